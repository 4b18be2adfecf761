#pragma once
#include "integrator/integrator.h"

namespace lantern {

class PathIntegrator final : public Integrator {
 public:
  explicit PathIntegrator(const RenderSettings& settings);
  Vec3 radiance(const Scene& scene, const Ray& ray, Sampler& sampler, RayCounter& counter) const override;
};

}  // namespace lantern
