// Visibility in photon estimates, and the shortcuts that let estimates and
// importance lookups skip work without changing their answer:
// Scene::only_plane_near (a point query that stands in for visibility rays)
// and NearGrid (an exact "no importon is near"). Each shortcut is checked
// against the slow way it replaces.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "photon/near_grid.h"
#include "photon/radiance_cache.h"
#include "photon/radiance_estimate.h"
#include "scene/scene.h"

using namespace lantern;

namespace {

// A 10 x 10 floor (y = 0, two triangles), a wall standing on it at x = 4
// (from z = 0 to 5, 2 high), and a small rect lamp 0.3 above the floor at (1, 1).
struct FloorAndWall {
  RTCDevice device = rtcNewDevice("verbose=0");
  std::unique_ptr<Scene> scene;
  FloorAndWall() {
    SceneDesc d;
    d.materials.push_back(MaterialDesc{});
    MeshDesc floor;
    floor.positions = {{0, 0, 0}, {10, 0, 0}, {10, 0, 10}, {0, 0, 10}};
    floor.indices = {0, 2, 1, 0, 3, 2};
    MeshDesc wall;
    wall.positions = {{4, 0, 0}, {4, 0, 5}, {4, 2, 5}, {4, 2, 0}};
    wall.indices = {0, 1, 2, 0, 2, 3};
    d.meshes = {floor, wall};
    LightDesc lamp;
    lamp.kind = LightKind::Rect;
    lamp.position = {1, 0.3f, 1};
    lamp.direction = {0, -1, 0};
    lamp.up = {0, 0, 1};
    lamp.size_x = lamp.size_y = 0.1f;
    d.lights.push_back(lamp);
    scene = std::make_unique<Scene>(device, d, Warnings{});
  }
  ~FloorAndWall() {
    scene.reset();
    rtcReleaseDevice(device);
  }
};

}  // namespace

TEST(OnlyPlaneNear, TellsTheOpenFloorFromTheFootOfAWallAndALamp) {
  FloorAndWall f;
  const Vec3 up(0, 1, 0);
  EXPECT_TRUE(f.scene->only_plane_near({7, 0, 7}, up, 0.5f, 1e-5f)) << "the open floor";
  EXPECT_FALSE(f.scene->only_plane_near({3.8f, 0, 2}, up, 0.5f, 1e-5f)) << "0.2 from the wall";
  EXPECT_TRUE(f.scene->only_plane_near({3.4f, 0, 2}, up, 0.5f, 1e-5f)) << "0.6 from the wall";
  EXPECT_TRUE(f.scene->only_plane_near({4.3f, 0, 5.6f}, up, 0.5f, 1e-5f)) << "past the wall's end, 0.67 from its corner";
  EXPECT_FALSE(f.scene->only_plane_near({4.3f, 0, 5.3f}, up, 0.5f, 1e-5f)) << "0.42 from the wall's corner";
  EXPECT_FALSE(f.scene->only_plane_near({1, 0, 1.2f}, up, 0.5f, 1e-5f)) << "under the lamp";
  EXPECT_FALSE(f.scene->only_plane_near({7, 0, 7}, Vec3(1, 0, 0), 0.5f, 1e-5f)) << "the floor is not the plane x = 7";
  EXPECT_FALSE(f.scene->only_plane_near({7, 0, 7}, up, std::nanf(""), 1e-5f)) << "a NaN radius claims nothing";
}

// Wherever only_plane_near lets an estimate skip its rays, every ray it skips
// would have found the photon visible; and the test meets both kinds of point.
TEST(OnlyPlaneNear, SkipsOnlyRaysThatWouldSeeThePhoton) {
  FloorAndWall f;
  const Vec3 up(0, 1, 0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  int clear = 0, traced = 0, blocked_near_wall = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3 x(0.5f + 9 * u(rng), 0, 0.5f + 9 * u(rng));
    const float r = 0.1f + 0.5f * u(rng);
    const bool skip = visible_without_rays(*f.scene, x, up, r);
    (skip ? clear : traced)++;
    for (int k = 0; k < 32; ++k) {
      const float a = 2 * kPi * u(rng), d = r * std::sqrt(u(rng));
      const Vec3 p(x.x + d * std::cos(a), 0, x.z + d * std::sin(a));
      const bool visible = photon_visible(*f.scene, x, up, p, up, up);
      if (skip) {
        ASSERT_TRUE(visible) << "x (" << x.x << ", " << x.z << "), p (" << p.x << ", " << p.z << "), r " << r;
      }
      blocked_near_wall += !visible;
    }
  }
  EXPECT_GT(clear, 200);
  EXPECT_GT(traced, 10);
  EXPECT_GT(blocked_near_wall, 0) << "no segment crossed the wall: the test would show nothing";
}

// A photon that landed at the foot of the wall from the far side lies on
// this side's floor plane too; its light must not count here. (Lifted along
// the floor's normal alone, its segment ended in the wall, not beyond it,
// and such photons, clamped to eps and so 100x brighter than their
// neighbours, left blotches in the corners of rooms-10x10.)
TEST(RadianceEstimate, NoLightFromTheFarSideOfAWallsFoot) {
  FloorAndWall f;
  const Vec3 up(0, 1, 0), from_beyond = normalize(Vec3(1, 1, 0));  // it came down from x > 4
  KdTree<Photon> map(std::vector<Photon>{Photon::make({4.0f, 0, 2.5f}, Vec3(1.0f), from_beyond, up, 0, 0)});
  EstimateSettings blind;
  blind.max_radius = 0.25f;
  EstimateSettings seeing = blind;
  seeing.visibility = f.scene.get();
  const Vec3 here(3.9f, 0, 2.5f), beyond(4.1f, 0, 2.5f);
  EXPECT_GT(luminance(irradiance_estimate(map, here, up, blind)), 0) << "without visibility the photon counts";
  EXPECT_EQ(luminance(irradiance_estimate(map, here, up, seeing)), 0) << "the photon lit the other side of the wall";
  EXPECT_GT(luminance(irradiance_estimate(map, beyond, up, seeing)), 0) << "on its own side it counts";
}

namespace {
struct Point {
  Vec3 p;
  Vec3 position() const { return p; }
};
}  // namespace

// A "no" from NearGrid is exact: no point within r. Queries at 0.5 r to r
// from a point (the band where too small a dilation would fail) all say yes.
TEST(NearGrid, NeverMissesAPointWithinTheRadius) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Point> pts;
  for (int c = 0; c < 6; ++c) {  // clusters, so that most of the box is far from every point
    Vec3 centre(20 * u(rng), 20 * u(rng), 20 * u(rng));
    for (int i = 0; i < 200; ++i) pts.push_back({centre + Vec3(u(rng), u(rng), u(rng)) * 0.5f});
  }
  for (float r : {0.05f, 0.3f, 2.0f}) {
    NearGrid grid(pts, r);
    auto brute = [&](Vec3 q) {
      for (const Point& p : pts)
        if (length(p.p - q) <= r) return true;
      return false;
    };
    int no = 0;
    for (int i = 0; i < 20000; ++i) {
      Vec3 q;
      if (i % 2) {
        q = Vec3(-2 + 24 * u(rng), -2 + 24 * u(rng), -2 + 24 * u(rng));
      } else {
        Vec3 d(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f);
        q = pts[size_t(u(rng) * pts.size()) % pts.size()].p + d / std::max(length(d), 1e-6f) * (r * (0.5f + 0.5f * u(rng)));
      }
      if (!grid.maybe_near(q)) {
        ++no;
        ASSERT_FALSE(brute(q)) << "r " << r << ": a point lies within r of (" << q.x << ", " << q.y << ", " << q.z << ")";
      }
    }
    EXPECT_GT(no, 1000) << "r " << r << ": the grid never said no, the test would show nothing";
  }
  EXPECT_FALSE(NearGrid(std::vector<Point>{}, 1.0f).maybe_near({0, 0, 0}));
}
