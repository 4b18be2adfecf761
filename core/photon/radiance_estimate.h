// Radiance leaving a surface, estimated from a photon map (Jensen 2001,
// eq. 7.6) with the cone filter (k = 1, normalisation 1 - 2/3): the k
// nearest photons within max_radius that belong to the viewer's side of the
// surface (photon.h) and lie close to its tangent plane (a flattened disc,
// so corners do not leak).
#pragma once
#include "photon/kdtree.h"
#include "photon/photon.h"
#include "photon/photon_params.h"
#include "photon/visibility.h"

namespace lantern {

class Scene;

struct EstimateSettings {
  int neighbours = PhotonParams{}.global_neighbours;
  float max_radius = 0.1f;
  bool skip_primary = false;  // leave out direct light (primary photons): indirect only
  // When set, a photon counts only if it is visible from the query point
  // (photon_visible): without it, light leaks under thin walls wherever one
  // plane (a floor) runs through two rooms; door-slit was 23% too bright
  // along its wall.
  const Scene* visibility = nullptr;
};

struct ShadingPoint;

// Radiance leaving x towards wo, from the photons that arrived on wo's side:
// each weighted by the surface's BSDF for its direction (Lambert: albedo/pi
// for all, the classic estimate).
Vec3 radiance_estimate(const KdTree<Photon>& map, const ShadingPoint& sp, Vec3 x, Vec3 wo, const EstimateSettings& s);

}  // namespace lantern
