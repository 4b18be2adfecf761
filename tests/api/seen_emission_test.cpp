// More paths per sample in the pixels where the emission seen directly
// varies (render/seen_emission.h, camera.edge_paths): unbiased, and less
// noisy at a lamp's edge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_scenes.h"

using namespace test;

namespace {

// A lamp (radiance 10) whose edges cross the image at a slant, over a
// diffuse floor it lights, seen from above; the world is black.
void lamp_scene(Device& d, Scene& s) {
  Geometry floor;
  const float f[12] = {-5, 0, -5, -5, 0, 5, 5, 0, 5, 5, 0, -5};
  floor.quad(f);
  s.attach(mesh(d, floor, diffuse(d, s, 0.5f)));
  Geometry lamp;
  const float q[12] = {-0.3f, 1, -0.2f, 0.25f, 1, -0.35f, 0.35f, 1, 0.3f, -0.2f, 1, 0.25f};
  lamp.quad(q);
  s.attach(mesh(d, lamp, diffuse(d, s, 0.0f, 10.0f)));
  const float eye[3] = {0.05f, 2.2f, 1.3f}, at[3] = {0, 1, 0};  // looking down: the lit floor behind the lamp
  s.set_camera(look_at(d, eye, at, 1.0f));
  s.commit();
}

std::vector<float> render(Device& d, Scene& s, const char* integrator, int spp, int max_depth, int edge_paths,
                          uint32_t seed = 3) {
  Renderer r(d);
  r.set("integrator", integrator).set("width", 64).set("height", 48).set("spp", spp).set("path.max_depth", max_depth);
  r.set("seed", int64_t(seed)).set("camera.edge_paths", edge_paths).set("photon.count", 20000);
  r.commit();
  r.render(s);
  EXPECT_EQ(r.stat_int("photons_traced") > 0, std::string(integrator) == "photon") << integrator;
  return r.framebuffer();
}

double squared_error(const std::vector<float>& a, const std::vector<float>& b) {
  double e = 0;
  for (size_t i = 0; i < a.size(); i += 4) e += (a[i] - b[i]) * (a[i] - b[i]);
  return e;
}

}  // namespace

// Emission only (no bounce): against 4096 samples of one path each, the
// image's squared error at 16 spp falls with 8 paths per sample in the edge
// pixels; stratified over the pixel, the edge error of N rays falls as
// N^-1.5, so 8x the rays should give some 20x. Required: 4x. The sum of
// the image (the lamp's projected area) stays within the reference's noise.
TEST(SeenEmission, EdgePathsAntialiasALampWithoutBias) {
  Device d;
  Scene s(d);
  lamp_scene(d, s);
  const std::vector<float> ref = render(d, s, "path", 4096, 0, 1, 11);
  const std::vector<float> one = render(d, s, "path", 16, 0, 1);
  const std::vector<float> apart = render(d, s, "path", 16, 0, 8);
  const double e_one = squared_error(one, ref), e_apart = squared_error(apart, ref);
  std::printf("squared error at 16 spp: %.4f with one path per sample, %.4f with 8 in the edge pixels\n", e_one, e_apart);
  EXPECT_GT(e_one, 4 * e_apart);
  double sum_ref = 0, sum_apart = 0;
  for (size_t i = 0; i < ref.size(); i += 4) {
    sum_ref += ref[i];
    sum_apart += apart[i];
  }
  // About 70 edge pixels, each off by at most ~0.1 (10 x 128^-0.75 for 128 stratified rays).
  EXPECT_NEAR(sum_apart, sum_ref, 0.01 * sum_ref);
}

// With the whole light path, through both integrators: the image sum with
// 8 paths per sample at the edges agrees with one path per sample (the
// other pixels are bit-identical; the edge pixels differ by their noise).
// And where the rest of the light makes up for the emission's jump (glass
// in front of a wall that emits what the glass passes), more paths cost
// nothing in noise: Analytic.GlassSphereInUniformEnclosureChangesNothing.
TEST(SeenEmission, EdgePathsLeaveTheImageUnbiased) {
  Device d;
  Scene s(d);
  lamp_scene(d, s);
  for (const char* integrator : {"path", "photon"}) {
    const std::vector<float> one = render(d, s, integrator, 64, 32, 1), more = render(d, s, integrator, 64, 32, 8);
    double a = 0, b = 0;
    for (size_t i = 0; i < one.size(); i += 4) {
      a += one[i];
      b += more[i];
    }
    std::printf("%s: image sum %.4f with one path per sample, %.4f with 8 at the edges\n", integrator, a, b);
    EXPECT_NEAR(b, a, 0.01 * a) << integrator;
  }
}
