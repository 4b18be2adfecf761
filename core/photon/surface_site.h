// A point on a surface with the normal of the side it is seen from: where
// the photon pass precomputes what estimates read (importance W, cached
// radiance, light-id sets) and where it checks itself (the importance map's
// camera test points).
#pragma once
#include "math/vec.h"

namespace lantern {

struct SurfaceSite {
  Vec3 position;
  Vec3 normal;  // unit, on the side the site is seen or lit from
};

}  // namespace lantern
