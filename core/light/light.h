// Light types and their sampling: one place that knows how each light emits.
// Units are radiometric: radiance (W/m^2/sr) for surfaces, radiant intensity
// (W/sr) for points and spots, irradiance (W/m^2) for the sun.
#pragma once
#include <cstdint>

#include "math/vec.h"
#include "scene/scene_desc.h"

namespace lantern {

class Scene;
struct SurfaceHit;

// What sampling a mesh light reads comes first, in one cache line: with
// thousands of lamps, the one a shadow ray goes to is rarely in cache.
struct alignas(64) Light {
  LightKind kind = LightKind::Point;
  Vec3 emission;          // mesh/rect/disk: radiance; point/spot: intensity; sun: radiance inside its cone
  float area = 0;         // mesh/rect/disk surface area
  uint32_t tri_begin = 0, tri_count = 0;  // mesh lights: range in the scene's light triangles
  uint32_t material = 0;                  // mesh lights: the emissive material (its texture)
  float power = 0;        // scalar emitted power, for power-proportional selection
  Vec3 position;          // point/spot/rect/disk centre
  Vec3 normal;            // rect/disk: emitting side; spot: axis; sun: direction light travels
  Vec3 axis_x, axis_y;    // rect: half edges; disk: radii (ellipse axes)
  float radius = 0;       // point/spot sphere radius
  float cos_spot = -1, spot_smooth = 0;  // spot cone (Cycles' spot_attenuation)
  float cos_sun = 1;      // cos of the sun's angular radius (1: a delta direction)
  Vec3 sun_irradiance;
  // Where and which way it emits, for the light BVH (not set for suns):
  // bounds of the emitter; emission directions lie within acos(cos_theta_o)
  // of cone_axis (cos_theta_o = -1: all directions), or of -cone_axis too
  // when two_sided.
  Vec3 bounds_min, bounds_max;
  Vec3 cone_axis{0, 0, 1};
  float cos_theta_o = -1;
  bool two_sided = false;
  bool is_delta() const {
    return (kind == LightKind::Point || kind == LightKind::Spot) ? radius == 0 : (kind == LightKind::Sun && cos_sun >= 1);
  }
};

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

// Cycles 3.4's spot cone mask: smoothstep over the blend region, times the
// cosine to the axis (that is what Cycles' spot_attenuation returns).
float spot_attenuation(const Light& l, Vec3 dir_from_light);

// A photon leaving a light: where, which way, and the power it carries
// (emitted radiance x cos / (pdf of the position x pdf of the direction)),
// before dividing by the light's selection probability and the photon count.
struct EmissionSample {
  Vec3 origin, dir, power;
};
bool sample_emission(const Scene& scene, const Light& l, Vec2 u_pos, Vec2 u_dir, EmissionSample& out);

// Builds a committed light from its description (not for mesh lights).
Light make_light(const LightDesc& d, float scene_radius);

}  // namespace lantern
