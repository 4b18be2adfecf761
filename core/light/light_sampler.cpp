#include "light/light_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "light/emission.h"
#include "scene/scene.h"

namespace lantern {

namespace {
const char* const kStrategyNames[] = {"uniform", "power", "bvh", "photon", "photon-guided"};
}

const char* strategy_name(LightStrategy s) { return kStrategyNames[int(s)]; }

std::string strategy_choices() {
  std::string out;
  for (const char* name : kStrategyNames) out += (out.empty() ? "" : "|") + std::string(name);
  return out;
}

bool strategy_from_name(const char* name, LightStrategy& s) {
  for (int i = 0; i < 5; ++i)
    if (std::strcmp(name, kStrategyNames[i]) == 0) {
      s = LightStrategy(i);
      return true;
    }
  return false;
}

namespace {

// photon-guided: the share of L_on's choice spread uniformly, so a lamp whose
// photons happened to be few around x keeps a fair chance (ALGORITHM.md 3).
constexpr float kGuidedUniformShare = 0.1f;

// Hands `extra` rays to entries by weight (largest remainder), every entry
// keeping the one ray it already has.
void stratify(LightSet& set, const float* weight, int extra) {
  float total = 0;
  for (int j = 0; j < set.count; ++j) total += weight[j];
  float frac[LightReach::kCapacity];
  int given = 0;
  for (int j = 0; j < set.count; ++j) {
    float share = total > 0 ? extra * weight[j] / total : float(extra) / set.count;
    int whole = int(share);
    set.rays[j] = uint16_t(1 + whole);
    frac[j] = share - whole;
    given += whole;
  }
  for (; given < extra; ++given) {
    int best = 0;
    for (int j = 1; j < set.count; ++j)
      if (frac[j] > frac[best]) best = j;
    ++set.rays[best];
    frac[best] = -1;
  }
}

}  // namespace

LightSampler::LightSampler(const Scene& scene, const LightParams& params, std::unique_ptr<LightReach> ids)
    : scene_(scene), params_(params), ids_(std::move(ids)) {
  if (params_.sampler == LightStrategy::Bvh) bvh_ = LightBvh(scene.lights());
  if (params_.uses_photons() && !ids_) params_.sampler = LightStrategy::Power;  // no lights, hence no photons
}

LightSampler::~LightSampler() = default;

void LightSampler::plan(Vec3 p, Vec3 n, float u, LightSet& set, float glossiness) const {
  set.p = p;
  set.n = n;
  set.count = 0;
  set.on_mass = 0;
  set.stratified = false;
  set.rays_on = 0;
  set.rays_off = params_.shadow_rays;
  set.off_expected = float(params_.shadow_rays);
  set.glossiness = std::min(1.0f, std::max(0.0f, glossiness));
  if (!params_.uses_photons()) return;

  float found_power[LightReach::kCapacity];
  int c = ids_->query(p, n, set.id, found_power, LightReach::kCapacity, &scene_);
  if (c == 0) return;  // no photon here: every ray samples all lights by power
  // Ascending ids (insertion sort, c is small) for the L_off sampling and lookups.
  for (int i = 1; i < c; ++i)
    for (int j = i; j > 0 && set.id[j] < set.id[j - 1]; --j) {
      std::swap(set.id[j], set.id[j - 1]);
      std::swap(found_power[j], found_power[j - 1]);
    }
  set.count = c;
  const Distribution1D& power = scene_.light_power();
  for (int j = 0; j < c; ++j) set.on_mass += power.pmf(set.id[j]);
  const bool off_exists = set.on_mass < 1 - 1e-6;
  const int S = params_.shadow_rays;
  if (off_exists && !params_.biased) {
    // S_on is fixed by the whole part of S_off, so the plan over L_on does
    // not depend on whether a fractional L_off ray is traced here.
    const float whole = std::floor(params_.offset_rays);
    set.off_expected = params_.offset_rays;
    set.rays_off = int(whole) + (u < params_.offset_rays - whole ? 1 : 0);
    set.rays_on = S - int(whole);
  } else {
    set.off_expected = 0;
    set.rays_off = 0;
    set.rays_on = S;
  }

  float strat_weight[LightReach::kCapacity];
  if (params_.sampler == LightStrategy::Photon) {
    for (int j = 0; j < c; ++j) {
      set.pick[j] = set.on_mass > 0 ? float(power.pmf(set.id[j]) / set.on_mass) : 1.0f / c;
      strat_weight[j] = scene_.lights()[set.id[j]].area;  // the paper: stratify by emission area
    }
  } else {
    float total = 0;
    for (int j = 0; j < c; ++j) total += found_power[j];
    for (int j = 0; j < c; ++j) {
      float guided = total > 0 ? found_power[j] / total : 1.0f / c;
      const float share = std::max(kGuidedUniformShare, std::min(1.0f, glossiness));
      set.pick[j] = (1 - share) * guided + share / c;
      strat_weight[j] = set.pick[j];
    }
  }
  set.stratified = set.rays_on >= c;
  if (set.stratified) stratify(set, strat_weight, set.rays_on - c);
}

bool LightSampler::choose(const LightSet& set, int k, float u, uint32_t& light, float& expected) const {
  const size_t n = scene_.lights().size();
  if (n == 0) return false;
  if (k < set.rays_on) {
    int j = 0;
    if (set.stratified) {
      for (int first = 0; j < set.count && k >= first + set.rays[j]; ++j) first += set.rays[j];
      expected = set.rays[j];
    } else {
      float acc = 0;
      for (; j < set.count - 1; ++j) {
        acc += set.pick[j];
        if (u < acc) break;
      }
      expected = set.rays_on * set.pick[j];
    }
    light = set.id[j];
    return expected > 0;
  }
  const Distribution1D& power = scene_.light_power();
  const float g = mixes_uniform() ? set.glossiness : 0;
  if (g > 0 && u < g) {
    // The uniform share: any light outside L_on, each equally likely.
    const size_t off = n - size_t(set.count);
    if (off == 0) return false;
    size_t k = std::min(off - 1, size_t(u / g * float(off)));
    for (int j = 0; j < set.count && set.id[j] <= k; ++j) ++k;  // skip L_on's ids (ascending)
    light = uint32_t(k);
  } else {
    if (g > 0) u = std::min(0.99999994f, (u - g) / (1 - g));
    switch (params_.sampler) {
      case LightStrategy::Uniform:
        light = uint32_t(std::min<size_t>(n - 1, size_t(u * float(n))));
        break;
      case LightStrategy::Power:
        if (power.empty()) return false;
        light = power.sample(u);
        break;
      case LightStrategy::Bvh: {
        float pmf;
        if (!bvh_.sample(set.p, set.n, u, light, pmf)) return false;
        break;
      }
      case LightStrategy::Photon:
      case LightStrategy::PhotonGuided:
        if (power.empty() || !power.sample_excluding(u, set.id, set.count, set.on_mass, light)) return false;
        break;
    }
  }
  // Every choice above is outside L_on (sample_excluding and the uniform
  // share skip its ids; power, uniform and bvh choose only when L_on is empty).
  expected = off_expected_rays(set, light);
  return expected > 0;
}

bool LightSampler::choice_reads_u() const { return scene_.lights().size() > 1; }

bool LightSampler::mixes_uniform() const {
  return params_.sampler == LightStrategy::Power || params_.uses_photons();
}

float LightSampler::expected_rays(const LightSet& set, uint32_t light) const {
  const uint32_t* end = set.id + set.count;
  const uint32_t* it = std::lower_bound(set.id, end, light);
  if (it != end && *it == light) {
    int j = int(it - set.id);
    return set.stratified ? float(set.rays[j]) : set.rays_on * set.pick[j];
  }
  return off_expected_rays(set, light);
}

float LightSampler::off_expected_rays(const LightSet& set, uint32_t light) const {
  const float off = set.off_expected;
  if (off == 0) return 0;
  float pmf = 0;
  switch (params_.sampler) {
    case LightStrategy::Uniform: pmf = 1.0f / float(scene_.lights().size()); break;
    case LightStrategy::Power: pmf = scene_.light_power().pmf(light); break;
    case LightStrategy::Bvh: pmf = bvh_.pmf(set.p, set.n, light); break;
    case LightStrategy::Photon:
    case LightStrategy::PhotonGuided: pmf = float(scene_.light_power().pmf(light) / (1 - set.on_mass)); break;
  }
  const float g = mixes_uniform() ? set.glossiness : 0;
  if (g > 0) pmf = (1 - g) * pmf + g / float(scene_.lights().size() - size_t(set.count));
  return off * pmf;
}

size_t LightSampler::bytes() const { return bvh_.bytes() + (ids_ ? ids_->bytes() : 0); }

}  // namespace lantern
