// The renderer's parameters (params.cpp) as typed settings, read once when a
// renderer is committed.
#pragma once
#include "integrator/settings.h"
#include "render/params.h"

namespace lantern {

// Throws Error naming the parameters whose values do not go together, or
// OutOfMemory when the render would not fit memory_limit.
RenderSettings render_settings(const ParamSet& p);

}  // namespace lantern
