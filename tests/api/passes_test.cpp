// First-hit passes (ltnReadPass) against answers known exactly: a square
// facing a camera straight on at distance 2 has z = 2, normal +Z and albedo
// its base colour in every pixel it covers; a texture's albedo is the
// texture's mean.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "test_scenes.h"

using namespace test;

namespace {

// A 2 x 2 square at z = 0 facing +Z, filling the view of a camera at z = 2.
struct Facing {
  Device d;
  Scene s{d};
  Material m = new_material(d, "diffuse");
  explicit Facing(std::function<void(Material&)> material = nullptr) {
    m.set("base_color", 0.2f, 0.4f, 0.6f);
    if (material) material(m);
    m.commit();
    const int index = s.attach(m);
    Geometry g;
    const float q[12] = {-2, -2, 0, 2, -2, 0, 2, 2, 0, -2, 2, 0};
    g.quad(q);
    std::vector<float> uv = {0, 1, 1, 1, 1, 0, 0, 0};
    Mesh mesh = new_mesh(d);
    mesh.positions(g.positions).indices(g.indices).uvs(uv).set("material", index).commit();
    s.attach(mesh);
    Light sun = new_light(d, "sun");
    sun.set("direction", 0, 0, -1).commit();
    s.attach(sun);
    const float eye[3] = {0, 0, 2}, at[3] = {0, 0, 0};
    s.set_camera(look_at(d, eye, at, 1.0f));
    s.commit();
  }
  Renderer render(bool z, bool normal, bool albedo) {
    Renderer r = renderer(d, 16, 12, 4);
    r.set("use_pass_z", z).set("use_pass_normal", normal).set("use_pass_albedo", albedo).set("filter_type", "blackman_harris").commit();
    r.render(s);
    return r;
  }
};

}  // namespace

TEST(Passes, FirstHitPassesOfASquareFacingTheCamera) {
  Facing f;
  Renderer r = f.render(true, true, true);
  const std::vector<float> z = r.pass("z", 1), n = r.pass("normal", 3), a = r.pass("albedo", 3);
  ASSERT_EQ(z.size(), 16u * 12u);
  for (size_t i = 0; i < z.size(); ++i) {
    EXPECT_NEAR(z[i], 2.0f, 1e-4f) << "pixel " << i << ": the depth along the view axis is the same across a facing plane";
    EXPECT_NEAR(n[3 * i + 2], 1.0f, 1e-5f) << i;
    EXPECT_NEAR(a[3 * i], 0.2f, 1e-6f) << i;
    EXPECT_NEAR(a[3 * i + 1], 0.4f, 1e-6f) << i;
    EXPECT_NEAR(a[3 * i + 2], 0.6f, 1e-6f) << i;
  }
  EXPECT_EQ(r.pass("combined", 4), r.framebuffer()) << "combined is the framebuffer";
}

// The albedo reads textures: a checker of 0 and 1 (linear) averages 0.5 over
// the image, the sRGB base colour multiplying it.
TEST(Passes, AlbedoIncludesTextures) {
  std::vector<float> checker(8 * 8);
  for (int i = 0; i < 64; ++i) checker[size_t(i)] = float((i % 8 + i / 8) % 2);
  Facing f([&](Material& m) {
    m.set("base_color", 1.0f, 1.0f, 1.0f).set_image("base_color_texture", checker.data(), 8, 8, 1, LTN_COLORSPACE_LINEAR);
  });
  Renderer r = f.render(false, false, true);
  const std::vector<float> a = r.pass("albedo", 3);
  double mean = 0;
  for (size_t i = 0; i < a.size(); i += 3) mean += a[i] / double(a.size() / 3);
  EXPECT_NEAR(mean, 0.5, 0.08) << "16 x 12 pixels over an 8 x 8 checker";
  EXPECT_GT(*std::max_element(a.begin(), a.end()), 0.8f) << "the checker shows: a pixel mostly on a white square";
  EXPECT_LT(*std::min_element(a.begin(), a.end()), 0.2f);
}

TEST(Passes, APassNotKeptOrUnknownIsAClearError) {
  Facing f;
  Renderer r = f.render(true, false, false);
  std::vector<float> buf(16 * 12 * 3);
  EXPECT_EQ(ltnReadPass(r.get(), "normal", buf.data(), buf.size() * sizeof(float), LTN_ROWS_TOP_DOWN), LTN_ERROR_INVALID_OPERATION);
  EXPECT_NE(take_error().find("set use_pass_normal"), std::string::npos);
  EXPECT_EQ(ltnReadPass(r.get(), "mist", buf.data(), buf.size() * sizeof(float), LTN_ROWS_TOP_DOWN), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("unknown pass 'mist'"), std::string::npos);
  EXPECT_EQ(ltnReadPass(r.get(), "z", buf.data(), 16 * 12 * sizeof(float) - 1, LTN_ROWS_TOP_DOWN), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("pass z size"), std::string::npos);
  EXPECT_EQ(ltnReadPass(r.get(), "z", buf.data(), 16 * 12 * sizeof(float), LTN_ROWS_TOP_DOWN), LTN_ERROR_NONE);
}

// Passes cost nothing when off: the image is the same with and without them
// (their ray comes from the same sample and consumes no random number).
TEST(Passes, ThePassesLeaveTheImageAsItWas) {
  Facing f;
  EXPECT_EQ(f.render(false, false, false).framebuffer(), f.render(true, true, true).framebuffer());
}
