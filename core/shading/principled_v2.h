// Blender 4.x's Principled BSDF (v2), as Cycles 4.2 builds it from closures
// (intern/cycles/kernel/svm/closure.h, case CLOSURE_BSDF_PRINCIPLED_ID),
// layer by layer from the top, each taking its weight from what the layers
// above leave (Cycles' closure_layering_weight: w *= 1 - max(layer albedo)):
//   sheen     Zeltner, Burley and Chiang 2022's microfiber sheen, an LTC
//             (kernel/closure/bsdf_sheen.h) x sheen_weight x sheen_tint;
//   coat      GGX reflection, dielectric Fresnel of coat_ior, no energy
//             compensation; below it, w x (1 - coat_weight F(n.wo)) and
//             the coat tint's absorption tint^(1/cos_t) mixed by coat_weight;
//   metal     GGX with the F82-tint Fresnel (Kutz et al., "Novel aspects of
//             the Adobe Standard Material"): F0 = base colour, the tint at
//             ~82 degrees = specular_tint; x metallic, then w x (1 - metallic);
//   glass     GGX reflection and refraction, Fresnel at each microfacet (the
//             real Fresnel remapped to [F0 x specular_tint, 1]), refraction
//             tinted sqrt(base colour); x transmission, then w x (1 - it);
//   specular  GGX reflection, the same Fresnel with F0 of the IOR scaled by
//             2 x specular_ior_level (and the IOR re-derived from it);
//             below it, w x (1 - its estimated albedo);
//   diffuse   Lambert x base colour (Cycles 4.2; Blender 4.3 added a
//             Diffuse Roughness), subsurface_weight's share standing in
//             for random-walk subsurface scattering with the clamped colour.
// Metal, glass and specular use Cycles' multiple-scattering compensation
// (microfacet_ggx_preserve_energy: Kulla and Conty 2017's 1 + Fms (1 - E) / E
// on the single-scattering lobe), from the tables in ggx_albedo.h.
// Everything is in the local frame: +z is the shading normal on wo's side.
#pragma once
#include "math/vec.h"
#include "shading/microfacet.h"

namespace lantern {

struct ShadingPoint;

// The sheen LTC at (cos(theta_o), sheen roughness): the inverse transform
// M^-1 = [[a 0 b] [0 a 0] [0 0 1]] in the frame whose x axis is wo's
// azimuth, and the lobe's directional albedo. Cycles reads them from a
// 32 x 32 table of the paper's fit to its volumetric fibre layer; these are
// MaterialX's closed-form fits to that table (mx_microfacet_sheen.glsl:
// rational functions for a and b, a Gaussian in cos(theta_o) for the
// albedo), written from their formulas.
struct SheenLtc {
  float a, b, albedo;
};
SheenLtc sheen_ltc(float cos_o, float roughness);

struct PrincipledV2 {
  enum Lobe { kSheen, kCoat, kMetal, kGlass, kSpecular, kDiffuse, kLobes };
  // Each lobe's closure weight (its energy compensation included) and the
  // chance that sampling picks it.
  Vec3 weight[kLobes];
  float pick[kLobes] = {};
  bool active[kLobes] = {};
  bool coat_delta = false, base_delta = false;  // the coat; metal, glass and specular (one roughness)
  float roughness = 0, coat_roughness = 0;
  Ggx base{1}, coat{1};
  SheenLtc sheen{0, 0, 0};
  Vec2 sheen_x{1, 0};  // the sheen frame's x axis: wo's azimuth
  float coat_ior = 1.5f;
  Vec3 metal_f0{0.0f}, metal_b{0.0f};              // F82-tint
  float glass_eta = 1.5f;                           // n beyond / n on wo's side
  Vec3 glass_f0{0.0f}, glass_tint{1.0f};
  float spec_eta = 1.5f;
  Vec3 spec_f0{0.0f};
};

// The lobes at a shading point seen from wo (local, wo.z > 0); `outside`:
// wo is on the side the geometric normal points to (glass's IOR).
PrincipledV2 principled_v2(const ShadingPoint& sp, Vec3 wo, bool outside);

// f cos of the non-delta lobes and the density bsdf sampling draws wi with.
// `reflects`: the geometric normal puts wi on wo's side; `bump`: the
// diffuse lobes' bump shadowing factor (Cycles applies it to sheen too).
Vec3 principled_v2_eval(const PrincipledV2& p, Vec3 wo, Vec3 wi, bool reflects, float bump, float& pdf);

// Picks a lobe with uc (its remainder reused inside the lobe) and samples
// wi. A delta lobe sets `delta` and its sample weight; any other sample is
// weighed by the caller with principled_v2_eval (the mixture). False: absorbed.
bool principled_v2_sample(const PrincipledV2& p, Vec3 wo, Vec2 u, float uc, Vec3& wi, bool& delta, Vec3& delta_weight,
                          bool& transmitted);

// glossiness() for Principled v2: the chance of picking a microfacet lobe,
// each times how smooth it is.
float principled_v2_glossiness(const PrincipledV2& p);

}  // namespace lantern
