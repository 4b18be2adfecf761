// The GGX (Trowbridge-Reitz) microfacet distribution, isotropic, in a local
// frame whose +z is the macro normal on the side the light or view comes
// from. alpha = roughness^2 (Blender's convention). Masking-shadowing is
// the separable Smith form G2 = G1(wo) G1(wi) that Cycles 3.4 uses (Heitz
// 2014, "Understanding the Masking-Shadowing Function", eq. 98; the
// height-correlated 1 / (1 + L(wo) + L(wi)) of eq. 99 is up to 7% brighter
// on a roughness-1 metal, which MultiUVTest.glb showed against Cycles 3.4;
// Cycles 4.x and Lantern's Principled v2 use eq. 99, G2_correlated);
// normals are sampled from the distribution of visible normals (Heitz 2018,
// "Sampling the GGX Distribution of Visible Normals").
#pragma once
#include <algorithm>
#include <cmath>

#include "math/vec.h"

namespace lantern {

struct Ggx {
  float alpha;

  // D(h): microfacet normals per solid angle, projected: integral of D(h) h.z = 1.
  float D(Vec3 h) const {
    if (h.z <= 0) return 0;
    float a2 = alpha * alpha;
    // cos^2 (a2 - 1) + 1 written as sin^2 + cos^2 a2 (h is unit): the usual
    // form cancels to 0 in float near the normal once a2 < 6e-8 (roughness
    // just above kDeltaRoughness), and D became infinite.
    float d = (h.x * h.x + h.y * h.y) + h.z * h.z * a2;
    return a2 / (kPi * d * d);
  }
  // Smith's Lambda(w), the same on both sides of the surface.
  float lambda(Vec3 w) const {
    float c2 = w.z * w.z;
    if (c2 >= 1) return 0;
    if (c2 <= 0) return 1e30f;  // grazing: fully masked
    float tan2 = (1 - c2) / c2;
    return 0.5f * (std::sqrt(1 + alpha * alpha * tan2) - 1);
  }
  float G1(Vec3 w) const { return 1 / (1 + lambda(w)); }
  float G2(Vec3 wo, Vec3 wi) const { return G1(wo) * G1(wi); }
  // Heitz 2014's height-correlated form, eq. 99, which Cycles 4.x uses
  // (bsdf_microfacet.h) and so Principled v2 does.
  float G2_correlated(Vec3 wo, Vec3 wi) const { return 1 / (1 + lambda(wo) + lambda(wi)); }

  // Density of the visible normal h seen from wo (wo.z > 0): G1(wo) max(0, wo.h) D(h) / wo.z.
  float pdf_visible(Vec3 wo, Vec3 h) const {
    float c = dot(wo, h);
    if (c <= 0 || wo.z <= 0) return 0;
    return G1(wo) * c * D(h) / wo.z;
  }
  // A visible normal seen from wo (wo.z > 0), Heitz 2018 listing 1.
  Vec3 sample_visible(Vec3 wo, Vec2 u) const {
    Vec3 v = normalize(Vec3(alpha * wo.x, alpha * wo.y, wo.z));  // the view in the hemisphere configuration
    float len2 = v.x * v.x + v.y * v.y;
    Vec3 t1 = len2 > 0 ? Vec3(-v.y, v.x, 0) * (1 / std::sqrt(len2)) : Vec3(1, 0, 0);
    Vec3 t2 = cross(v, t1);
    float r = std::sqrt(u.x), phi = 2 * kPi * u.y;
    float p1 = r * std::cos(phi), p2 = r * std::sin(phi);
    float s = 0.5f * (1 + v.z);
    p2 = (1 - s) * std::sqrt(std::max(0.0f, 1 - p1 * p1)) + s * p2;
    Vec3 nh = t1 * p1 + t2 * p2 + v * std::sqrt(std::max(0.0f, 1 - p1 * p1 - p2 * p2));
    return normalize(Vec3(alpha * nh.x, alpha * nh.y, std::max(1e-7f, nh.z)));
  }
};

}  // namespace lantern
