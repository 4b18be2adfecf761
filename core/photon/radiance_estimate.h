// Radiance leaving a surface, estimated from a photon map (Jensen 2001,
// eq. 7.6) with the cone filter (k = 1, normalisation 1 - 2/3): the k
// nearest photons within max_radius that belong to the viewer's side of the
// surface (photon.h) and lie close to its tangent plane (a flattened disc,
// so corners do not leak).
#pragma once
#include "photon/kdtree.h"
#include "photon/photon.h"

namespace lantern {

class Scene;

struct EstimateSettings {
  int neighbours = 64;
  float max_radius = 0.1f;
  bool skip_primary = false;  // leave out direct light (primary photons): indirect only
  // When set, a photon counts only if it is visible from the query point
  // (photon_visible): without it, light leaks under thin walls wherever one
  // plane (a floor) runs through two rooms; door-slit was 23% too bright
  // along its wall.
  const Scene* visibility = nullptr;
};

// Whether light that arrived at p (a photon, or a radiance cache site) on
// the side n_p of its surface, from direction `in`, can light x (normal n)
// along the surface: the segment between them, each end raised off its own
// side by the floating-point offset (the photon's also a little along `in`,
// the path it came by), meets nothing. The raise is kept that small because
// a larger one passes through what lies near: raised by a tenth of the
// estimate's radius, a block-top point 2 mm beside a closed box saw the
// photons on the box's inside floor 1 mm above it, and shop-hall's blocks
// glowed along every box's foot. Where x's surface bends away between the
// two (p below x's tangent plane, its normal turned: a sphere, a cylinder,
// a bevel), a straight segment would cut through it; there p is first
// raised to x's tangent plane, by a ray of its own that must be clear too
// (a shelf over p stops it).
bool photon_visible(const Scene& scene, Vec3 x, Vec3 n, Vec3 p, Vec3 n_p, Vec3 in);
// The raise photon_visible gives a segment's end at x.
float visibility_offset(Vec3 x);
// True when photon_visible(scene, x', n, p, ...) holds, without a ray, for
// any x' and p within `reach` of x on its plane: nothing but that plane lies
// within reach of x (one BVH point query). Queries in the open middle of a
// floor or wall skip their rays; near an edge or another object they trace.
bool visible_without_rays(const Scene& scene, Vec3 x, Vec3 n, float reach);

struct ShadingPoint;

// Radiance leaving x towards wo, from the photons that arrived on wo's side:
// each weighted by the surface's BSDF for its direction (Lambert: albedo/pi
// for all, the classic estimate).
Vec3 radiance_estimate(const KdTree<Photon>& map, const ShadingPoint& sp, Vec3 x, Vec3 wo, const EstimateSettings& s);

}  // namespace lantern
