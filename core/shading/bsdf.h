// BSDFs of Lantern's materials (MaterialKind: Blender's Diffuse, Glossy,
// Glass and Principled BSDFs), evaluated and sampled at a surface hit. One
// implementation shared by every integrator (path, photon, ...).
//   Diffuse: Lambert, two-sided. Glossy: GGX reflection (microfacet.h),
//   reflectance = base colour, no Fresnel; a perfect mirror below
//   kDeltaRoughness. Glass: a dielectric with exact Fresnel, tinted on
//   reflection and refraction (Cycles' Glass BSDF); smooth: delta lobes,
//   rough: Walter et al. 2007 with Cycles' Fresnel split (see bsdf.cpp). Principled (Cycles 3.4's v1): Burley's
//   diffuse x (1 - metallic)(1 - transmission), plus a GGX specular layer
//   with Fresnel from F0 = lerp(0.08 x specular, base colour, metallic), plus
//   a rough dielectric x transmission (1 - metallic), refraction tinted.
//   PrincipledV2 (Blender 4.x, Cycles 4.2): sheen over coat over metal,
//   glass and a specular layer over Lambert, multiple-scattering GGX with
//   the height-correlated Smith term; its lobes live in principled_v2.h.
#pragma once
#include "scene/material.h"
#include "math/vec.h"

namespace lantern {

struct SurfaceHit;

// Refraction keeps Cycles' convention: radiance is not scaled by 1/eta^2 at
// a refraction (Cycles' refraction closures leave it out), so the BSDF is the
// same for camera paths and for photons (the adjoint of a symmetric BSDF is
// itself; Veach 1997, 5.2, has the physical 1/eta^2 on camera paths only). A
// single-sheet glass shade then shows the lamp behind it, and lights the room
// through it, as Blender does, instead of 2.25x darker; through any closed
// object the factors cancel and both conventions agree.

struct BsdfSample {
  Vec3 wi;
  Vec3 weight;      // f * |cos| / pdf
  float pdf = 0;    // solid angle; meaningless for delta lobes
  bool delta = false;
  bool transmitted = false;
};

// The shading context of a hit: frame (ns after any normal map), the
// material and its parameters after textures.
struct ShadingPoint {
  const Material* material = nullptr;
  Vec3 base_color;
  float roughness = 0, metallic = 0, transmission = 0;
  Vec3 ng, ns;
  Vec3 ns_smooth;  // the interpolated normal before any normal map (Cycles' sd->N)
  // The material's own values, without textures.
  static ShadingPoint of(const Material& m, Vec3 ng, Vec3 ns) {
    ShadingPoint sp;
    sp.material = &m;
    sp.base_color = m.base_color;
    sp.roughness = m.roughness;
    sp.metallic = m.metallic;
    sp.transmission = m.transmission;
    sp.ng = ng;
    sp.ns = sp.ns_smooth = ns;
    return sp;
  }
};

// The BSDF at a shading point seen from wo, for a vertex's evaluations and
// sample: what depends on wo alone is found once. For plain Lambert (most
// walls) that is the frame's normal and whether wo sees the lobe, a third
// of an evaluation when each call worked it out again (two shadow rays and
// a bounce a vertex). Other materials still set up their lobes per call.
// Values are bsdf_eval's and bsdf_sample's, which go through it.
class BsdfAt {
 public:
  BsdfAt(const ShadingPoint& sp, Vec3 wo);  // sp must outlive it
  const ShadingPoint& point() const { return sp_; }
  Vec3 wo() const { return wo_; }
  Vec3 eval(Vec3 wi, float& pdf) const;  // as bsdf_eval(sp, wo, wi, pdf)
  bool sample(Vec2 u, float uc, BsdfSample& out) const;  // as bsdf_sample(sp, wo, u, uc, out)

 private:
  const ShadingPoint& sp_;
  Vec3 wo_;
  bool lambert_;
  Vec3 n_;            // Lambert: local_normal(sp, wo)
  bool lit_ = false;  // Lambert: wo above n_ and a colour to reflect
};

// f(wo, wi) * |cos(ns, wi)| of the non-delta lobes; 0 for delta lobes.
Vec3 bsdf_eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi);
// bsdf_eval for many directions against one wo, into f[0..count): the frame
// and the lobes, which depend on wo alone, are set up once (a radiance
// estimate weighs each of its photons by the BSDF; set up per photon, that
// was a quarter of glossy-interior's render).
void bsdf_eval_directions(const ShadingPoint& sp, Vec3 wo, const Vec3* wi, int count, Vec3* f);
// Whether photons are stored at this point (Material::holds_photons with the
// point's textured roughness, metallic and transmission).
inline bool holds_photons(const ShadingPoint& sp, float glossy_threshold) {
  return sp.material->holds_photons_at(sp.roughness, sp.metallic, sp.transmission, glossy_threshold);
}
// The density bsdf_sample draws non-delta directions with (solid angle):
// the lobes' densities weighted by the probability of picking each.
float bsdf_pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi);
// Both at once, for the price of one: bsdf_eval's value, bsdf_pdf in `pdf`.
Vec3 bsdf_eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi, float& pdf);
// Samples wi given wo (both pointing away from the surface). `uc` picks the
// lobe. For non-delta samples weight = bsdf_eval / bsdf_pdf. Returns false
// when the path is absorbed.
bool bsdf_sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, float uc, BsdfSample& out);

// Whether bsdf_sample's result depends on its `uc`: not for Diffuse, whose
// one lobe (normal-mapped or not) needs u alone. A caller may skip drawing it.
bool bsdf_chooses_lobe(const ShadingPoint& sp);

// bsdf_eval and bsdf_sample through the general set-up of every lobe, never
// a fast path for a single lobe: what tests check the fast paths against.
Vec3 bsdf_eval_all_lobes(const ShadingPoint& sp, Vec3 wo, Vec3 wi, float& pdf);
bool bsdf_sample_all_lobes(const ShadingPoint& sp, Vec3 wo, Vec2 u, float uc, BsdfSample& out);

// How much a narrow lobe dominates at this point, in [0, 1]: the chance
// bsdf_sample picks a specular or dielectric lobe, times how smooth it is
// (1 - roughness). 0 for Lambert; light selection reads it (light_sampler.h).
float glossiness(const ShadingPoint& sp, Vec3 wo);

// How much of the light arriving from all around the surface (on wo's side)
// leaves towards wo: where a BSDF's shape does not matter, as at the far end
// of a final-gathering ray, its radiance is reflectance x irradiance / pi.
// An unbiased one-sample estimate (a BSDF sample's weight where it reflects,
// u and uc as for bsdf_sample); exactly the base colour for Lambert. The
// lobes' weights times their Fresnel at wo, the estimate this replaced, ignore
// the microfacet lobes' masking: glossy-interior came out 3-4% bright.
Vec3 reflectance_sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, float uc);

// Unpolarised Fresnel reflectance of a smooth dielectric; cos_i > 0 on the side
// the normal points to, eta = n_inside / n_outside.
float fresnel_dielectric(float cos_i, float eta);

}  // namespace lantern
