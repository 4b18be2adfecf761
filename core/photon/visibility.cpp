#include "photon/visibility.h"

#include "scene/scene.h"

namespace lantern {

namespace {

// Normals within 3 degrees of each other are one plane's (a photon's is
// stored to within 2): past that, a photon below x's tangent plane lies
// where x's surface bends away.
constexpr float kFlat = 0.99863f;

}  // namespace

bool segment_clear(const Scene& scene, Vec3 a, Vec3 b) {
  const Vec3 d = b - a;
  const float len = length(d);
  return !(len > 1e-7f) || !scene.occluded(a, d / len, len);
}

bool in_pocket(const Scene& scene, Vec3 p, Vec3 n, float depth) {
  return scene.occluded(p + n * visibility_offset(p), n, depth);
}

// Twice the offset of a ray leaving a surface (Scene::offset_origin): clear
// of Embree's hit error at both ends of a segment.
float visibility_offset(Vec3 x) { return 2e-5f * (1 + max_component(vmax(x, -x))); }

bool photon_visible(const Scene& scene, Vec3 x, Vec3 n, Vec3 p, Vec3 n_p, Vec3 in) {
  const float lift = visibility_offset(x);
  const Vec3 a = x + n * lift;
  // Along `in` as well: a photon in the corner where a wall meets the floor
  // lies on the wall's plane, and raised along its normal alone it would
  // stay there, seen from both rooms (a blotch in rooms-10x10's corners,
  // from one photon clamped to eps).
  Vec3 b = p + (n_p + in) * lift;
  const float h = dot(b - x, n);  // b's height over x's tangent plane; a's is `lift`
  if (h < lift && dot(n, n_p) < kFlat) {
    // As high over x's tangent plane as a: a convex surface lies below the
    // plane, so the segment then runs clear of it. (Raised only onto the
    // plane, a photon inside a box standing 1 mm above its block, on a
    // side wall near the floor, was seen from the box's underside: the
    // segment met the box's floor at a grazing angle and slipped past.)
    const Vec3 raised = b + n * (lift - h);
    if (!segment_clear(scene, b, raised)) return false;
    b = raised;
  }
  return segment_clear(scene, a, b);
}

// A segment between points within `reach` of x runs within reach + 2 lifts
// of x (the raise to x's tangent plane keeps it within reach: the points lie
// near the plane), at least one lift above x's plane: if nothing but that
// plane, to a tenth of a lift, is that near, nothing blocks it.
bool visible_without_rays(const Scene& scene, Vec3 x, Vec3 n, float reach) {
  const float lift = visibility_offset(x);
  return scene.only_plane_near(x, n, 1.01f * reach + 3 * lift, 0.1f * lift);
}

}  // namespace lantern
