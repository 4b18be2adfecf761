// Directional albedos of GGX lobes, the tables Cycles 4.x's Principled BSDF
// reads to conserve energy (kernel/closure/bsdf_microfacet.h,
// microfacet_ggx_preserve_energy and bsdf_microfacet_estimate_albedo), with
// Cycles' axes, sizes and bilinear / trilinear lookups
// (kernel/util/lookup_table.h). Their values are computed at build time by
// ggx_albedo_gen.cpp (which says how); nothing is allocated or computed at
// run time. `roughness` is sqrt(alpha) (Blender's roughness), `mu` the
// cosine of the view direction to the normal, `eta` n beyond / n on the
// view's side. Masking is Cycles 4.x's height-correlated Smith term.
#pragma once

namespace lantern::ggx_albedo {

// Single-scattering albedo of GGX reflection with F = 1, and its average
// over the hemisphere (integral of 2 mu E dmu): Kulla and Conty's E and E_avg.
float E(float roughness, float mu);
float E_avg(float roughness);
// The same for a GGX dielectric (reflection and refraction, exact Fresnel
// at each microfacet); eta < 1 reads Cycles' inverse-IOR tables.
float glass_E(float roughness, float mu, float eta);
float glass_E_avg(float roughness, float eta);
// Where between F0 and 1 the albedo of a GGX reflection with Cycles'
// generalized Schlick Fresnel lies (F = mix(F0, 1, s)): for the dielectric
// Fresnel of eta remapped to [F0, 1] (Principled's specular layer and
// glass), and for Schlick's (1 - cos)^5 (its F82-tint metal).
float schlick_ior_s(float roughness, float mu, float eta);
float schlick5_s(float roughness, float mu);

}  // namespace lantern::ggx_albedo
