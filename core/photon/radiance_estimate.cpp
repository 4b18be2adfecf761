#include "photon/radiance_estimate.h"

#include "photon/disc_coverage.h"
#include "photon/radiance_cache.h"
#include "scene/scene.h"
#include "shading/bsdf.h"

namespace lantern {

namespace {

constexpr int kMaxNeighbours = 512;
// Where only x's plane lies within the radius (no disc coverage measured), a
// photon on a surface facing more than 100 degrees away from x's is on
// another side: the back of x's own face, or of a thin wall. Near an edge
// or another object only photons on surfaces facing as x's does count
// (kCoverSameSurface), and the estimate divides by the share of the disc
// that such surfaces cover (disc_coverage.h): before, the photons on a
// wall near the floor stood in for the floor's disc beyond it, and nothing
// stood in past a convex edge, where shop-hall lost 2.8% of its light.
constexpr float kSameSide = -0.17f;

// The photons around x that count (Jensen 2001, eq. 7.6, with the cone
// filter, k = 1): of the k nearest, those that belong to x's side of its
// surface (photon.h) and lie near its tangent plane, each with its power x
// (1 - d / r) in `flux` and its incoming direction in `wi` (unless null).
// The estimate is the sum of their flux, weighted by the BSDF for radiance,
// times `scale` = 1 / ((1 - 2/3) pi r^2) (0 when no photon is near).
// Returns how many there are.
// The radius is that of the k nearest on any surface, not of the k that
// count: photons on a box's other faces or inside it keep the disc from
// reaching far past the face's edge, whose missing area would darken the
// estimate (searching for k that count, shop-hall's mean fell from 0.952 to
// 0.934 of the path tracer's, occluded-lights' from 0.992 to 0.982: measured
// before the disc's coverage was).
int counted_photons(const KdTree<Photon>& map, Vec3 x, Vec3 n, const EstimateSettings& s, float* radius2,
                    Vec3* wi, Vec3* flux, float& scale) {
  scale = 0;
  Neighbour heap[kMaxNeighbours];
  int k = std::min(s.neighbours, kMaxNeighbours);
  float r2max = s.max_radius * s.max_radius;
  if (map.size() == 0) return 0;
  int found = map.nearest(x, k, r2max, heap);
  if (found == 0) return 0;
  float r2 = found == k ? heap[0].dist2 : r2max;
  if (radius2) *radius2 = r2;
  float r = std::sqrt(r2);
  // Photons on x's plane away from any edge are all visible: one point query
  // instead of a ray per photon (on occluded-lights, 40% of building the
  // radiance cache).
  const bool trace_visibility = s.visibility && !visible_without_rays(*s.visibility, x, n, r);
  const float same_side = trace_visibility ? kCoverSameSurface : kSameSide;
  const float slab = 0.25f * r;
  // A pocket: a surface with something over it within the slab, as the
  // ceiling above a lamp hung 1 cm below it, or a block top under a box
  // standing 1 mm above it. From a point in the open, the photons in a
  // pocket do not count (nor its area, disc_coverage.h): the lamps of
  // occluded-lights and rooms-10x10 light their own backs and the ceiling
  // over them, and the estimates beside each lamp spread that light out of
  // the gap (occluded-lights' image mean was 0.9% above Cycles', its RMSE
  // 24% higher).
  const bool x_in_pocket = trace_visibility && in_pocket(*s.visibility, x, n, slab);
  int counted = 0;
  for (int i = 0; i < found; ++i) {
    const Photon& ph = map.items()[heap[i].index];
    // A photon belongs to one side of one surface: the inside of a closed
    // box's face, the back of a thin wall and the faces meeting x's at an
    // edge all lie within the radius, and before this test their photons
    // lit the outside of every lamp-holding box in the shop-hall scene
    // (image mean 2.5x the path tracer's).
    const Vec3 side = ph.normal();
    if (dot(side, n) < same_side) continue;
    Vec3 d = ph.position() - x;
    if (std::abs(dot(d, n)) > slab) continue;  // another surface, parallel to x's
    Vec3 in = ph.incoming();
    if (dot(in, n) <= 0) continue;                   // arrived from below x's tangent plane
    if (s.skip_primary && (ph.flags() & kPhotonPrimary)) continue;
    if (trace_visibility && !photon_visible(*s.visibility, x, n, ph.position(), side, in)) continue;
    if (trace_visibility && !x_in_pocket && in_pocket(*s.visibility, ph.position(), side, slab)) continue;
    if (wi) wi[counted] = in;
    flux[counted++] = ph.power() * (1 - std::sqrt(heap[i].dist2) / r);  // cone filter
  }
  // The share of the disc where photons that count can lie; at least 1/20,
  // so that a photon or two on a sliver of a face stays a modest estimate.
  float coverage = 1;
  if (trace_visibility && counted > 0) coverage = std::max(disc_coverage(*s.visibility, x, n, r, slab, x_in_pocket), 0.05f);
  scale = 3.0f * kInvPi / std::max(r2 * coverage, 1e-20f);
  return counted;
}

}  // namespace

Vec3 irradiance_estimate(const KdTree<Photon>& map, Vec3 x, Vec3 n, const EstimateSettings& s, float* radius2) {
  Vec3 flux[kMaxNeighbours];
  float scale;
  int c = counted_photons(map, x, n, s, radius2, nullptr, flux, scale);
  Vec3 sum(0.0f);
  for (int i = 0; i < c; ++i) sum += flux[i];
  return sum * scale;
}

Vec3 radiance_estimate(const KdTree<Photon>& map, const ShadingPoint& sp, Vec3 x, Vec3 wo, const EstimateSettings& s) {
  Vec3 n = facing(sp.ng, wo);
  if (sp.material->kind == MaterialKind::Diffuse)  // Lambert: the BSDF leaves the sum
    return sp.base_color * irradiance_estimate(map, x, n, s) * kInvPi;
  // Any other BSDF: each photon weighted by f(wo, wi), its cosine taken out
  // (the photon's power is flux through the surface already).
  Vec3 wi[kMaxNeighbours], flux[kMaxNeighbours], f[kMaxNeighbours];
  float scale;
  int c = counted_photons(map, x, n, s, nullptr, wi, flux, scale);
  if (c == 0) return Vec3(0.0f);
  bsdf_eval_directions(sp, wo, wi, c, f);
  Vec3 sum(0.0f);
  for (int i = 0; i < c; ++i) {
    float cos = std::abs(dot(wi[i], sp.ns));
    if (cos > 1e-4f) sum += flux[i] * f[i] / cos;
  }
  return sum * scale;
}

}  // namespace lantern
