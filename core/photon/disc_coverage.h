// How much of a radiance estimate's disc lies on the query point's own
// surface. A k-nearest estimate divides the photons' power by the disc's
// area, pi r^2; where the surface ends inside the disc (a box's top near its
// edge, a floor at a wall, a block beside a box standing on it) part of that
// area holds no photons that count, and the estimate is too dark there. On
// shop-hall, a scene of edges, the image mean was 2.8% below the path
// tracer's at the default 500k photons and 1.1% below at 4M: the bias
// shrinks with the radius, as a missing part of the disc does.
#pragma once
#include "math/vec.h"

namespace lantern {

class Scene;

// Normals within 26 degrees of x's: the surfaces whose photons stand for x's
// own (and whose area covers its disc). A wall meeting x's floor at a corner
// is not one of them: its photons arrived at another angle.
constexpr float kCoverSameSurface = 0.9f;

// The cone-filter-weighted share (0..1) of the disc of radius r around x in
// its tangent plane (normal n) under which a surface facing n within
// kCoverSameSurface lies, within `slab` of the plane (the estimate's: a
// quarter of its radius), visible from x (photon_visible), and, unless x
// itself lies in a pocket (x_in_pocket), with nothing over it within the
// slab (in_pocket, visibility.h). Measured by 32 probes, each a ray down
// through the slab and the visibility test to the surface it finds, in a
// pattern turned by an angle hashed from x: deterministic, so the same at x
// in every render and on every thread.
float disc_coverage(const Scene& scene, Vec3 x, Vec3 n, float r, float slab, bool x_in_pocket);

}  // namespace lantern
