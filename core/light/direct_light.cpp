#include "light/direct_light.h"

#include "light/emission.h"
#include "light/light_sampler.h"
#include "sample/warp.h"
#include "scene/scene.h"

namespace lantern {

Vec3 sample_direct_light(const Scene& scene, const LightSampler& lights, const SurfaceHit& hit, const BsdfAt& bsdf,
                         Sampler& sampler, RayCounter& counter, LightSet& set, int bsdf_samples) {
  const Vec3 wo = bsdf.wo();
  lights.plan(hit.p, facing(hit.ng, wo), sampler.next_1d_if(lights.plan_reads_u()), set, glossiness(bsdf.point(), wo));
  ++counter.shading_points;
  counter.lights_on += uint64_t(set.count);
  // The rays go in batches: a batch's lights are chosen (their data
  // prefetched: with thousands of lamps a random lamp is out of cache), its
  // light points sampled and weighed, and only then its shadow rays traced.
  // One ray at a time, each sample's chain of dependent loads, square roots
  // and divisions waited behind the previous ray's traversal; a batch's
  // samples do not depend on each other, so the processor overlaps them.
  // Draws, arithmetic and the order of the sum are as one ray at a time, so
  // images are unchanged.
  constexpr int kBatch = 4;
  const bool choice_reads_u = lights.choice_reads_u();
  const int rays = set.total_rays();
  Vec3 sum(0.0f);
  for (int first = 0; first < rays; first += kBatch) {
    const int n = std::min(kBatch, rays - first);
    uint32_t light[kBatch];
    float expected[kBatch];
    bool ok[kBatch];
    Vec2 u_point[kBatch];
    for (int j = 0; j < n; ++j) {
      const float u_pick = sampler.next_1d_if(choice_reads_u);
      u_point[j] = sampler.next_2d();
      ok[j] = lights.choose(set, first + j, u_pick, light[j], expected[j]);
      if (ok[j]) scene.prefetch_light(light[j]);
    }
    // What each unoccluded ray adds, and its segment.
    Vec3 add[kBatch], origin[kBatch], dir[kBatch];
    float tmax[kBatch];
    int m = 0;
    for (int j = 0; j < n; ++j) {
      if (!ok[j]) continue;
      LightSample ls;
      if (!sample_light(scene, scene.lights()[light[j]], hit.p, u_point[j], ls)) continue;
      float bsdf_density;
      Vec3 f = bsdf.eval(ls.wi, bsdf_density);
      if (is_black(f)) continue;
      // The shadow ray runs from the offset origin to the light point itself.
      // Along wi for ls.dist it would end past the light's surface by the
      // offset over the cosine: a lamp hung 1 cm below a ceiling shadowed
      // nearly every ray from the ceiling beside it that way.
      origin[m] = Scene::offset_origin(hit.p, hit.ng, ls.wi);
      dir[m] = ls.wi;
      tmax[m] = 1e30f;
      if (ls.dist < 1e29f) {
        Vec3 to = hit.p + ls.wi * ls.dist - origin[m];
        float len = length(to);
        if (!(len > 0)) continue;  // the light point is the origin itself
        dir[m] = to / len;
        tmax[m] = len * (1 - 1e-4f);
      }
      // The plan puts `expected` rays on this light on average, each with
      // density ls.pdf: together one sample of density expected x pdf.
      float pdf = expected[j] * ls.pdf;
      float w = (ls.delta || bsdf_samples == 0) ? 1.0f : power_heuristic(pdf, float(bsdf_samples) * bsdf_density);
      add[m++] = f * ls.Li * (w / pdf);
    }
    for (int j = 0; j < m; ++j) {
      ++counter.rays;
      if (!scene.occluded(origin[j], dir[j], tmax[j])) sum += add[j];
    }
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
