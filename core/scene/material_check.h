// One place that knows which material values are valid. Scene's commit
// checks every material with it (InvalidScene), and the C API checks each
// material as it is committed (InvalidArgument), so a host hears about a bad
// roughness at the call that set it, with the same words either way.
#pragma once
#include <string>

#include "scene/scene_desc.h"
#include "util/error.h"

namespace lantern {

// Throws Error(code, "<what>: ...") naming the first bad value: non-finite
// or negative colours, tints and emission, IOR <= 0 where light refracts
// (and for Principled v2's specular layer), coat_ior below 1, the [0, 1]
// factors (by their C API names), a non-finite normal strength.
void check_material_values(const MaterialDesc& m, const std::string& what, ErrorCode code);

}  // namespace lantern
