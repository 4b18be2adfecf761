#include "photon/radiance_estimate.h"

#include "photon/radiance_cache.h"
#include "scene/scene.h"

namespace lantern {

bool photon_visible(const Scene& scene, Vec3 x, Vec3 p, Vec3 n, float radius) {
  Vec3 lift = n * (0.01f * radius + 1e-5f * (1 + max_component(vmax(x, -x))));
  Vec3 a = x + lift, b = p + lift;
  Vec3 d = b - a;
  float len = length(d);
  if (len < 1e-7f) return true;
  return !scene.occluded(a, d / len, len);
}

Vec3 diffuse_radiance_estimate(const KdTree<Photon>& map, Vec3 x, Vec3 n, Vec3 albedo, const EstimateSettings& s) {
  return albedo * irradiance_estimate(map, x, n, s) * kInvPi;
}

Vec3 irradiance_estimate(const KdTree<Photon>& map, Vec3 x, Vec3 n, const EstimateSettings& s, float* radius2) {
  constexpr int kMax = 512;
  Neighbour heap[kMax];
  int k = std::min(s.neighbours, kMax);
  float r2max = s.max_radius * s.max_radius;
  if (map.size() == 0) return Vec3(0.0f);
  int found = map.nearest(x, k, r2max, heap);
  if (found == 0) return Vec3(0.0f);
  float r2 = found == k ? heap[0].dist2 : r2max;
  if (radius2) *radius2 = r2;
  float r = std::sqrt(r2);
  Vec3 sum(0.0f);
  for (int i = 0; i < found; ++i) {
    const Photon& ph = map.items()[heap[i].index];
    Vec3 d = ph.position() - x;
    if (std::abs(dot(d, n)) > 0.25f * r) continue;  // another surface
    if (dot(ph.incoming(), n) <= 0) continue;       // arrived on the other side
    if (s.skip_primary && (ph.flags & kPhotonPrimary)) continue;
    if (s.visibility && !photon_visible(*s.visibility, x, ph.position(), n, r)) continue;
    float w = 1 - std::sqrt(heap[i].dist2) / r;     // cone filter
    sum += ph.power() * w;
  }
  // sum / ((1 - 2/3) pi r^2); the radiance is this times albedo / pi
  return sum * (3.0f * kInvPi / std::max(r2, 1e-20f));
}

}  // namespace lantern
