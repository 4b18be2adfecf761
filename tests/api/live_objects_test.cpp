// What lantern.h promises a host about objects: they are live (an edit shows
// once the object and then the scene are committed), one commit rule for
// every kind, read-back of every parameter, a camera per renderer, a glTF
// placed by a transform, and statistics by name. Each image check compares
// two renders of one seed, so the expected change is exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "test_scenes.h"

using namespace test;

namespace {

// A grey floor under a point lamp, seen from above.
struct LitFloor {
  Device d;
  Scene s{d};
  Material grey = new_material(d, "diffuse");
  Light lamp = new_light(d, "point");
  Mesh floor = new_mesh(d);
  Camera camera = new_camera(d, "perspective");
  LitFloor() {
    grey.set("base_color", 0.5f, 0.5f, 0.5f).commit();
    const int material = s.attach(grey);
    Geometry g;
    const float q[12] = {-2, 0, -2, -2, 0, 2, 2, 0, 2, 2, 0, -2};
    g.quad(q);
    floor.positions(g.positions).indices(g.indices).set("material", material).commit();
    s.attach(floor);
    lamp.set("position", 0.0f, 1.0f, 0.0f).set("strength", 1.0f).commit();
    s.attach(lamp);
    const float eye[3] = {0, 3, 0.01f}, at[3] = {0, 0, 0};
    camera = look_at(d, eye, at, 1.0f);
    s.set_camera(camera);
    s.commit();
  }
  double mean() {
    Renderer r = renderer(d, 16, 16, 2, 4, 7);
    r.render(s);
    return stats(r.framebuffer()).mean[0];
  }
};

}  // namespace

// The edit shows: light strength x2 doubles the image, a grey of 0.25
// halves it, a mesh moved away leaves nothing lit.
TEST(LiveObjects, ACommittedEditShowsAtTheScenesNextCommit) {
  LitFloor f;
  const double before = f.mean();
  ASSERT_GT(before, 0.01);
  f.lamp.set("strength", 2.0f).commit();
  f.s.commit();
  EXPECT_NEAR(f.mean(), 2 * before, 1e-5 * before) << "light";
  f.lamp.set("strength", 1.0f).commit();
  f.grey.set("base_color", 0.25f, 0.25f, 0.25f).commit();
  f.s.commit();
  EXPECT_NEAR(f.mean(), 0.5 * before, 1e-5 * before) << "material";
  std::vector<float> away = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 100, 0, 0, 1};
  f.floor.set("transform", away).commit();
  f.s.commit();
  EXPECT_EQ(f.mean(), 0.0) << "mesh transform";
}

// One rule: a changed-but-uncommitted object stops the scene's commit, and a
// scene older than one of its objects' commits stops the render, each naming
// what changed.
TEST(LiveObjects, AnEditThatWouldNotShowIsAnError) {
  LitFloor f;
  Renderer r = renderer(f.d, 8, 8, 1);
  f.lamp.set("strength", 3.0f);  // set, not committed
  EXPECT_EQ(ltnCommit(f.s.handle()), LTN_ERROR_INVALID_OPERATION);
  std::string e = take_error();
  EXPECT_NE(e.find("light 0 has changes not committed ('strength' was set)"), std::string::npos) << e;
  EXPECT_EQ(ltnRender(r.get(), f.s.get()), LTN_ERROR_INVALID_OPERATION);
  EXPECT_NE(take_error().find("'strength' was set"), std::string::npos);
  f.lamp.commit();  // committed after the scene
  EXPECT_EQ(ltnRender(r.get(), f.s.get()), LTN_ERROR_INVALID_OPERATION);
  e = take_error();
  EXPECT_NE(e.find("light 0 was committed after the scene: commit the scene again"), std::string::npos) << e;
  f.s.commit();
  EXPECT_EQ(r.render(f.s), LTN_ERROR_NONE);
  r.set("spp", 2);  // the renderer under the same rule
  EXPECT_EQ(ltnRender(r.get(), f.s.get()), LTN_ERROR_INVALID_OPERATION);
  EXPECT_NE(take_error().find("the renderer has changes not committed ('spp' was set)"), std::string::npos);
  f.camera.set("fov", 0.5f).commit();
  EXPECT_EQ(ltnRender(r.get(), f.s.get()), LTN_ERROR_INVALID_OPERATION);
  take_error();
}

// An object is in a scene once; a second attach would have made a second
// object under the old copy semantics, so it is refused, not ignored.
TEST(LiveObjects, AttachingTheSameObjectTwiceIsRefused) {
  LitFloor f;
  EXPECT_EQ(ltnSceneAttachLight(f.s.get(), f.lamp.get()), -1);
  LTNError code;
  const std::string e = take_error(&code);
  EXPECT_EQ(code, LTN_ERROR_INVALID_OPERATION);
  EXPECT_NE(e.find("light 0 is already attached to this scene"), std::string::npos) << e;
  Scene other(f.d);  // another scene may hold it too
  EXPECT_EQ(other.attach(f.lamp), 0);
}

// The scene holds what is attached: the host may release its handles at once
// (as cornell.c does), and the handle stays valid while the scene lives.
TEST(LiveObjects, TheSceneHoldsWhatIsAttached) {
  Device d;
  Scene s(d);
  LTNLight raw = ltnNewLight(d.get(), "point");
  ltnSetFloat3(raw, "position", 0, 1, 0);
  ASSERT_EQ(ltnCommit(raw), LTN_ERROR_NONE);
  ASSERT_EQ(ltnSceneAttachLight(s.get(), raw), 0);
  ltnRelease(raw);
  double strength = 0;
  EXPECT_EQ(ltnGetFloat(raw, "strength", &strength), LTN_ERROR_NONE) << "the scene's reference keeps it alive";
  EXPECT_EQ(strength, 1.0);
  s.commit();
  EXPECT_EQ(s.info().lights_point, 1u);
  s = Scene(d);  // the last reference goes with the scene
  EXPECT_EQ(ltnGetFloat(raw, "strength", &strength), LTN_ERROR_INVALID_OPERATION);
  take_error();
}

// Every parameter reads back what was set, else its table default, with the
// getter of its type.
TEST(LiveObjects, ParametersReadBackWhatWasSet) {
  Device d;
  Material m = new_material(d, "principled");
  EXPECT_EQ(m.get_float("roughness"), 0.5) << "principled's Blender default";
  EXPECT_EQ(m.get_string("base_color_texture"), "");
  m.set("roughness", 0.25f).set("base_color", 0.1f, 0.2f, 0.3f).set("alpha_mode", "mask").set("emission_texture_uv", 1);
  EXPECT_EQ(m.get_float("roughness"), 0.25);
  EXPECT_EQ(m.get_floats("base_color"), (std::vector<float>{0.1f, 0.2f, 0.3f}));
  EXPECT_EQ(m.get_string("alpha_mode"), "mask");
  EXPECT_EQ(m.get_int("emission_texture_uv"), 1);
  Camera c = new_camera(d, "perspective");
  std::vector<float> identity = c.get_floats("transform");
  ASSERT_EQ(identity.size(), 16u);
  EXPECT_EQ(identity[0] + identity[5] + identity[10] + identity[15], 4.0f);
  Renderer r(d);
  for (const LTNParameterInfo& p : renderer_parameter_info())
    if (std::string(p.name) == "integrator") {
      EXPECT_EQ(r.get_string("integrator"), p.default_value);
    }
  r.set("spp", 7).set("photon.importance", false);
  EXPECT_EQ(r.get_int("spp"), 7);
  EXPECT_EQ(r.get_float("spp"), 7.0) << "ltnGetFloat reads an INT";
  EXPECT_FALSE(r.get_bool("photon.importance"));
  // A string read stays valid until the object's next set, whatever else is read.
  const char *integrator = nullptr, *sampler = nullptr;
  ASSERT_EQ(ltnGetString(r.get(), "integrator", &integrator), LTN_ERROR_NONE);
  const std::string first = integrator;
  ASSERT_EQ(ltnGetString(r.get(), "light.sampler", &sampler), LTN_ERROR_NONE);
  EXPECT_EQ(std::string(integrator), first);
  // Wrong getter, unknown name.
  const char* text = nullptr;
  EXPECT_EQ(ltnGetString(m.get(), "roughness", &text), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("'roughness' has another type than ltnGetString reads"), std::string::npos);
  double v;
  EXPECT_EQ(ltnGetFloat(m.get(), "shininess", &v), LTN_ERROR_UNKNOWN_PARAMETER);
  take_error();
  EXPECT_EQ(ltnGetFloat(m.get(), "roughness", nullptr), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
}

// Two cameras, one scene: the renderer's camera gives exactly the image the
// scene gives with that camera, and NULL goes back to the scene's.
TEST(LiveObjects, ARendererRendersThroughItsOwnCamera) {
  LitFloor f;
  const float eye[3] = {1.5f, 2, 1.5f}, at[3] = {0, 0, 0};
  Camera side = look_at(f.d, eye, at, 0.8f);
  Renderer r = renderer(f.d, 16, 16, 2, 4, 7);
  r.render(f.s);
  const std::vector<float> top = r.framebuffer();
  r.set_camera(side);
  r.render(f.s);
  const std::vector<float> through_side = r.framebuffer();
  r.use_scene_camera();
  r.render(f.s);
  EXPECT_EQ(r.framebuffer(), top);
  f.s.set_camera(side);
  f.s.commit();
  r.render(f.s);
  EXPECT_EQ(r.framebuffer(), through_side) << "the renderer's camera is the scene's camera, used from the renderer";
  EXPECT_NE(through_side, top);
}

// A glTF placed by a transform: its bounds move by the translation, scale by
// the scale (the Cornell box spans x in [-1, 1]).
TEST(LiveObjects, AGltfIsPlacedByItsTransform) {
  Device d;
  Scene plain(d), placed(d);
  plain.load_gltf(scenes_dir() + "/cornell-box.gltf");
  const float t[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 10, 0, -5, 1};
  placed.load_gltf(scenes_dir() + "/cornell-box.gltf", "", t);
  plain.commit();
  placed.commit();
  const LTNSceneInfo a = plain.info(), b = placed.info();
  for (int k = 0; k < 3; ++k) {
    const float shift = k == 0 ? 10.0f : k == 2 ? -5.0f : 0.0f;
    EXPECT_NEAR(b.bounds_min[k], 2 * a.bounds_min[k] + shift, 1e-4) << k;
    EXPECT_NEAR(b.bounds_max[k], 2 * a.bounds_max[k] + shift, 1e-4) << k;
  }
  const float singular[16] = {};
  EXPECT_EQ(ltnSceneLoadGLTFTransformed(placed.get(), (scenes_dir() + "/cornell-box.gltf").c_str(), "", singular),
            LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("singular"), std::string::npos);
}

// Every statistic is enumerated with a type and read with its getter; the
// old struct's fields are all there by name.
TEST(LiveObjects, StatisticsAreNamedAndTyped) {
  LitFloor f;
  Renderer r = renderer(f.d, 8, 8, 3);
  double v;
  EXPECT_EQ(ltnGetStatisticFloat(r.get(), "samples", &v), LTN_ERROR_INVALID_OPERATION) << "nothing rendered yet";
  take_error();
  r.render(f.s);
  std::vector<LTNStatisticInfo> all = statistic_info();
  ASSERT_GE(all.size(), 27u);
  for (const LTNStatisticInfo& s : all) {
    EXPECT_NE(std::string(s.description), "") << s.name;
    if (s.type == LTN_TYPE_INT) EXPECT_GE(r.stat_int(s.name), 0) << s.name;
    else if (s.type == LTN_TYPE_FLOAT) EXPECT_GE(r.stat_float(s.name), 0.0) << s.name;
    else EXPECT_EQ(s.type, LTN_TYPE_STRING) << s.name;
  }
  EXPECT_EQ(r.stat_int("samples"), 8 * 8 * 3);
  EXPECT_EQ(r.stat_float("samples"), 8.0 * 8 * 3);
  EXPECT_EQ(r.stat_int("width"), 8);
  EXPECT_EQ(r.stat_string("light_sampler"), "power") << "the path integrator's sampler with one light";
  int64_t i;
  EXPECT_EQ(ltnGetStatisticInt(r.get(), "render_seconds", &i), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  EXPECT_EQ(ltnGetStatisticInt(r.get(), "frames", &i), LTN_ERROR_UNKNOWN_PARAMETER);
  EXPECT_NE(take_error().find("unknown statistic 'frames'"), std::string::npos);
  LTNStatisticInfo info;
  EXPECT_EQ(ltnGetStatisticInfo(int(all.size()), &info), 0);
  EXPECT_EQ(ltnGetStatisticInfo(0, nullptr), 0);
  EXPECT_EQ(take_error().find("NULL") != std::string::npos, true);
}
// The progress function runs on the rendering thread at each phase and pass,
// sees the samples grow, and cancels the render when it returns 0.
TEST(LiveObjects, ProgressFunctionSeesEveryPassAndCanCancel) {
  LitFloor f;
  Renderer r = renderer(f.d, 16, 16, 6);
  std::vector<LTNProgress> seen;
  r.on_progress([&](const LTNProgress& p) {
    seen.push_back(p);
    return true;
  });
  EXPECT_EQ(r.render(f.s), LTN_ERROR_NONE);
  int render_calls = 0;
  for (size_t k = 0; k < seen.size(); ++k) {
    if (seen[k].phase == LTN_PHASE_RENDER) ++render_calls;
    if (k) {
      EXPECT_GE(seen[k].samples, seen[k - 1].samples);
    }
  }
  EXPECT_GE(render_calls, 1) << "called in the render phase";
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back().samples, uint64_t(16 * 16 * 6)) << "the last call sees every sample";
  // Returning false cancels: the render stops with a valid image.
  int calls = 0;
  r.on_progress([&](const LTNProgress& p) { return !(p.phase == LTN_PHASE_RENDER && ++calls >= 1); });
  r.set("spp", 100000).commit();
  EXPECT_EQ(r.render(f.s), LTN_ERROR_CANCELLED);
  EXPECT_LT(r.stat_int("spp_done"), 100000);
  r.on_progress(nullptr);
}
