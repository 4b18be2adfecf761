// Keller-Wald 3: which lights reach a point, told by photons. Each primary
// photon (the first diffuse hit after leaving a light) keeps the id of its
// light; the ids among the primary photons around x form L_on, the lights that
// probably reach x. A wall between x and a lamp stops that lamp's photons, so
// occluded lamps are left out without a single shadow ray.
//
// Gathering ~150 photons per shading point would cost more than the shadow
// rays it saves, so the sets are precomputed at sites (a photon position
// and normal per grid cell a third of the radius wide, as Christensen
// precomputes radiance; one more for each part of the cell a wall hides
// from the others) and a shading point takes its cell's sets.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "light/light_reach.h"
#include "photon/kdtree.h"
#include "photon/photon.h"
#include "photon/surface_site.h"

namespace lantern {

class Scene;

class LightIdMap : public LightReach {
 public:
  // Most primary photons one gather looks at: bounds the cost in bright
  // spots (which photons these are is fixed by the tree: deterministic).
  static constexpr int kMaxPhotonsPerQuery = 2048;

  // `query_radius` 0: automatic, from the photon density at `probes` (points
  // the camera sees; photon sites when there are none): 3x the median
  // distance to the 16th nearest photon, so a query finds ~150 photons and a
  // light bringing 2% of the light at x leaves none there only e^-3 of the time.
  // `sites`: (position, normal) where sets are precomputed; with `scene`,
  // there only lights with a photon in sight of the site count. `cancel`
  // set stops the precomputation (the map is then unusable: the render is
  // stopping).
  LightIdMap(std::vector<Photon> primary, float query_radius, const std::vector<Vec3>& probes,
             const std::vector<SurfaceSite>& sites, int capacity, const Scene* scene,
             const std::atomic<bool>* cancel = nullptr);

  // L_on at p (normal n): up to `capacity` distinct light ids with the summed
  // power (luminance) of their photons near p: the union of the sets of the
  // sites of p's grid cell (and normal direction), or of a face neighbour's;
  // none: empty.
  // With `scene`, a point in a cell that a wall splits takes only the sets
  // of the sites it sees (a ray to each).
  int query(Vec3 p, Vec3 n, uint32_t* ids, float* power, int capacity, const Scene* scene = nullptr) const override;
  // The gather itself: primary photons within the radius that arrived from
  // n's side (and, with a scene, lights with a photon in sight of p).
  int gather(Vec3 p, Vec3 n, uint32_t* ids, float* power, int capacity, const Scene* scene) const;

  float radius() const { return radius_; }
  size_t size() const { return photons_.size(); }
  size_t sites() const { return sites_.size(); }
  size_t bytes() const override;
  // The grid cell (of width `cell`) and dominant normal direction of a point, as one key.
  static uint64_t cell_key(Vec3 p, Vec3 n, float cell);

 private:
  // What a gather reads, decoded once: 24 bytes like the photon record.
  struct IdPhoton {
    float pos[3];
    uint32_t light;
    float power;          // luminance
    int8_t incoming[3];   // towards where it came from, x127
    uint8_t pad;
    Vec3 position() const { return {pos[0], pos[1], pos[2]}; }
  };
  struct Site {
    uint16_t normal;  // octahedral, as photon directions
    uint16_t count;   // ids in the set
    uint32_t first;   // into ids_ / power_
    Vec3 direction() const { return decode_octahedral<8>(normal); }
  };
  KdTree<IdPhoton> photons_;
  // The sites [first, end) of p's cell; false when none faces n.
  bool find_sites(Vec3 p, Vec3 n, size_t& first, size_t& end) const;
  static bool faces(const Site& site, Vec3 n);
  // How far every visibility test here lifts its ends off their surfaces,
  // so that a ray does not hit the surface it starts or ends on.
  float lift() const { return 1e-3f * radius_; }
  // Whether p (normal n) sees site `site`, both lifted off their surfaces.
  bool sees(const Scene& scene, Vec3 p, Vec3 n, size_t site) const;
  void mark_split_cells(const Scene& scene);

  std::vector<uint64_t> site_keys_;  // ascending: cell keys of the sites
  std::vector<Site> sites_;          // in key order
  std::vector<Vec3> site_points_;    // the sites' positions
  std::vector<uint8_t> split_;       // per site: its cell is split (mark_split_cells); empty without a scene
  float cell_ = 1e29f;
  std::vector<uint32_t> ids_;
  std::vector<float> power_;
  float radius_ = 0;
};

struct LightParams;

// Traces `params.photons` light-id photons (primary only) and builds the map.
// `probes`: points the camera sees, for the automatic radius (may be empty).
std::unique_ptr<LightIdMap> trace_light_ids(const Scene& scene, const LightParams& params, uint32_t seed,
                                            const std::vector<Vec3>& probes, const std::atomic<bool>& cancel,
                                            std::atomic<uint64_t>& done);

}  // namespace lantern
