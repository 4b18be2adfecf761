#include "photon/radiance_cache.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace lantern {

RadianceCache::RadianceCache(const std::vector<std::pair<Vec3, Vec3>>& sites, const KdTree<Photon>& global,
                             const KdTree<Photon>& caustic, const EstimateSettings& global_est,
                             const EstimateSettings& caustic_est, const std::atomic<bool>& cancel) {
  // In chunks, each allocated by the thread that fills it: one zeroed array
  // of all sites up front takes 40 ms of page faults on this machine for
  // 344k sites, time a cancel would wait for.
  const size_t chunk = 4096, chunks = (sites.size() + chunk - 1) / chunk;
  std::vector<std::vector<CacheSite>> parts(chunks);
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
    for (size_t i = c * chunk; i < std::min(sites.size(), (c + 1) * chunk); ++i) {
      if (cancel.load(std::memory_order_relaxed)) return;
      Vec3 x = sites[i].first, n = sites[i].second;
      float r2 = 0;
      Vec3 e = irradiance_estimate(global, x, n, global_est, &r2) + irradiance_estimate(caustic, x, n, caustic_est);
      // A site serves lookups within half its estimate's radius. (With a
      // site at every importon it served r / sqrt(8); at every second one,
      // that left glossy-interior's gathering hits without a site twice as
      // often, and their full estimates made the render 16-35% slower.)
      const float reach2 = r2 / 4, reach = std::sqrt(reach2);
      const bool clear = global_est.visibility && visible_without_rays(*global_est.visibility, x, n, reach);
      parts[c].push_back(CacheSite{{x.x, x.y, x.z}, {n.x, n.y, n.z}, {e.x, e.y, e.z}, reach2, clear});
    }
  });
  if (cancel.load()) return;  // cancelled: an empty cache (the render is stopping)
  std::vector<CacheSite> out;
  out.reserve(sites.size());
  for (std::vector<CacheSite>& p : parts) {
    if (cancel.load(std::memory_order_relaxed)) return;  // per part, as importance.cpp's merge
    out.insert(out.end(), p.begin(), p.end());
    p = {};
  }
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
  int pick = tree_.nearest_accepted(x, max_reach2_, [&](uint32_t i, float d2) {
    const CacheSite& s = sites_[tree_.items()[i].site];
    return s.normal[0] * n.x + s.normal[1] * n.y + s.normal[2] * n.z >= 0.9f && d2 <= s.reach2;
  });
  if (pick < 0) return false;
  const CacheSite& s = sites_[tree_.items()[uint32_t(pick)].site];
  const Vec3 site_normal(s.normal[0], s.normal[1], s.normal[2]);
  if (scene && !s.clear && !photon_visible(*scene, x, n, s.position(), site_normal, site_normal)) return false;
  irradiance = {s.irradiance[0], s.irradiance[1], s.irradiance[2]};
  return true;
}

}  // namespace lantern
