// Next-event estimation: direct light at a shading point by light sampling,
// weighted against BSDF sampling with MIS (Veach 1997, ch. 9). Shared by every
// integrator; the photon-based light selection of Keller-Wald 3 plugs in here.
#pragma once
#include <cstdint>

#include "material/bsdf.h"
#include "math/vec.h"
#include "sample/sampler.h"

namespace lantern {

class Scene;
struct SurfaceHit;

struct RayCounter {
  uint64_t rays = 0;
};

// One light-sampling estimate of reflected direct light towards wo (includes
// the BSDF and cosine). Picks one light by power (as Cycles 3.4 / pbrt's
// PowerLightSampler). With `mis`, weighted against BSDF sampling (the caller
// then counts emission its BSDF rays hit); without, the full estimate.
Vec3 sample_direct_light(const Scene& scene, const SurfaceHit& hit, const ShadingPoint& sp, Vec3 wo, Sampler& sampler,
                         RayCounter& counter, bool mis = true);

// Solid-angle density with which sample_direct_light would pick the light point
// a BSDF-sampled ray from `from` just hit: P(light) * pdf(point).
float direct_light_pdf(const Scene& scene, Vec3 from, const SurfaceHit& hit);

// Radiance a ray leaving the scene along d picks up (world colour and suns),
// each sun MIS-weighted against light sampling when the bounce was not delta.
Vec3 escaped_radiance(const Scene& scene, Vec3 d, bool after_delta, float bsdf_pdf);

}  // namespace lantern
