// The GGX albedo tables Principled v2 reads (shading/ggx_albedo.h), made at
// build time by ggx_albedo_gen.cpp, against an independent Monte Carlo with
// the renderer's own float GGX (shading/microfacet.h).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shading/bsdf.h"
#include "shading/ggx_albedo.h"
#include "shading/microfacet.h"

using namespace lantern;

namespace {
constexpr double kSigmas = 4;  // a fixed-seed estimate outside 4 standard errors is a real difference
}  // namespace

// The generated tables (ggx_albedo_gen.cpp, double precision, its own GGX)
// against the renderer's float GGX, at table nodes (no interpolation):
// E by the expected visible-normal weight G2 / G1, glass E with Fresnel at
// each microfacet from both sides. 20000 samples each: se <= 0.0035.
TEST(GgxAlbedoTables, AgreeWithAnIndependentMonteCarlo) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> U(0, 1);
  int checked = 0;
  for (int xi : {4, 10, 20, 31})
    for (int yi : {3, 8, 16, 31}) {
      const float r = xi / 31.0f, mu = yi / 31.0f;
      const Ggx g{r * r};
      const Vec3 wo(std::sqrt(1 - mu * mu), 0, mu);
      double sum = 0, sum2 = 0;
      const int n = 20000;
      for (int i = 0; i < n; ++i) {
        Vec3 h = g.sample_visible(wo, {U(rng), U(rng)});
        Vec3 wi = h * (2 * dot(wo, h)) - wo;
        double w = wi.z > 0 ? g.G2_correlated(wo, wi) / g.G1(wo) : 0;
        sum += w;
        sum2 += w * w;
      }
      double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
      EXPECT_NEAR(ggx_albedo::E(r, mu), mean, kSigmas * se + 1e-3) << "roughness " << r << " mu " << mu;
      ++checked;
    }
  // Glass at z = 6/15 (IOR 1.39) and its inverse, roughness 10/15 and 15/15.
  const float z = 6 / 15.0f, f0 = z * z * z * z, ior = (1 + std::sqrt(f0)) / (1 - std::sqrt(f0));
  for (float eta : {ior, 1 / ior})
    for (int xi : {10, 15})
      for (int yi : {4, 10, 15}) {
        const float r = xi / 15.0f, mu = yi / 15.0f;
        const Ggx g{r * r};
        const Vec3 wo(std::sqrt(1 - mu * mu), 0, mu);
        double sum = 0, sum2 = 0;
        const int n = 20000;
        for (int i = 0; i < n; ++i) {
          Vec3 h = g.sample_visible(wo, {U(rng), U(rng)});
          float c = dot(wo, h), F = fresnel_dielectric(c, eta);
          Vec3 wr = h * (2 * c) - wo;
          double w = wr.z > 0 ? F * g.G2_correlated(wo, wr) / g.G1(wo) : 0;
          float s2 = (1 - c * c) / (eta * eta);
          if (s2 < 1) {
            Vec3 wt = normalize(-wo / eta + h * (c / eta - std::sqrt(1 - s2)));
            if (wt.z < 0) w += (1 - F) * g.G2_correlated(wo, wt) / g.G1(wo);
          }
          sum += w;
          sum2 += w * w;
        }
        double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
        EXPECT_NEAR(ggx_albedo::glass_E(r, mu, eta), mean, kSigmas * se + 1e-3) << "eta " << eta << " roughness " << r << " mu " << mu;
        ++checked;
      }
  EXPECT_EQ(checked, 28);
  // Averages over mu lie within the range of E, and a smooth surface loses nothing.
  for (int xi = 0; xi < 32; ++xi) {
    const float r = xi / 31.0f;
    EXPECT_GT(ggx_albedo::E_avg(r), 0.3f);
    EXPECT_LE(ggx_albedo::E_avg(r), 1.0f);
  }
  EXPECT_NEAR(ggx_albedo::E(0, 0.5f), 1, 1e-6);
  EXPECT_NEAR(ggx_albedo::glass_E(0.5f, 0.5f, 1.0f), 1, 1e-6);  // IOR 1: a straight, singular pass
}
