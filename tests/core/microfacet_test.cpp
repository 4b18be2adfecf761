// The microfacet BSDFs (issue 7): sampling matches evaluation (chi-square
// tests as Mitsuba and pbrt run them), reciprocity, finite values at grazing
// angles, and furnace tests whose expected energy loss is computed by an
// independent quadrature of the analytic BSDF.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "shading/bsdf.h"
#include "shading/microfacet.h"
#include "bsdf_checks.h"

using namespace lantern;
using namespace lantern::test;

namespace {

ShadingPoint point_for(const Material& m) { return ShadingPoint::of(m, Vec3(0, 0, 1), Vec3(0, 0, 1)); }

Material make(MaterialKind kind, float roughness, Vec3 color = Vec3(0.8f)) {
  Material m;
  m.kind = kind;
  m.roughness = roughness;
  m.base_color = color;
  return m;
}

Material principled(float roughness, float metallic, float specular, float transmission = 0) {
  Material m = make(MaterialKind::Principled, roughness, Vec3(0.8f, 0.5f, 0.3f));
  m.metallic = metallic;
  m.specular = specular;
  m.transmission = transmission;
  return m;
}

struct Case {
  const char* name;
  Material m;
};

std::vector<Case> chi2_cases() {
  std::vector<Case> c;
  for (float r : {0.2f, 0.5f, 0.8f}) c.push_back({"glossy", make(MaterialKind::Glossy, r)});
  for (float r : {0.2f, 0.5f, 0.8f}) c.push_back({"principled specular 0.5", principled(r, 0, 0.5f)});
  for (float r : {0.1f, 0.4f}) c.push_back({"principled metallic", principled(r, 1, 0.5f)});
  for (float r : {0.1f, 0.3f, 0.6f}) c.push_back({"rough glass", make(MaterialKind::Glass, r, Vec3(1.0f))});
  c.push_back({"principled transmission", principled(0.3f, 0, 0.5f, 1)});
  return c;
}

}  // namespace

TEST(Microfacet, GgxIsNormalisedAndVisibleNormalsIntegrateToOne) {
  // integral D(h) h.z dh = 1, and integral of the visible-normal density = 1 (Heitz 2014, eq. 2 and 17).
  for (float alpha : {0.05f, 0.3f, 1.0f}) {
    Ggx g{alpha};
    Vec3 wo = normalize(Vec3(0.6f, 0.1f, 0.5f));
    double proj = 0, vis = 0;
    const int nt = 2000, np = 64;
    for (int i = 0; i < nt; ++i)
      for (int j = 0; j < np; ++j) {
        // theta_h on a grid dense near the pole, where D peaks for small alpha
        double u = (i + 0.5) / nt, th = 0.5 * kPi * u * u, dth = 0.5 * kPi * 2 * u / nt;
        double ph = (j + 0.5) * 2 * kPi / np;
        Vec3 h = direction(float(th), float(ph));
        double dw = std::sin(th) * dth * 2 * kPi / np;
        proj += g.D(h) * h.z * dw;
        vis += g.pdf_visible(wo, h) * dw;
      }
    EXPECT_NEAR(proj, 1.0, 2e-3) << "alpha " << alpha;
    EXPECT_NEAR(vis, 1.0, 2e-3) << "alpha " << alpha;
  }
}

TEST(Microfacet, SamplingMatchesEvaluationChiSquare) {
  std::vector<Case> cases = chi2_cases();
  const float angles[] = {0.2f, 0.8f, 1.35f};
  const int tests = int(cases.size()) * 3 * 2;
  const double alpha = 0.01 / tests;  // Sidak-style correction: the whole suite fails by chance 1% of the time
  uint32_t seed = 1;
  for (const Case& c : cases) {
    ShadingPoint sp = point_for(c.m);
    for (float theta : angles)
      for (float side : {1.0f, -1.0f}) {
        if (side < 0 && c.m.kind != MaterialKind::Glass && c.m.transmission == 0) continue;  // two-sided reflection: same
        Vec3 wo = direction(theta, 0.3f) * Vec3(1, 1, side);
        ChiSquare t(sp, wo, 400000, seed++);
        EXPECT_GT(t.p_value, alpha) << c.name << " roughness " << c.m.roughness << " theta " << theta << " side " << side;
        EXPECT_LT(t.max_weight_error, 1e-3) << c.name << ": weight != eval / pdf";
      }
  }
}

TEST(Microfacet, Reciprocity) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> U(0, 1);
  for (const Case& c : chi2_cases()) {
    ShadingPoint sp = point_for(c.m);
    for (int i = 0; i < 2000; ++i) {
      Vec3 wo = direction(std::acos(U(rng) * 2 - 1), 2 * kPi * U(rng));
      Vec3 wi = direction(std::acos(U(rng) * 2 - 1), 2 * kPi * U(rng));
      if (std::abs(wo.z) < 0.02f || std::abs(wi.z) < 0.02f) continue;
      // f(wo, wi) = f(wi, wo). Dielectrics are left out: Cycles' Fresnel
      // split, which Lantern matches, weighs them by F(n.wo), which is not
      // reciprocal (RoughDielectric in bsdf.cpp).
      if (c.m.kind == MaterialKind::Glass || c.m.transmission > 0) continue;
      Vec3 a = bsdf_eval(sp, wo, wi) / std::abs(wi.z);
      Vec3 b = bsdf_eval(sp, wi, wo) / std::abs(wo.z);
      ASSERT_NEAR(a.x, b.x, 1e-3f * std::max(1.0f, std::abs(b.x))) << c.name << " " << c.m.roughness;
    }
  }
}

TEST(Microfacet, FiniteAndNonNegativeAtGrazingAngles) {
  for (const Case& c : chi2_cases()) {
    ShadingPoint sp = point_for(c.m);
    for (float zo : {1e-7f, 1e-4f, 0.01f, -1e-6f})
      for (float zi : {1e-7f, 1e-4f, 0.5f, -1e-6f, -0.3f}) {
        Vec3 wo = normalize(Vec3(1, 0.2f, zo)), wi = normalize(Vec3(-0.7f, 0.1f, zi));
        Vec3 f = bsdf_eval(sp, wo, wi);
        float pdf = bsdf_pdf(sp, wo, wi);
        ASSERT_TRUE(std::isfinite(f.x) && std::isfinite(f.y) && std::isfinite(f.z) && std::isfinite(pdf)) << c.name;
        ASSERT_GE(min_component(f), 0.0f) << c.name;
        ASSERT_GE(pdf, 0.0f) << c.name;
        BsdfSample s;
        if (bsdf_sample(sp, wo, {0.3f, 0.7f}, 0.5f, s)) {
          ASSERT_TRUE(std::isfinite(s.weight.x) && std::isfinite(s.wi.x)) << c.name;
          ASSERT_GE(min_component(s.weight), 0.0f) << c.name;
        }
      }
  }
}

// Roughness just above kDeltaRoughness (alpha ~ 1e-4, as a roughness texture
// gives TransmissionTest.glb) is a lobe, not a delta: D must stay finite
// where cos^2 (alpha^2 - 1) + 1 cancels to 0 in float, and so must every
// sample's weight and density (they were NaN and infinite).
TEST(Microfacet, NearlySmoothLobesStayFinite) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> U(0, 1);
  for (float r : {1.00001f * kDeltaRoughness, 0.0105f, 0.012f}) {
    EXPECT_TRUE(std::isfinite(Ggx{r * r}.D(Vec3(0, 0, 1)))) << r;
    for (MaterialKind kind : {MaterialKind::Glossy, MaterialKind::Glass, MaterialKind::Principled}) {
      Material m = make(kind, r, Vec3(1.0f));
      if (kind == MaterialKind::Principled) m.transmission = 0.5f;
      ShadingPoint sp = point_for(m);
      for (int i = 0; i < 20000; ++i) {
        Vec3 wo = direction(std::acos(U(rng) * 2 - 1), 2 * kPi * U(rng));
        BsdfSample s;
        if (!bsdf_sample(sp, wo, {U(rng), U(rng)}, U(rng), s)) continue;
        ASSERT_TRUE(is_finite(s.weight) && std::isfinite(s.pdf)) << int(kind) << " roughness " << r << " sample " << i;
        ASSERT_TRUE(is_finite(bsdf_eval(sp, wo, s.wi))) << int(kind) << " roughness " << r;
      }
    }
  }
}

// Furnace: F = 1 everywhere, so all a single-scattering microfacet model
// loses is light that would scatter more than once among the microfacets:
// reflections its masking-shadowing term G2 / G1 says are blocked, and
// microfacets that send light below the horizon. The expected loss is the
// quadrature's (about 1% at roughness 0.3, a fifth at 0.6, two thirds at 1);
// the Monte Carlo mean of the sampling weights must reproduce it within 4
// standard errors, and the loss must grow with roughness. An analytic bound
// checks the quadrature itself: at alpha = 1, D = 1/pi, and only microfacets
// within 45 degrees of the normal reflect normally incident light above the
// horizon, which caps the albedo at integral over them of D cos = 1/2.
TEST(Furnace, RoughConductorAndDielectricLoseOnlyTheirSingleScatteringShare) {
  std::mt19937 rng(11);
  double previous_loss = -1;
  for (float r : {0.3f, 0.6f, 1.0f}) {
    Material m = principled(r, 1, 0.5f);
    m.base_color = Vec3(1.0f);  // F0 = 1: a perfect conductor
    ShadingPoint sp = point_for(m);
    Vec3 wo = direction(0.5f, 0);
    double expected = albedo_by_quadrature(sp, wo);
    auto [mean, se] = albedo_by_sampling(sp, wo, rng);
    double loss = 1 - expected;
    std::printf("conductor roughness %.1f: albedo %.4f by quadrature, %.4f +- %.4f sampled (loss %.1f%%)\n", r,
                expected, mean, se, 100 * loss);
    EXPECT_NEAR(mean, expected, 4 * se + 2e-3);
    EXPECT_GT(loss, previous_loss);
    EXPECT_GE(loss, 0.0);
    EXPECT_LT(loss, r < 0.5f ? 0.03 : 0.7);
    previous_loss = loss;
    if (r == 1.0f) {
      EXPECT_LT(albedo_by_quadrature(sp, Vec3(0, 0, 1)), 0.5);
    }
  }
  // A rough dielectric (white glass): reflection + refraction, radiance
  // transport (no 1/eta^2 in Lantern's convention, see bsdf.h), from both sides. From inside, microfacets that
  // would refract beyond the critical angle lose their light (22% at
  // roughness 0.6), as in Cycles' single-scattering glass.
  for (float r : {0.1f, 0.3f, 0.6f})
    for (float side : {1.0f, -1.0f}) {
      Material m = make(MaterialKind::Glass, r, Vec3(1.0f));
      ShadingPoint sp = point_for(m);
      Vec3 wo = direction(0.4f, 0) * Vec3(1, 1, side);
      auto [mean, se] = albedo_by_sampling(sp, wo, rng);
      // The quadrature resolves lobes from roughness 0.3 up; at 0.1 almost nothing is lost.
      double expected = r >= 0.3f ? albedo_by_quadrature(sp, wo) : 1.0;
      std::printf("glass roughness %.1f side %+.0f: albedo %.4f by quadrature, %.4f +- %.4f sampled\n", r, side, expected,
                  mean, se);
      EXPECT_LE(mean, 1.0 + 4 * se);
      EXPECT_NEAR(mean, expected, r >= 0.3f ? 4 * se + 3e-3 : 0.01);
    }
}

// The final gather reads reflectance x E / pi at its far end. The reflectance
// is one BSDF sample's weight (reflection only): its mean over many samples
// must be the directional albedo, the hemisphere integral of f cos by
// quadrature of the evaluated BSDF (Principled defaults, a brushed metal, a
// rough glass's reflection). Lambert gives its base colour exactly.
TEST(Reflectance, SampledReflectanceIsTheDirectionalAlbedo) {
  const Material cases[] = {principled(0.5f, 0, 0.5f), principled(0.3f, 1, 0.5f), make(MaterialKind::Glossy, 0.4f),
                            principled(0.3f, 0, 0.5f, 1)};
  for (const Material& m : cases) {
    ShadingPoint sp = point_for(m);
    for (float theta_o : {0.2f, 0.9f, 1.35f}) {
      Vec3 wo = direction(theta_o, 0.3f);
      // Quadrature: midpoint rule in (cos theta, phi) over the upper hemisphere.
      const int nt = 400, np = 200;
      double quad = 0;
      for (int i = 0; i < nt; ++i)
        for (int j = 0; j < np; ++j) {
          float c = (i + 0.5f) / nt, phi = 2 * float(M_PI) * (j + 0.5f) / np;
          Vec3 wi = direction(std::acos(c), phi);
          quad += luminance(bsdf_eval(sp, wo, wi)) * (2 * M_PI / (double(nt) * np));  // f cos dw, cos dw = d(cos) dphi
        }
      std::mt19937 rng(7);
      std::uniform_real_distribution<float> U(0, 0.99999994f);
      const int n = 200000;
      double sum = 0, sum2 = 0;
      for (int k = 0; k < n; ++k) {
        double r = luminance(reflectance_sample(sp, wo, {U(rng), U(rng)}, U(rng)));
        sum += r;
        sum2 += r * r;
      }
      double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
      std::printf("kind %d theta %.2f: sampled %.4f +- %.4f, quadrature %.4f\n", int(m.kind), theta_o, mean, se, quad);
      EXPECT_NEAR(mean, quad, 4 * se + 0.004 * quad) << "kind " << int(m.kind) << " theta " << theta_o;
    }
  }
  Material lambert = make(MaterialKind::Diffuse, 1, Vec3(0.3f, 0.5f, 0.7f));
  Vec3 r = reflectance_sample(point_for(lambert), direction(0.7f, 0), {0.1f, 0.9f}, 0.5f);
  EXPECT_EQ(r.x, 0.3f);
  EXPECT_EQ(r.z, 0.7f);
}
