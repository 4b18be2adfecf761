// disc_coverage, the share of a radiance estimate's disc on the query point's
// surface, against the exact share of a disc cut by a wall; and the estimate
// it corrects, on a floor at a wall's foot, on a ledge at its edge and beside
// a pocket, against the irradiance its photons were drawn for.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "photon/disc_coverage.h"
#include "photon/radiance_cache.h"
#include "photon/visibility.h"
#include "scene/scene.h"

using namespace lantern;

namespace {

struct TestScene {
  RTCDevice device = rtcNewDevice("verbose=0");
  std::unique_ptr<Scene> scene;
  explicit TestScene(const std::vector<MeshDesc>& meshes, const std::vector<LightDesc>& lights = {}) {
    SceneDesc d;
    d.materials.push_back(MaterialDesc{});
    d.meshes = meshes;
    d.lights = lights;
    scene = std::make_unique<Scene>(device, d, Warnings{});
  }
  ~TestScene() {
    scene.reset();
    rtcReleaseDevice(device);
  }
};

MeshDesc quad(std::vector<Vec3> corners) {
  MeshDesc m;
  m.positions = std::move(corners);
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// A 10 x 10 floor (y = 0) with a wall across it at x = 4, 2 high: the floor
// beyond the wall is there, but not visible from this side.
TestScene floor_and_wall() {
  return TestScene({quad({{0, 0, 0}, {0, 0, 10}, {10, 0, 10}, {10, 0, 0}}), quad({{4, 0, 0}, {4, 0, 10}, {4, 2, 10}, {4, 2, 0}})});
}

// A ledge: its top at y = 1 for x < 4, its face down to the floor at x = 4,
// the floor beyond.
TestScene ledge() {
  return TestScene({quad({{0, 1, 0}, {0, 1, 10}, {4, 1, 10}, {4, 1, 0}}), quad({{4, 0, 0}, {4, 0, 10}, {4, 1, 10}, {4, 1, 0}}),
                    quad({{4, 0, 0}, {4, 0, 10}, {10, 0, 10}, {10, 0, 0}})});
}

// The cone-weighted share of the unit disc with u < t (a straight cut at
// distance t from the centre), by midpoint quadrature.
double exact_share(double t) {
  const int n = 1000;
  double in = 0, all = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double u = -1 + (i + 0.5) * 2.0 / n, v = -1 + (j + 0.5) * 2.0 / n, d = std::sqrt(u * u + v * v);
      if (d >= 1) continue;
      all += 1 - d;
      if (u < t) in += 1 - d;
    }
  return in / all;
}

}  // namespace

TEST(DiscCoverage, IsOneOnTheOpenFloor) {
  TestScene s = floor_and_wall();
  EXPECT_FLOAT_EQ(disc_coverage(*s.scene, {2, 0, 5}, {0, 1, 0}, 0.5f, 0.125f, false), 1.0f);
}

// A lamp 1 cm above the floor lies in the floor's slab: the floor under it
// is a pocket. Seen from beside the lamp it is not covered; seen from under
// the lamp, in the pocket itself, the floor around is.
TEST(DiscCoverage, ALampInTheSlabMakesAPocket) {
  LightDesc lamp;
  lamp.kind = LightKind::Rect;
  lamp.position = {2, 0.01f, 5};
  lamp.direction = {0, 1, 0};
  lamp.up = {0, 0, 1};
  lamp.size_x = lamp.size_y = 0.2f;
  TestScene s({quad({{0, 0, 0}, {0, 0, 10}, {10, 0, 10}, {10, 0, 0}})}, {lamp});
  const Vec3 beside(2, 0, 5.15f), under(2, 0, 5);
  EXPECT_TRUE(in_pocket(*s.scene, under, {0, 1, 0}, 0.075f));
  EXPECT_FALSE(in_pocket(*s.scene, beside, {0, 1, 0}, 0.075f));
  const float share = disc_coverage(*s.scene, beside, {0, 1, 0}, 0.3f, 0.075f, false);
  EXPECT_GT(share, 0.5f);
  EXPECT_LT(share, 0.95f);
  EXPECT_FLOAT_EQ(disc_coverage(*s.scene, under, {0, 1, 0}, 0.3f, 0.075f, true), 1.0f);
}

// At distance t r from a wall, the probes' mean share over 400 points along
// it is the exact share within 4 standard errors, plus 0.005 for the 32
// rings of radii the probes stand on (a quadrature of the disc's weight).
TEST(DiscCoverage, MatchesTheShareOfTheDiscThisSideOfAWall) {
  TestScene s = floor_and_wall();
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> z(2, 8);
  for (float t : {0.01f, 0.3f, 0.7f}) {
    const float r = 0.5f;
    double sum = 0, sum2 = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
      const double c = disc_coverage(*s.scene, {4 - t * r, 0, z(rng)}, {0, 1, 0}, r, 0.25f * r, false);
      sum += c;
      sum2 += c * c;
    }
    const double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    EXPECT_NEAR(mean, exact_share(t), 4 * se + 0.005) << "at " << t << " r from the wall";
  }
}

namespace {

// Irradiance estimates on a surface of photon density rho (points x0 - d *
// toward_edge, z from 1 to 9, normal n) over 20 photon sets drawn uniformly
// on each of `faces` at its density: for each d, the mean of estimate / the
// surface's irradiance is 1 within 4 standard errors and 1% (the power's
// 8-bit mantissa and k-nearest estimation on a finite set, both a fraction
// of that).
struct Face {
  Vec3 origin, span_a, span_b, normal;
  float density;  // photons per unit area
};
void expect_irradiance_near_edge(const Scene& scene, const std::vector<Face>& faces, Vec3 x0, Vec3 toward_edge, Vec3 n,
                                 const std::vector<float>& ds, double rho, const char* edge) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0, 1);
  const float power = 1e-3f;
  const int sets = 20;
  std::vector<double> sum(ds.size()), sum2(ds.size());
  int n_est = 0;
  for (int set = 0; set < sets; ++set) {
    std::vector<Photon> photons;
    for (const Face& f : faces) {
      const int count = int(f.density * length(f.span_a) * length(f.span_b));
      for (int i = 0; i < count; ++i)
        photons.push_back(Photon::make(f.origin + f.span_a * u(rng) + f.span_b * u(rng), Vec3(power), f.normal, f.normal, 0, 0));
    }
    KdTree<Photon> map(std::move(photons));
    EstimateSettings s;
    s.neighbours = 64;
    s.max_radius = 1;
    s.visibility = &scene;
    for (float z = 1; z < 9; z += 0.25f, ++n_est)  // 0.25 apart: more than an estimate's diameter (0.2)
      for (size_t k = 0; k < ds.size(); ++k) {
        const double e = irradiance_estimate(map, x0 + toward_edge * (-ds[k]) + Vec3(0, 0, z), n, s).x / (rho * power);
        sum[k] += e;
        sum2[k] += e * e;
      }
  }
  for (size_t k = 0; k < ds.size(); ++k) {
    const double mean = sum[k] / n_est, se = std::sqrt((sum2[k] / n_est - mean * mean) / n_est);
    EXPECT_NEAR(mean, 1.0, 4 * se + 0.01) << ds[k] << " from the " << edge;
  }
}

}  // namespace

// Photons of one density on the floor and three times as dense on both faces
// of the wall: at and near the wall's foot the floor's estimate is its
// irradiance. Without the disc's coverage it was 0.59 at 0.005 from the wall.
TEST(DiscCoverage, TheEstimateAtAWallsFootIsTheFloorsIrradiance) {
  TestScene s = floor_and_wall();
  const float rho = 2000;
  const std::vector<Face> faces = {{{0, 0, 0}, {10, 0, 0}, {0, 0, 10}, {0, 1, 0}, rho},
                                   {{4, 0, 0}, {0, 2, 0}, {0, 0, 10}, {-1, 0, 0}, 3 * rho},
                                   {{4, 0, 0}, {0, 2, 0}, {0, 0, 10}, {1, 0, 0}, 3 * rho}};
  expect_irradiance_near_edge(*s.scene, faces, {4, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.005f, 0.05f, 0.1f, 0.3f}, rho, "wall");
}

// The same on a ledge's top at its edge, with photons on its face and on the
// floor below: past the edge the disc reaches over empty air. Without the
// disc's coverage it was 0.57 at 0.005 from the edge, 0.96 at 0.05.
TEST(DiscCoverage, TheEstimateAtALedgesEdgeIsItsTopsIrradiance) {
  TestScene s = ledge();
  const float rho = 2000;
  const std::vector<Face> faces = {{{0, 1, 0}, {4, 0, 0}, {0, 0, 10}, {0, 1, 0}, rho},
                                   {{4, 0, 0}, {0, 1, 0}, {0, 0, 10}, {1, 0, 0}, 3 * rho},
                                   {{4, 0, 0}, {6, 0, 0}, {0, 0, 10}, {0, 1, 0}, 3 * rho}};
  expect_irradiance_near_edge(*s.scene, faces, {4, 1, 0}, {1, 0, 0}, {0, 1, 0}, {0.005f, 0.05f, 0.1f, 0.3f}, rho, "edge");
}

// A shelf 1 cm above the floor over 4 < x < 6, the floor under it 20 times
// as bright (as the ceiling over a lamp that lights its own back): beside
// the shelf the estimate is the open floor's irradiance. Without the pocket
// rule it was 4.07 at 0.02 from the shelf and 1.39 at 0.05.
TEST(DiscCoverage, TheEstimateBesideAPocketIsTheOpenFloorsIrradiance) {
  TestScene s({quad({{0, 0, 0}, {0, 0, 10}, {10, 0, 10}, {10, 0, 0}}), quad({{4, 0.01f, 0}, {4, 0.01f, 10}, {6, 0.01f, 10}, {6, 0.01f, 0}})});
  const float rho = 2000;
  const std::vector<Face> faces = {{{0, 0, 0}, {10, 0, 0}, {0, 0, 10}, {0, 1, 0}, rho},
                                   {{4, 0, 0}, {2, 0, 0}, {0, 0, 10}, {0, 1, 0}, 19 * rho}};
  expect_irradiance_near_edge(*s.scene, faces, {4, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.02f, 0.05f, 0.1f}, rho, "shelf");
}
