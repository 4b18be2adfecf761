#include "photon/light_id_map.h"

#include "light/light_sampler.h"
#include "photon/photon_tracer.h"
#include "render/settings.h"
#include "scene/scene.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace lantern {

namespace {

// One site per grid cell of width `cell` and per dominant normal direction.
std::vector<std::pair<Vec3, Vec3>> thin_sites(const std::vector<std::pair<Vec3, Vec3>>& sites, float cell) {
  std::unordered_set<uint64_t> taken;
  std::vector<std::pair<Vec3, Vec3>> kept;
  for (const auto& s : sites) {
    Vec3 q = s.first / cell, n = s.second;
    Vec3 a(std::abs(n.x), std::abs(n.y), std::abs(n.z));
    int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    uint64_t side = uint64_t(axis * 2 + (n[axis] < 0));
    auto key = [](float v) { return uint64_t(int64_t(std::floor(v)) & 0x1fffff); };
    uint64_t k = (key(q.x) | key(q.y) << 21 | key(q.z) << 42) * 6 + side;  // wraps: a rare collision drops a site
    if (taken.insert(k).second) kept.push_back(s);
  }
  return kept;
}

}  // namespace

LightIdMap::LightIdMap(std::vector<Photon> primary, float query_radius, const std::vector<Vec3>& probes,
                       const std::vector<std::pair<Vec3, Vec3>>& sites, int capacity, const Scene* scene)
    : radius_(query_radius) {
  if (primary.empty()) return;
  std::vector<IdPhoton> decoded(primary.size());
  tbb::parallel_for(size_t(0), primary.size(), [&](size_t i) {
    const Photon& ph = primary[i];
    Vec3 d = ph.incoming();
    decoded[i] = IdPhoton{{ph.pos[0], ph.pos[1], ph.pos[2]}, ph.light, luminance(ph.power()),
                          {int8_t(std::lround(d.x * 127)), int8_t(std::lround(d.y * 127)), int8_t(std::lround(d.z * 127))}, 0};
  });
  Vec3 lo(1e30f), hi(-1e30f);
  for (const IdPhoton& p : decoded) {
    lo = vmin(lo, p.position());
    hi = vmax(hi, p.position());
  }
  const float extent = length(hi - lo);
  primary = {};
  photons_ = KdTree<IdPhoton>(std::move(decoded));
  // Automatic radius: 3x the median distance to the 16th nearest photon at
  // the probes; without probes at sites spread by area (a first thinning
  // with a guess), not by photon density, which crowds around every lamp.
  if (radius_ <= 0) {
    std::vector<Vec3> at = probes;
    if (at.empty())
      for (const auto& s : thin_sites(sites, 0.02f * extent)) at.push_back(s.first);
    const int k = 16;
    std::vector<float> r;
    Neighbour heap[k];
    for (Vec3 p : at) {
      int found = photons_.nearest(p, k, 1e30f, heap);
      if (found == k) r.push_back(std::sqrt(heap[0].dist2));  // heap[0]: the farthest of the k
    }
    if (r.empty()) {
      radius_ = 1e30f;  // fewer than k photons in all: every photon counts everywhere
    } else {
      std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
      radius_ = 3 * r[r.size() / 2];
    }
  }
  // Sites a third of the radius apart: as dense as a shading point needs.
  const std::vector<std::pair<Vec3, Vec3>> sites_kept = thin_sites(sites, radius_ < 1e29f ? radius_ / 3 : 1e29f);
  // Precompute the sets at the sites, in parallel, then pack them.
  capacity = std::min(capacity, LightSet::kCapacity);  // gather's per-light arrays
  std::vector<uint32_t> all_ids(sites_kept.size() * size_t(capacity));
  std::vector<float> all_power(all_ids.size());
  std::vector<int> counts(sites_kept.size());
  tbb::parallel_for(size_t(0), sites_kept.size(), [&](size_t i) {
    counts[i] = gather(sites_kept[i].first, sites_kept[i].second, &all_ids[i * capacity], &all_power[i * capacity], capacity,
                       scene);
  });
  std::vector<Site> packed(sites_kept.size());
  for (size_t i = 0; i < sites_kept.size(); ++i) {
    Vec3 p = sites_kept[i].first;
    packed[i] = Site{{p.x, p.y, p.z}, Photon::encode_direction(sites_kept[i].second), uint16_t(counts[i]), uint32_t(ids_.size())};
    ids_.insert(ids_.end(), all_ids.begin() + i * capacity, all_ids.begin() + i * capacity + counts[i]);
    power_.insert(power_.end(), all_power.begin() + i * capacity, all_power.begin() + i * capacity + counts[i]);
  }
  sites_ = KdTree<Site>(std::move(packed));
}

int LightIdMap::gather(Vec3 p, Vec3 n, uint32_t* ids, float* power, int capacity, const Scene* scene) const {
  // With a scene, a light's photons count only once one of them is in
  // sight of p: photons on the floor beyond a wall (or inside a closed
  // fixture standing on it) lie within the radius but not in p's room. A
  // light gets a few tries, so the cost stays a few rays per light.
  constexpr int kTries = 3;
  int count = 0, seen = 0;
  uint8_t tries[LightSet::kCapacity];
  bool visible[LightSet::kCapacity];
  const auto& items = photons_.items();
  const float lift = 1e-3f * radius_;
  photons_.within(p, radius_ * radius_, [&](uint32_t i, float) {
    const IdPhoton& ph = items[i];
    // arrived at the other side of x's tangent plane: not a light of x's
    if (ph.incoming[0] * n.x + ph.incoming[1] * n.y + ph.incoming[2] * n.z <= 0) return true;
    int j = 0;
    while (j < count && ids[j] != ph.light) ++j;
    if (j == count) {
      if (count == capacity) return ++seen < kMaxPhotonsPerQuery;  // full: further lights stay in L_off
      ids[count] = ph.light;
      power[count] = 0;
      tries[count] = 0;
      visible[count++] = scene == nullptr;
    }
    if (!visible[j] && tries[j] < kTries) {
      ++tries[j];
      // Both ends lifted to the lit side: p along its normal, the photon
      // towards where it came from (a photon on the inside of a fixture's
      // wall is then inside the fixture, not on the wall).
      Vec3 in(ph.incoming[0] / 127.0f, ph.incoming[1] / 127.0f, ph.incoming[2] / 127.0f);
      Vec3 from = p + n * lift, to = ph.position() + in * lift, d = to - from;
      float len = length(d);
      visible[j] = len <= 0 || !scene->occluded(from, d / len, len);
    }
    power[j] += ph.power;
    return ++seen < kMaxPhotonsPerQuery;
  });
  // Keep the lights seen, in the order found.
  int kept = 0;
  for (int j = 0; j < count; ++j)
    if (visible[j]) {
      ids[kept] = ids[j];
      power[kept++] = power[j];
    }
  return kept;
}

int LightIdMap::query(Vec3 p, Vec3 n, uint32_t* ids, float* power, int capacity) const {
  constexpr int k = 4;
  Neighbour heap[k];
  int found = sites_.nearest(p, k, radius_ * radius_, heap);
  const Site* best = nullptr;
  float best_d2 = 1e30f;
  for (int i = 0; i < found; ++i) {
    const Site& s = sites_.items()[heap[i].index];
    if (heap[i].dist2 < best_d2 && dot(Photon{{0, 0, 0}, 0, s.normal, 0, 0}.incoming(), n) > 0.9f) {
      best = &s;
      best_d2 = heap[i].dist2;
    }
  }
  // No site near: fewer than ~8 photons within the radius, i.e. hardly any
  // direct light here (a ceiling above downlights). An empty L_on sends
  // every ray to all lights by power, which is right and cheap.
  if (!best) return 0;
  int c = std::min<int>(best->count, capacity);
  std::copy(ids_.begin() + best->first, ids_.begin() + best->first + c, ids);
  std::copy(power_.begin() + best->first, power_.begin() + best->first + c, power);
  return c;
}

std::unique_ptr<LightIdMap> trace_light_ids(const Scene& scene, const LightParams& params, uint32_t seed,
                                            const std::vector<Vec3>& probes, const std::atomic<bool>& cancel,
                                            std::atomic<uint64_t>& done) {
  PhotonSettings ps;
  ps.count = uint64_t(params.photons);
  ps.seed = seed ^ 0x5bd1e995u;  // independent of the photon maps' photons
  ps.primary_only = true;
  PhotonMaps m = trace_photons(scene, nullptr, ps, cancel, done);
  return std::make_unique<LightIdMap>(std::move(m.primary), params.query_radius, probes, m.cache_sites,
                                      LightSet::kCapacity, &scene);
}

size_t LightIdMap::bytes() const {
  return photons_.bytes() + sites_.bytes() + ids_.capacity() * sizeof(uint32_t) + power_.capacity() * sizeof(float);
}

}  // namespace lantern
