#pragma once
// Build.LayeringCheckFires: world may include core (line 3), not experiment (line 4).
#include "engine/core/error.h"
#include "engine/experiment/y.h"
