// Precomputed photon map radiance (Christensen 1999, "Faster photon map global
// illumination"): the full estimate (global + caustic maps) is computed once
// at a subset of global photon sites; final gathering then reads the nearest
// site whose normal agrees instead of running two k-nearest queries per ray.
// Stored without the albedo, so textured surfaces stay sharp.
#pragma once
#include <atomic>
#include <vector>

#include "photon/kdtree.h"
#include "photon/photon.h"
#include "photon/radiance_estimate.h"

namespace lantern {

struct CacheSite {
  float pos[3];
  float normal[3];       // on the side the photon arrived from
  float irradiance[3];   // sum(phi w) / (norm pi r^2): times albedo/pi gives radiance
  Vec3 position() const { return {pos[0], pos[1], pos[2]}; }
};

class RadianceCache {
 public:
  RadianceCache() = default;
  // sites: (position, normal) pairs recorded while tracing photons.
  RadianceCache(const std::vector<std::pair<Vec3, Vec3>>& sites, const KdTree<Photon>& global, const KdTree<Photon>& caustic,
                const EstimateSettings& global_est, const EstimateSettings& caustic_est, const std::atomic<bool>& cancel);
  // The cached irradiance term at x (normal n); false if no agreeing site is
  // near enough (the caller then estimates from the maps).
  bool lookup(Vec3 x, Vec3 n, float max_dist2, Vec3& irradiance) const;
  size_t size() const { return tree_.size(); }
  size_t bytes() const { return tree_.bytes(); }

 private:
  KdTree<CacheSite> tree_;
};

// The irradiance term of diffuse_radiance_estimate: the estimate without albedo/pi.
Vec3 irradiance_estimate(const KdTree<Photon>& map, Vec3 x, Vec3 n, const EstimateSettings& s);

}  // namespace lantern
