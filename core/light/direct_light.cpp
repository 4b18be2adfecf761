#include "light/direct_light.h"

#include "light/light_sampler.h"
#include "sample/warp.h"
#include "scene/scene.h"

namespace lantern {

Vec3 sample_direct_light(const Scene& scene, const LightSampler& lights, const SurfaceHit& hit, const ShadingPoint& sp,
                         Vec3 wo, Sampler& sampler, RayCounter& counter, LightSet& set, int bsdf_samples) {
  lights.plan(hit.p, facing(hit.ng, wo), sampler.next_1d_if(lights.plan_reads_u()), set, glossiness(sp, wo));
  ++counter.shading_points;
  counter.lights_on += uint64_t(set.count);
  // Each ray's light is chosen one ray ahead and its data prefetched: with
  // thousands of lamps the L_off ray's lamp is far away and out of cache
  // (two dependent misses, a sixth of a direct-light render of
  // rooms-lights-10000), and the ray before it hides the wait. The draws
  // keep their order, so images are unchanged.
  // (Scalars, not a struct copied per ray: the copy went through the stack
  // with mixed-width stores and loads that stall store forwarding, 2% of a
  // path-traced cornell-glass.)
  Vec2 next_point;
  uint32_t next_light = 0;
  float next_expected = 0;
  bool next_ok = false;
  const bool choice_reads_u = lights.choice_reads_u();
  auto pick = [&](int k) {
    const float u_pick = sampler.next_1d_if(choice_reads_u);
    next_point = sampler.next_2d();
    next_ok = lights.choose(set, k, u_pick, next_light, next_expected);
    if (next_ok) scene.prefetch_light(next_light);
  };
  const int rays = set.total_rays();
  Vec3 sum(0.0f);
  if (rays > 0) pick(0);
  for (int k = 0; k < rays; ++k) {
    const Vec2 u_point = next_point;
    const uint32_t light = next_light;
    const float expected = next_expected;
    const bool ok = next_ok;
    if (k + 1 < rays) pick(k + 1);
    if (!ok) continue;
    LightSample ls;
    if (!sample_light(scene, scene.lights()[light], hit.p, u_point, ls)) continue;
    float bsdf_density;
    Vec3 f = bsdf_eval(sp, wo, ls.wi, bsdf_density);
    if (is_black(f)) continue;
    // The shadow ray runs from the offset origin to the light point itself.
    // Along wi for ls.dist it would end past the light's surface by the
    // offset over the cosine: a lamp hung 1 cm below a ceiling shadowed
    // nearly every ray from the ceiling beside it that way.
    Vec3 origin = Scene::offset_origin(hit.p, hit.ng, ls.wi), dir = ls.wi;
    float tmax = 1e30f;
    if (ls.dist < 1e29f) {
      Vec3 to = hit.p + ls.wi * ls.dist - origin;
      float len = length(to);
      if (!(len > 0)) continue;  // the light point is the origin itself
      dir = to / len;
      tmax = len * (1 - 1e-4f);
    }
    ++counter.rays;
    if (scene.occluded(origin, dir, tmax)) continue;
    // The plan puts `expected` rays on this light on average, each with
    // density ls.pdf: together one sample of density expected x pdf.
    float pdf = expected * ls.pdf;
    float w = (ls.delta || bsdf_samples == 0) ? 1.0f : power_heuristic(pdf, float(bsdf_samples) * bsdf_density);
    sum += f * ls.Li * (w / pdf);
  }
  return sum;
}

namespace {
// Effective solid-angle density (expected rays x pdf of the point) with which
// the plan `set` made at `from` samples the light point a BSDF ray just hit.
float direct_light_pdf(const Scene& scene, const LightSampler& lights, const LightSet& set, Vec3 from,
                       const SurfaceHit& hit) {
  if (hit.light < 0) return 0;
  const Light& l = scene.lights()[hit.light];
  return lights.expected_rays(set, uint32_t(hit.light)) * surface_light_pdf(l, from, hit.p, hit.ng);
}
}  // namespace

float bsdf_emission_weight(const Scene& scene, const LightSampler& lights, const LightSet& set, Vec3 from,
                           const SurfaceHit& hit, float bsdf_pdf, int bsdf_samples) {
  return power_heuristic(float(bsdf_samples) * bsdf_pdf, direct_light_pdf(scene, lights, set, from, hit));
}

Vec3 escaped_radiance(const Scene& scene, Vec3 d, const LightSampler* lights, const LightSet* set, float bsdf_pdf) {
  Vec3 L = scene.world_color();
  // Only the suns can be hit by a ray that left the scene; the scene lists
  // them, so a scene of thousands of lamps pays nothing here.
  for (uint32_t i : scene.suns()) {
    float pdf;
    Vec3 Le = sun_radiance(scene.lights()[i], d, pdf);
    if (is_black(Le)) continue;
    float w = set ? power_heuristic(bsdf_pdf, lights->expected_rays(*set, i) * pdf) : 1.0f;
    L += Le * w;
  }
  return L;
}

}  // namespace lantern
