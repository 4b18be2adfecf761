// Light selection (Keller-Wald 3 and the baselines), checked where the answer
// is known: every strategy's direct-light estimate has the mean of the
// brute-force sum over all lights; stratification gives every light in L_on
// a ray; the light BVH's pmf is the probability it samples with; sampling
// with L_on cut out of the power distribution has the renormalised pmf.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <array>
#include <map>
#include <memory>

#include "integrator/integrator.h"
#include "io/gltf_loader.h"
#include "light/emission.h"
#include "light/light_bvh.h"
#include "light/light_sampler.h"
#include "photon/light_id_map.h"
#include "scene/scene.h"
#include "shading/bsdf.h"
#include "shading/shading_point.h"

using namespace lantern;

namespace {

struct Fixture {
  RTCDevice device = rtcNewDevice("verbose=0");
  std::unique_ptr<Scene> scene;
  explicit Fixture(const std::string& name) {
    SceneDesc d;
    load_gltf(std::string(LANTERN_SCENES_DIR) + "/" + name, GltfLoadOptions{}, Warnings{}, d);
    scene = std::make_unique<Scene>(device, d, Warnings{});
  }
  ~Fixture() {
    scene.reset();
    rtcReleaseDevice(device);
  }
  std::unique_ptr<LightSampler> sampler(LightParams p) const {
    std::atomic<bool> cancel{false};
    std::atomic<uint64_t> done{0};
    std::unique_ptr<LightIdMap> ids;
    if (p.uses_photons()) ids = trace_light_ids(*scene, p, 1, {}, cancel, done);
    return std::make_unique<LightSampler>(*scene, p, std::move(ids));
  }
  // The floor (or whatever is below) under (x, z), seen from above.
  SurfaceHit floor_at(float x, float z, float from_y = 2.9f) const {
    SurfaceHit hit;
    Ray ray{Vec3(x, from_y, z), Vec3(0, -1, 0), 1e30f};
    EXPECT_TRUE(scene->intersect(ray, hit));
    return hit;
  }
};

struct Moments {
  double mean = 0, var = 0;  // of the mean
};

// Luminance of the reflected direct light towards wo at `hit`, averaged over
// n independent estimates of `lights` (no MIS: the full light-sampling estimate).
// `material` replaces the surface's own when given (glossy points).
ShadingPoint shading(const Scene& scene, const SurfaceHit& hit, const Material* material) {
  return material ? ShadingPoint::of(*material, hit.ng, hit.ns) : shading_point(scene, hit);
}

Moments estimate(const Scene& scene, const LightSampler& lights, const SurfaceHit& hit, Vec3 wo, int n, uint32_t seed,
                 const Material* material = nullptr) {
  ShadingPoint sp = shading(scene, hit, material);
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    Sampler sampler(seed, uint32_t(i), 7, 0);
    RayCounter counter;
    LightSet set;
    double v = luminance(sample_direct_light(scene, lights, hit, BsdfAt(sp, wo), sampler, counter, set, 0));
    s += v;
    s2 += v * v;
  }
  Moments m;
  m.mean = s / n;
  m.var = std::max(0.0, s2 / n - m.mean * m.mean) / n;
  return m;
}

// The brute-force answer: every light, m samples each, summed.
Moments brute_force(const Scene& scene, const SurfaceHit& hit, Vec3 wo, int m, const Material* material = nullptr) {
  ShadingPoint sp = shading(scene, hit, material);
  Moments total;
  for (uint32_t li = 0; li < scene.lights().size(); ++li) {
    double s = 0, s2 = 0;
    for (int i = 0; i < m; ++i) {
      Sampler sampler(99, li, uint32_t(i), 1);
      LightSample ls;
      double v = 0;
      if (sample_light(scene, scene.lights()[li], hit.p, sampler.next_2d(), ls)) {
        Vec3 f = bsdf_eval(sp, wo, ls.wi);
        float tmax = ls.dist >= 1e29f ? 1e30f : ls.dist * (1 - 1e-4f);
        if (!is_black(f) && !scene.occluded(Scene::offset_origin(hit.p, hit.ng, ls.wi), ls.wi, tmax))
          v = luminance(f * ls.Li) / ls.pdf;
      }
      s += v;
      s2 += v * v;
    }
    double mean = s / m;
    total.mean += mean;
    total.var += std::max(0.0, s2 / m - mean * mean) / m;
  }
  return total;
}

// Hall floor points of occluded-lights: under a lamp, between lamps, by a
// closed fixture, near the sealed side rooms' wall, and on a fixture's lid.
const float kPoints[][2] = {{4.0f, 3.0f}, {8.0f, 5.0f}, {13.5f, 1.0f}, {19.5f, 9.5f}, {0.5f, 5.0f}, {2.5f, 5.0f}};

}  // namespace

TEST(LightSampler, EveryStrategyMatchesTheBruteForceSumOverAllLights) {
  Fixture fx("occluded-lights.gltf");
  const Scene& scene = *fx.scene;
  ASSERT_EQ(scene.lights().size(), 100u);
  struct Config {
    LightStrategy strategy;
    int rays;
    float offset = 1;
  };
  const Config configs[] = {{LightStrategy::Uniform, 2},      {LightStrategy::Power, 2},  {LightStrategy::Bvh, 2},
                            {LightStrategy::Photon, 2},       {LightStrategy::Photon, 8}, {LightStrategy::PhotonGuided, 2},
                            {LightStrategy::PhotonGuided, 8}, {LightStrategy::PhotonGuided, 2, 0.25f}};
  const Vec3 wo = normalize(Vec3(0.3f, 1.0f, 0.2f));
  for (const auto& pt : kPoints) {
    SurfaceHit hit = fx.floor_at(pt[0], pt[1]);
    Moments truth = brute_force(scene, hit, wo, 600);
    ASSERT_GT(truth.mean, 0) << "the point must be lit";
    for (const Config& c : configs) {
      LightParams p;
      p.sampler = c.strategy;
      p.shadow_rays = c.rays;
      p.offset_rays = c.offset;
      auto lights = fx.sampler(p);
      Moments est = estimate(scene, *lights, hit, wo, 6000, 5);
      double bound = 4.5 * std::sqrt(est.var + truth.var);
      EXPECT_NEAR(est.mean, truth.mean, bound)
          << strategy_name(c.strategy) << " S=" << c.rays << " S_off=" << c.offset << " at (" << pt[0] << ", " << pt[1] << ")";
      // The bound is tight enough to catch a hall lamp left out (each brings
      // 10-40% here) for photon-guided; the others are noisier (photon picks
      // by power, not by what reaches the point; the blind ones waste rays).
      // (A fractional S_off is noisier where the photons missed a lamp.)
      const double tight = c.strategy == LightStrategy::PhotonGuided && c.offset >= 1 ? 0.08
                           : p.uses_photons()                                      ? 0.15
                                                                                   : 0.5;
      EXPECT_LT(bound, tight * truth.mean) << strategy_name(c.strategy) << " S=" << c.rays << " S_off=" << c.offset;
    }
  }
}

// At glossy points (a rough metal floor here) a uniform share enters the
// light choice (LightSampler::plan's glossiness); the estimate must stay
// the brute-force sum. materials.gltf: a bright panel (two triangle lights)
// and a point light 50 times dimmer, so a uniform pick weighed by power
// would be far off.
TEST(LightSampler, GlossyPointsMixUniformChoiceAndStayUnbiased) {
  Fixture fx("materials.gltf");
  const Scene& scene = *fx.scene;
  Material metal;
  metal.kind = MaterialKind::Principled;
  metal.metallic = 1;
  metal.roughness = 0.35f;
  metal.base_color = Vec3(0.9f);
  const Vec3 wo = normalize(Vec3(0.3f, 1.0f, 0.2f));
  const float points[][2] = {{-2.5f, 1.0f}, {0.5f, 1.5f}, {2.0f, 0.9f}, {3.5f, -0.5f}};
  for (const auto& pt : points) {
    SurfaceHit hit = fx.floor_at(pt[0], pt[1], 2.5f);
    ASSERT_GT(glossiness(ShadingPoint::of(metal, hit.ng, hit.ns), wo), 0.5f);
    Moments truth = brute_force(scene, hit, wo, 4000, &metal);
    ASSERT_GT(truth.mean, 0);
    for (LightStrategy strategy : {LightStrategy::Power, LightStrategy::Photon, LightStrategy::PhotonGuided}) {
      LightParams p;
      p.sampler = strategy;
      p.shadow_rays = 2;
      auto lights = fx.sampler(p);
      Moments est = estimate(scene, *lights, hit, wo, 20000, 5, &metal);
      std::printf("[ glossy   ] (%4.1f, %4.1f) %s: %.5f +- %.5f, brute force %.5f +- %.5f\n", pt[0], pt[1],
                  strategy_name(strategy), est.mean, std::sqrt(est.var), truth.mean, std::sqrt(truth.var));
      EXPECT_NEAR(est.mean, truth.mean, 4.5 * std::sqrt(est.var + truth.var))
          << strategy_name(strategy) << " at (" << pt[0] << ", " << pt[1] << ")";
    }
  }
}

TEST(LightSampler, BiasedModeBiasIsMeasuredAndReported) {
  // light.biased drops the L_off ray: its bias is whatever the lights the
  // photons missed would have brought. Measured here, printed, not asserted
  // away (the paper: "hardly visible if the query radius is large enough").
  Fixture fx("occluded-lights.gltf");
  const Vec3 wo(0, 1, 0);
  LightParams unbiased, biased;
  unbiased.sampler = biased.sampler = LightStrategy::PhotonGuided;
  unbiased.shadow_rays = biased.shadow_rays = 4;
  biased.biased = true;
  auto lu = fx.sampler(unbiased), lb = fx.sampler(biased);
  double sum_u = 0, sum_b = 0;
  for (const auto& pt : kPoints) {
    SurfaceHit hit = fx.floor_at(pt[0], pt[1]);
    Moments mu = estimate(*fx.scene, *lu, hit, wo, 6000, 11), mb = estimate(*fx.scene, *lb, hit, wo, 6000, 11);
    std::printf("[ biased   ] (%5.1f, %4.1f): unbiased %.5f, biased %.5f (%+.2f%%)\n", pt[0], pt[1], mu.mean, mb.mean,
                100 * (mb.mean / mu.mean - 1));
    sum_u += mu.mean;
    sum_b += mb.mean;
    EXPECT_LE(mb.mean, mu.mean + 4.5 * std::sqrt(mu.var + mb.var)) << "dropping lights can only darken";
  }
  std::printf("[ biased   ] over all points: %+.3f%%\n", 100 * (sum_b / sum_u - 1));
  ::testing::Test::RecordProperty("biased_mode_relative_bias", std::to_string(sum_b / sum_u - 1));
}

TEST(LightSampler, StratificationGivesEveryLightOfLonARay) {
  Fixture fx("occluded-lights.gltf");
  LightParams p;
  p.sampler = LightStrategy::Photon;
  p.shadow_rays = 64;
  auto lights = fx.sampler(p);
  int checked = 0;
  for (const auto& pt : kPoints) {
    SurfaceHit hit = fx.floor_at(pt[0], pt[1]);
    LightSet set;
    lights->plan(hit.p, Vec3(0, 1, 0), 0.5f, set);
    if (set.count == 0) continue;
    ++checked;
    ASSERT_EQ(set.rays_off, 1);
    ASSERT_EQ(set.rays_on, 63);
    ASSERT_TRUE(set.stratified);
    std::map<uint32_t, int> rays;
    for (int k = 0; k < set.rays_on; ++k) {
      uint32_t li;
      float expected;
      ASSERT_TRUE(lights->choose(set, k, 0.5f, li, expected));
      ++rays[li];
    }
    EXPECT_EQ(int(rays.size()), set.count) << "every light in L_on gets a ray";
    for (int j = 0; j < set.count; ++j) {
      EXPECT_GE(rays[set.id[j]], 1);
      EXPECT_EQ(rays[set.id[j]], set.rays[j]);
      EXPECT_FLOAT_EQ(lights->expected_rays(set, set.id[j]), float(set.rays[j]));
    }
  }
  EXPECT_GE(checked, 4);
  // With fewer rays than lights in L_on, lights are picked at random instead.
  p.shadow_rays = 2;
  auto few = fx.sampler(p);
  LightSet set;
  SurfaceHit hit = fx.floor_at(8.0f, 5.0f);
  few->plan(hit.p, Vec3(0, 1, 0), 0.5f, set);
  ASSERT_GT(set.count, 1);
  EXPECT_FALSE(set.stratified);
}

TEST(LightSampler, HallPointsFindHallLampsNotSealedOnes) {
  // Light ids 0-9 hang in the hall, 10-69 light sealed side rooms, 70-99
  // sit in closed fixtures (scenes/generate.py). A hall floor point away
  // from fixtures, or beside one (whose lamp lights the inside of its box,
  // on the floor plane), must find hall lamps only.
  Fixture fx("occluded-lights.gltf");
  LightParams p;
  p.sampler = LightStrategy::Photon;
  auto lights = fx.sampler(p);
  for (const auto& pt : {std::array<float, 2>{8.0f, 3.0f}, std::array<float, 2>{12.0f, 7.0f}, std::array<float, 2>{8.0f, 5.0f}}) {
    SurfaceHit hit = fx.floor_at(pt[0], pt[1]);
    LightSet set;
    lights->plan(hit.p, Vec3(0, 1, 0), 0.5f, set);
    EXPECT_GE(set.count, 2);
    for (int j = 0; j < set.count; ++j) EXPECT_LT(set.id[j], 10u) << "lamp " << set.id[j] << " is sealed away";
  }
}

// Issue 39's shop hall: 8 open ceiling panels light all the camera sees;
// 64 point lamps, each 10x a panel's power, sit in closed boxes. Light-id
// photons that leave the lights by power alone go 99% into the boxes, and a
// floor point's L_on then held 0.33 of the 8 panels on average over these
// points; with half of them leaving the lights evenly it holds 4.6. No
// point may take a boxed lamp.
TEST(LightSampler, ShopHallPointsFindThePanelsNotTheBoxedLamps) {
  Fixture fx("shop-hall.gltf");
  LightParams p;
  p.sampler = LightStrategy::Photon;
  auto lights = fx.sampler(p);
  int panels = 0, points = 0;
  for (float x = 1.5f; x < 16; x += 3.0f)
    for (float z : {1.0f, 5.0f, 9.0f}) {
      SurfaceHit hit = fx.floor_at(x, z, 3.9f);
      LightSet set;
      lights->plan(hit.p, Vec3(0, 1, 0), 0.5f, set);
      for (int j = 0; j < set.count; ++j) {
        EXPECT_EQ(fx.scene->lights()[set.id[j]].kind, LightKind::Mesh) << "boxed lamp " << set.id[j] << " at (" << x << ", " << z << ")";
        panels += fx.scene->lights()[set.id[j]].kind == LightKind::Mesh;
      }
      ++points;
    }
  std::printf("panels in L_on: %.2f on average over %d floor points\n", double(panels) / points, points);
  EXPECT_GE(double(panels) / points, 2.5);
}

TEST(LightBvh, PmfIsTheProbabilityItSamplesWith) {
  Fixture fx("occluded-lights.gltf");
  LightBvh bvh(fx.scene->lights());
  const Vec3 p(6, 0.01f, 4), n(0, 1, 0);
  double total = 0;
  for (uint32_t i = 0; i < fx.scene->lights().size(); ++i) total += bvh.pmf(p, n, i);
  EXPECT_NEAR(total, 1.0, 1e-4);
  const int draws = 200000;
  std::vector<int> count(fx.scene->lights().size(), 0);
  for (int k = 0; k < draws; ++k) {
    uint32_t li;
    float pmf;
    ASSERT_TRUE(bvh.sample(p, n, (k + 0.5f) / draws, li, pmf));
    EXPECT_FLOAT_EQ(pmf, bvh.pmf(p, n, li));
    ++count[li];
  }
  for (uint32_t i = 0; i < count.size(); ++i) {
    double expect = bvh.pmf(p, n, i) * draws;
    EXPECT_NEAR(count[i], expect, 4 * std::sqrt(expect) + 2) << "light " << i;
  }
  // Near lights weigh more than far ones of the same power (importance ~ 1/d^2).
  EXPECT_GT(bvh.pmf(p, n, 2), 3 * bvh.pmf(p, n, 9));
}

TEST(Distribution1D, SamplingWithEntriesCutOutRenormalises) {
  Distribution1D d({1, 2, 3, 4, 5, 6});
  const uint32_t excluded[] = {1, 4};
  double mass = d.pmf(1) + d.pmf(4);
  std::vector<int> count(6, 0);
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    uint32_t i;
    ASSERT_TRUE(d.sample_excluding((k + 0.5f) / n, excluded, 2, mass, i));
    ++count[i];
  }
  EXPECT_EQ(count[1], 0);
  EXPECT_EQ(count[4], 0);
  for (uint32_t i : {0u, 2u, 3u, 5u}) EXPECT_NEAR(count[i] / double(n), d.pmf(i) / (1 - mass), 1e-3) << i;
}

// Callers leave plan's and choose's u uncomputed where these say it is not
// read (Sampler::next_1d_if); so it must make no difference there: with one
// light for choose, with a strategy other than the photon ones for plan.
TEST(LightSampler, NumbersSaidUnreadChangeNothing) {
  // (A fractional S_off is what makes the photon strategies' plan read u.)
  struct Case {
    const char* name;
    LightStrategy strategy;
    float offset_rays;
  };
  const Case cases[] = {{"cornell-box.gltf", LightStrategy::Uniform, 1},  {"cornell-box.gltf", LightStrategy::Power, 1},
                        {"cornell-box.gltf", LightStrategy::Bvh, 1},      {"rooms-10x10.gltf", LightStrategy::Uniform, 1},
                        {"rooms-10x10.gltf", LightStrategy::Power, 1},    {"rooms-10x10.gltf", LightStrategy::Bvh, 1},
                        {"rooms-10x10.gltf", LightStrategy::PhotonGuided, 0.5f}};
  int choices_checked = 0, plans_checked = 0, plan_u_mattered = 0;
  for (const auto& [name, strategy, offset_rays] : cases) {
    int points = 0;
    Fixture f(name);
    LightParams p;
    p.sampler = strategy;
    p.offset_rays = offset_rays;
    auto lights = f.sampler(p);
    const SceneStats& st = f.scene->stats();
    for (int i = 0; i < 50; ++i) {
      // Points on whatever lies below a line across the scene, inside it.
      const float t = (float(i) + 0.5f) / 50;
      Vec3 from(st.bounds_min.x + t * (st.bounds_max.x - st.bounds_min.x), 0,
                st.bounds_min.z + (0.3f + 0.4f * t) * (st.bounds_max.z - st.bounds_min.z));
      from.y = st.bounds_min.y + 0.6f * (st.bounds_max.y - st.bounds_min.y);
      SurfaceHit hit;
      Ray ray{from, Vec3(0, -1, 0), 1e30f};
      if (!f.scene->intersect(ray, hit)) continue;
      ++points;
      for (float glossiness : {0.0f, 0.6f}) {
        LightSet a, b;
        lights->plan(hit.p, hit.ng, 0.05f, a, glossiness);
        lights->plan(hit.p, hit.ng, 0.95f, b, glossiness);
        if (lights->plan_reads_u()) {
          plan_u_mattered += a.total_rays() != b.total_rays();
        } else {
          ASSERT_EQ(a.total_rays(), b.total_rays()) << name;
          ASSERT_EQ(a.off_expected, b.off_expected) << name;
          ++plans_checked;
        }
        if (lights->choice_reads_u()) continue;
        for (int k = 0; k < a.total_rays(); ++k) {
          uint32_t la = 0, lb = 0;
          float ea = 0, eb = 0;
          bool oka = lights->choose(a, k, 0.02f, la, ea), okb = lights->choose(a, k, 0.97f, lb, eb);
          ASSERT_EQ(oka, okb) << name;
          ASSERT_EQ(la, lb) << name;
          ASSERT_EQ(ea, eb) << name;
          ++choices_checked;
        }
      }
    }
    EXPECT_GT(points, 40) << name;
  }
  EXPECT_GT(choices_checked, 200);
  EXPECT_GT(plans_checked, 400);
  EXPECT_GT(plan_u_mattered, 10);  // the photon strategy's plan does read it
}
