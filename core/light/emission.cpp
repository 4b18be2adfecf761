#include "light/emission.h"

#include "sample/warp.h"
#include "scene/scene.h"

namespace lantern {

namespace {
float smoothstep01(float t) {
  t = std::min(std::max(t, 0.0f), 1.0f);
  return t * t * (3 - 2 * t);
}
}  // namespace

float spot_attenuation(const Light& l, Vec3 dir_from_light) {
  const float c = dot(dir_from_light, l.normal);
  if (c <= l.cos_spot) return 0;
  const float t = c - l.cos_spot;
  const float blend = l.spot_smooth > 0 && t < l.spot_smooth ? smoothstep01(t / l.spot_smooth) : 1.0f;
  return l.spot_axis_cosine ? c * blend : blend;
}

namespace {
// Which sides emit: a mesh both, as Cycles; rect/disk lights the front only.
Vec3 one_sided(const Light& l, Vec3 n, Vec3 d, Vec3 Le) {
  return l.kind == LightKind::Mesh || dot(n, d) < 0 ? Le : Vec3(0.0f);
}
}  // namespace

Vec3 surface_light_radiance(const Scene& scene, const Light& l, const SurfaceHit& hit, Vec3 d) {
  return one_sided(l, hit.ng, d, scene.emitted(l, hit));
}

float surface_light_pdf(const Light& l, Vec3 p, Vec3 pl, Vec3 nl) {
  Vec3 d = pl - p;
  float dist2 = dot(d, d);
  float cos_l = std::abs(dot(nl, d)) / std::sqrt(dist2);
  if (cos_l <= 0 || l.area <= 0) return 0;
  return dist2 / (cos_l * l.area);
}

Vec3 sun_radiance(const Light& l, Vec3 d, float& pdf) {
  pdf = 0;
  if (l.cos_sun >= 1 || dot(d, -l.normal) < l.cos_sun) return Vec3(0.0f);
  pdf = uniform_cone_pdf(l.cos_sun);
  return l.emission;
}

bool sample_light(const Scene& scene, const Light& l, Vec3 p, Vec2 u, LightSample& s) {
  switch (l.kind) {
    case LightKind::Point:
    case LightKind::Spot: {
      Vec3 to = l.position - p;
      float d2 = dot(to, to);
      if (d2 <= 0) return false;
      float d = std::sqrt(d2);
      Vec3 w = to / d;
      float mask = l.kind == LightKind::Spot ? spot_attenuation(l, -w) : 1.0f;
      if (mask <= 0) return false;
      if (l.radius <= 0) {
        s.wi = w;
        s.dist = d;
        s.Li = l.emission * (mask / d2);
        s.pdf = 1;
        s.delta = true;
        return true;
      }
      if (d <= l.radius) return false;
      // Uniform point on the disk of radius r through the centre, facing p.
      Frame f(w);
      Vec2 c = concentric_disk(u);
      Vec3 pl = l.position + (f.s * c.x + f.t * c.y) * l.radius;
      Vec3 dl = pl - p;
      float dist2 = dot(dl, dl);
      s.dist = std::sqrt(dist2);
      s.wi = dl / s.dist;
      float cos_l = dot(s.wi, w);
      if (cos_l <= 0) return false;
      s.pdf = dist2 / (cos_l * kPi * l.radius * l.radius);
      s.Li = l.emission * mask;
      s.delta = false;
      return true;
    }
    case LightKind::Rect:
    case LightKind::Disk: {
      Vec3 pl;
      if (l.kind == LightKind::Rect) {
        pl = l.position + l.axis_x * (2 * u.x - 1) + l.axis_y * (2 * u.y - 1);
      } else {
        Vec2 c = concentric_disk(u);
        pl = l.position + l.axis_x * c.x + l.axis_y * c.y;
      }
      Vec3 dl = pl - p;
      float dist2 = dot(dl, dl);
      if (dist2 <= 0) return false;
      s.dist = std::sqrt(dist2);
      s.wi = dl / s.dist;
      s.Li = one_sided(l, l.normal, s.wi, l.emission);
      if (is_black(s.Li)) return false;
      s.pdf = surface_light_pdf(l, p, pl, l.normal);
      s.delta = false;
      return s.pdf > 0;
    }
    case LightKind::Mesh: {
      Vec3 nl, Le;
      Vec3 pl = scene.sample_mesh_light(l, u, nl, Le);
      Vec3 dl = pl - p;
      float dist2 = dot(dl, dl);
      if (dist2 <= 0) return false;
      s.dist = std::sqrt(dist2);
      s.wi = dl / s.dist;
      s.pdf = surface_light_pdf(l, p, pl, nl);
      s.Li = Le;
      s.delta = false;
      return s.pdf > 0;
    }
    case LightKind::Sun: {
      Vec3 to_sun = -l.normal;
      s.dist = 1e30f;
      if (l.cos_sun >= 1) {
        s.wi = to_sun;
        s.Li = l.emission;
        s.pdf = 1;
        s.delta = true;
        return true;
      }
      s.wi = Frame(to_sun).to_world(uniform_cone(u, l.cos_sun));
      s.Li = l.emission;
      s.pdf = uniform_cone_pdf(l.cos_sun);
      s.delta = false;
      return true;
    }
  }
  return false;
}

bool sample_emission(const Scene& scene, const Light& l, Vec2 u_pos, Vec2 u_dir, EmissionSample& e) {
  switch (l.kind) {
    case LightKind::Point:
    case LightKind::Spot: {
      // A sphere's light leaves its centre for photon purposes: the radius
      // only softens shadows, which the photons do not carry.
      e.origin = l.position;
      if (l.kind == LightKind::Point) {
        e.dir = uniform_sphere(u_dir);
        e.power = l.emission * (l.radius > 0 ? kPi * l.radius * l.radius : 1.0f) * (4 * kPi);
        return true;
      }
      float cos_max = l.cos_spot;
      e.dir = Frame(l.normal).to_world(uniform_cone(u_dir, cos_max));
      float mask = spot_attenuation(l, e.dir);
      if (mask <= 0) return false;
      e.power = l.emission * (l.radius > 0 ? kPi * l.radius * l.radius : 1.0f) * (mask / uniform_cone_pdf(cos_max));
      return true;
    }
    case LightKind::Rect:
    case LightKind::Disk: {
      if (l.kind == LightKind::Rect) {
        e.origin = l.position + l.axis_x * (2 * u_pos.x - 1) + l.axis_y * (2 * u_pos.y - 1);
      } else {
        Vec2 c = concentric_disk(u_pos);
        e.origin = l.position + l.axis_x * c.x + l.axis_y * c.y;
      }
      e.dir = Frame(l.normal).to_world(cosine_hemisphere(u_dir));
      e.power = l.emission * (kPi * l.area);  // L cos / ((1/A) (cos/pi))
      return true;
    }
    case LightKind::Mesh: {
      Vec3 n, Le;
      // u_pos.x picks the triangle and, rescaled, the point; u_dir.x the side.
      e.origin = scene.sample_mesh_light(l, u_pos, n, Le);
      float side = u_dir.x < 0.5f ? 1.0f : -1.0f;
      Vec2 ud{u_dir.x < 0.5f ? 2 * u_dir.x : 2 * u_dir.x - 1, u_dir.y};
      e.dir = Frame(n * side).to_world(cosine_hemisphere(ud));
      e.power = Le * (2 * kPi * l.area);  // both sides: pdf of the direction halves
      return true;
    }
    case LightKind::Sun: {
      // Photons from a disk covering the scene, perpendicular to the sun.
      float R = scene.bounding_radius() * 1.01f;
      Frame f(l.normal);
      Vec2 c = concentric_disk(u_pos);
      e.origin = scene.bounding_center() - l.normal * (2 * R) + (f.s * c.x + f.t * c.y) * R;
      e.dir = l.cos_sun < 1 ? f.to_world(uniform_cone(u_dir, l.cos_sun)) : l.normal;
      e.power = l.sun_irradiance * (kPi * R * R);
      return true;
    }
  }
  return false;
}

}  // namespace lantern
