// Light selection for next-event estimation: which lights a shading point
// spends its S shadow rays on. One implementation for every integrator and
// every strategy (light.sampler):
//   uniform, power         every ray picks from all lights (power: as Cycles 3.4,
//                          pbrt's PowerLightSampler)
//   bvh                    every ray walks the light BVH (light_bvh.h)
//   photon                 Keller-Wald 3: the light ids of the primary photons
//                          around x form L_on; S_on = S - S_off rays go to L_on
//                          (stratified by emission area when S_on >= |L_on|,
//                          else picked by power), S_off to the rest (L_off), by
//                          power, so the estimate stays unbiased; a fractional
//                          S_off (0.25) traces that ray at a quarter of the
//                          points, with four times the weight
//   photon-guided          as photon, but within L_on by the power the found
//                          photons bring from each light, mixed with a uniform
//                          share (ALGORITHM.md 3, "beyond the paper")
// Every ray's contribution is divided by m_i pdf, where m_i is the expected
// number of the plan's rays landing on light i; MIS against BSDF sampling
// uses the same m_i (Veach's multi-sample balance/power heuristic).
#pragma once
#include <cstdint>
#include <memory>

#include "light/light_bvh.h"
#include "math/vec.h"
#include "light/light_params.h"
#include "light/light_reach.h"

namespace lantern {

class Scene;

// The plan at one shading point: L_on and the split of the rays. Lives on
// the stack of the integrator (no allocation).
struct LightSet {
  static constexpr int kCapacity = LightReach::kCapacity;  // lights beyond it stay in L_off: still unbiased
  Vec3 p, n;
  int count = 0;               // |L_on|
  uint32_t id[kCapacity];      // ascending
  float pick[kCapacity];       // selection probability within L_on
  uint16_t rays[kCapacity];    // rays per light when stratified
  double on_mass = 0;          // power share of L_on among all lights
  int rays_on = 0, rays_off = 0;  // rays traced at this point
  float off_expected = 0;      // rays L_off gets on average (S_off may be a fraction)
  bool stratified = false;
  float glossiness = 0;        // this point's; > 0 mixes a uniform share into the L_off rays
  int total_rays() const { return rays_on + rays_off; }
};

class LightSampler {
 public:
  // `ids` is needed by the photon strategies (null otherwise).
  LightSampler(const Scene& scene, const LightParams& params, std::unique_ptr<LightReach> ids);
  ~LightSampler();

  // Fills `set` for the shading point p with normal n (facing the viewer);
  // u decides whether a fractional S_off traces its ray here. `glossiness`
  // (bsdf.h, 0 for Lambert) raises photon-guided's uniform share within
  // L_on, and mixes the same share of uniform choice into the power-sampled
  // rays (power, photon and photon-guided): where a narrow lobe decides
  // what a light gives, power and the photons' power say little, and a dim
  // point light the lobe faces must not be picked too rarely (BSDF
  // sampling cannot find it). Lambert points (0) are unaffected.
  void plan(Vec3 p, Vec3 n, float u, LightSet& set, float glossiness = 0) const;
  // Whether plan() and choose() read their u: plan's decides a fractional
  // L_off ray, which only the photon strategies have; choose's picks among
  // lights, of which there may be one. A caller leaves an unread number
  // uncomputed (Sampler::next_1d_if).
  bool plan_reads_u() const { return params_.uses_photons(); }
  bool choice_reads_u() const;
  // Whether glossiness mixes uniform choice into the L_off rays.
  bool mixes_uniform() const;
  // The light of the plan's k-th ray (u uniform in [0,1)) and its m_i; false
  // when this ray has no light to go to.
  bool choose(const LightSet& set, int k, float u, uint32_t& light, float& expected) const;
  // m_i for any light: what MIS needs when a BSDF ray hits light i.
  float expected_rays(const LightSet& set, uint32_t light) const;

  LightStrategy strategy() const { return params_.sampler; }
  const LightReach* light_ids() const { return ids_.get(); }
  size_t bytes() const;

 private:
  // expected_rays of a light known to be outside L_on.
  float off_expected_rays(const LightSet& set, uint32_t light) const;

  const Scene& scene_;
  LightParams params_;
  std::unique_ptr<LightReach> ids_;
  LightBvh bvh_;
};

}  // namespace lantern
