#include "scene/light.h"

#include <cmath>

#include "sample/warp.h"

namespace lantern {

Light make_light(const LightDesc& d, float scene_radius) {
  Light l;
  l.kind = d.kind;
  Vec3 c = d.color * d.strength;
  l.position = d.position;
  l.normal = normalize(d.direction);
  switch (d.kind) {
    case LightKind::Point:
    case LightKind::Spot: {
      l.radius = d.radius;
      // Point lights with a radius emit as a disk facing the shading point, of
      // radiance I / (pi r^2): the same intensity seen from afar (Cycles 3.4).
      l.emission = l.radius > 0 ? c / (kPi * l.radius * l.radius) : c;
      if (d.kind == LightKind::Spot) {
        l.cos_spot = std::cos(0.5f * d.spot_size);
        l.spot_smooth = (1 - l.cos_spot) * d.spot_blend;
        l.spot_axis_cosine = d.spot_axis_cosine;
      }
      l.power = 4 * kPi * luminance(c);  // a spot masks, it does not concentrate (as Cycles)
      break;
    }
    case LightKind::Rect:
    case LightKind::Disk: {
      Vec3 up = d.up - l.normal * dot(d.up, l.normal);
      up = length(up) > 1e-6f ? normalize(up) : Frame(l.normal).t;
      Vec3 right = cross(up, l.normal);
      l.axis_x = right * (0.5f * d.size_x);
      l.axis_y = up * (0.5f * d.size_y);
      l.area = d.kind == LightKind::Rect ? d.size_x * d.size_y : kPi * 0.25f * d.size_x * d.size_y;
      l.emission = c;
      l.power = kPi * l.area * luminance(c);
      break;
    }
    case LightKind::Sun: {
      float half = 0.5f * d.angle;
      l.cos_sun = half > 0 ? std::cos(half) : 1.0f;
      l.sun_irradiance = c;
      // Uniform radiance inside the cone: E = L * pi * sin^2(half).
      float s = std::sin(half);
      l.emission = half > 0 ? c / (kPi * s * s) : c;
      l.power = luminance(c) * kPi * scene_radius * scene_radius;
      break;
    }
    case LightKind::Mesh:
      break;
  }
  // Bounds and emission cone (mesh lights get theirs from their triangles).
  Vec3 extent(l.radius);
  if (d.kind == LightKind::Rect || d.kind == LightKind::Disk) {
    extent = Vec3(std::abs(l.axis_x.x) + std::abs(l.axis_y.x), std::abs(l.axis_x.y) + std::abs(l.axis_y.y),
                  std::abs(l.axis_x.z) + std::abs(l.axis_y.z));
    l.cone_axis = l.normal;
    l.cos_theta_o = 1;  // one-sided, flat: every direction within 90 degrees of the normal (theta_e)
  } else if (d.kind == LightKind::Spot) {
    l.cone_axis = l.normal;
    l.cos_theta_o = l.cos_spot;
  }
  l.bounds_min = l.position - extent;
  l.bounds_max = l.position + extent;
  return l;
}

}  // namespace lantern
