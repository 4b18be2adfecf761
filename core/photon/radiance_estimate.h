// Radiance leaving a diffuse surface, estimated from a photon map (Jensen
// 2001, eq. 7.6) with the cone filter (k = 1, normalisation 1 - 2/3): the k
// nearest photons within max_radius that arrived on the viewer's side and lie
// close to the tangent plane (a flattened disc, so corners do not leak).
#pragma once
#include "photon/kdtree.h"
#include "photon/photon.h"

namespace lantern {

struct EstimateSettings {
  int neighbours = 64;
  float max_radius = 0.1f;
};

// n faces the side the radiance leaves towards; albedo is the surface's.
Vec3 diffuse_radiance_estimate(const KdTree<Photon>& map, Vec3 x, Vec3 n, Vec3 albedo, const EstimateSettings& s);

}  // namespace lantern
