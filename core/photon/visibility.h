// Whether light that landed on one point of a surface may stand for the
// light at another: the photon pass's one visibility test, used by radiance
// estimates, radiance cache lookups and the importance map.
#pragma once
#include "math/vec.h"

namespace lantern {

class Scene;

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
// Whether the segment from a to b meets nothing (both ends already raised
// off their surfaces).
bool segment_clear(const Scene& scene, Vec3 a, Vec3 b);
// Whether p, on the side n of its surface, lies in a pocket: something is
// over it within `depth` along n (a lamp hung just below a ceiling, over
// the ceiling; a box standing 1 mm above a block, over the block's top).
bool in_pocket(const Scene& scene, Vec3 p, Vec3 n, float depth);

}  // namespace lantern
