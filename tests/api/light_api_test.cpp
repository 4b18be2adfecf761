// Direct light through the C API: the light-id query of Keller & Wald 3 in a
// two-room scene whose answer is known geometrically, light ids and their
// range, statistics, and the light.* parameters' bad values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "test_scenes.h"

using namespace test;

namespace {


// Rooms A (x 0..4) and B (x 4..8), z 0..4, 2.5 m high, split by one
// zero-thickness wall at x = 4 with a door (z 1.5..2.5, up to y 2). Three
// ceiling lamps in A (ids 0-2), two in B (ids 3-4), rect lights facing down.
struct TwoRooms {
  static constexpr float kDoorZ0 = 1.5f, kDoorZ1 = 2.5f, kDoorY = 2.0f, kLampY = 2.45f, kHalf = 0.2f;
  const float lamps[5][2] = {{1.0f, 1.0f}, {1.0f, 3.0f}, {2.5f, 2.0f}, {6.0f, 1.0f}, {7.0f, 3.2f}};

  Device d;
  Scene s{d};
  TwoRooms() {
    int white = diffuse(d, s, 0.7f);
    Geometry g;
    const float floor_q[12] = {0, 0, 0, 0, 0, 4, 8, 0, 4, 8, 0, 0};
    const float ceil_q[12] = {0, 2.5f, 0, 8, 2.5f, 0, 8, 2.5f, 4, 0, 2.5f, 4};
    g.quad(floor_q);
    g.quad(ceil_q);
    auto wall_x = [&](float x, float z0, float z1, float y0, float y1) {
      const float q[12] = {x, y0, z0, x, y1, z0, x, y1, z1, x, y0, z1};
      g.quad(q);
    };
    auto wall_z = [&](float z, float x0, float x1) {
      const float q[12] = {x0, 0, z, x1, 0, z, x1, 2.5f, z, x0, 2.5f, z};
      g.quad(q);
    };
    wall_x(0, 0, 4, 0, 2.5f);
    wall_x(8, 0, 4, 0, 2.5f);
    wall_z(0, 0, 8);
    wall_z(4, 0, 8);
    wall_x(4, 0, kDoorZ0, 0, 2.5f);     // the dividing wall, left of the door
    wall_x(4, kDoorZ1, 4, 0, 2.5f);     // right of the door
    wall_x(4, kDoorZ0, kDoorZ1, kDoorY, 2.5f);  // above it
    s.attach(mesh(d, g, white));
    for (const auto& l : lamps) {
      Light light = new_light(d, "rect");
      light.set("position", l[0], kLampY, l[1]).set("direction", 0, -1, 0).set("up", 0, 0, 1);
      light.set("size_x", 2 * kHalf).set("size_y", 2 * kHalf).set("strength", 20.0f).commit();
      s.attach(light);
    }
    const float eye[3] = {0.5f, 1.6f, 0.5f}, at[3] = {4, 0.5f, 2};
    s.set_camera(look_at(d, eye, at, 1.2f));
    s.commit();
  }

  // A direct-light render that traced the light-id photons, for queries.
  Renderer light_id_render() {
    Renderer r(d);
    r.set("integrator", "path").set("width", 32).set("height", 24).set("spp", 1).set("path.max_depth", 1);
    r.set("light.sampler", "photon").set("light.photons", 400000).commit();
    r.render(s);
    return r;
  }

  // The light ids L_on holds at floor point p (normal up).
  static std::set<uint32_t> lights_at(const Renderer& r, const float p[3]) {
    const float up[3] = {0, 1, 0};
    uint32_t ids[64];
    size_t count = 0;
    EXPECT_EQ(ltnQueryLights(r.get(), p, up, ids, 64, &count), LTN_ERROR_NONE) << take_error();
    return std::set<uint32_t>(ids, ids + std::min<size_t>(count, 64));
  }

  // Share of lamp j that a floor point p sees (the only occluder is the wall
  // at x = 4; the rooms are otherwise convex).
  double visible_share(const float p[3], int j) const {
    int seen = 0, n = 0;
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b, ++n) {
        float q[3] = {lamps[j][0] - kHalf + 2 * kHalf * (a + 0.5f) / 8, kLampY, lamps[j][1] - kHalf + 2 * kHalf * (b + 0.5f) / 8};
        if ((p[0] - 4) * (q[0] - 4) >= 0) {
          ++seen;  // same side of the wall
          continue;
        }
        float t = (4 - p[0]) / (q[0] - p[0]);
        float y = p[1] + t * (q[1] - p[1]), z = p[2] + t * (q[2] - p[2]);
        seen += y < kDoorY && z > kDoorZ0 && z < kDoorZ1;
      }
    return double(seen) / n;
  }
};

}  // namespace

TEST(LightIds, TwoRoomsQueryFindsTheRoomsLampsAndThoseSeenThroughTheDoor) {
  TwoRooms rooms;
  Renderer r = rooms.light_id_render();
  // Floor points: A far from the door, A in front of it, B far from it, B by it.
  const float points[][3] = {{1.0f, 0, 2.0f}, {3.2f, 0, 2.0f}, {6.8f, 0, 1.0f}, {4.8f, 0, 2.0f}, {2.0f, 0, 0.6f}};
  int through_door = 0;
  for (const auto& p : points) {
    const std::set<uint32_t> found = TwoRooms::lights_at(r, p);
    for (int j = 0; j < 5; ++j) {
      double share = rooms.visible_share(p, j);
      bool same_room = (p[0] < 4) == (rooms.lamps[j][0] < 4);
      if (!same_room && share > 0.5) ++through_door;
      if (share > 0.5) {
        EXPECT_TRUE(found.count(uint32_t(j))) << "lamp " << j << " lights (" << p[0] << ", " << p[2] << "), "
                                              << int(100 * share) << "% visible";
      }
      if (share == 0) {
        EXPECT_FALSE(found.count(uint32_t(j))) << "lamp " << j << " is hidden from (" << p[0] << ", " << p[2] << ")";
      }
    }
  }
  EXPECT_GE(through_door, 1) << "the scene must test a lamp seen through the door";
  EXPECT_EQ(r.stat_string("light_sampler"), "photon");
  EXPECT_GT(r.stat_int("light_id_photons"), 100000);
  EXPECT_GT(r.stat_float("light_query_radius"), 0.0);
  EXPECT_GT(r.stat_float("average_lights_on"), 0.5);
  EXPECT_LE(r.stat_float("average_lights_on"), 5.0);
}

// Light-id sets live at sites, a few per grid cell (LightIdMap). The
// dividing wall crosses the cells beside it: a point on either side, a
// hand's width or 2 mm from the wall (where often no photon lands in the
// cell's part on its side), must still find its own room's lamps, not take the
// set of a site in the other room.
TEST(LightIds, PointsBesideAWallFindTheirOwnRoomsLamps) {
  TwoRooms rooms;
  Renderer r = rooms.light_id_render();
  int checked = 0;
  for (int iz = 0; iz < 24; ++iz)
    for (float x : {3.97f, 3.998f, 4.002f, 4.03f}) {
      const float z = iz < 12 ? 0.2f + 0.1f * float(iz) : 2.7f + 0.1f * float(iz - 12);  // away from the door
      const float p[3] = {x, 0, z};
      const std::set<uint32_t> found = TwoRooms::lights_at(r, p);
      for (int j = 0; j < 5; ++j) {
        if (rooms.visible_share(p, j) < 0.99) continue;  // only the own room's lamps, in full view
        ++checked;
        EXPECT_TRUE(found.count(uint32_t(j))) << "lamp " << j << " lights (" << x << ", " << z << ") beside the wall";
      }
    }
  EXPECT_GE(checked, 200);
}

TEST(LightIds, LightInfoAndIdRange) {
  TwoRooms rooms;
  LTNSceneInfo info;
  ASSERT_EQ(ltnGetSceneInfo(rooms.s.get(), &info), LTN_ERROR_NONE);
  EXPECT_EQ(info.lights_rect, 5u);
  LTNLightInfo li;
  ASSERT_EQ(ltnGetLightInfo(rooms.s.get(), 3, &li), LTN_ERROR_NONE) << take_error();
  EXPECT_EQ(li.kind, LTN_LIGHT_RECT);
  EXPECT_NEAR(li.position[0], 6.0f, 1e-4f);
  EXPECT_NEAR(li.area, 0.16f, 1e-5f);
  EXPECT_GT(li.power, 0.0f);
  EXPECT_EQ(ltnGetLightInfo(rooms.s.get(), 5, &li), LTN_ERROR_INVALID_ARGUMENT);
  std::string e = take_error();
  EXPECT_NE(e.find("light id 5 is out of range"), std::string::npos) << e;
  EXPECT_NE(e.find("5 lights"), std::string::npos) << e;
  EXPECT_EQ(ltnGetLightInfo(rooms.s.get(), 0, nullptr), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
}

TEST(LightIds, BadLightParametersGetClearErrors) {
  Device d;
  LTNRenderer r = ltnNewRenderer(d.get());
  EXPECT_EQ(ltnSetInt(r, "light.shadow_rays", 0), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("light.shadow_rays"), std::string::npos);
  EXPECT_EQ(ltnSetFloat(r, "light.query_radius", -1.0), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("light.query_radius"), std::string::npos);
  EXPECT_EQ(ltnSetString(r, "light.sampler", "tree"), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("photon-guided"), std::string::npos) << "the error lists the choices";
  // Unbiased photon sampling needs a ray beyond the one for L_off.
  ASSERT_EQ(ltnSetString(r, "light.sampler", "photon-guided"), LTN_ERROR_NONE);
  ASSERT_EQ(ltnSetInt(r, "light.shadow_rays", 1), LTN_ERROR_NONE);
  EXPECT_EQ(ltnCommit(r), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("light.offset_rays"), std::string::npos);
  ASSERT_EQ(ltnSetBool(r, "light.biased", 1), LTN_ERROR_NONE);
  EXPECT_EQ(ltnCommit(r), LTN_ERROR_NONE) << "biased mode spends every ray on L_on";
  ASSERT_EQ(ltnSetInt(r, "light.photons", 0), LTN_ERROR_NONE);
  EXPECT_EQ(ltnCommit(r), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("light.photons = 0"), std::string::npos);
  ltnRelease(r);
}

TEST(LightIds, QueryNeedsAPhotonSamplerRenderAndValidPoints) {
  TwoRooms rooms;
  const float p[3] = {1, 0, 2}, up[3] = {0, 1, 0}, nan3[3] = {NAN, 0, 0}, zero[3] = {0, 0, 0};
  uint32_t ids[8];
  size_t count;
  Renderer never(rooms.d);
  never.commit();
  EXPECT_EQ(ltnQueryLights(never.get(), p, up, ids, 8, &count), LTN_ERROR_INVALID_OPERATION);
  take_error();
  Renderer power(rooms.d);
  power.set("width", 8).set("height", 8).set("spp", 1).set("light.sampler", "power").commit();
  power.render(rooms.s);
  EXPECT_EQ(ltnQueryLights(power.get(), p, up, ids, 8, &count), LTN_ERROR_INVALID_OPERATION);
  EXPECT_NE(take_error().find("light.sampler power"), std::string::npos);
  Renderer photon(rooms.d);
  photon.set("width", 8).set("height", 8).set("spp", 1).set("light.sampler", "photon").set("light.photons", 20000).commit();
  photon.render(rooms.s);
  EXPECT_EQ(ltnQueryLights(photon.get(), nan3, up, ids, 8, &count), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  EXPECT_EQ(ltnQueryLights(photon.get(), p, zero, ids, 8, &count), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  EXPECT_EQ(ltnQueryLights(photon.get(), p, up, nullptr, 8, &count), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  EXPECT_EQ(ltnQueryLights(photon.get(), p, up, nullptr, 0, &count), LTN_ERROR_NONE) << "capacity 0: count only";
  EXPECT_GE(count, 1u);
}

TEST(LightIds, EveryLightTypeRendersTheSameWithPhotonGuidedAsWithPower) {
  // Point, spot, rect, disk and sun lamps all send light-id photons; direct
  // light with photon-guided selection must have the mean that power
  // selection (which needs no photons) has.
  Device d;
  Scene s(d);
  int grey = diffuse(d, s, 0.6f);
  Geometry g;
  const float floor_q[12] = {-4, 0, -4, -4, 0, 4, 4, 0, 4, 4, 0, -4};
  g.quad(floor_q);
  Geometry b = box(-0.5f, 0, -0.5f, 0.5f, 1, 0.5f);
  s.attach(mesh(d, g, grey));
  s.attach(mesh(d, b, grey));
  auto add = [&](const char* kind, auto&& configure) {
    Light l = new_light(d, kind);
    configure(l);
    l.commit();
    s.attach(l);
  };
  add("point", [](Object& l) { l.set("position", -2, 2, 1).set("strength", 3.0f); });
  add("spot", [](Object& l) {
    l.set("position", 2, 3, 0).set("direction", 0, -1, 0).set("strength", 8.0f).set("spot_size", 1.0f).set("spot_blend", 0.2f);
  });
  add("rect", [](Object& l) { l.set("position", 0, 2.5f, 2).set("direction", 0, -1, 0).set("size_x", 1.0f).set("size_y", 0.5f).set("strength", 4.0f); });
  add("disk", [](Object& l) { l.set("position", 0, 2.5f, -2).set("direction", 0, -1, 0).set("size_x", 0.8f).set("size_y", 0.8f).set("strength", 4.0f); });
  add("sun", [](Object& l) { l.set("direction", 0.3f, -1, 0.2f).set("strength", 1.0f).set("angle", 0.05f); });
  const float eye[3] = {0, 5, 6}, at[3] = {0, 0, 0};
  s.set_camera(look_at(d, eye, at, 1.0f));
  s.commit();
  double mean[2][3];
  const char* samplers[2] = {"power", "photon-guided"};
  for (int k = 0; k < 2; ++k) {
    Renderer r(d);
    r.set("width", 48).set("height", 36).set("spp", 256).set("path.max_depth", 1).set("light.sampler", samplers[k]);
    // A generous radius: the weakest lamp here (the disk) brings under 2% of the light at the query point below.
    r.set("light.photons", 200000).set("light.query_radius", 1.0f).commit();
    r.render(s);
    ImageStats st = stats(r.framebuffer());
    for (int c = 0; c < 3; ++c) mean[k][c] = st.mean[c];
    if (k == 1) {
      EXPECT_GT(r.stat_float("average_lights_on"), 1.0) << "the photons found the lamps";
      // A floor point every lamp reaches: each type's photons carry its id
      // (ids in attach order: point 0, spot 1, rect 2, disk 3, sun 4).
      const float p[3] = {2.0f, 0, 0.6f}, up[3] = {0, 1, 0};
      uint32_t ids[8];
      size_t count = 0;
      ASSERT_EQ(ltnQueryLights(r.get(), p, up, ids, 8, &count), LTN_ERROR_NONE);
      std::set<uint32_t> found(ids, ids + std::min<size_t>(count, 8));
      for (uint32_t id = 0; id < 5; ++id) EXPECT_TRUE(found.count(id)) << "light " << id << " missing";
    }
  }
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[1][c], mean[0][c], 0.02 * mean[0][c]) << "channel " << c;
}
