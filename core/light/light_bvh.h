// A visibility-blind light BVH: the `bvh` light sampler, Lantern's stand-in
// for pbrt-v4's BVHLightSampler and Cycles 3.5's light tree, kept as the
// baseline Keller-Wald 3 is measured against. Each node bounds its lights'
// positions, emission directions (a cone) and power; a shading point walks
// from the root choosing a child with probability proportional to
//   importance = power x (cosine of the angle left outside the cones) / distance^2,
// so near lights facing the point are chosen often, whether or not a wall
// stands in between (which is exactly what the photon samplers fix).
// Suns (infinite) are chosen apart, as pbrt does.
#pragma once
#include <cstdint>
#include <vector>

#include "math/vec.h"

namespace lantern {

struct Light;

class LightBvh {
 public:
  LightBvh() = default;
  explicit LightBvh(const std::vector<Light>& lights);

  // Picks a light for shading point p (normal n); false when no light can
  // reach it. pmf is the probability of the pick.
  bool sample(Vec3 p, Vec3 n, float u, uint32_t& light, float& pmf) const;
  // The probability sample() picks `light` from p: one walk down its trail.
  float pmf(Vec3 p, Vec3 n, uint32_t light) const;

  size_t bytes() const;

 private:
  struct Node {
    Vec3 bmin, bmax;
    Vec3 axis;
    float cos_theta_o;  // -1: emits in every direction
    float power;
    uint32_t child_or_light;  // interior: first of two children; leaf: light index
    bool leaf, two_sided;
  };
  float importance(const Node& node, Vec3 p, Vec3 n) const;
  uint32_t build(std::vector<uint32_t>& ids, size_t lo, size_t hi, const std::vector<Light>& lights, int depth);
  float infinite_probability() const;

  std::vector<Node> nodes_;
  std::vector<uint64_t> trail_;  // per light: the child taken at each level (bit d = level d)
  std::vector<uint8_t> depth_;   // per light: its leaf's depth; 255: a sun or not in the tree
  std::vector<uint32_t> infinite_;
};

}  // namespace lantern
