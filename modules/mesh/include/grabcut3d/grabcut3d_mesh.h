#pragma once

// Forwarding header: the unit moved to grabcut3d/mesh/grabcut3d_mesh.h; this name keeps working for
// existing code.

#include "grabcut3d/mesh/grabcut3d_mesh.h"
