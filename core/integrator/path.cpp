// Integrator `path`: unidirectional path tracing with next-event estimation and
// multiple importance sampling (Veach 1997), lights chosen by the shared
// LightSampler (light.sampler, Keller-Wald 3 by default),
// Russian roulette after `path.rr_depth` bounces, at most `path.max_depth`
// bounces: the camera path every integrator shares (camera_path.h), with no
// rule of its own. It is the ground truth every other integrator is checked
// against, so it stays unbiased: each light path is counted by exactly one
// strategy or by both with weights summing to one.
#include "integrator/path.h"

#include "integrator/camera_path.h"

namespace lantern {

PathIntegrator::PathIntegrator(const RenderSettings& s) : Integrator(s) {}

Vec3 PathIntegrator::radiance(const Scene& scene, const Ray& camera_ray, Sampler& sampler, RayCounter& counter) const {
  return trace_camera_path(scene, camera_ray, sampler, counter,
                           [](const SurfaceHit&, const ShadingPoint&, const BsdfAt&, PathState&) { return false; });
}

}  // namespace lantern
