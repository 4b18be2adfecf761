#include "photon/radiance_cache.h"

#include <algorithm>
#include <cmath>

#include "photon/chunked.h"

namespace lantern {

RadianceCache::RadianceCache(const std::vector<SurfaceSite>& sites, const KdTree<Photon>& global,
                             const KdTree<Photon>& caustic, const EstimateSettings& global_est,
                             const EstimateSettings& caustic_est, const std::atomic<bool>& cancel) {
  struct Part {
    std::vector<CacheSite> sites;
  };
  std::vector<Part> parts;
  const bool built = for_each_chunk(sites.size(), 4096, cancel, parts, [&](uint64_t begin, uint64_t end, Part& part) {
    for (uint64_t i = begin; i < end; ++i) {
      if (cancel.load(std::memory_order_relaxed)) return;
      Vec3 x = sites[i].position, n = sites[i].normal;
      float r2 = 0;
      Vec3 e = irradiance_estimate(global, x, n, global_est, &r2) + irradiance_estimate(caustic, x, n, caustic_est);
      // A site serves lookups within half its estimate's radius. (With a
      // site at every importon it served r / sqrt(8); at every second one,
      // that left glossy-interior's gathering hits without a site twice as
      // often, and their full estimates made the render 16-35% slower.)
      const float reach2 = r2 / 4, reach = std::sqrt(reach2);
      const bool clear = global_est.visibility && visible_without_rays(*global_est.visibility, x, n, reach);
      part.sites.push_back(CacheSite{{x.x, x.y, x.z}, {n.x, n.y, n.z}, {e.x, e.y, e.z}, reach2, clear});
    }
  });
  std::vector<CacheSite> out;
  if (!built || !concat_parts(parts, &Part::sites, out, cancel)) return;  // cancelled: an empty cache (the render is stopping)
  std::vector<CachePoint> points(out.size());
  for (size_t i = 0; i < out.size(); ++i) {
    max_reach2_ = std::max(max_reach2_, out[i].reach2);
    points[i] = CachePoint{{out[i].pos[0], out[i].pos[1], out[i].pos[2]}, uint32_t(i)};
  }
  sites_ = std::move(out);
  tree_ = KdTree<CachePoint>(std::move(points), &cancel);
}

bool RadianceCache::lookup(Vec3 x, Vec3 n, Vec3& irradiance, const Scene* scene) const {
  // The nearest site that faces the same way and has x in its reach.
  // Within 26 degrees: a site's irradiance is that of its own surface's
  // side; a curved one bends less across a site's reach (half an estimate's
  // radius).
  constexpr float kSameSurface = 0.9f;
  int pick = tree_.nearest_accepted(x, max_reach2_, [&](uint32_t i, float d2) {
    const CacheSite& s = sites_[tree_.items()[i].site];
    return s.normal[0] * n.x + s.normal[1] * n.y + s.normal[2] * n.z >= kSameSurface && d2 <= s.reach2;
  });
  if (pick < 0) return false;
  const CacheSite& s = sites_[tree_.items()[uint32_t(pick)].site];
  const Vec3 site_normal(s.normal[0], s.normal[1], s.normal[2]);
  if (scene && !s.clear && !photon_visible(*scene, x, n, s.position(), site_normal, site_normal)) return false;
  irradiance = {s.irradiance[0], s.irradiance[1], s.irradiance[2]};
  return true;
}

}  // namespace lantern
