// Light transport checked against answers known in closed form. Every scene
// is built through the public C API. Tolerances come from the estimator's
// noise at the sample counts used (seeds fixed), not from fitting results.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <utility>
#include <vector>

#include "test_scenes.h"

using namespace test;

namespace {

// Closed diffuse enclosure of albedo a emitting E everywhere: the radiance is
// E / (1 - a) everywhere (white furnace); a path tracer capped at D bounces
// sees E (1 - a^(D+1)) / (1 - a), which also checks the depth convention.
double furnace(float albedo, int max_depth, double& min_px, double& max_px) {
  Device d;
  Scene s(d);
  int m = diffuse(d, s, albedo, 1.0f);
  s.attach(mesh(d, box(-1, -1, -1, 1, 1, 1), m));
  const float eye[3] = {0.1f, 0.2f, 0.3f}, at[3] = {0.5f, -0.3f, -1};
  s.set_camera(look_at(d, eye, at, 1.2f));
  s.commit();
  Renderer r = renderer(d, 24, 24, 256, max_depth);
  r.render(s);
  ImageStats st = stats(r.framebuffer());
  min_px = st.min;
  max_px = st.max;
  double L = (st.mean[0] + st.mean[1] + st.mean[2]) / 3;
  std::printf("furnace albedo %.2f, max depth %d: mean %.5f, pixels %.4f..%.4f\n", albedo, max_depth, L, min_px, max_px);
  return L;
}

}  // namespace

TEST(Analytic, WhiteFurnaceHalfAlbedo) {
  double lo, hi;
  double L = furnace(0.5f, 100000, lo, hi);
  EXPECT_NEAR(L, 2.0, 0.02) << "E/(1-a) = 2";
  EXPECT_GT(lo, 2.0 * 0.9);
  EXPECT_LT(hi, 2.0 * 1.1);
}

TEST(Analytic, WhiteFurnaceHighAlbedo) {
  double lo, hi;
  double L = furnace(0.9f, 100000, lo, hi);
  EXPECT_NEAR(L, 10.0, 0.1) << "E/(1-a) = 10";
}

TEST(Analytic, FurnaceDepthCapIsATruncatedSeries) {
  double lo, hi;
  // D = 2 bounces: E (1 + a + a^2) = 1.75 for a = 0.5, with no roulette variance
  // (it starts after 3 bounces), so only light-sampling noise remains.
  double L = furnace(0.5f, 2, lo, hi);
  EXPECT_NEAR(L, 1.75, 0.0175);
  double L0 = furnace(0.5f, 0, lo, hi);
  EXPECT_NEAR(L0, 1.0, 1e-6) << "0 bounces: emission only";
  EXPECT_NEAR(lo, 1.0, 1e-6);
}

// Camera looking at the point below an emitter, from the side, with a narrow
// field of view so the whole image covers ~1 cm around the axis.
static double plane_radiance(Device& d, Scene& s) {
  const float eye[3] = {0, 0.5f, 2}, at[3] = {0, 0, 0};
  s.set_camera(look_at(d, eye, at, 0.01f));
  s.commit();
  Renderer r = renderer(d, 16, 16, 256);
  r.render(s);
  ImageStats st = stats(r.framebuffer());
  std::printf("plane radiance: %.5f\n", st.mean[0]);
  return st.mean[0];
}

static Geometry floor_plane() {
  Geometry g;
  const float q[12] = {-50, 0, -50, -50, 0, 50, 50, 0, 50, 50, 0, -50};
  g.quad(q);
  return g;
}

TEST(Analytic, PlaneUnderDiskLight) {
  Device d;
  Scene s(d);
  const float rho = 0.5f, L = 10, R = 0.5f, h = 1;
  s.attach(mesh(d, floor_plane(), diffuse(d, s, rho)));
  Light disk = new_light(d, "disk");
  disk.set("position", 0, h, 0).set("direction", 0, -1, 0).set("size_x", 2 * R).set("size_y", 2 * R).set("strength", L).commit();
  s.attach(disk);
  // E = pi L sin^2(theta), sin^2(theta) = R^2 / (R^2 + h^2); L_o = rho / pi * E
  double expected = rho * L * R * R / (R * R + h * h);
  EXPECT_NEAR(plane_radiance(d, s), expected, 0.01 * expected);
}

// Form factor from a point to a parallel rectangle h away with one corner
// straight across from it and the opposite corner at (a, b) in its plane:
// F = 1/(2 pi) [A/sqrt(1+A^2) atan(B/sqrt(1+A^2)) + B/sqrt(1+B^2) atan(A/sqrt(1+B^2))],
// A = a/h, B = b/h. It is odd in a and in b, so any rectangle [a0, a1] x
// [b0, b1] is the signed sum over its four corners.
static double corner_form_factor(double a, double b, double h) {
  double A = a / h, B = b / h;
  return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
          B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) / (2 * M_PI);
}
static double rectangle_form_factor(double a0, double a1, double b0, double b1, double h) {
  return corner_form_factor(a1, b1, h) - corner_form_factor(a0, b1, h) - corner_form_factor(a1, b0, h) +
         corner_form_factor(a0, b0, h);
}

TEST(Analytic, PlaneUnderEmissiveRectangle) {
  Device d;
  Scene s(d);
  const float rho = 0.7f, L = 5, a = 0.8f, b = 0.4f, h = 0.6f;
  s.attach(mesh(d, floor_plane(), diffuse(d, s, rho)));
  int lamp = diffuse(d, s, 0.0f, L);
  Geometry g;
  const float q[12] = {-a / 2, h, -b / 2, a / 2, h, -b / 2, a / 2, h, b / 2, -a / 2, h, b / 2};
  g.quad(q);
  s.attach(mesh(d, g, lamp));
  // E = pi L F at the point below the centre.
  double expected = rho / M_PI * (M_PI * L * rectangle_form_factor(-a / 2, a / 2, -b / 2, b / 2, h));
  EXPECT_NEAR(plane_radiance(d, s), expected, 0.01 * expected);
}

// A lamp hung 1 cm below a ceiling lights, with its back (mesh lights emit
// from both sides, as Cycles'), the ceiling in a band a few centimetres wide
// around it; rooms-10x10 hangs its lamps so. The camera looks up at that band
// beside the lamp, so the image mean is rho L F averaged over the ceiling it
// covers. Shadow rays once ran along wi for the unoffset distance and ended
// past the lamp: they hit it and it shadowed itself, which left the path
// tracer 5x too dark here and the photon integrator (no MIS with its gather
// rays then) nearly black. Both must match, and the photon integrator's MIS
// of 2 shadow rays with 4 gathering rays must be no noisier than the path
// tracer's 2 with 1.
TEST(Analytic, CeilingBesideTheBackOfAHangingLamp) {
  Device d;
  Scene s(d);
  const float rho = 0.7f, L = 10, h = 0.01f, half = 0.1f;
  int ceiling = diffuse(d, s, rho);
  int lamp = diffuse(d, s, 0.0f, L);
  Geometry c, l;
  const float ceiling_quad[12] = {-2, 1, -2, 2, 1, -2, 2, 1, 2, -2, 1, 2};
  const float lamp_quad[12] = {-half, 1 - h, -half, half, 1 - h, -half, half, 1 - h, half, -half, 1 - h, half};
  c.quad(ceiling_quad);
  l.quad(lamp_quad);
  s.attach(mesh(d, c, ceiling));
  s.attach(mesh(d, l, lamp));
  // Straight up from 10 cm below: the image is the ceiling square of half
  // width w = 0.1 tan(fov / 2) around (0.13, 1, 0), the lamp out of view.
  const float cx = 0.13f, fov = 0.3f;
  const float eye[3] = {cx, 0.9f, 0}, at[3] = {cx, 1, 0};
  s.set_camera(look_at(d, eye, at, fov, 1));
  s.commit();
  const double w = 0.1 * std::tan(0.5 * fov);
  double expected = 0;
  const int n = 64;  // midpoint rule over the square; F is smooth there
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double x = cx + w * (2 * (i + 0.5) / n - 1), z = w * (2 * (j + 0.5) / n - 1);
      expected += rho * L * rectangle_form_factor(-half - x, half - x, -half - z, half - z, h) / (n * n);
    }
  // Image mean and per-pixel noise (half the RMS difference of two seeds).
  auto measure = [&](const char* integrator, double& mean, double& noise) {
    std::vector<float> img[2];
    for (int k = 0; k < 2; ++k) {
      Renderer r(d);
      r.set("integrator", integrator).set("width", 32).set("height", 32).set("spp", 16).set("seed", int64_t(k + 1));
      r.set("photon.count", 20000).set("photon.gather_rays", 4).commit();
      r.render(s);
      img[k] = r.framebuffer();
    }
    double sum2 = 0, sum = 0;
    const size_t pixels = img[0].size() / 4;
    for (size_t i = 0; i < img[0].size(); i += 4) {
      sum2 += double(img[0][i] - img[1][i]) * (img[0][i] - img[1][i]);
      sum += 0.5 * (img[0][i] + img[1][i]);
    }
    mean = sum / pixels;
    noise = 0.5 * std::sqrt(sum2 / pixels);
    std::printf("%s: mean %.4f (expected %.4f), noise per pixel %.4f\n", integrator, mean, expected, noise);
    // The mean of 2 x 1024 pixels: its standard error is noise / sqrt(2048).
    EXPECT_NEAR(mean, expected, 4 * noise / std::sqrt(2.0 * pixels) + 0.002 * expected) << integrator;
  };
  double path_mean, path_noise, photon_mean, photon_noise;
  measure("path", path_mean, path_noise);
  measure("photon", photon_mean, photon_noise);
  EXPECT_LT(photon_noise, path_noise);
}

// A spot lamp h above the plane, its axis tilted 30 degrees from the point
// straight below, well inside its 90-degree cone (no blend there): that point
// receives I cos(30) / h^2 with Cycles 3.x's mask (times the cosine to the
// axis, spot_axis_cosine on, the default) and I / h^2 with Cycles 4.x's.
TEST(Analytic, SpotMaskWithAndWithoutTheCosineToItsAxis) {
  const float rho = 0.5f, I = 4, h = 1.5f;
  const double tilt = M_PI / 6;
  for (bool axis_cosine : {true, false}) {
    Device d;
    Scene s(d);
    s.attach(mesh(d, floor_plane(), diffuse(d, s, rho)));
    Light spot = new_light(d, "spot");
    spot.set("position", 0, h, 0).set("direction", float(std::sin(tilt)), float(-std::cos(tilt)), 0);
    spot.set("spot_size", float(M_PI / 2)).set("spot_blend", 0.1f).set("strength", I);
    spot.set("spot_axis_cosine", axis_cosine).commit();
    s.attach(spot);
    const double expected = rho / M_PI * I / (h * h) * (axis_cosine ? std::cos(tilt) : 1.0);
    EXPECT_NEAR(plane_radiance(d, s), expected, 0.005 * expected) << "spot_axis_cosine " << axis_cosine;
  }
}

TEST(Analytic, SunOnAPlane) {
  Device d;
  Scene s(d);
  const float rho = 0.6f, E = 3;
  s.attach(mesh(d, floor_plane(), diffuse(d, s, rho)));
  Light sun = new_light(d, "sun");
  sun.set("direction", 0, -1, 0).set("strength", E).set("angle", 0.00918f).commit();
  s.attach(sun);
  double expected = rho / M_PI * E;  // the cone's cosine falloff is 1 - 5e-6
  EXPECT_NEAR(plane_radiance(d, s), expected, 0.01 * expected);
}

// A glass sphere inside a uniformly emitting, black enclosure: every path
// ends on the enclosure, so glass must return exactly its radiance. Roulette
// is off, so any loss or gain shows up pixel by pixel.
// A sphere of the scene's material `m` inside a black box that emits 1
// everywhere, 32 x 32 pixels of the path tracer without roulette: every path
// ends on the box, so whatever keeps its energy returns exactly 1.
static ImageStats in_uniform_enclosure(Device& d, Scene& s, int m, float radius, int spp) {
  s.attach(mesh(d, box(-2, -2, -2, 2, 2, 2), diffuse(d, s, 0.0f, 1.0f)));
  s.attach(mesh(d, sphere(0, 0, 0, radius), m));
  const float eye[3] = {0.05f, 0.1f, 1.9f}, at[3] = {0, 0, 0};
  s.set_camera(look_at(d, eye, at, 0.9f));
  s.commit();
  Renderer r(d);
  r.set("integrator", "path").set("width", 32).set("height", 32).set("spp", spp).set("path.max_depth", 1000).set("path.rr_depth", 100000).commit();
  r.render(s);
  return stats(r.framebuffer());
}

TEST(Analytic, GlassSphereInUniformEnclosureChangesNothing) {
  Device d;
  Scene s(d);
  Material glass = new_material(d, "glass");
  glass.set("base_color", 1.0f, 1.0f, 1.0f).set("ior", 1.5f).commit();
  ImageStats st = in_uniform_enclosure(d, s, s.attach(glass), 0.7f, 16);
  std::printf("glass in enclosure: mean %.6f, pixels %.6f..%.6f\n", st.mean[0], st.min, st.max);
  EXPECT_NEAR(st.mean[0], 1.0, 1e-3);
  EXPECT_GT(st.min, 0.995);
  EXPECT_LT(st.max, 1.005);
}

// Principled v2 (Blender 4.x) in the same enclosure: a rough white metal,
// a rough white glass and a white base under the specular layer, coat and
// sheen all return the enclosure's radiance, because Cycles' multiple-
// scattering compensation and layering keep their energy (the core's
// furnace tests, principled_v2_test.cpp, check each lobe; this is the whole
// renderer). Noise: 64 spp over 1024 pixels, a mean good to ~0.2%; the
// tables allow 1% (metal) to 1.5% (glass).
TEST(Analytic, PrincipledV2SpheresInUniformEnclosureKeepTheirEnergy) {
  struct Case {
    const char* name;
    std::vector<std::pair<const char*, float>> floats;
    double tolerance;
  } cases[] = {{"white metal, roughness 0.7", {{"metallic", 1}, {"roughness", 0.7f}}, 0.01},
               {"white glass, roughness 0.5", {{"transmission", 1}, {"roughness", 0.5f}}, 0.015},
               {"specular over white diffuse", {{"roughness", 0.4f}}, 0.01},
               {"sheen over white diffuse", {{"sheen_weight", 1}, {"specular_ior_level", 0}}, 0.005}};
  for (const Case& c : cases) {
    Device d;
    Scene s(d);
    Material m = new_material(d, "principled_v2");
    m.set("base_color", 1.0f, 1.0f, 1.0f);
    for (const auto& [name, v] : c.floats) m.set(name, v);
    m.commit();
    ImageStats st = in_uniform_enclosure(d, s, s.attach(m), 0.9f, 64);
    std::printf("principled_v2 %s in enclosure: mean %.5f, pixels %.4f..%.4f\n", c.name, st.mean[0], st.min, st.max);
    EXPECT_NEAR(st.mean[0], 1.0, c.tolerance) << c.name;
  }
}

// A point light of I candela, d metres above a diffuse plane of albedo rho,
// from a glTF file: L = rho / pi * (I / 683) / d^2.
TEST(Analytic, PointLightUnitsFromGLTF) {
  const double I = 2000, dist = 2, rho = 0.5;
  std::string path = ::testing::TempDir() + "/point_units.gltf";
  {
    std::ofstream f(path);
    // one quad y = 0: 4 float3 positions + 6 uint32 indices in a data URI
    float pos[12] = {-50, 0, -50, -50, 0, 50, 50, 0, 50, 50, 0, -50};
    uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
    std::string bytes(reinterpret_cast<const char*>(pos), sizeof pos);
    bytes.append(reinterpret_cast<const char*>(idx), sizeof idx);
    std::string enc = base64(bytes);
    char buf[4096];
    std::snprintf(buf, sizeof buf, R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1,2]}],
"nodes":[{"mesh":0},{"translation":[0,%g,0],"extensions":{"KHR_lights_punctual":{"light":0}}},
 {"camera":0,"matrix":[1,0,0,0, 0,0.970143,-0.242536,0, 0,0.242536,0.970143,0, 0,0.5,2,1]}],
"cameras":[{"type":"perspective","perspective":{"yfov":0.01,"znear":0.01}}],
"extensionsUsed":["KHR_lights_punctual"],
"extensions":{"KHR_lights_punctual":{"lights":[{"type":"point","intensity":%g}]}},
"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[%g,%g,%g,1],"metallicFactor":0},"extras":{"lantern_bsdf":"diffuse"}}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-50,0,-50],"max":[50,0,50]},
 {"bufferView":1,"componentType":5125,"count":6,"type":"SCALAR"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":24}],
"buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,%s"}]})",
                  dist, I, rho, rho, rho, enc.c_str());
    f << buf;
  }
  Device d;
  Scene s(d);
  s.load_gltf(path);
  s.commit();
  Renderer r = renderer(d, 16, 16, 64);
  r.render(s);
  double expected = rho / M_PI * (I / 683) / (dist * dist);
  double measured = stats(r.framebuffer()).mean[0];
  std::printf("point light: %.6f, expected %.6f\n", measured, expected);
  EXPECT_NEAR(measured, expected, 0.01 * expected);
}

TEST(Determinism, SameImageAtAnyThreadCount) {
  Device d;
  Scene s(d);
  s.load_gltf(scenes_dir() + "/cornell-glass.gltf");
  s.commit();
  std::vector<float> images[3];
  int threads[3] = {1, 2, 3};
  for (int i = 0; i < 3; ++i) {
    Renderer r(d);
    r.set("integrator", "path").set("width", 48).set("height", 36).set("spp", 8).set("seed", 42).set("threads", threads[i]).commit();
    r.render(s);
    images[i] = r.framebuffer();
  }
  EXPECT_EQ(images[0], images[1]);
  EXPECT_EQ(images[0], images[2]);
  Renderer other(d);
  other.set("integrator", "path").set("width", 48).set("height", 36).set("spp", 8).set("seed", 43).commit();
  other.render(s);
  EXPECT_NE(images[0], other.framebuffer()) << "the seed must matter";
}
