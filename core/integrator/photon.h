#pragma once
#include <memory>

#include "integrator/integrator.h"
#include "integrator/settings.h"
#include "photon/importance.h"
#include "photon/photon_tracer.h"
#include "photon/radiance_cache.h"
#include "photon/radiance_estimate.h"

namespace lantern {

struct PathState;

class PhotonIntegrator final : public Integrator {
 public:
  explicit PhotonIntegrator(const RenderSettings& settings);
  void preprocess(const Scene& scene, const RenderSettings& settings, PreprocessContext& ctx) override;
  Vec3 radiance(const Scene& scene, const Ray& ray, Sampler& sampler, RayCounter& counter) const override;
  int refresh_interval(double rays_per_spp) const override;
  void refresh(const Scene& scene, const RenderSettings& settings, PreprocessContext& ctx, uint32_t set) override;
  void own_statistics(IntegratorStats& out) const override { out = stats_; }
  const PhotonMaps& maps() const { return maps_; }
  const ImportanceMap* importance() const { return importance_.get(); }

 private:
  void trace_maps(const Scene& scene, const RenderSettings& settings, PreprocessContext& ctx, uint32_t set);
  void retrace_caustic_map(const Scene& scene, const RenderSettings& settings, PreprocessContext& ctx, uint32_t set);
  PhotonSettings photon_settings(const RenderSettings& settings, uint32_t set) const;
  Vec3 map_radiance(const ShadingPoint& sp, Vec3 p, Vec3 wo, bool include_global) const;
  // Adds to the path the radiance leaving the first surface that holds
  // photons towards bsdf.wo(): light sampling, caustics from the caustic
  // map, final gathering into the maps (ALGORITHM.md section 4).
  void gather(const Scene& scene, const SurfaceHit& hit, const ShadingPoint& sp, const BsdfAt& bsdf, Sampler& sampler,
              RayCounter& counter, PathState& st) const;

  int gather_rays_;
  bool visualize_;
  bool precompute_;
  float glossy_threshold_;
  int retrace_spp_;
  RetraceMaps retrace_maps_;
  uint64_t set_rays_ = 0;  // rays the first set of maps cost
  EstimateSettings global_est_, caustic_est_, indirect_est_;
  std::unique_ptr<ImportanceMap> importance_;
  PhotonMaps maps_;
  RadianceCache cache_;
  IntegratorStats stats_;
};

}  // namespace lantern
