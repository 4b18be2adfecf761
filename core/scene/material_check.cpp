#include "scene/material_check.h"
#include "util/number_text.h"

#include <cmath>
#include <utility>

namespace lantern {

void check_material_values(const MaterialDesc& m, const std::string& what, ErrorCode code) {
  if (!is_finite(m.base_color) || !is_finite(m.emission) || !std::isfinite(m.ior))
    throw Error(code, what + " has a NaN or infinite colour, emission or IOR");
  if (min_component(m.base_color) < 0 || min_component(m.emission) < 0)
    throw Error(code, what + " has a negative colour or emission");
  // Principled v2's specular layer reads the IOR whether or not light refracts.
  if ((m.kind == MaterialKind::Glass || m.kind == MaterialKind::PrincipledV2 ||
       (m.kind == MaterialKind::Principled && m.transmission > 0)) &&
      !(m.ior > 0))
    throw Error(code, what + " has IOR " + number_text(m.ior) + "; it must be > 0");
  const PrincipledV2Inputs& v2 = m.v2;
  for (auto [name, c] : {std::pair<const char*, Vec3>{"specular_tint", v2.specular_tint}, {"coat_tint", v2.coat_tint},
                         {"sheen_tint", v2.sheen_tint}})
    if (!is_finite(c) || min_component(c) < 0) throw Error(code, what + " has a NaN, infinite or negative " + name);
  if (!(v2.coat_ior >= 1) || !std::isfinite(v2.coat_ior))
    throw Error(code, what + " has coat_ior " + number_text(v2.coat_ior) + "; it must be >= 1");
  for (auto [name, v] : {std::pair<const char*, float>{"roughness", m.roughness}, {"metallic", m.metallic},
                         {"specular", m.specular}, {"transmission", m.transmission},
                         {"transmission_roughness", m.transmission_roughness}, {"alpha", m.alpha},
                         {"alpha_cutoff", m.alpha_cutoff}, {"specular_ior_level", v2.specular_ior_level},
                         {"coat_weight", v2.coat_weight}, {"coat_roughness", v2.coat_roughness},
                         {"sheen_weight", v2.sheen_weight}, {"sheen_roughness", v2.sheen_roughness},
                         {"subsurface_weight", v2.subsurface_weight}})
    if (!(v >= 0 && v <= 1)) throw Error(code, what + ": " + name + " = " + number_text(v) + " is outside [0, 1]");
  if (!std::isfinite(m.normal_scale)) throw Error(code, what + " has a NaN or infinite normal_strength");
  if (int(m.alpha_mode) > int(AlphaMode::Blend)) throw Error(code, what + " has an unknown alpha mode");
}

}  // namespace lantern
