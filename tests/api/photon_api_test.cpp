// The photon integrator through the public API: bad parameters, a scene it
// cannot store photons in, statistics, determinism, top views.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "test_scenes.h"

using namespace test;

namespace {
struct Log {
  std::vector<std::string> lines;
  static void fn(void* user, const char* message) { static_cast<Log*>(user)->lines.push_back(message); }
};
}  // namespace

TEST(PhotonParameters, BadValuesAreRefused) {
  LTNDevice d = ltnNewDevice();
  LTNRenderer r = ltnNewRenderer(d);
  take_error();
  EXPECT_EQ(ltnSetFloat(r, "photon.q", 0), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("photon.q"), std::string::npos);
  EXPECT_EQ(ltnSetFloat(r, "photon.q", 1.5), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  EXPECT_EQ(ltnSetFloat(r, "photon.eps", 0), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  EXPECT_EQ(ltnSetFloat(r, "photon.eps", -1), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  EXPECT_EQ(ltnSetString(r, "photon.eps_mode", "sometimes"), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("clamp|discard"), std::string::npos);
  EXPECT_EQ(ltnSetBool(r, "photon.importance", 0), LTN_ERROR_NONE);
  EXPECT_EQ(ltnSetInt(r, "photon.importance", 3), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  ltnSetString(r, "integrator", "photon");
  ltnSetInt(r, "photon.count", 0);
  EXPECT_EQ(ltnCommit(r), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("photon.count = 0"), std::string::npos);
  ltnRelease(r);
  ltnRelease(d);
}

TEST(PhotonScene, NoDiffuseSurfaceWarnsAndRenders) {
  Device d;
  Log log;
  ltnSetDeviceLogFunction(d.get(), Log::fn, &log);
  Scene s(d);
  Material glass = new_material(d, "glass");
  glass.commit();
  int g = s.attach(glass);
  s.attach(mesh(d, sphere(0, 0, 0, 0.5f, 8, 16), g));
  Light light = new_light(d, "point");
  light.set("position", 0, 2, 0).set("strength", 1.0f).commit();
  s.attach(light);
  const float eye[3] = {0, 0, 3}, at[3] = {0, 0, 0};
  s.set_camera(look_at(d, eye, at, 0.8f));
  s.commit();
  Renderer r(d);
  r.set("integrator", "photon").set("width", 16).set("height", 16).set("spp", 1).commit();
  r.render(s);
  bool warned = false;
  for (const auto& l : log.lines) warned |= l.find("no diffuse surface") != std::string::npos;
  EXPECT_TRUE(warned);
  for (float v : r.framebuffer()) ASSERT_TRUE(std::isfinite(v));
}

// Issue 3: once photon won its benchmarks it became the default, so a host
// that names no integrator gets photon maps, and path only when it asks.
TEST(PhotonRender, IsTheDefaultIntegrator) {
  Device d;
  Scene s(d);
  s.load_gltf(scenes_dir() + "/cornell-glass.gltf");
  s.commit();
  Renderer unnamed(d);
  unnamed.set("width", 16).set("height", 12).set("spp", 1).set("photon.count", 5000).commit();
  unnamed.render(s);
  EXPECT_EQ(unnamed.stat_int("photons_traced"), 5000);
  EXPECT_GT(unnamed.stat_int("caustic_photons"), 0);
  Renderer path(d);
  path.set("integrator", "path").set("width", 16).set("height", 12).set("spp", 1).set("photon.count", 5000).commit();
  path.render(s);
  EXPECT_EQ(path.stat_int("photons_traced"), 0);
}

TEST(PhotonRender, StatisticsDeterminismAndTopView) {
  Device d;
  Scene s(d);
  s.load_gltf(scenes_dir() + "/cornell-glass.gltf");
  s.commit();
  std::vector<float> img[2];
  for (int i = 0; i < 2; ++i) {
    Renderer r(d);
    r.set("integrator", "photon").set("width", 32).set("height", 24).set("spp", 2).set("threads", i + 1);
    // A second set of maps for the second sample: retraced maps are the same at any thread count too.
    r.set("photon.count", 20000).set("photon.gather_rays", 4).set("photon.retrace_spp", 1).commit();
    r.render(s);
    img[i] = r.framebuffer();
    EXPECT_EQ(r.stat_int("photons_traced"), 2 * 20000);
    EXPECT_GT(r.stat_int("global_photons"), 0);
    EXPECT_GT(r.stat_int("caustic_photons"), 0);
    EXPECT_EQ(r.stat_int("photon_record_bytes"), 24);
    EXPECT_GT(r.stat_int("photon_map_bytes"), (r.stat_int("global_photons") + r.stat_int("caustic_photons")) * 24);
    EXPECT_GT(r.stat_int("importons"), 0);
    if (i == 0) {
      std::string path = ::testing::TempDir() + "/topview.png";
      r.write_image(::testing::TempDir() + "/photon.png");
      ASSERT_EQ(ltnWritePhotonTopView(r.get(), path.c_str(), 64), LTN_ERROR_NONE) << take_error();
      EXPECT_TRUE(std::ifstream(path).good());
      size_t count = 0;
      std::vector<float> xyz(30);
      ASSERT_EQ(ltnReadPhotons(r.get(), LTN_PHOTON_MAP_CAUSTIC, xyz.data(), 10, &count), LTN_ERROR_NONE);
      EXPECT_EQ(int64_t(count), r.stat_int("caustic_photons"));
      EXPECT_LT(xyz[1], 2.0f);  // inside the box
    }
  }
  EXPECT_EQ(img[0], img[1]) << "photon renders are the same at any thread count";
  Renderer path_only(d);
  path_only.set("integrator", "path").set("width", 8).set("height", 8).set("spp", 1).commit();
  path_only.render(s);
  EXPECT_EQ(ltnWritePhotonTopView(path_only.get(), "/tmp/x.png", 64), LTN_ERROR_INVALID_OPERATION);
  take_error();
}

// photon.retrace_spp: a render that traces a new, independent set of maps
// every few samples averages the sets, so the noise one set freezes into
// the image falls with their number. photon.visualize shows the maps'
// estimate alone, so most of the noise here is the maps' (64 camera samples
// antialias the rest). Against the mean of 256 sets of the same size (the
// same kernel bias), one set's squared error is its variance, and 16 sets'
// a 16th of it plus the pixels' own noise; measured: 0.09 of one set's
// (photon.retrace_maps = all).
namespace {
struct RetraceRender {
  std::vector<float> image;
  uint64_t traced = 0, global = 0;
};
RetraceRender render_retraced(Device& d, Scene& s, int spp, int retrace_spp, const char* maps, int seed, int count) {
  Renderer r(d);
  r.set("integrator", "photon").set("width", 32).set("height", 24).set("spp", spp).set("seed", seed);
  // Importance off: where photons are stored, so the estimates' kernel bias, must not depend on the seed.
  r.set("photon.visualize", true).set("photon.importance", false).set("photon.count", count);
  r.set("photon.retrace_spp", retrace_spp).set("photon.retrace_maps", maps).commit();
  r.render(s);
  return {r.framebuffer(), uint64_t(r.stat_int("photons_traced")), uint64_t(r.stat_int("global_photons"))};
}
// Squared error against `ref`, the lamp left out (its edge's noise is the pixel filter's).
double squared_error(const std::vector<float>& img, const std::vector<float>& ref) {
  double se = 0;
  for (size_t i = 0; i < ref.size(); i += 4) {
    if (ref[i] + ref[i + 1] + ref[i + 2] > 3) continue;
    for (int c = 0; c < 3; ++c) se += (img[i + c] - ref[i + c]) * (img[i + c] - ref[i + c]);
  }
  return se;
}
}  // namespace

TEST(PhotonRender, RetracedMapsAverageOutTheirNoise) {
  Device d;
  Scene s(d);
  s.load_gltf(scenes_dir() + "/cornell-box.gltf");
  s.commit();
  RetraceRender one = render_retraced(d, s, 64, 0, "none", 1, 2000);
  RetraceRender sixteen = render_retraced(d, s, 64, 4, "all", 1, 2000);
  RetraceRender ref = render_retraced(d, s, 1024, 4, "all", 2, 2000);
  EXPECT_EQ(one.traced, 2000u);
  EXPECT_EQ(sixteen.traced, 16 * 2000u);
  EXPECT_EQ(ref.traced, 256 * 2000u);
  double se_one = squared_error(one.image, ref.image), se_sixteen = squared_error(sixteen.image, ref.image);
  EXPECT_GT(se_one, 0);
  EXPECT_LT(se_sixteen, 0.25 * se_one) << "one set " << se_one << ", sixteen sets " << se_sixteen;
  // The caustic map alone has nothing to retrace in a box without glass:
  // the automatic schedule traces one set.
  EXPECT_EQ(render_retraced(d, s, 64, 0, "caustic", 1, 2000).traced, 2000u);
}

// photon.retrace_spp = 0 (the default) schedules new caustic sets by the
// rays rendering has traced, counted over all threads: the schedule and the
// image are the same at any thread count. At 32x24 with 20,000 trajectories
// a set costs about 100 samples per pixel's rays, so 240 spp retrace it.
TEST(PhotonRender, AutomaticRetraceIsTheSameAtAnyThreadCount) {
  Device d;
  Scene s(d);
  s.load_gltf(scenes_dir() + "/cornell-glass.gltf");
  s.commit();
  std::vector<float> img[2];
  uint64_t traced[2];
  for (int i = 0; i < 2; ++i) {
    Renderer r(d);
    r.set("integrator", "photon").set("width", 32).set("height", 24).set("spp", 240).set("threads", i + 1);
    r.set("photon.count", 20000).commit();
    r.render(s);
    img[i] = r.framebuffer();
    traced[i] = uint64_t(r.stat_int("photons_traced"));
  }
  EXPECT_GT(traced[0], 20000u) << "no caustic set was retraced";
  EXPECT_EQ(traced[0], traced[1]);
  EXPECT_EQ(img[0], img[1]);
}

// photon.retrace_maps = caustic (the default): the global map stays, the
// caustic map is retraced. The three renders share seed 1's global map and
// camera paths (visualize reads the maps where a path first meets a diffuse
// surface, so the paths do not depend on them); only the caustic sets
// differ: one, 16 (every 16 spp) and 256 (every sample, the reference). So
// the error left is the caustic map's frozen noise alone, and 16 sets must
// show at most a quarter of one set's squared error (a 16th is expected;
// measured: 0.107).
TEST(PhotonRender, RetracedCausticMapsAverageOutTheirNoise) {
  Device d;
  Scene s(d);
  s.load_gltf(scenes_dir() + "/cornell-glass.gltf");
  s.commit();
  RetraceRender one = render_retraced(d, s, 256, 0, "none", 1, 20000);
  RetraceRender sixteen = render_retraced(d, s, 256, 16, "caustic", 1, 20000);
  RetraceRender ref = render_retraced(d, s, 256, 1, "caustic", 1, 20000);
  EXPECT_EQ(one.traced, 20000u);
  EXPECT_EQ(sixteen.traced, 16 * 20000u);
  EXPECT_EQ(sixteen.global, one.global) << "the global map is not retraced";
  double se_one = squared_error(one.image, ref.image), se_sixteen = squared_error(sixteen.image, ref.image);
  EXPECT_GT(se_one, 0);
  EXPECT_LT(se_sixteen, 0.25 * se_one) << "one set " << se_one << ", sixteen sets " << se_sixteen;
}
