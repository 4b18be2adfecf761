// A committed light: what every light type needs to be sampled, in one
// record. Units are radiometric: radiance (W/m^2/sr) for surfaces, radiant
// intensity (W/sr) for points and spots, irradiance (W/m^2) for the sun.
// How lights emit is light/emission.h.
#pragma once
#include <cstdint>

#include "math/vec.h"
#include "scene/scene_desc.h"

namespace lantern {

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
  bool spot_axis_cosine = true;           // spot: the mask times the cosine to the axis (Cycles 3.x)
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

// Builds a committed light from its description (not for mesh lights).
Light make_light(const LightDesc& d, float scene_radius);

}  // namespace lantern
