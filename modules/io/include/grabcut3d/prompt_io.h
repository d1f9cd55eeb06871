#pragma once

// Forwarding header: the unit moved to grabcut3d/io/prompt_io.h; this name keeps working for
// existing code.

#include "grabcut3d/io/prompt_io.h"
