// How shading points choose lights (light.* parameters): the typed values
// the light sampler reads, from the renderer's parameter table.
#pragma once
#include <cstdint>
#include <string>

namespace lantern {

// light.sampler
enum class LightStrategy { Uniform, Power, Bvh, Photon, PhotonGuided };
// The parameter's spelling of a strategy ("photon-guided").
const char* strategy_name(LightStrategy s);
// The strategy a spelling names; false when none does.
bool strategy_from_name(const char* name, LightStrategy& s);
// Every spelling, '|'-separated, as the parameter table lists them.
std::string strategy_choices();

struct LightParams {
  LightStrategy sampler = LightStrategy::PhotonGuided;
  int shadow_rays = 2;   // S, per shading point
  float offset_rays = 1;  // S_off: rays for the lights outside L_on (photon samplers); a fraction: on average
  bool biased = false;   // S_off = 0
  float query_radius = 0;  // 0: automatic
  int64_t photons = 200000;  // light-id photon trajectories (photon samplers)
  bool uses_photons() const { return sampler == LightStrategy::Photon || sampler == LightStrategy::PhotonGuided; }
};

}  // namespace lantern
