// Which lights reach a point: the question Keller & Wald's light ids answer
// (section 3; photon/light_id_map.h answers it from primary photons). The
// light sampler asks it once per shading point and knows nothing of how it
// is answered, so light/ stays below photon/.
#pragma once
#include <cstddef>
#include <cstdint>

#include "math/vec.h"

namespace lantern {

class Scene;

class LightReach {
 public:
  // The most lights one answer holds; the others stay in L_off, which keeps
  // the estimate unbiased.
  static constexpr int kCapacity = 64;

  virtual ~LightReach() = default;
  // L_on at p (normal n, facing the viewer): up to `capacity` distinct light
  // ids, each with a weight (the light its photons bring near p). With
  // `scene`, an answer may trace rays to tell the sides of a wall apart.
  virtual int query(Vec3 p, Vec3 n, uint32_t* ids, float* power, int capacity, const Scene* scene) const = 0;
  virtual size_t bytes() const = 0;
};

}  // namespace lantern
