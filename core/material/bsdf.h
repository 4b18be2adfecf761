// BSDFs of Lantern's materials, evaluated and sampled at a surface hit. One
// implementation shared by every integrator (path, photon, ...).
//   diffuse: Lambert, two-sided; mirror: perfect reflection, reflectance =
//   base colour, no Fresnel; glass: smooth dielectric with exact Fresnel, the
//   tint multiplying reflection and refraction (as Cycles' sharp Glass BSDF).
#pragma once
#include "material/material.h"
#include "math/vec.h"

namespace lantern {

struct SurfaceHit;

// How radiance-carrying (camera) and importance-carrying (photon) paths differ:
// refraction scales radiance by 1/eta^2 but not importance (Veach 1997, 5.2).
enum class Transport : uint8_t { Radiance, Importance };

struct BsdfSample {
  Vec3 wi;
  Vec3 weight;      // f * |cos| / pdf
  float pdf = 0;    // solid angle; meaningless for delta lobes
  bool delta = false;
  bool transmitted = false;
  float eta = 1;    // refraction: n on the far side / n on wo's side (1 otherwise)
};

// The shading context of a hit: frame, base colour after textures, material.
struct ShadingPoint {
  const Material* material = nullptr;
  Vec3 base_color;
  Vec3 ng, ns;
};

// f(wo, wi) * |cos(ns, wi)| for the non-delta part (diffuse); 0 for delta lobes.
Vec3 bsdf_eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi);
float bsdf_pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi);
// Samples wi given wo (both pointing away from the surface). `uc` picks the
// lobe for glass. Returns false when the path is absorbed.
bool bsdf_sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, float uc, Transport mode, BsdfSample& out);

// Unpolarised Fresnel reflectance of a smooth dielectric; cos_i > 0 on the side
// the normal points to, eta = n_inside / n_outside.
float fresnel_dielectric(float cos_i, float eta);

}  // namespace lantern
