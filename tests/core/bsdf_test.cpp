#include <gtest/gtest.h>

#include <random>

#include "shading/bsdf.h"
#include "sample/warp.h"

using namespace lantern;

namespace {
ShadingPoint point_for(const Material& m) { return ShadingPoint::of(m, Vec3(0, 0, 1), Vec3(0, 0, 1)); }
}  // namespace

TEST(Fresnel, NormalIncidenceAndTotalInternalReflection) {
  float eta = 1.5f;
  float r0 = (eta - 1) * (eta - 1) / ((eta + 1) * (eta + 1));
  EXPECT_NEAR(fresnel_dielectric(1.0f, eta), r0, 1e-6);
  EXPECT_NEAR(fresnel_dielectric(-1.0f, eta), r0, 1e-6);  // from inside, same at normal incidence
  // Beyond the critical angle asin(1/1.5) = 41.8 deg inside the glass: all reflected.
  EXPECT_EQ(fresnel_dielectric(-std::cos(0.8f), eta), 1.0f);
  EXPECT_LT(fresnel_dielectric(-std::cos(0.7f), eta), 1.0f);
}

// Glass neither creates nor destroys energy: the expected radiance weight of
// a sample is the tint, whatever the incident angle (camera paths take no
// 1/eta^2 factor in Lantern's convention, see bsdf.h).
TEST(Glass, ExpectedWeightIsTheTint) {
  Material glass;
  glass.kind = MaterialKind::Glass;
  glass.base_color = Vec3(1.0f);
  glass.ior = 1.5f;
  ShadingPoint sp = point_for(glass);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> U(0, 1);
  for (float theta : {0.0f, 0.5f, 1.0f, 1.4f}) {
    for (float side : {1.0f, -1.0f}) {
      Vec3 wo(std::sin(theta), 0, side * std::cos(theta));
      double sum = 0;
      int reflected = 0;
      const int n = 20000;
      for (int i = 0; i < n; ++i) {
        BsdfSample s;
        ASSERT_TRUE(bsdf_sample(sp, wo, {U(rng), U(rng)}, U(rng), s));
        ASSERT_NEAR(length(s.wi), 1.0f, 1e-4);
        sum += s.weight.x;
        reflected += !s.transmitted;
      }
      EXPECT_NEAR(sum / n, 1.0, 1e-6) << "theta " << theta;
      double F = fresnel_dielectric(wo.z, 1.5f);
      // Binomial bound, 4 sigma
      EXPECT_NEAR(double(reflected) / n, F, 4 * std::sqrt(F * (1 - F) / n) + 1e-9) << "theta " << theta << " side " << side;
    }
  }
}

TEST(Glass, RefractionObeysSnell) {
  Material glass;
  glass.kind = MaterialKind::Glass;
  glass.base_color = Vec3(1.0f);
  ShadingPoint sp = point_for(glass);
  Vec3 wo = normalize(Vec3(0.5f, 0, 1));
  BsdfSample s;
  ASSERT_TRUE(bsdf_sample(sp, wo, {0.5f, 0.5f}, 0.999f, s));
  ASSERT_TRUE(s.transmitted);
  float sin_i = std::sqrt(1 - wo.z * wo.z), sin_t = std::sqrt(1 - s.wi.z * s.wi.z);
  EXPECT_NEAR(sin_i, 1.5f * sin_t, 1e-5);
  EXPECT_LT(s.wi.z, 0);
  EXPECT_NEAR(s.weight.x, 1, 1e-6);  // Cycles' convention: no 1/eta^2 (bsdf.h)
  ASSERT_TRUE(bsdf_sample(sp, s.wi, {0.5f, 0.5f}, 0.999f, s));  // from inside, back out: no eta^2 either
  ASSERT_TRUE(s.transmitted);
  EXPECT_NEAR(s.weight.x, 1, 1e-6);
}

TEST(Diffuse, SamplingMatchesEvaluation) {
  Material m;
  m.base_color = Vec3(0.5f);
  ShadingPoint sp = point_for(m);
  Vec3 wo = normalize(Vec3(0.3f, 0.2f, 1));
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> U(0, 1);
  for (int i = 0; i < 1000; ++i) {
    BsdfSample s;
    ASSERT_TRUE(bsdf_sample(sp, wo, {U(rng), U(rng)}, U(rng), s));
    Vec3 f = bsdf_eval(sp, wo, s.wi);
    float pdf = bsdf_pdf(sp, wo, s.wi);
    ASSERT_GT(pdf, 0);
    EXPECT_NEAR(f.x / pdf, s.weight.x, 1e-4);
    EXPECT_NEAR(pdf, s.pdf, 1e-4);
  }
  // no light through the surface
  EXPECT_EQ(bsdf_eval(sp, wo, Vec3(0, 0, -1)).x, 0.0f);
}

// A normal map tilts the diffuse lobe's normal; as in Cycles 3.4, light that
// grazes the smooth surface then reaches the bump only partly (bsdf.cpp,
// bump_shadowing): f is scaled by g + g^2 - g^3, g = cos(smooth, wi) /
// (cos(n, wi) cos(smooth, n)), and sampling stays consistent with it.
TEST(Diffuse, NormalMappedLobeTakesCyclesBumpShadowing) {
  Material m;
  m.base_color = Vec3(0.5f);
  const Vec3 up(0, 0, 1), tilted = normalize(Vec3(0.6f, 0, 0.8f));
  ShadingPoint mapped = ShadingPoint::of(m, up, up);
  mapped.ns = tilted;
  ShadingPoint plain = ShadingPoint::of(m, up, tilted);  // an interpolated normal: no term
  const Vec3 wo = up;  // its mirror direction about the tilted normal clears the surface: no bending
  const Vec3 grazing = normalize(Vec3(1, 0, 0.2f));
  float lambert = 0.5f / kPi * dot(tilted, grazing);
  float g = dot(up, grazing) / (dot(tilted, grazing) * dot(up, tilted));
  ASSERT_GT(g, 0.2f);
  ASSERT_LT(g, 0.5f);
  EXPECT_NEAR(bsdf_eval(mapped, wo, grazing).x, lambert * (g + g * g - g * g * g), 1e-6);
  EXPECT_NEAR(bsdf_eval(plain, wo, grazing).x, lambert, 1e-6);
  // Light along the bump's own normal is not shadowed (g = 1).
  EXPECT_NEAR(bsdf_eval(mapped, wo, tilted).x, 0.5f / kPi, 1e-6);
  // Light below the smooth surface reaches no bump (g < 0), though the tilted lobe faces it.
  EXPECT_EQ(bsdf_eval(mapped, wo, normalize(Vec3(1, 0, -0.1f))).x, 0.0f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> U(0, 1);
  Material principled;
  principled.kind = MaterialKind::Principled;
  principled.base_color = Vec3(0.5f);
  principled.roughness = 0.5f;
  ShadingPoint mapped_principled = ShadingPoint::of(principled, up, up);
  mapped_principled.ns = tilted;
  for (const ShadingPoint* sp : {&mapped, &mapped_principled}) {
    int accepted = 0;
    for (int i = 0; i < 2000; ++i) {
      BsdfSample s;
      if (!bsdf_sample(*sp, wo, {U(rng), U(rng)}, U(rng), s)) continue;
      ++accepted;
      float pdf;
      Vec3 f = bsdf_eval(*sp, wo, s.wi, pdf);
      ASSERT_GT(pdf, 0);
      EXPECT_NEAR(f.x / pdf, s.weight.x, 1e-4 * (1 + s.weight.x));
    }
    EXPECT_GT(accepted, 1500);
  }
}

TEST(Warp, ConcentricDiskStaysInDisk) {
  for (float a = 0; a <= 1; a += 0.125f)
    for (float b = 0; b <= 1; b += 0.125f) {
      Vec2 d = concentric_disk({a, b});
      EXPECT_LE(d.x * d.x + d.y * d.y, 1.0f + 1e-6f);
    }
}

// concentric_disk's own sin and cos agree with libm's (in double) to float
// rounding over the quarter turn it uses, and the map is Shirley and Chiu's:
// the same points as the textbook form with std::cos and std::sin.
TEST(Warp, ConcentricDiskMatchesTheTextbookMap) {
  double worst = 0;
  for (int i = -1000; i <= 1000; ++i) {
    const float x = float(i) / 1000 * (kPi / 4);
    float s, c;
    sincos_quarter_turn(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(double(x))), std::abs(c - std::cos(double(x)))});
  }
  EXPECT_LT(worst, 2e-7);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> U(0, 1);
  for (int i = 0; i < 100000; ++i) {
    Vec2 u{U(rng), U(rng)};
    double a = 2.0 * u.x - 1, b = 2.0 * u.y - 1, r, phi;
    if (std::abs(a) > std::abs(b)) {
      r = a;
      phi = M_PI / 4 * (b / a);
    } else {
      r = b;
      phi = M_PI / 2 - M_PI / 4 * (a / b);
    }
    Vec2 d = concentric_disk(u);
    ASSERT_NEAR(d.x, r * std::cos(phi), 5e-7) << u.x << " " << u.y;
    ASSERT_NEAR(d.y, r * std::sin(phi), 5e-7) << u.x << " " << u.y;
  }
}

// The Lambert fast path (bsdf.cpp) skips the general lobe set-up; it must
// give the general path's results bit for bit: same values, densities,
// directions and failures, for random normals (interpolated ones off the
// geometric normal, too), both sides, grazing views and black colours.
TEST(Bsdf, LambertFastPathMatchesTheGeneralOne) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> U(0, 1), S(-1, 1);
  auto direction = [&] {
    Vec3 d(S(rng), S(rng), S(rng));
    return length(d) > 1e-3f ? normalize(d) : Vec3(0, 0, 1);
  };
  int compared = 0, agreed_failures = 0;
  for (int i = 0; i < 20000; ++i) {
    Material m;
    m.kind = MaterialKind::Diffuse;
    m.base_color = i % 50 == 0 ? Vec3(0.0f) : Vec3(U(rng), U(rng), U(rng));
    Vec3 ng = direction();
    Vec3 ns = i % 3 == 0 ? ng : normalize(ng + direction() * 0.4f);
    if (dot(ns, ng) < 0) ns = -ns;
    ShadingPoint sp = ShadingPoint::of(m, ng, ns);
    // Some points as a normal map leaves them (ns off the smooth normal):
    // the general path, where bsdf_chooses_lobe must still hold.
    const bool mapped = i % 7 == 0;
    if (mapped) sp.ns = normalize(sp.ns + direction() * 0.2f);
    if (dot(sp.ns, ng) < 0.05f) sp.ns = ns;
    Vec3 wo = direction(), wi = direction();
    float pdf_fast = -1, pdf_all = -1;
    Vec3 f_fast = bsdf_eval(sp, wo, wi, pdf_fast), f_all = bsdf_eval_all_lobes(sp, wo, wi, pdf_all);
    ASSERT_EQ(pdf_fast, pdf_all) << i;
    ASSERT_TRUE(f_fast.x == f_all.x && f_fast.y == f_all.y && f_fast.z == f_all.z) << i;
    // One BsdfAt for a vertex's several directions, as direct light uses it.
    const BsdfAt at(sp, wo);
    for (int k = 0; k < 3; ++k) {
      Vec3 w = k == 0 ? wi : direction();
      float p_at = -1, p_all = -1;
      Vec3 f_at = at.eval(w, p_at), f_ref = bsdf_eval_all_lobes(sp, wo, w, p_all);
      ASSERT_EQ(p_at, p_all) << i << " " << k;
      ASSERT_TRUE(f_at.x == f_ref.x && f_at.y == f_ref.y && f_at.z == f_ref.z) << i << " " << k;
    }
    Vec2 u{U(rng), U(rng)};
    float uc = U(rng);
    BsdfSample a, b;
    bool ok_fast = bsdf_sample(sp, wo, u, uc, a), ok_all = bsdf_sample_all_lobes(sp, wo, u, uc, b);
    ASSERT_EQ(ok_fast, ok_all) << i;
    BsdfSample c;
    ASSERT_EQ(at.sample(u, uc, c), ok_all) << i;  // after its evaluations
    if (ok_all) {
      ASSERT_TRUE(c.wi.x == b.wi.x && c.wi.y == b.wi.y && c.wi.z == b.wi.z && c.pdf == b.pdf) << i;
    }
    // Diffuse does not choose a lobe: any uc, 0 included, samples the same.
    ASSERT_FALSE(bsdf_chooses_lobe(sp));
    BsdfSample z;
    bool ok_zero = bsdf_sample_all_lobes(sp, wo, u, 0.0f, z);
    ASSERT_EQ(ok_zero, ok_all) << i;
    if (ok_zero) {
      ASSERT_TRUE(z.wi.x == b.wi.x && z.wi.y == b.wi.y && z.wi.z == b.wi.z && z.pdf == b.pdf) << i;
    }
    if (!ok_fast) {
      ++agreed_failures;
      continue;
    }
    ASSERT_TRUE(a.wi.x == b.wi.x && a.wi.y == b.wi.y && a.wi.z == b.wi.z) << i;
    ASSERT_TRUE(a.weight.x == b.weight.x && a.weight.y == b.weight.y && a.weight.z == b.weight.z) << i;
    ASSERT_EQ(a.pdf, b.pdf) << i;
    ASSERT_EQ(a.delta, b.delta);
    ASSERT_EQ(a.transmitted, b.transmitted);
    ++compared;
  }
  // Both kinds of outcome occurred (black colours, directions through the surface).
  EXPECT_GT(compared, 5000);
  EXPECT_GT(agreed_failures, 300);
}
