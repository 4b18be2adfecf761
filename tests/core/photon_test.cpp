// The photon pass, checked where its answer is known: deposition by
// importance is unbiased, stored power matches emitted power, paths are
// classified by their last scattering event, and q splits the maps as
// Keller & Wald 2.4 says.
#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "io/gltf_loader.h"
#include "photon/importance.h"
#include "photon/photon_tracer.h"
#include "photon/radiance_cache.h"
#include "scene/camera.h"
#include "scene/scene.h"

using namespace lantern;

namespace {

struct Fixture {
  RTCDevice device = rtcNewDevice("verbose=0");
  ~Fixture() { rtcReleaseDevice(device); }
  std::unique_ptr<Scene> load(const std::string& name) {
    SceneDesc d;
    load_gltf(std::string(LANTERN_SCENES_DIR) + "/" + name, GltfLoadOptions{}, Warnings{}, d);
    return std::make_unique<Scene>(device, d, Warnings{});
  }
};

std::atomic<bool> no_cancel{false};

ImportanceMap importance_for(const Scene& s, uint32_t seed, int w = 64, int h = 48) {
  Camera cam(s.camera_desc(), w, h);
  ImportanceSettings is;
  is.count = uint64_t(w) * h * 4;
  is.max_radius = 0.2f * s.bounding_radius();
  is.seed = seed;
  return ImportanceMap(s, cam, w, h, is, no_cancel);
}

PhotonMaps photons(const Scene& s, const ImportanceMap* imp, uint64_t n, float q, uint32_t seed, bool guided = true) {
  PhotonSettings ps;
  ps.count = n;
  ps.q = q;
  ps.seed = seed;
  ps.guide_emission = guided;
  std::atomic<uint64_t> done{0};
  return trace_photons(s, imp, ps, no_cancel, done);
}

// Power of the photons within r of x (on x's side of x's surface and in its
// sight, as an estimate counts them), per unit area: an estimator of the
// disc-averaged irradiance whose expectation does not depend on how
// deposition was sampled. (Without the sight test it counted the photons
// on the floor inside occluded-lights' closed fixtures, which no camera
// path reaches: stored at p = eps, one of them made a seed's sum 9x the
// others'.)
double disc_irradiance(const Scene& scene, const KdTree<Photon>& map, Vec3 x, Vec3 n, float r) {
  double sum = 0;
  map.within(x, r * r, [&](uint32_t i, float) {
    const Photon& p = map.items()[i];
    if (std::abs(dot(p.position() - x, n)) < 0.01f && dot(p.incoming(), n) > 0 && dot(p.normal(), n) > 0 &&
        photon_visible(scene, x, n, p.position(), p.normal(), p.incoming()))
      sum += luminance(p.power());
  });
  return sum / (M_PI * r * r);
}

// Sample mean of v, and its sample variance into `var`.
double mean_var(const std::vector<double>& v, double& var) {
  double m = 0;
  for (double x : v) m += x / v.size();
  var = 0;
  for (double x : v) var += (x - m) * (x - m) / (v.size() - 1);
  return m;
}

}  // namespace

// Keller-Wald 2.1: storing with probability p and power Phi/p keeps every
// estimate unbiased. Over 24 seeds, the disc irradiance at camera-visible
// points agrees with the standard photon map within 4 standard errors.
TEST(Deposition, ImportanceDrivenStorageIsUnbiased) {
  Fixture f;
  auto scene = f.load("cornell-box.gltf");
  ImportanceMap probe = importance_for(*scene, 1000);
  ASSERT_GE(probe.test_points().size(), 10u);
  const int seeds = 24;
  const size_t points = 6;
  std::vector<std::vector<double>> with(points), without(points);
  for (int seed = 0; seed < seeds; ++seed) {
    ImportanceMap imp = importance_for(*scene, uint32_t(seed));
    PhotonMaps a = photons(*scene, &imp, 40000, 1.0f, uint32_t(seed));
    PhotonMaps b = photons(*scene, nullptr, 40000, 1.0f, uint32_t(seed + 500));
    for (size_t k = 0; k < points; ++k) {
      auto [x, n] = probe.test_points()[k * 3];
      with[k].push_back(disc_irradiance(*scene, a.global, x, n, 0.15f));
      without[k].push_back(disc_irradiance(*scene, b.global, x, n, 0.15f));
    }
  }
  for (size_t k = 0; k < points; ++k) {
    double va, vb;
    double ma = mean_var(with[k], va), mb = mean_var(without[k], vb);
    double se = std::sqrt(va / seeds + vb / seeds);
    std::printf("point %zu: importance %.4f, standard %.4f, 4 se %.4f\n", k, ma, mb, 4 * se);
    EXPECT_NEAR(ma, mb, 4 * se + 1e-6) << "point " << k;
    EXPECT_GT(mb, 0);
  }
}

// Beyond the paper (photon_tracer.cpp, guided_emission): with importance,
// trajectories choose lights by the importance a pilot of their photons
// found. In occluded-lights only lamps 0-9 hang where the camera looks; 60
// light sealed rooms and 30 sit in closed fixtures. By power the hall lamps
// start 12% of the trajectories; guided, at least 75% (the rest by power).
TEST(GuidedEmission, TrajectoriesStartAtTheLampsTheCameraNeeds) {
  Fixture f;
  auto scene = f.load("occluded-lights.gltf");
  ImportanceMap imp = importance_for(*scene, 4);
  PhotonMaps by_power = photons(*scene, &imp, 40000, 1.0f, 2, false);
  PhotonMaps guided = photons(*scene, &imp, 40000, 1.0f, 2, true);
  auto hall = [](const PhotonMaps& m) {
    size_t n = 0;
    for (const Photon& p : m.global.items()) n += p.light < 10;
    return n;
  };
  std::printf("stored photons from hall lamps: by power %zu of %zu, guided %zu of %zu\n", hall(by_power),
              by_power.global.size(), hall(guided), guided.global.size());
  EXPECT_GT(double(hall(guided)), 3.0 * double(hall(by_power)));
  EXPECT_GT(double(hall(guided)), 0.9 * double(guided.global.size()));
}

// Guided emission only moves where trajectories start; the photons carry
// Phi / (N pmf) of that choice, so the irradiance summed over discs at 40
// camera-visible points agrees with power-chosen emission (both with
// importance-driven deposition) within 4 standard errors over 10 seeds.
TEST(GuidedEmission, IsUnbiased) {
  Fixture f;
  auto scene = f.load("occluded-lights.gltf");
  ImportanceMap probe = importance_for(*scene, 1000);
  const int seeds = 10;
  const size_t points = 40;
  ASSERT_GE(probe.test_points().size(), points * 5);
  std::vector<double> with, without;
  for (int seed = 0; seed < seeds; ++seed) {
    ImportanceMap imp = importance_for(*scene, uint32_t(seed));
    PhotonMaps a = photons(*scene, &imp, 20000, 1.0f, uint32_t(seed), true);
    PhotonMaps b = photons(*scene, &imp, 60000, 1.0f, uint32_t(seed + 500), false);
    double sa = 0, sb = 0;
    for (size_t k = 0; k < points; ++k) {
      auto [x, n] = probe.test_points()[k * 5];
      sa += disc_irradiance(*scene, a.global, x, n, 0.3f);
      sb += disc_irradiance(*scene, b.global, x, n, 0.3f);
    }
    std::printf("seed %d: guided %.4f, by power %.4f\n", seed, sa, sb);
    with.push_back(sa);
    without.push_back(sb);
  }
  double va, vb;
  double ma = mean_var(with, va), mb = mean_var(without, vb);
  double se = std::sqrt(va / seeds + vb / seeds);
  std::printf("summed disc irradiance: guided %.4f, by power %.4f, 4 se %.4f\n", ma, mb, 4 * se);
  EXPECT_NEAR(ma, mb, 4 * se);
  EXPECT_GT(mb, 0);
  EXPECT_LT(4 * se, 0.25 * mb) << "too few photons for the comparison to mean anything";
}

// p = 1 wherever the camera looks directly: at f's own test points by
// construction, and at fresh camera-visible points for nearly all of them.
TEST(Deposition, ProbabilityIsOneWhereTheCameraLooks) {
  Fixture f;
  auto scene = f.load("rooms-10x10.gltf");
  ImportanceMap imp = importance_for(*scene, 3);
  for (auto [x, n] : imp.test_points()) EXPECT_FLOAT_EQ(imp.probability(x, n), 1.0f);
  ImportanceMap other = importance_for(*scene, 77);  // its test points are other camera rays
  size_t ones = 0;
  for (auto [x, n] : other.test_points()) ones += imp.probability(x, n) >= 0.999f;
  EXPECT_GE(double(ones), 0.9 * other.test_points().size());
  // and far away, in rooms the camera cannot see, p is small
  EXPECT_LT(imp.probability({2, 0, 2}, {0, 1, 0}), 0.05f);
}

// Deposition reads W at the nearest importon only within half its own
// estimate's radius. Above the camera room's floor (where a table top would
// be) the nearest importons facing up are the floor's, but their W is not
// the density there, which falls off with the height.
TEST(Deposition, SiteLookupKeepsTheFalloffAwayFromImportons) {
  Fixture f;
  auto scene = f.load("rooms-10x10.gltf");
  ImportanceMap imp = importance_for(*scene, 3);
  const Vec3 up(0, 1, 0);
  ASSERT_GT(imp.density({18, 0, 18}, up), 0) << "no importons on the floor: the test would show nothing";
  for (float h : {0.05f, 0.1f, 0.2f, 0.4f, 0.8f}) {
    Vec3 x(18, h, 18);
    EXPECT_LE(imp.site_density(x, up), 2 * imp.density(x, up)) << "at " << h << " m above the floor";
  }
  // On the camera's own surfaces the lookup and the full estimate agree.
  size_t close = 0;
  for (auto [x, n] : imp.test_points()) {
    float a = imp.site_density(x, n), b = imp.density(x, n);
    close += a <= 2 * b && b <= 2 * a;
  }
  EXPECT_GE(double(close), 0.9 * imp.test_points().size());
}

// With importance off, every photon lands: in a closed box of albedo a with a
// point light inside, the stored power is Phi / (1 - a) (Russian roulette by
// albedo keeps each photon's power and ends 1 - a of them per bounce).
TEST(PhotonPower, StoredPowerMatchesEmittedPowerAndAlbedo) {
  Fixture f;
  SceneDesc d;
  MaterialDesc m;
  m.base_color = Vec3(0.6f);
  d.materials.push_back(m);
  MeshDesc box;
  float c[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
  for (auto& v : c) box.positions.push_back({v[0], v[1], v[2]});
  box.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
  d.meshes.push_back(box);
  LightDesc l;
  l.kind = LightKind::Point;
  l.strength = 2.0f;
  l.position = {0.1f, 0.2f, -0.3f};
  d.lights.push_back(l);
  d.has_camera = true;
  Scene scene(f.device, d, Warnings{});
  PhotonMaps maps = photons(scene, nullptr, 200000, 1.0f, 5);
  double stored = 0;
  for (const Photon& p : maps.global.items()) stored += p.power().x;
  double expected = 4 * M_PI * 2.0 / (1 - 0.6);
  std::printf("stored %.4f, expected %.4f (%zu photons)\n", stored, expected, maps.global.size());
  EXPECT_NEAR(stored / expected, 1.0, 0.02);
  EXPECT_EQ(maps.caustic.size(), 0u) << "no specular surface, no caustic photon";
  size_t primary = 0;
  for (const Photon& p : maps.global.items()) primary += (p.flags() & kPhotonPrimary) != 0;
  EXPECT_NEAR(double(primary), 200000.0, 1.0) << "every trajectory's first hit is a primary photon";
}

// Keller-Wald 2.3: L S+ D paths and L D S+ D paths land in the caustic map.
TEST(Classification, CausticsDirectAndIndirect) {
  Fixture f;
  auto glass = f.load("cornell-glass.gltf");
  PhotonMaps a = photons(*glass, nullptr, 100000, 1.0f, 1);
  EXPECT_GT(a.caustic.size(), 1000u);
  for (const Photon& p : a.caustic.items()) {
    ASSERT_TRUE(p.flags() & kPhotonCaustic);
    ASSERT_FALSE(p.flags() & kPhotonPrimary) << "a caustic photon has scattered at least once";
  }
  for (const Photon& p : a.global.items()) ASSERT_FALSE(p.flags() & kPhotonCaustic);
  // indirect-caustic: the light is hidden in a hood and cannot see the glass,
  // so every caustic photon there has a diffuse bounce before its specular chain.
  auto indirect = f.load("indirect-caustic.gltf");
  PhotonMaps b = photons(*indirect, nullptr, 200000, 1.0f, 1);
  EXPECT_GT(b.caustic.size(), 100u) << "L D S D caustics must be found without any flag";
  // cornell-box has no specular surface: L D D only
  auto box = f.load("cornell-box.gltf");
  PhotonMaps c = photons(*box, nullptr, 50000, 1.0f, 1);
  EXPECT_EQ(c.caustic.size(), 0u);
  EXPECT_GT(c.global.size(), 20000u);  // half the light leaves upward through the hole it sits in
}

// Keller-Wald 2.4 / Figure 3: with (2N, q/2) instead of (N, q) the global map
// is the same (the same first qN trajectories) and the caustic map doubles.
TEST(QSplit, HalvingQDoublesTheCausticMapOnly) {
  Fixture f;
  auto scene = f.load("cornell-glass.gltf");
  PhotonMaps a = photons(*scene, nullptr, 100000, 0.5f, 2);
  PhotonMaps b = photons(*scene, nullptr, 200000, 0.25f, 2);
  EXPECT_EQ(a.global.size(), b.global.size());
  double ratio = double(b.caustic.size()) / double(a.caustic.size());
  // caustic counts are sums of Bernoulli events: the ratio's spread is ~ 1/sqrt(count)
  double tol = 4 * std::sqrt(1.0 / a.caustic.size() + 1.0 / b.caustic.size()) * 2;
  std::printf("caustic %zu -> %zu (ratio %.3f), global %zu -> %zu\n", a.caustic.size(), b.caustic.size(), ratio,
              a.global.size(), b.global.size());
  EXPECT_NEAR(ratio, 2.0, tol);
}

TEST(PhotonDeterminism, SameMapsAtAnyThreadCount) {
  Fixture f;
  auto scene = f.load("cornell-glass.gltf");
  PhotonMaps a, b;
  {
    tbb::task_arena one(1);
    one.execute([&] { a = photons(*scene, nullptr, 30000, 0.5f, 9); });
  }
  {
    tbb::task_arena two(2);
    two.execute([&] { b = photons(*scene, nullptr, 30000, 0.5f, 9); });
  }
  ASSERT_EQ(a.global.size(), b.global.size());
  ASSERT_EQ(a.caustic.size(), b.caustic.size());
  for (size_t i = 0; i < a.global.size(); ++i)
    ASSERT_EQ(std::memcmp(&a.global.items()[i], &b.global.items()[i], sizeof(Photon)), 0);
}

// The guided light choice comes from integer tallies of a pilot: the same at
// any thread count, and so are the maps it leads to.
TEST(PhotonDeterminism, GuidedEmissionIsTheSameAtAnyThreadCount) {
  Fixture f;
  auto scene = f.load("occluded-lights.gltf");
  ImportanceMap imp = importance_for(*scene, 6);
  PhotonMaps a, b;
  {
    tbb::task_arena one(1);
    one.execute([&] { a = photons(*scene, &imp, 20000, 0.5f, 9); });
  }
  {
    tbb::task_arena two(2);
    two.execute([&] { b = photons(*scene, &imp, 20000, 0.5f, 9); });
  }
  ASSERT_GT(a.global.size(), 1000u);
  ASSERT_EQ(a.global.size(), b.global.size());
  for (size_t i = 0; i < a.global.size(); ++i)
    ASSERT_EQ(std::memcmp(&a.global.items()[i], &b.global.items()[i], sizeof(Photon)), 0);
}

// Light must not leak under a thin wall: door-slit's floor runs through both
// rooms, and 5 cm from the wall on the dark side a plain k-nearest estimate
// picks up the lit room's photons. With the visibility test it must not.
TEST(RadianceEstimate, NoLightThroughThinWalls) {
  Fixture f;
  auto scene = f.load("door-slit.gltf");
  PhotonMaps maps = photons(*scene, nullptr, 400000, 1.0f, 4);
  EstimateSettings blind;
  blind.neighbours = 64;
  blind.max_radius = 0.25f;
  EstimateSettings seeing = blind;
  seeing.visibility = scene.get();
  Vec3 up(0, 1, 0);
  Vec3 dark{3.95f, 0, 1.0f}, lit{4.05f, 0, 1.0f};  // either side of the wall x = 4, far from the slit
  float e_lit = luminance(irradiance_estimate(maps.global, lit, up, seeing));
  float e_dark_blind = luminance(irradiance_estimate(maps.global, dark, up, blind));
  float e_dark = luminance(irradiance_estimate(maps.global, dark, up, seeing));
  std::printf("lit side %.4f, dark side without visibility %.4f, with %.4f\n", e_lit, e_dark_blind, e_dark);
  EXPECT_GT(e_dark_blind, 3 * e_dark) << "the leak this test guards against should show without visibility";
  EXPECT_LT(e_dark, 0.05f * e_lit);
}
