#include "light/direct_light.h"

#include "sample/warp.h"
#include "scene/scene.h"

namespace lantern {

Vec3 sample_direct_light(const Scene& scene, const SurfaceHit& hit, const ShadingPoint& sp, Vec3 wo, Sampler& sampler,
                         RayCounter& counter, bool mis) {
  Vec2 u_pick = sampler.next_2d();
  Vec2 u_point = sampler.next_2d();
  const Distribution1D& power = scene.light_power();
  if (power.empty()) return Vec3(0.0f);
  float u = u_pick.x;
  uint32_t li = power.sample(u);
  const Light& light = scene.lights()[li];
  float p_pick = power.pmf(li);
  LightSample ls;
  if (!sample_light(scene, light, hit.p, u_point, ls)) return Vec3(0.0f);
  Vec3 f = bsdf_eval(sp, wo, ls.wi);
  if (is_black(f)) return Vec3(0.0f);
  Vec3 origin = Scene::offset_origin(hit.p, hit.ng, ls.wi);
  float tmax = ls.dist >= 1e29f ? 1e30f : ls.dist * (1 - 1e-4f);
  ++counter.rays;
  if (scene.occluded(origin, ls.wi, tmax)) return Vec3(0.0f);
  float pdf = p_pick * ls.pdf;
  if (ls.delta || !mis) return f * ls.Li / pdf;
  float w = power_heuristic(pdf, bsdf_pdf(sp, wo, ls.wi));
  return f * ls.Li * (w / pdf);
}

float direct_light_pdf(const Scene& scene, Vec3 from, const SurfaceHit& hit) {
  if (hit.light < 0) return 0;
  const Light& l = scene.lights()[hit.light];
  return scene.light_power().pmf(uint32_t(hit.light)) * surface_light_pdf(l, from, hit.p, hit.ng);
}

Vec3 escaped_radiance(const Scene& scene, Vec3 d, bool after_delta, float bsdf_pdf) {
  Vec3 L = scene.world_color();
  // Only the suns can be hit by a ray that left the scene; the scene lists
  // them, so a scene of thousands of lamps pays nothing here.
  for (uint32_t i : scene.suns()) {
    float pdf;
    Vec3 Le = sun_radiance(scene.lights()[i], d, pdf);
    if (is_black(Le)) continue;
    float w = after_delta ? 1.0f : power_heuristic(bsdf_pdf, scene.light_power().pmf(i) * pdf);
    L += Le * w;
  }
  return L;
}

}  // namespace lantern
