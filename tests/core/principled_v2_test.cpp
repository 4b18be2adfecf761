// Principled v2 (Blender 4.x, Cycles 4.2; shading/principled_v2.h), lobe by
// lobe: white furnaces whose expected value is known (1 where Cycles' model
// conserves energy, an independent estimate where it does not; the GGX
// albedo tables are checked in ggx_albedo_test.cpp), reciprocity where the
// model is reciprocal (and where it is not, the factor Cycles' layering puts
// in), chi-square tests of sampling against the density, and energy <= 1.
// Every Monte Carlo number has a fixed seed; bounds are 4 standard errors
// of its estimator plus what a table's resolution allows, stated per test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "bsdf_checks.h"
#include "scene/material.h"
#include "shading/ggx_albedo.h"
#include "shading/microfacet.h"
#include "shading/principled_v2.h"

using namespace lantern;
using namespace lantern::test;

namespace {

ShadingPoint point_for(const Material& m) { return ShadingPoint::of(m, Vec3(0, 0, 1), Vec3(0, 0, 1)); }
ShadingPoint point_for(const Material&& m) = delete;  // a point keeps a pointer to its material

Material v2(Vec3 base, float roughness) {
  Material m;
  m.kind = MaterialKind::PrincipledV2;
  m.base_color = base;
  m.roughness = roughness;
  return m;
}

Material white_metal(float roughness) {
  Material m = v2(Vec3(1.0f), roughness);
  m.metallic = 1;
  return m;
}

Material white_glass(float roughness, float ior = 1.5f) {
  Material m = v2(Vec3(1.0f), roughness);
  m.transmission = 1;
  m.ior = ior;
  return m;
}

// A coat (or sheen) over a white Lambert base with no specular layer of its
// own, so that what the base receives is exactly what the layer leaves.
Material coat_over_white(float coat_roughness) {
  Material m = v2(Vec3(1.0f), 0.5f);
  m.v2.specular_ior_level = 0;
  m.v2.coat_weight = 1;
  m.v2.coat_roughness = coat_roughness;
  return m;
}

Material sheen_over(Vec3 base, float sheen_roughness) {
  Material m = v2(base, 0.5f);
  m.v2.specular_ior_level = 0;
  m.v2.sheen_weight = 1;
  m.v2.sheen_roughness = sheen_roughness;
  return m;
}

// 4 standard errors: a fixed-seed estimate outside it is a real difference
// (or a 1-in-15000 draw, the same every run).
constexpr double kSigmas = 4;

// The single-scattering albedo of a GGX dielectric reflection (the coat),
// by sampling visible normals with the core's Ggx alone: the expected
// weight F(wo.h) G2 / G1(wo), independent of principled_v2.cpp.
Estimate coat_albedo(float roughness, float ior, Vec3 wo, int n, uint32_t seed) {
  Ggx g{std::max(1e-4f, roughness * roughness)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> U(0, 1);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    Vec3 h = g.sample_visible(wo, {U(rng), U(rng)});
    Vec3 wi = h * (2 * dot(wo, h)) - wo;
    double w = wi.z > 0 ? fresnel_dielectric(dot(wo, h), ior) * g.G2_correlated(wo, wi) / g.G1(wo) : 0;
    sum += w;
    sum2 += w * w;
  }
  double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

}  // namespace

// The metal lobe with Cycles' multiple-scattering compensation: a white
// (F0 = 1, edge tint white, F = 1) metal reflects 1 at any roughness and
// angle. Sampled (200000 samples, a million from roughness 0.8, and 4 se
// must be below 0.006 so the test can see a 1% loss), and by quadrature of bsdf_eval where the lobe is wide
// enough for it (roughness >= 0.3, theta <= 1.4), which has no noise: what
// is left is the 32 x 32 table's interpolation, measured below 0.1%.
TEST(PrincipledV2Furnace, WhiteMetalReflectsOneAtAnyRoughness) {
  std::mt19937 rng(5);
  for (float r : {0.0f, 0.05f, 0.2f, 0.5f, 0.8f, 1.0f}) {
    const Material m = white_metal(r);
    const ShadingPoint sp = point_for(m);
    for (float theta : {0.0f, 0.5f, 1.0f, 1.3f, 1.5f}) {
      Vec3 wo = direction(theta, 0.3f);
      Estimate e = albedo_by_sampling(sp, wo, rng, r >= 0.8f ? 1000000 : 200000);  // 1 / E(wo) weights: noisier when rough
      std::printf("white metal roughness %.2f theta %.2f: %.4f +- %.4f sampled\n", r, theta, e.mean, e.se);
      EXPECT_LT(kSigmas * e.se, 0.006);
      EXPECT_NEAR(e.mean, 1.0, 0.01) << "roughness " << r << " theta " << theta;
      if (r >= 0.3f && theta <= 1.4f) {
        double q = albedo_by_quadrature(sp, wo);
        std::printf("white metal roughness %.2f theta %.2f: %.4f by quadrature\n", r, theta, q);
        EXPECT_NEAR(q, 1.0, 0.005) << "roughness " << r << " theta " << theta;
      }
    }
  }
}

// The same compensation on a coloured metal is Kulla and Conty's: the
// single-scattering albedo plus Fms (1 - E), Fms from the F82-tint
// Fresnel's average. A gold-like F0 must lie between its single-scattering
// value and that value plus the white metal's compensation, and grow with it.
TEST(PrincipledV2Furnace, ColouredMetalGainsLessThanWhite) {
  for (float r : {0.5f, 1.0f}) {
    Material gold = v2(Vec3(1.0f, 0.78f, 0.34f), r);
    gold.metallic = 1;
    Vec3 wo = direction(0.6f, 0);
    const Material white_m = white_metal(r);
    double white = albedo_by_quadrature(point_for(white_m), wo);
    ShadingPoint sp = point_for(gold);
    // Blue channel: F0 = 0.34.
    const int nt = 600, np = 120;
    double blue = 0;
    for (int i = 0; i < nt; ++i)
      for (int j = 0; j < np; ++j) {
        double th = (i + 0.5) * kPi / nt, ph = (j + 0.5) * 2 * kPi / np;
        blue += bsdf_eval(sp, wo, direction(float(th), float(ph))).z * std::sin(th);
      }
    blue *= (kPi / nt) * (2 * kPi / np);
    const float E = ggx_albedo::E(r, wo.z);
    std::printf("roughness %.1f: white %.4f, blue channel (F0 0.34) %.4f, E %.4f\n", r, white, blue, E);
    EXPECT_NEAR(white, 1.0, 0.005);
    EXPECT_LT(blue, 1.0);
    EXPECT_GT(blue, 0.34 * E);  // more than its single scattering at F0 (F >= F0 everywhere)
  }
}

// Glass (transmission 1): reflection and refraction with Fresnel at each
// microfacet and Cycles' glass compensation (16^3 tables, one per side).
// At IOR 1 light passes straight on, singular, and the furnace is exactly 1.
// At IOR 1.5 the tables' resolution (16 mu nodes across the critical angle
// inside) allows 1.5%; measured: within 0.3% outside, 1.3% inside at roughness 1.
TEST(PrincipledV2Furnace, WhiteGlassKeepsAllTheLight) {
  std::mt19937 rng(7);
  for (float theta : {0.0f, 0.7f, 1.3f})
    for (float side : {1.0f, -1.0f}) {
      Vec3 wo = direction(theta, 0.3f) * Vec3(1, 1, side);
      const Material m = white_glass(0.5f, 1.0f);
      Estimate e = albedo_by_sampling(point_for(m), wo, rng, 20000);
      EXPECT_NEAR(e.mean, 1.0, 1e-6) << "IOR 1, theta " << theta;
      EXPECT_LT(e.se, 1e-6);
    }
  for (float r : {0.0f, 0.2f, 0.5f, 0.8f, 1.0f})
    for (float theta : {0.0f, 0.5f, 1.0f, 1.3f, 1.5f})
      for (float side : {1.0f, -1.0f}) {
        const Material m = white_glass(r);
        const ShadingPoint sp = point_for(m);
        Vec3 wo = direction(theta, 0.3f) * Vec3(1, 1, side);
        Estimate e = albedo_by_sampling(sp, wo, rng);
        std::printf("white glass roughness %.1f theta %.1f side %+.0f: %.4f +- %.4f\n", r, theta, side, e.mean, e.se);
        EXPECT_NEAR(e.mean, 1.0, kSigmas * e.se + 0.015) << "roughness " << r << " theta " << theta << " side " << side;
      }
}

// The specular layer over a white diffuse base: the base gets 1 - the
// layer's estimated albedo (Cycles' closure_layering_weight with its
// generalized-Schlick albedo table), the layer its compensated lobe. With
// Cycles' Fss for Fms the two add up to 1 within 0.5% (measured 0.2%).
TEST(PrincipledV2Furnace, SpecularLayerOverWhiteDiffuseIsOne) {
  std::mt19937 rng(9);
  for (float r : {0.0f, 0.2f, 0.5f, 1.0f})
    for (float ior : {1.5f, 2.5f})
      for (float theta : {0.0f, 0.8f, 1.3f, 1.5f}) {
        Material m = v2(Vec3(1.0f), r);
        m.ior = ior;
        Estimate e = albedo_by_sampling(point_for(m), direction(theta, 0.3f), rng);
        std::printf("specular over white, roughness %.1f IOR %.1f theta %.1f: %.4f +- %.4f\n", r, ior, theta, e.mean, e.se);
        EXPECT_NEAR(e.mean, 1.0, kSigmas * e.se + 0.005) << "roughness " << r << " IOR " << ior << " theta " << theta;
      }
}

// The coat over a white base: Cycles gives the coat no energy compensation
// and estimates its albedo by the smooth surface's F(n.wo), so a rough coat
// loses what its microfacets mask (at grazing angles, half the light at
// roughness 0.5). The furnace is therefore coat albedo + (1 - F(n.wo)),
// with the coat's albedo by an independent estimate (coat_albedo above);
// a smooth coat (a delta lobe) is exactly 1. Nor is it quite <= 1: tilted
// microfacets see a larger F than the F(n.wo) the base loses, 0.03% more
// than 1 at roughness 0.2, theta 0.8 (measured).
TEST(PrincipledV2Furnace, CoatOverWhiteIsItsAlbedoPlusWhatItLeaves) {
  std::mt19937 rng(11);
  uint32_t seed = 100;
  for (float r : {0.0f, 0.2f, 0.5f})
    for (float theta : {0.0f, 0.8f, 1.3f, 1.5f}) {
      Material m = coat_over_white(r);
      Vec3 wo = direction(theta, 0.3f);
      Estimate e = albedo_by_sampling(point_for(m), wo, rng);
      Estimate coat = r < kDeltaRoughness ? Estimate{fresnel_dielectric(wo.z, 1.5f), 0} : coat_albedo(r, 1.5f, wo, 200000, seed++);
      double expected = coat.mean + (1 - fresnel_dielectric(wo.z, 1.5f));
      std::printf("coat roughness %.1f theta %.1f: %.4f +- %.4f, expected %.4f +- %.4f\n", r, theta, e.mean, e.se, expected, coat.se);
      EXPECT_NEAR(e.mean, expected, kSigmas * std::hypot(e.se, coat.se) + 1e-4) << "roughness " << r << " theta " << theta;
      EXPECT_LE(e.mean, 1.001 + kSigmas * e.se);
    }
}

// Coat tint is Beer's law along the refracted view through a unit-thick
// coat, mixed in by coat_weight: the base receives
// (1 - w F(n.wo)) mix(1, tint^(1 / cos_t), w). A smooth coat leaves only
// the base to bsdf_eval, so this is exact.
TEST(PrincipledV2Coat, TintAbsorbsAlongTheRefractedView) {
  for (float weight : {1.0f, 0.5f})
    for (float theta : {0.0f, 0.7f, 1.3f}) {
      Material m = coat_over_white(0);
      m.v2.coat_weight = weight;
      m.v2.coat_tint = Vec3(0.2f, 0.5f, 1.0f);
      m.v2.coat_ior = 1.6f;
      Vec3 wo = direction(theta, 0), wi = direction(0.4f, 2.0f);
      Vec3 f = bsdf_eval(point_for(m), wo, wi);
      float F = fresnel_dielectric(wo.z, 1.6f), cos_t = std::sqrt(1 - (1 - wo.z * wo.z) / (1.6f * 1.6f));
      for (int c = 0; c < 3; ++c) {
        float tint = m.v2.coat_tint[c];
        float expected = (1 - weight * F) * (1 + (std::pow(tint, 1 / cos_t) - 1) * weight) * wi.z / kPi;
        EXPECT_NEAR(f[c], expected, 1e-5f * (1 + expected)) << "weight " << weight << " theta " << theta << " channel " << c;
      }
    }
}

// Sheen: the LTC is a distribution on the upper hemisphere (M keeps z >= 0
// for a > 0), so the lobe's albedo is the fit's albedo exactly, and over a
// white base, which receives 1 - that, the furnace is exactly 1.
TEST(PrincipledV2Furnace, SheenOverWhiteIsOne) {
  std::mt19937 rng(13);
  for (float r : {0.1f, 0.3f, 0.5f, 1.0f})
    for (float theta : {0.0f, 0.7f, 1.2f, 1.5f}) {
      Vec3 wo = direction(theta, 0.3f);
      const Material over_white = sheen_over(Vec3(1.0f), r), alone = sheen_over(Vec3(0.0f), r);
      Estimate e = albedo_by_sampling(point_for(over_white), wo, rng, 50000);
      Estimate lobe = albedo_by_sampling(point_for(alone), wo, rng, 50000);
      double q = albedo_by_quadrature(point_for(alone), wo);
      const float R = sheen_ltc(wo.z, r).albedo;
      std::printf("sheen roughness %.1f theta %.1f: over white %.5f +- %.5f; alone %.4f sampled, %.4f by quadrature, fit %.4f\n", r,
                  theta, e.mean, e.se, lobe.mean, q, R);
      EXPECT_NEAR(e.mean, 1.0, kSigmas * e.se + 1e-4) << "roughness " << r << " theta " << theta;
      EXPECT_NEAR(lobe.mean, R, kSigmas * lobe.se + 1e-4);
      EXPECT_NEAR(q, R, 0.002 + 0.01 * R);  // the quadrature resolves the lobe to 1%
    }
  // The fit's own shape (Zeltner et al. 2022, fig. 4): sheen is strongest at
  // grazing angles and grows with roughness at normal incidence.
  EXPECT_GT(sheen_ltc(0.1f, 0.5f).albedo, sheen_ltc(0.9f, 0.5f).albedo);
  EXPECT_GT(sheen_ltc(1.0f, 1.0f).albedo, sheen_ltc(1.0f, 0.5f).albedo);
  EXPECT_EQ(sheen_ltc(1.0f, 0.5f).b, 0.0f);  // at normal incidence the lobe leans nowhere
}

// Reciprocity. Cycles' Principled v2 as a whole is not reciprocal: the
// compensation 1 + Fms (1 - E(wo)) / E(wo) and every layer's attenuation
// 1 - albedo(wo) are taken at the view direction only, and the sheen LTC is
// fitted per view. What is reciprocal is checked: the coat lobe alone, and
// a white metal once its view-side scale 1 / E(wo) is divided out; the
// layering's non-reciprocity is exactly (1 - a(wo)) / (1 - a(wi)).
TEST(PrincipledV2, ReciprocalWhereCyclesIsAndOnlyByItsLayeringWhereNot) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<float> U(0, 1);
  Material coat = coat_over_white(0.3f);
  coat.base_color = Vec3(0.0f);  // the coat lobe alone
  const Material metal = white_metal(0.4f);
  const ShadingPoint coat_sp = point_for(coat), metal_sp = point_for(metal);
  Material layered = v2(Vec3(0.8f), 0.0f);  // a smooth specular layer: bsdf_eval is the base alone
  const ShadingPoint layered_sp = point_for(layered);
  int compared = 0;
  for (int i = 0; i < 3000; ++i) {
    Vec3 wo = direction(std::acos(0.05f + 0.95f * U(rng)), 2 * kPi * U(rng));
    Vec3 wi = direction(std::acos(0.05f + 0.95f * U(rng)), 2 * kPi * U(rng));
    Vec3 a = bsdf_eval(coat_sp, wo, wi) / wi.z, b = bsdf_eval(coat_sp, wi, wo) / wo.z;
    ASSERT_NEAR(a.x, b.x, 1e-4f * std::max(1.0f, b.x)) << i;
    a = bsdf_eval(metal_sp, wo, wi) * (ggx_albedo::E(0.4f, wo.z) / wi.z);
    b = bsdf_eval(metal_sp, wi, wo) * (ggx_albedo::E(0.4f, wi.z) / wo.z);
    ASSERT_NEAR(a.x, b.x, 1e-4f * std::max(1.0f, b.x)) << i;
    // The base under a specular layer of estimated albedo a(w) = mix(F0, 1, s(w)).
    auto left = [](Vec3 w) {
      float f0 = 0.04f;
      return 1 - (f0 + (1 - f0) * ggx_albedo::schlick_ior_s(0.0f, w.z, 1.5f));
    };
    a = bsdf_eval(layered_sp, wo, wi) / wi.z;
    b = bsdf_eval(layered_sp, wi, wo) / wo.z;
    ASSERT_NEAR(a.x / b.x, left(wo) / left(wi), 1e-4f) << i;
    ++compared;
  }
  EXPECT_EQ(compared, 3000);
}

namespace {

struct V2Case {
  const char* name;
  Material m;
};

std::vector<V2Case> v2_cases() {
  std::vector<V2Case> c;
  Material m = v2(Vec3(0.8f, 0.5f, 0.3f), 0.3f);
  c.push_back({"specular over diffuse", m});
  m.roughness = 0.7f;
  m.v2.specular_tint = Vec3(1.0f, 0.6f, 0.4f);
  c.push_back({"tinted specular over diffuse", m});
  m = v2(Vec3(0.9f, 0.6f, 0.3f), 0.25f);
  m.metallic = 1;
  m.v2.specular_tint = Vec3(0.7f, 0.9f, 1.0f);
  c.push_back({"F82-tint metal", m});
  m = white_glass(0.35f);
  m.base_color = Vec3(0.8f, 0.9f, 1.0f);
  c.push_back({"glass", m});
  m = coat_over_white(0.2f);
  m.base_color = Vec3(0.5f, 0.3f, 0.2f);
  c.push_back({"coat over diffuse", m});
  m = sheen_over(Vec3(0.3f, 0.2f, 0.6f), 0.5f);
  c.push_back({"sheen over diffuse", m});
  m = sheen_over(Vec3(0.0f), 0.3f);
  c.push_back({"sheen alone", m});
  m = v2(Vec3(0.7f, 0.4f, 0.2f), 0.4f);
  m.metallic = 0.3f;
  m.transmission = 0.3f;
  m.v2.coat_weight = 0.6f;
  m.v2.coat_roughness = 0.15f;
  m.v2.coat_tint = Vec3(0.9f, 0.8f, 0.7f);
  m.v2.sheen_weight = 0.5f;
  m.v2.sheen_roughness = 0.6f;
  m.v2.subsurface_weight = 0.5f;
  c.push_back({"every lobe", m});
  return c;
}

}  // namespace

// bsdf_sample draws directions with the density bsdf_pdf reports, and its
// weights are bsdf_eval / bsdf_pdf (the microfacet tests' chi-square).
TEST(PrincipledV2, SamplingMatchesEvaluationChiSquare) {
  const std::vector<V2Case> cases = v2_cases();
  const float angles[] = {0.3f, 1.2f};
  int tests = 0;
  for (const V2Case& c : cases) tests += c.m.transmission > 0 ? 4 : 2;
  const double alpha = 0.01 / tests;
  uint32_t seed = 1000;
  for (const V2Case& c : cases) {
    ShadingPoint sp = point_for(c.m);
    for (float theta : angles)
      for (float side : {1.0f, -1.0f}) {
        if (side < 0 && c.m.transmission == 0) continue;
        ChiSquare t(sp, direction(theta, 0.3f) * Vec3(1, 1, side), 300000, seed++);
        EXPECT_GT(t.p_value, alpha) << c.name << " theta " << theta << " side " << side;
        EXPECT_LT(t.max_weight_error, 1e-3) << c.name << ": weight != eval / pdf";
      }
  }
}

// Energy <= 1 for colours, tints and weights in [0, 1], drawn at random
// (fixed seed), at random angles, both sides: the directional albedo by
// sampling stays below 1 + 4 se + 1.5% (what the furnaces above allow the
// tables), and every value is finite and non-negative.
TEST(PrincipledV2, NoMoreEnergyOutThanIn) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> U(0, 1);
  auto colour = [&] { return Vec3(U(rng), U(rng), U(rng)); };
  double worst = 0;
  for (int i = 0; i < 40; ++i) {
    Material m = v2(i % 4 == 0 ? Vec3(1.0f) : colour(), U(rng));
    m.metallic = i % 3 == 0 ? 0 : U(rng);
    m.transmission = i % 2 == 0 ? 0 : U(rng);
    m.ior = 1 + 1.5f * U(rng);
    m.v2.specular_ior_level = U(rng);
    m.v2.specular_tint = i % 4 == 0 ? Vec3(1.0f) : colour();
    m.v2.coat_weight = i % 5 == 0 ? 0 : U(rng);
    m.v2.coat_roughness = U(rng);
    m.v2.coat_ior = 1 + U(rng);
    m.v2.coat_tint = colour();
    m.v2.sheen_weight = i % 3 == 1 ? 0 : U(rng);
    m.v2.sheen_roughness = U(rng);
    m.v2.sheen_tint = colour();
    m.v2.subsurface_weight = U(rng);
    ShadingPoint sp = point_for(m);
    for (int k = 0; k < 3; ++k) {
      float side = m.transmission > 0 && k == 2 ? -1.0f : 1.0f;
      Vec3 wo = direction(std::acos(0.02f + 0.98f * U(rng)), 2 * kPi * U(rng)) * Vec3(1, 1, side);
      for (int c = 0; c < 3; ++c) {
        std::mt19937 r2(uint32_t(1000 * i + 10 * k + c));
        std::uniform_real_distribution<float> V(0, 1);
        double sum = 0, sum2 = 0;
        const int n = 40000;
        for (int s = 0; s < n; ++s) {
          BsdfSample bs;
          double w = bsdf_sample(sp, wo, {V(r2), V(r2)}, V(r2), bs) ? bs.weight[c] : 0;
          ASSERT_TRUE(std::isfinite(w) && w >= 0) << i;
          sum += w;
          sum2 += w * w;
        }
        double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
        worst = std::max(worst, mean - kSigmas * se);
        EXPECT_LE(mean, 1.015 + kSigmas * se) << "material " << i << " view " << k << " channel " << c;
      }
    }
  }
  std::printf("largest albedo less 4 se over 120 random views: %.4f\n", worst);
}

// Finite, non-negative values at grazing angles and just above the delta
// roughness, as the other kinds (microfacet_test.cpp).
TEST(PrincipledV2, FiniteAndNonNegativeAtGrazingAngles) {
  for (const V2Case& c : v2_cases()) {
    for (float r : {c.m.roughness, 1.00001f * kDeltaRoughness}) {
      Material m = c.m;
      m.roughness = r;
      ShadingPoint sp = point_for(m);
      for (float zo : {1e-7f, 1e-4f, 0.01f, -1e-6f, 0.7f})
        for (float zi : {1e-7f, 1e-4f, 0.5f, -1e-6f, -0.3f}) {
          Vec3 wo = normalize(Vec3(1, 0.2f, zo)), wi = normalize(Vec3(-0.7f, 0.1f, zi));
          float pdf;
          Vec3 f = bsdf_eval(sp, wo, wi, pdf);
          ASSERT_TRUE(is_finite(f) && std::isfinite(pdf)) << c.name;
          ASSERT_GE(min_component(f), 0.0f) << c.name;
          ASSERT_GE(pdf, 0.0f) << c.name;
          for (float uc : {0.05f, 0.3f, 0.6f, 0.95f}) {
            BsdfSample s;
            if (bsdf_sample(sp, wo, {0.3f, 0.7f}, uc, s)) {
              ASSERT_TRUE(is_finite(s.weight) && is_finite(s.wi)) << c.name;
              ASSERT_GE(min_component(s.weight), 0.0f) << c.name;
            }
          }
        }
    }
  }
}

// The final gather's reflectance (one sample's weight, reflection only) is
// the directional albedo of the reflecting lobes, for v2 as for v1.
TEST(PrincipledV2, SampledReflectanceIsTheDirectionalAlbedo) {
  for (const V2Case& c : v2_cases()) {
    if (c.m.transmission > 0) continue;
    ShadingPoint sp = point_for(c.m);
    Vec3 wo = direction(0.8f, 0.3f);
    double quad = 0;
    const int nt = 400, np = 200;
    for (int i = 0; i < nt; ++i)
      for (int j = 0; j < np; ++j) {
        float cz = (i + 0.5f) / nt, phi = 2 * kPi * (j + 0.5f) / np;
        quad += luminance(bsdf_eval(sp, wo, direction(std::acos(cz), phi))) * (2 * kPi / (double(nt) * np));
      }
    std::mt19937 rng(29);
    std::uniform_real_distribution<float> U(0, 0.99999994f);
    double sum = 0, sum2 = 0;
    const int n = 100000;
    for (int k = 0; k < n; ++k) {
      double r = luminance(reflectance_sample(sp, wo, {U(rng), U(rng)}, U(rng)));
      sum += r;
      sum2 += r * r;
    }
    double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    EXPECT_NEAR(mean, quad, kSigmas * se + 0.005 * quad) << c.name;
  }
}

// Which points are delta, hold photons, and how glossy light selection sees them.
TEST(PrincipledV2, DeltaPhotonsAndGlossinessFollowTheLobes) {
  const float threshold = 0.5f;
  Material diffuse = v2(Vec3(0.8f), 0.0f);  // smooth specular layer over diffuse
  EXPECT_FALSE(diffuse.is_delta());
  EXPECT_TRUE(diffuse.holds_photons(threshold));
  Material coated = diffuse;
  coated.v2.coat_weight = 1;
  coated.v2.coat_roughness = 0;
  EXPECT_TRUE(coated.holds_photons(threshold));  // a smooth coat over diffuse still holds them
  Material mirror = white_metal(0.0f);
  EXPECT_TRUE(mirror.is_delta());
  EXPECT_FALSE(mirror.holds_photons(threshold));
  Material coated_mirror = mirror;
  coated_mirror.v2.coat_weight = 1;
  coated_mirror.v2.coat_roughness = 0;
  EXPECT_TRUE(coated_mirror.is_delta());
  coated_mirror.v2.coat_roughness = 0.6f;
  EXPECT_FALSE(coated_mirror.is_delta());
  EXPECT_TRUE(coated_mirror.holds_photons(threshold));  // a rough coat is a broad lobe
  Material sheened_mirror = mirror;
  sheened_mirror.v2.sheen_weight = 0.5f;
  EXPECT_FALSE(sheened_mirror.is_delta());
  EXPECT_TRUE(sheened_mirror.holds_photons(threshold));
  Material glass = white_glass(0.0f);
  EXPECT_TRUE(glass.is_delta());
  EXPECT_FALSE(glass.holds_photons(threshold));
  EXPECT_FALSE(white_glass(0.8f).holds_photons(threshold));  // transmissive: never
  EXPECT_TRUE(white_metal(0.7f).holds_photons(threshold));
  EXPECT_FALSE(white_metal(0.3f).holds_photons(threshold));
  // Textured metallic can bring a diffuse lobe in: not delta.
  Material textured = mirror;
  textured.metallic_roughness_texture.texture = 0;
  EXPECT_FALSE(textured.is_delta());
  // Glossiness: 0 for a sheen-only Lambert, near 1 for a mirror, between for a coated diffuse.
  Vec3 wo = direction(0.5f, 0);
  const Material sheen = sheen_over(Vec3(0.5f), 0.5f);
  EXPECT_EQ(glossiness(point_for(sheen), wo), 0.0f);
  EXPECT_NEAR(glossiness(point_for(mirror), wo), 1.0f, 1e-5f);
  float g = glossiness(point_for(coated), wo);
  EXPECT_GT(g, 0.0f);
  EXPECT_LT(g, 0.5f);
}
