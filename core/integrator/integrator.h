// An integrator turns a camera ray into a radiance estimate. Each is a small
// class that composes the shared pieces (BSDFs, light sampling, later photon
// maps); the renderer owns tiles, threads and the film.
#pragma once
#include <memory>
#include <string>

#include "light/direct_light.h"
#include "math/vec.h"
#include "sample/sampler.h"

namespace lantern {

class Scene;
struct Ray;
struct RenderSettings;
struct SurfaceHit;
struct ShadingPoint;

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Work before the first pixel (photon tracing); may poll `cancelled`.
  virtual void preprocess(const Scene&, const RenderSettings&) {}
  virtual Vec3 radiance(const Scene& scene, const Ray& ray, Sampler& sampler, RayCounter& counter) const = 0;
};

std::unique_ptr<Integrator> make_integrator(const RenderSettings& settings);

// The shading context of a hit: material, textured base colour, normals.
ShadingPoint shading_point(const Scene& scene, const SurfaceHit& hit);

}  // namespace lantern
