// Precomputed photon map radiance (Christensen 1999, "Faster photon map global
// illumination"): the full estimate (global + caustic maps) is computed once
// at a set of sites; final gathering then reads the nearest
// site whose normal agrees instead of running two k-nearest queries per ray.
// Stored without the albedo, so textured surfaces stay sharp.
// Where the sites sit matters. Christensen puts them at photon positions,
// so they are densest where it is brightest: the nearest site to a gather
// hit leans towards the bright side of every gradient. With an importance
// map Lantern puts them at the importons instead, which sit where final
// gathering looks and care nothing for brightness: against the full
// estimate (photon.precompute off), image means at 32 spp, seeds 4 and 5,
// went from +2.0% to 0.0% on indirect-caustic and from +2.2% to 0.0% on
// door-slit, and glossy-interior (seed 3) from +1.8% to +1.0%. Without
// importance the sites are every 2nd global photon. A site is used
// only within r/sqrt(8) of itself, r its own estimate radius, which bounds
// that bias by the irradiance change over that distance; elsewhere the caller
// estimates from the maps. (With photon sites: at r/4 about 14% of lookups
// would find no site, by estimate; at r/sqrt(8) 3.3% of rooms-10x10's
// missed, measured. r/sqrt(8) rendered glossy-interior 1.5x faster than r/4
// and brightened it by 0.7%, door-slit by 1.5%, measured at 16 spp.)
#pragma once
#include <atomic>
#include <vector>

#include "photon/kdtree.h"
#include "photon/photon.h"
#include "photon/radiance_estimate.h"
#include "photon/surface_site.h"

namespace lantern {

struct CacheSite {
  float pos[3];
  float normal[3];       // on the side the photon arrived from
  float irradiance[3];   // sum(phi w) / (norm pi r^2): times albedo/pi gives radiance
  float reach2;          // (r / 2)^2, r the estimate's radius
  bool clear;            // only its own plane lies within reach: a lookup here needs no visibility ray
  Vec3 position() const { return {pos[0], pos[1], pos[2]}; }
};

// The kd-tree holds only positions and site numbers (16 B, not the site's
// 40): lookups are bound by the memory their descent touches.
struct CachePoint {
  float pos[3];
  uint32_t site;
  Vec3 position() const { return {pos[0], pos[1], pos[2]}; }
};

class RadianceCache {
 public:
  RadianceCache() = default;
  // sites: (position, normal) pairs recorded while tracing photons.
  RadianceCache(const std::vector<SurfaceSite>& sites, const KdTree<Photon>& global, const KdTree<Photon>& caustic,
                const EstimateSettings& global_est, const EstimateSettings& caustic_est, const std::atomic<bool>& cancel);
  // The cached irradiance term at x (normal n); false if no agreeing site is
  // near enough (the caller then estimates from the maps).
  // With `scene`, the site must also be visible from x (no reading across a wall).
  bool lookup(Vec3 x, Vec3 n, Vec3& irradiance, const Scene* scene = nullptr) const;
  size_t size() const { return sites_.size(); }
  size_t bytes() const { return tree_.bytes() + sites_.capacity() * sizeof(CacheSite); }

 private:
  KdTree<CachePoint> tree_;
  std::vector<CacheSite> sites_;
  float max_reach2_ = 0;
};

// The irradiance term of radiance_estimate for a Lambert surface (the
// estimate without albedo/pi); `radius2` (optional) receives the squared radius it used.
Vec3 irradiance_estimate(const KdTree<Photon>& map, Vec3 x, Vec3 n, const EstimateSettings& s, float* radius2 = nullptr);

}  // namespace lantern
