#include "photon/radiance_estimate.h"

#include "material/bsdf.h"
#include "photon/radiance_cache.h"
#include "scene/scene.h"

namespace lantern {

// Both ends are lifted off the surface by a tenth of the estimate's radius
// (plus the floating-point offset): on a convex surface of radius R the chord
// between two points d apart sinks d^2 / (8 R) below them, and with a lift of
// 0.01 r the chords across a sphere not much larger than r ran through it,
// rejecting the photons at the disc's rim (measured: the materials scene's
// spheres 3.3% dark in red against Cycles; with 0.1 r, within 0.1%, and the
// other benchmark scenes' means unchanged within 0.1%).
float visibility_lift(Vec3 x, float radius) { return 0.1f * radius + 1e-5f * (1 + max_component(vmax(x, -x))); }

bool photon_visible(const Scene& scene, Vec3 x, Vec3 p, Vec3 n, float radius) {
  return photon_visible(scene, x, p, n, radius, n);
}

bool photon_visible(const Scene& scene, Vec3 x, Vec3 p, Vec3 n, float radius, Vec3 p_side) {
  const float lift = visibility_lift(x, radius);
  Vec3 a = x + n * lift, b = p + p_side * lift;
  Vec3 d = b - a;
  float len = length(d);
  if (len < 1e-7f) return true;
  return !scene.occluded(a, d / len, len);
}

// A segment between points within `reach` of x, lifted by at most the lift
// (the 1e-5 term differs between its ends; 1% covers it), stays within
// reach + lift of x, and runs above x's plane (a photon's end, lifted along
// normalize(n + incoming), by at least lift / sqrt(2)): if nothing but that
// plane is that near, nothing blocks it.
bool visible_without_rays(const Scene& scene, Vec3 x, Vec3 n, float reach, float radius) {
  return scene.only_plane_near(x, n, 1.01f * (reach + visibility_lift(x, radius)));
}

namespace {

constexpr int kMaxNeighbours = 512;

// The photons around x that count (Jensen 2001, eq. 7.6, with the cone
// filter, k = 1): the k nearest that lie near x's tangent plane and arrived
// on its side, each with its power x (1 - d / r) in `flux` and its incoming
// direction in `wi` (unless null). The estimate is the sum of their flux,
// weighted by the BSDF for radiance, times `scale` = 1 / ((1 - 2/3) pi r^2)
// (0 when no photon is near). Returns how many there are.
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
  const bool trace_visibility = s.visibility && !visible_without_rays(*s.visibility, x, n, r, r);
  int counted = 0;
  for (int i = 0; i < found; ++i) {
    const Photon& ph = map.items()[heap[i].index];
    Vec3 d = ph.position() - x;
    if (std::abs(dot(d, n)) > 0.25f * r) continue;  // another surface
    Vec3 in = ph.incoming();
    if (dot(in, n) <= 0) continue;                   // arrived on the other side
    if (s.skip_primary && (ph.flags & kPhotonPrimary)) continue;
    // The photon's end is lifted towards where it came from as well as off
    // x's plane: a photon that landed on the far side of a wall, at its
    // foot or where it meets the ceiling, lies on x's plane, and lifted
    // along n alone its segment ended in the wall instead of beyond it.
    // One such photon (eps-clamped, 9000x the median power) left a bright
    // blotch in a corner of rooms-10x10 at seed 4 (MSE 5x that of seed 3).
    if (trace_visibility && !photon_visible(*s.visibility, x, ph.position(), n, r, normalize(n + in))) continue;
    if (wi) wi[counted] = in;
    flux[counted++] = ph.power() * (1 - std::sqrt(heap[i].dist2) / r);  // cone filter
  }
  scale = 3.0f * kInvPi / std::max(r2, 1e-20f);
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
