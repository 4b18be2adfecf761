// Radiance leaving a surface, estimated from a photon map (Jensen 2001,
// eq. 7.6) with the cone filter (k = 1, normalisation 1 - 2/3): the k
// nearest photons within max_radius that arrived on the viewer's side and lie
// close to the tangent plane (a flattened disc, so corners do not leak).
#pragma once
#include "photon/kdtree.h"
#include "photon/photon.h"

namespace lantern {

class Scene;

struct EstimateSettings {
  int neighbours = 64;
  float max_radius = 0.1f;
  bool skip_primary = false;  // leave out direct light (primary photons): indirect only
  // When set, a photon counts only if it is visible from the query point (a
  // shadow ray between the two, lifted off the surface): without it, light
  // leaks under thin walls wherever one plane (a floor) runs through two
  // rooms; door-slit was 23% too bright along its wall.
  const Scene* visibility = nullptr;
};

// Whether a photon at p is visible from x across the surface (normal n): the
// segment between them, lifted off the surface by 0.1 radius, hits nothing.
// x's end is lifted along n, p's along `p_side` (unit; n if omitted).
bool photon_visible(const Scene& scene, Vec3 x, Vec3 p, Vec3 n, float radius);
bool photon_visible(const Scene& scene, Vec3 x, Vec3 p, Vec3 n, float radius, Vec3 p_side);
// How far photon_visible lifts a segment's ends off the surface at x.
float visibility_lift(Vec3 x, float radius);
// True when photon_visible(scene, x', p, n, radius) holds, without a ray, for
// any x' and p within `reach` of x on its plane: nothing but that plane lies
// within reach of x (one BVH point query). Queries in the open middle of a
// floor or wall skip their rays; near an edge or another object they trace.
bool visible_without_rays(const Scene& scene, Vec3 x, Vec3 n, float reach, float radius);

struct ShadingPoint;

// Radiance leaving x towards wo, from the photons that arrived on wo's side:
// each weighted by the surface's BSDF for its direction (Lambert: albedo/pi
// for all, the classic estimate).
Vec3 radiance_estimate(const KdTree<Photon>& map, const ShadingPoint& sp, Vec3 x, Vec3 wo, const EstimateSettings& s);

}  // namespace lantern
