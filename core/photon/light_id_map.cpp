#include "photon/light_id_map.h"

#include "light/light_params.h"
#include "photon/chunked.h"
#include "photon/photon_tracer.h"
#include "photon/visibility.h"
#include "scene/scene.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace lantern {

namespace {

// Whether nothing lies between two points (each already lifted off its surface).
bool in_sight(const Scene& scene, Vec3 from, Vec3 to) { return segment_clear(scene, from, to); }

// The axis nearest to n, which names a surface's side in the cell keys.
int dominant_axis(Vec3 n) {
  Vec3 a(std::abs(n.x), std::abs(n.y), std::abs(n.z));
  return a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
}

// One site per grid cell of width `cell` and per dominant normal direction;
// with a scene, up to kSitesPerCell: a point of the cell that none of its
// sites sees becomes one more. A cell that a wall crosses then has a site on
// each side, and a query takes the union of their sets. With one site, the
// points on the other side took the set of a room they are not in, and
// their own lamps went to L_off (direct light, photon-guided, 64 spp, seed
// 3: MSE 1.08e-5 -> 5.99e-6 on rooms-10x10, 8.51e-6 -> 3.49e-6 on
// occluded-lights). Sites of one cell follow each other, by input order.
// Polls `cancel` (may be null; cancelled: no sites): on rooms-10x10's 900k
// sites the keys, the sort and the visibility rays take 15, 21 and 24 ms,
// of the 50 ms ltnCancel may take.
constexpr int kSitesPerCell = 4;
std::vector<SurfaceSite> thin_sites(const std::vector<SurfaceSite>& sites, float cell,
                                              const Scene* scene, float lift, const std::atomic<bool>* cancel) {
  auto cancelled = [cancel] { return cancel && cancel->load(std::memory_order_relaxed); };
  std::vector<std::pair<uint64_t, uint32_t>> by_key(sites.size());
  for (size_t i = 0; i < sites.size(); ++i) {
    if (i % 4096 == 0 && cancelled()) return {};
    by_key[i] = {LightIdMap::cell_key(sites[i].position, sites[i].normal, cell), uint32_t(i)};
  }
  std::sort(by_key.begin(), by_key.end());
  std::vector<size_t> group;  // starts of the runs of one key
  for (size_t i = 0; i < by_key.size(); ++i)
    if (i == 0 || by_key[i].first != by_key[i - 1].first) group.push_back(i);
  group.push_back(by_key.size());
  std::vector<std::array<uint32_t, kSitesPerCell>> chosen(group.size() - 1);
  std::vector<uint8_t> count(group.size() - 1, 0);
  tbb::parallel_for(size_t(0), group.size() - 1, [&](size_t g) {
    if (cancelled()) return;
    auto& c = chosen[g];
    uint8_t& n = count[g];
    c[n++] = by_key[group[g]].second;
    if (!scene) return;
    for (size_t i = group[g] + 1; i < group[g + 1] && n < kSitesPerCell; ++i) {
      const auto& cand = sites[by_key[i].second];
      bool seen = false;
      for (int k = 0; k < n && !seen; ++k) {
        const auto& site = sites[c[k]];
        seen = in_sight(*scene, site.position + site.normal * lift, cand.position + cand.normal * lift);
      }
      if (!seen) c[n++] = by_key[i].second;
    }
  });
  if (cancelled()) return {};
  std::vector<SurfaceSite> kept;
  for (size_t g = 0; g + 1 < group.size(); ++g)
    for (int k = 0; k < count[g]; ++k) kept.push_back(sites[chosen[g][k]]);
  return kept;
}

}  // namespace

uint64_t LightIdMap::cell_key(Vec3 p, Vec3 n, float cell) {
  Vec3 q = p / cell;
  const int axis = dominant_axis(n);
  uint64_t side = uint64_t(axis * 2 + (n[axis] < 0));
  // Clamped, NaN to 0: a float beyond int64's range, or NaN (0 / 0 when a
  // user's query radius underflows the cell to 0; found by fuzz_capi), would
  // be undefined to convert.
  auto key = [](float v) {
    v = v == v ? std::min(std::max(v, -1e15f), 1e15f) : 0.0f;
    return uint64_t(int64_t(std::floor(v)) & 0x1fffff);
  };
  return (key(q.x) | key(q.y) << 21 | key(q.z) << 42) * 6 + side;  // wraps: a rare collision only shares a set
}

LightIdMap::LightIdMap(std::vector<Photon> primary, float query_radius, const std::vector<Vec3>& probes,
                       const std::vector<SurfaceSite>& sites, int capacity, const Scene* scene,
                       const std::atomic<bool>* cancel)
    : radius_(query_radius) {
  auto cancelled = [cancel] { return cancel && cancel->load(std::memory_order_relaxed); };
  if (primary.empty()) return;
  std::vector<IdPhoton> decoded(primary.size());
  tbb::parallel_for(size_t(0), primary.size(), [&](size_t i) {
    if (cancelled()) return;  // 20 ms for rooms-10x10's 200k photons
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
  photons_ = KdTree<IdPhoton>(std::move(decoded), cancel);
  if (cancelled()) return;
  // Automatic radius: 3x the median distance to the 16th nearest photon at
  // the probes; without probes at sites spread by area (a first thinning
  // with a guess), not by photon density, which crowds around every lamp.
  if (radius_ <= 0) {
    std::vector<Vec3> at = probes;
    if (at.empty())
      for (const auto& s : thin_sites(sites, std::max(0.02f * extent, 1e-6f), nullptr, 0, cancel)) at.push_back(s.position);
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
      radius_ = std::max(3 * r[r.size() / 2], 1e-6f * std::max(extent, 1.0f));  // photons piled on one point: not 0
    }
  }
  // One site per cell a third of the radius wide: as dense as a shading point needs.
  if (cancelled()) return;
  cell_ = radius_ < 1e29f ? std::max(radius_ / 3, 1e-30f) : 1e29f;  // a denormal radius must not make the cell 0
  const std::vector<SurfaceSite> kept = thin_sites(sites, cell_, scene, lift(), cancel);
  if (cancelled()) return;
  // Precompute the sets at the sites, in parallel, then pack them in key
  // order. Each chunk of sites keeps only the ids it found, in arrays its
  // own thread allocates: one zeroed array of capacity ids for every site
  // would be tens of MB of page faults (60 ms on rooms-10x10 here) before
  // the first cancel check.
  capacity = std::min(capacity, LightReach::kCapacity);  // gather's per-light arrays
  const size_t chunk = 1024;
  struct Found {
    std::vector<uint32_t> ids;
    std::vector<float> power;
    std::vector<uint32_t> begin;  // per site of the chunk, into ids (+ end)
  };
  std::vector<Found> found;
  // The longest step of the light-id phase (each site traces shadow rays):
  // it polls the cancel flag so that ltnCancel stops it within milliseconds.
  const std::atomic<bool> never{false};
  for_each_chunk(kept.size(), chunk, cancel ? *cancel : never, found, [&](uint64_t first, uint64_t end, Found& f) {
    uint32_t ids[LightReach::kCapacity];
    float power[LightReach::kCapacity];
    for (uint64_t i = first; i < end; ++i) {
      if (cancelled()) return;
      int n = gather(kept[i].position, kept[i].normal, ids, power, capacity, scene);
      f.begin.push_back(uint32_t(f.ids.size()));
      f.ids.insert(f.ids.end(), ids, ids + n);
      f.power.insert(f.power.end(), power, power + n);
    }
    f.begin.push_back(uint32_t(f.ids.size()));
  });
  if (cancelled()) return;
  std::vector<std::pair<uint64_t, uint32_t>> order(kept.size());
  for (size_t i = 0; i < kept.size(); ++i) order[i] = {cell_key(kept[i].position, kept[i].normal, cell_), uint32_t(i)};
  std::sort(order.begin(), order.end());
  for (const auto& [key, i] : order) {
    const Found& f = found[i / chunk];
    uint32_t b = f.begin[i % chunk], e = f.begin[i % chunk + 1];
    site_keys_.push_back(key);
    sites_.push_back(Site{Photon::encode_direction(kept[i].normal), uint16_t(e - b), uint32_t(ids_.size())});
    site_points_.push_back(kept[i].position);
    ids_.insert(ids_.end(), f.ids.begin() + b, f.ids.begin() + e);
    power_.insert(power_.end(), f.power.begin() + b, f.power.begin() + e);
  }
  if (scene && !cancelled()) mark_split_cells(*scene);
}

namespace {
// The two axes of the grid that a surface of normal n lies along.
void tangent_axes(Vec3 n, int& u, int& v) {
  const int axis = dominant_axis(n);
  u = (axis + 1) % 3;
  v = (axis + 2) % 3;
}
}  // namespace

void LightIdMap::mark_split_cells(const Scene& scene) {
  // A site's cell is split when a point one cell away from it in its
  // surface's plane is hidden from it: a wall runs through or beside the
  // cell. (Points, not the neighbours' sites: where photons are sparse, a
  // cell has no site.) Only in split cells does a query pay for rays.
  split_.assign(sites_.size(), 0);
  const float lift = this->lift();
  tbb::parallel_for(size_t(0), sites_.size(), [&](size_t s) {
    const Vec3 n = sites_[s].direction(), from = site_points_[s] + n * lift;
    int u, v;
    tangent_axes(n, u, v);
    bool split = false;
    for (int k = 0; k < 4 && !split; ++k) {
      Vec3 d(0.0f);
      d[k < 2 ? u : v] = k % 2 ? -cell_ : cell_;
      split = !in_sight(scene, from, from + d);
    }
    split_[s] = split;
  });
}

bool LightIdMap::sees(const Scene& scene, Vec3 p, Vec3 n, size_t site) const {
  const float lift = this->lift();
  return in_sight(scene, p + n * lift, site_points_[site] + sites_[site].direction() * lift);
}

int LightIdMap::gather(Vec3 p, Vec3 n, uint32_t* ids, float* power, int capacity, const Scene* scene) const {
  // With a scene, a light's photons count only once one of them is in
  // sight of p: photons on the floor beyond a wall (or inside a closed
  // fixture standing on it) lie within the radius but not in p's room. A
  // light gets up to 32 tries: beside a box, the first few photons a site
  // meets (in tree order) often lie behind it; with 3 tries occluded-lights
  // lost lights that reach p (direct-light MSE at 64 spp 1.7e-5 -> 8.5e-6
  // with 32, no change beyond). Only lights whose photons hide cost rays.
  constexpr int kTries = 32;
  int count = 0, seen = 0;
  uint8_t tries[LightReach::kCapacity];
  bool visible[LightReach::kCapacity];
  const auto& items = photons_.items();
  const float lift = this->lift();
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
      visible[j] = in_sight(*scene, p + n * lift, ph.position() + in * lift);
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

int LightIdMap::query(Vec3 p, Vec3 n, uint32_t* ids, float* power, int capacity, const Scene* scene) const {
  // The union of the sets of the sites of p's cell (more than one where a
  // wall crosses it), else of a face neighbour's (a cell few photons
  // reached, in a fixture's shadow): binary searches, no tree walk.
  // In a split cell (a wall through or beside it) and with a scene, only
  // the sites p sees count; where p sees none of its cell's (a strip of
  // the cell beside a wall that no photon landed on), the union of the
  // neighbouring cells' sites that p sees.
  int c = 0;
  auto add = [&](size_t site) {
    for (uint32_t s = sites_[site].first; s < sites_[site].first + sites_[site].count; ++s) {
      int j = 0;
      while (j < c && ids[j] != ids_[s]) ++j;
      if (j == c) {
        if (c == capacity) continue;  // further lights stay in L_off: still unbiased
        ids[c] = ids_[s];
        power[c++] = 0;
      }
      power[j] += power_[s];
    }
  };
  size_t first = 0, end = 0;
  bool found = find_sites(p, n, first, end);
  if (found && scene && !split_.empty()) {
    bool split = false;
    for (size_t i = first; i < end; ++i) split |= faces(sites_[i], n) && split_[i];
    if (split) {
      for (size_t i = first; i < end; ++i)
        if (faces(sites_[i], n) && sees(*scene, p, n, i)) add(i);
      // p sees none of its cell's sites: the sites p sees in the cells
      // around (the eight, then four two cells away).
      static constexpr int kRing[12][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1}, {1, 1}, {1, -1},
                                           {-1, 1}, {-1, -1}, {2, 0}, {-2, 0}, {0, 2}, {0, -2}};
      int u, v;
      tangent_axes(n, u, v);
      for (int k = 0; k < 12 && c == 0; ++k) {
        Vec3 d(0.0f);
        d[u] = float(kRing[k][0]) * cell_;
        d[v] = float(kRing[k][1]) * cell_;
        size_t f2, e2;
        if (!find_sites(p + d, n, f2, e2)) continue;
        for (size_t i = f2; i < e2; ++i)
          if (faces(sites_[i], n) && sees(*scene, p, n, i)) add(i);
      }
      if (c > 0) return c;
    }
  }
  for (int k = 0; !found && k < 6; ++k) {
    Vec3 d(0.0f);
    d[k / 2] = k % 2 ? -cell_ : cell_;
    found = find_sites(p + d, n, first, end);
  }
  if (!found) return 0;  // no photon landed near: hardly any direct light here
  for (size_t i = first; i < end; ++i)
    if (faces(sites_[i], n)) add(i);
  return c;
}

bool LightIdMap::faces(const Site& site, Vec3 n) {
  // Within 60 degrees: a site's set is its surface's; a wall's set does not
  // serve the floor beside it (the cells of both share a key only when one
  // axis dominates both normals, and then they are apart by this).
  constexpr float kFacing = 0.5f;
  return dot(site.direction(), n) >= kFacing;
}

bool LightIdMap::find_sites(Vec3 p, Vec3 n, size_t& first, size_t& end) const {
  uint64_t key = cell_key(p, n, cell_);
  auto range = std::equal_range(site_keys_.begin(), site_keys_.end(), key);
  first = size_t(range.first - site_keys_.begin());
  end = size_t(range.second - site_keys_.begin());
  for (size_t i = first; i < end; ++i)
    if (faces(sites_[i], n)) return true;
  return false;
}

size_t LightIdMap::bytes() const {
  return photons_.bytes() + site_keys_.capacity() * sizeof(uint64_t) + sites_.capacity() * sizeof(Site) +
         ids_.capacity() * sizeof(uint32_t) + power_.capacity() * sizeof(float) +
         site_points_.capacity() * sizeof(Vec3) + split_.capacity();
}

// Which lights reach a point is a question about every light, not only the
// bright ones: this share of the light-id photons leaves the lights evenly
// (those that emit at all), the rest by power. By power alone, shop-hall's
// 64 boxed lamps (99% of the power) took 99% of the photons, and the 8 open
// panels that light all the camera sees had 2,400 between them: most points
// missed a panel in L_on, and its light came from the L_off sample, weighted
// by |L_off| (fireflies).
constexpr double kEvenShare = 0.5;

std::unique_ptr<LightIdMap> trace_light_ids(const Scene& scene, const LightParams& params, uint32_t seed,
                                            const std::vector<Vec3>& probes, const std::atomic<bool>& cancel,
                                            std::atomic<uint64_t>& done) {
  const Distribution1D& power = scene.light_power();
  std::vector<double> weight(power.size());
  size_t emitting = 0;
  for (uint32_t i = 0; i < power.size(); ++i) emitting += power.pmf(i) > 0;
  for (uint32_t i = 0; i < power.size(); ++i)
    weight[i] = (1 - kEvenShare) * power.pmf(i) + (power.pmf(i) > 0 ? kEvenShare / double(emitting) : 0.0);
  const Distribution1D emission = power.empty() ? power : Distribution1D(weight);
  // Another seed than the photon maps': independent of their photons.
  PrimaryPhotons m = trace_primary_photons(scene, emission, uint64_t(params.photons), seed ^ 0x5bd1e995u, cancel, done);
  if (cancel.load()) return nullptr;  // cancelled: the render stops before any shading point asks
  auto map = std::make_unique<LightIdMap>(std::move(m.photons), params.query_radius, probes, m.sites,
                                          LightReach::kCapacity, &scene, &cancel);
  return cancel.load() ? nullptr : std::move(map);
}


}  // namespace lantern
