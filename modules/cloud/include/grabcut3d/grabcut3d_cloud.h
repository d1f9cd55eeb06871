#pragma once

// Forwarding header: the unit moved to grabcut3d/cloud/grabcut3d_cloud.h; this name keeps working
// for existing code.

#include "grabcut3d/cloud/grabcut3d_cloud.h"
