// How each light emits: light samples towards a shading point, the radiance
// a ray finds on a surface light, and photons leaving a light. One place that
// knows each light type's emission (the committed record: scene/light.h).
#pragma once
#include <cstdint>

#include "math/vec.h"
#include "scene/light.h"

namespace lantern {

class Scene;
struct SurfaceHit;

// A light sample as seen from a shading point.
struct LightSample {
  Vec3 wi;          // unit direction towards the light
  float dist = 0;   // distance to the sampled point (infinite lights: large)
  Vec3 Li;          // incident radiance (or intensity / d^2 for delta lights)
  float pdf = 0;    // solid-angle density of wi (1 for delta lights)
  bool delta = false;
};

// Samples light `l` from point p. Returns false when it cannot contribute.
bool sample_light(const Scene& scene, const Light& l, Vec3 p, Vec2 u, LightSample& out);

// Solid-angle density with which sample_light would have produced the point
// `pl` (normal nl) on surface light l as seen from p: used for MIS on hits.
float surface_light_pdf(const Light& l, Vec3 p, Vec3 pl, Vec3 nl);

// Radiance of a surface light seen along direction d at `hit` (the light's
// point, normal hit.ng).
Vec3 surface_light_radiance(const Scene& scene, const Light& l, const SurfaceHit& hit, Vec3 d);

// Sun radiance arriving along escaped direction d, with its solid-angle pdf.
Vec3 sun_radiance(const Light& l, Vec3 d, float& pdf);

// Cycles' spot cone mask: smoothstep over the blend region (the same in 3.x
// and 4.x), times the cosine to the axis where Light::spot_axis_cosine says
// so (what Cycles 3.x's spot_attenuation returns; 4.0 dropped the cosine).
float spot_attenuation(const Light& l, Vec3 dir_from_light);

// A photon leaving a light: where, which way, and the power it carries
// (emitted radiance x cos / (pdf of the position x pdf of the direction)),
// before dividing by the light's selection probability and the photon count.
struct EmissionSample {
  Vec3 origin, dir, power;
};
bool sample_emission(const Scene& scene, const Light& l, Vec2 u_pos, Vec2 u_dir, EmissionSample& out);

}  // namespace lantern
