// Next-event estimation: direct light at a shading point by light sampling,
// weighted against BSDF sampling with MIS (Veach 1997, ch. 9). Shared by every
// integrator; the photon-based light selection of Keller-Wald 3 plugs in here.
#pragma once
#include <cstdint>

#include "shading/bsdf.h"
#include "math/vec.h"
#include "sample/sampler.h"

namespace lantern {

class Scene;
struct RayCounter;
struct SurfaceHit;

class LightSampler;
struct LightSet;

// Reflected direct light towards bsdf.wo() (BSDF and cosine included), from the
// shadow rays `lights` plans at this point (LightSampler: S rays, split over
// L_on / L_off or picked by power or by the light BVH), weighted with MIS
// against `bsdf_samples` BSDF-sampled rays from the same point whose emission
// the caller counts (weighted by bsdf_emission_weight with the same `set`).
// With 0 BSDF samples, the full light-sampling estimate. `set` is filled with
// the plan.
Vec3 sample_direct_light(const Scene& scene, const LightSampler& lights, const SurfaceHit& hit, const BsdfAt& bsdf,
                         Sampler& sampler, RayCounter& counter, LightSet& set, int bsdf_samples);

// MIS weight of emission that one of `bsdf_samples` BSDF rays (density
// bsdf_pdf) leaving `from` found at `hit`, against the light sampling the plan
// `set` made there: the power heuristic over both strategies' sample counts.
float bsdf_emission_weight(const Scene& scene, const LightSampler& lights, const LightSet& set, Vec3 from,
                           const SurfaceHit& hit, float bsdf_pdf, int bsdf_samples);

// Radiance a ray leaving the scene along d picks up (world colour and suns).
// With a plan (`set` non-null: the bounce was not delta), each sun is
// MIS-weighted against the plan's light sampling; bsdf_pdf is then the BSDF
// density times the number of BSDF rays taken at that point.
Vec3 escaped_radiance(const Scene& scene, Vec3 d, const LightSampler* lights, const LightSet* set, float bsdf_pdf);

}  // namespace lantern
