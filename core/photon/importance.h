// Visual importance for photon deposition (Keller-Wald 2.1, 2.2).
// Importons are traced from the camera, pass through specular surfaces and
// are deposited at diffuse hits carrying their share of the image's
// importance. A photon landing at x is then stored with probability
//   p(x) = min(1, f W(x)),  W(x) = sum_i W_i / (pi r^2)
// over the n nearest importons whose surface normal agrees with the photon's
// and of which the nearest are in its sight (beyond the paper: no importance
// through thin walls, into a closed box or under a floor that runs on
// beyond a wall), f = 1 / min W over camera test rays, so p = 1 wherever the
// camera looks directly.
// W is computed once at every importon; a photon within half the radius of
// an importon's own estimate (and facing its way) reads that W instead of
// summing its n nearest. Any p > 0 keeps the photon map unbiased (stored
// photons carry 1/p), so the approximation costs at most variance, and it
// makes photon tracing cheap enough to retrace (photon.retrace_spp): the
// n-nearest sums were 97% of its time on door-slit. Photons farther from
// every importon (the room next door) get the full estimate: the nearest
// importon's W would ignore the distance to it.
#pragma once
#include <atomic>
#include <cstdint>

#include "photon/kdtree.h"
#include "photon/near_grid.h"
#include "photon/photon_params.h"
#include "photon/surface_site.h"

namespace lantern {

class Scene;
class Camera;

struct Importon {
  float pos[3];
  float normal[3];  // geometric normal on the side the importon arrived from
  float weight;     // W_i; all importons sum to 1
  Vec3 position() const { return {pos[0], pos[1], pos[2]}; }
};

struct ImportanceSettings {
  uint64_t count = 0;     // importon paths
  int neighbours = PhotonParams{}.importon_neighbours;  // n
  float max_radius = 0;   // search radius bound (world units)
  float cos_agree = 0.866f;  // normals within 30 degrees agree
  uint32_t seed = 0;
  int max_depth = 8;
  float glossy_threshold = PhotonParams{}.glossy_threshold;  // importons land where photons are stored
};

class ImportanceMap {
 public:
  // Traces the importons and the test rays; `cancel` stops it early.
  ImportanceMap(const Scene& scene, const Camera& camera, int width, int height, const ImportanceSettings& s,
                const std::atomic<bool>& cancel);

  // Importance density W(x) at a point with normal n (facing the arrival
  // side), from the n nearest importons; disc_r2: the squared radius used.
  float density(Vec3 x, Vec3 n, float* disc_r2 = nullptr) const;
  // What deposition reads: W of the nearest importon facing the way n does
  // if x is within its reach, else density(x, n).
  float site_density(Vec3 x, Vec3 n) const;
  // Deposition probability min(1, f W) (before eps handling).
  float probability(Vec3 x, Vec3 n) const { return std::min(1.0f, scale_ * site_density(x, n)); }

  float scale() const { return scale_; }
  size_t size() const { return tree_.size(); }
  size_t bytes() const { return tree_.bytes() + sites_.bytes() + near_.bytes(); }
  const KdTree<Importon>& tree() const { return tree_; }
  // The sites' positions and normals (every second importon, evenly
  // thinned everywhere): where final gathering will look (importons
  // continue diffusely as gathering rays do).
  std::vector<SurfaceSite> sites() const;
  // Test points (first diffuse hits of camera rays) with their normals, for checks.
  const std::vector<SurfaceSite>& test_points() const { return test_points_; }

 private:
  bool agrees(const float* normal, Vec3 n) const;

  KdTree<Importon> tree_;
  // Where an importon may lie within max_radius: elsewhere W is 0 with no
  // search. Half the photons of occluded-lights and rooms-10x10 land beyond
  // every site's reach (in the rooms and fixtures the camera does not see),
  // and most of those find no importon at all, after the longest searches.
  NearGrid near_;
  struct Site {
    float pos[3], normal[3];  // those of the importon it sits at
    float W;                  // density at the importon
    float reach2;             // (r / 2)^2, r the radius of that estimate
    bool clear;               // only its own plane lies within reach: no ray needed to see it
    Vec3 position() const { return {pos[0], pos[1], pos[2]}; }
  };
  // Whether a photon at x (side n) sees the importon or site at p (side
  // p_n): importance reaches only what the camera's paths could reach.
  bool sees(Vec3 x, Vec3 n, Vec3 p, Vec3 p_n) const;
  const Scene* scene_ = nullptr;
  KdTree<Site> sites_;  // at every kImportonsPerSite-th importon (importance.cpp)
  float max_reach2_ = 0;
  ImportanceSettings settings_;
  float scale_ = 1;
  std::vector<SurfaceSite> test_points_;
};

// Follows a camera ray through specular surfaces to its first diffuse hit
// (choosing reflection or refraction by Fresnel, from `sampler`); returns
// false if it leaves the scene or dies first. `weight` accumulates the
// specular chain's throughput.
struct SurfaceHit;
class Sampler;
// "Diffuse" is what holds photons (holds_photons(point, glossy_threshold), bsdf.h).
bool first_diffuse_hit(const Scene& scene, Vec3 o, Vec3 d, Sampler& sampler, SurfaceHit& hit, Vec3& weight, int max_depth,
                       float glossy_threshold);

}  // namespace lantern
