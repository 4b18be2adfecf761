// Material textures through the C API (emission_texture, normal_texture,
// alpha and alpha_mode), each against an answer known in closed form. The
// images are written here as PFM (float: read as stored, no sRGB decoding).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "test_scenes.h"

using namespace test;

namespace {

// A constant RGB image of w x h texels as a little-endian PFM file.
std::string constant_pfm(const std::string& name, float r, float g, float b, int w = 2, int h = 2) {
  std::string path = std::string(::testing::TempDir()) + "/" + name + ".pfm";
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fprintf(f, "PF\n%d %d\n-1.0\n", w, h);
  for (int i = 0; i < w * h; ++i) {
    float px[3] = {r, g, b};
    std::fwrite(px, sizeof(float), 3, f);
  }
  std::fclose(f);
  return path;
}

// A unit quad in the plane z = `z`, facing +z, uv (0,0)..(1,1) with u along +x.
Mesh textured_quad(const Device& d, float z, float half, int material) {
  std::vector<float> p = {-half, -half, z, half, -half, z, half, half, z, -half, half, z};
  std::vector<float> uv = {0, 1, 1, 1, 1, 0, 0, 0};
  std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3};
  Mesh m = new_mesh(d);
  check(ltnSetMeshBuffer(m.get(), LTN_BUFFER_POSITION, p.data(), 4));
  check(ltnSetMeshBuffer(m.get(), LTN_BUFFER_UV, uv.data(), 4));
  check(ltnSetMeshBuffer(m.get(), LTN_BUFFER_INDEX, idx.data(), 2));
  m.set("material", material);
  m.commit();
  return m;
}

// Mean of the image's red channel, seen straight down the -z axis from z = 3.
double mean_red(const Device& d, Scene& s, int spp) {
  const float eye[3] = {0, 0, 3}, at[3] = {0, 0, 0};
  s.set_camera(look_at(d, eye, at, 0.3f, 0));
  s.commit();
  Renderer r = renderer(d, 24, 24, spp);
  r.render(s);
  return stats(r.framebuffer()).mean[0];
}

TEST(MaterialTextures, EmissionTextureMultipliesEmission) {
  Device d;
  Scene s(d);
  Material m = new_material(d, "diffuse");
  m.set("base_color", 0.0f, 0.0f, 0.0f).set("emission", 2.0f, 2.0f, 2.0f);
  m.set("emission_texture", constant_pfm("emission", 0.25f, 0.5f, 1.0f).c_str()).commit();
  s.attach(textured_quad(d, 0, 2, s.attach(m)));
  EXPECT_NEAR(mean_red(d, s, 4), 2 * 0.25, 1e-4);  // the camera sees only the quad
}

// A 512 x 512 one-texel checker of 0 and 1 as emission, filling a 24 x 24
// image (about 20 texels per pixel) at 1 sample per pixel. Filtered
// (texture.filter, the default: a 1-pixel footprint at 1 spp) every pixel
// reads the checker's mean, 0.5, from the MIP pyramid; point-sampled, each
// pixel is a bilinear blend of four texels at a random place: 0.5 - 2 (ax -
// 0.5)(ay - 0.5), whose spread is 1/6.
TEST(MaterialTextures, DistantDetailIsFilteredFromMipLevelsNotAliased) {
  std::string path = std::string(::testing::TempDir()) + "/checker512.pfm";
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fprintf(f, "PF\n512 512\n-1.0\n");
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      float v = float((x + y) % 2), px[3] = {v, v, v};
      std::fwrite(px, sizeof(float), 3, f);
    }
  std::fclose(f);
  for (int filter : {1, 0}) {
    Device d;
    Scene s(d);
    Material m = new_material(d, "diffuse");
    m.set("base_color", 0.0f, 0.0f, 0.0f).set("emission", 1.0f, 1.0f, 1.0f).set("emission_texture", path.c_str()).commit();
    s.attach(textured_quad(d, 0, 2, s.attach(m)));
    const float eye[3] = {0, 0, 3}, at[3] = {0, 0, 0};
    s.set_camera(look_at(d, eye, at, 1.1f, 0));  // the quad fills the view
    s.commit();
    Renderer r = renderer(d, 24, 24, 1);
    r.set("texture.filter", filter).set("camera.edge_paths", 1).commit();  // one path per pixel: the texture's own spread
    r.render(s);
    std::vector<float> img = r.framebuffer();
    double sum = 0, sum2 = 0;
    size_t n = img.size() / 4;
    for (size_t i = 0; i < n; ++i) {
      sum += img[4 * i];
      sum2 += double(img[4 * i]) * img[4 * i];
    }
    double mean = sum / n, spread = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
    if (filter) {
      EXPECT_NEAR(mean, 0.5, 0.02);
      EXPECT_LT(spread, 0.05) << "filtered pixels should all read the mean";
    } else {
      EXPECT_NEAR(mean, 0.5, 0.05);  // 576 samples of spread 1/6: 7 standard errors
      EXPECT_GT(spread, 0.12) << "point samples of a fine checker should scatter";
    }
  }
}

// A constant tangent-space normal tilted 30 degrees towards +u, under a sun
// straight above: the diffuse radiance is rho / pi x E x cos 30.
TEST(MaterialTextures, NormalMapTiltsTheShadingNormal) {
  Device d;
  Scene s(d);
  const float rho = 0.8f, E = 2, tilt = float(M_PI) / 6;
  Material m = new_material(d, "diffuse");
  float nx = std::sin(tilt), nz = std::cos(tilt);
  m.set("base_color", rho, rho, rho)
      .set("normal_texture", constant_pfm("normal", 0.5f * (nx + 1), 0.5f, 0.5f * (nz + 1)).c_str())
      .commit();
  s.attach(textured_quad(d, 0, 2, s.attach(m)));
  Light sun = new_light(d, "sun");
  sun.set("direction", 0, 0, -1).set("strength", E).set("angle", 0.0f).commit();
  s.attach(sun);
  double expected = rho / M_PI * E * std::cos(tilt);
  double flat = rho / M_PI * E;
  double got = mean_red(d, s, 4);
  std::printf("normal map: %.5f (expected %.5f, unmapped %.5f)\n", got, expected, flat);
  EXPECT_NEAR(got, expected, 1e-3 * expected);
}

// A black quad of coverage alpha in front of an emitter of radiance 1.
double through_coverage(float alpha, const char* mode, int spp) {
  Device d;
  Scene s(d);
  int back = diffuse(d, s, 0.0f, 1.0f);
  Material m = new_material(d, "diffuse");
  m.set("base_color", 0.0f, 0.0f, 0.0f).set("alpha", alpha).set("alpha_mode", mode).commit();
  s.attach(textured_quad(d, 0, 2, back));
  s.attach(textured_quad(d, 1, 2, s.attach(m)));
  return mean_red(d, s, spp);
}

TEST(MaterialTextures, AlphaMaskCutsOutAndBlendIsStochasticCoverage) {
  EXPECT_NEAR(through_coverage(0.3f, "mask", 2), 1.0, 1e-6);  // below the 0.5 cutoff: not there
  EXPECT_NEAR(through_coverage(0.6f, "mask", 2), 0.0, 1e-6);  // above it: opaque and black
  EXPECT_NEAR(through_coverage(0.3f, "opaque", 2), 0.0, 1e-6);
  // Blend: each camera ray passes with probability 0.7, independently: over
  // 24 x 24 pixels x 64 samples the mean's standard deviation is
  // sqrt(0.7 x 0.3 / 36864) = 0.0024; the bound is 5 of them.
  double blend = through_coverage(0.3f, "blend", 64);
  std::printf("alpha blend 0.3: %.5f passes (expected 0.7)\n", blend);
  EXPECT_NEAR(blend, 0.7, 5 * 0.0024);
}

TEST(MaterialTextures, BadTextureParametersAreRefused) {
  Device d;
  // Refused at the set, as every value on its own (lantern.h).
  Material m = new_material(d, "principled");
  EXPECT_EQ(ltnSetString(m.get(), "alpha_mode", "sometimes"), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("alpha_mode"), std::string::npos);
  Material a = new_material(d, "principled");
  EXPECT_EQ(ltnSetFloat(a.get(), "alpha", 1.5f), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("alpha"), std::string::npos);
  EXPECT_EQ(ltnCommit(a.get()), LTN_ERROR_NONE) << "the material keeps alpha 1";
}

}  // namespace

// ---- images from memory, the data slots and the second UV set ---------------
namespace {

double emission_mean(const std::function<void(Material&)>& texture, const Geometry* uv1 = nullptr) {
  Device d;
  Scene s(d);
  Material m = new_material(d, "diffuse");
  m.set("base_color", 0.0f, 0.0f, 0.0f).set("emission", 2.0f, 2.0f, 2.0f);
  texture(m);
  m.commit();
  Mesh q = textured_quad(d, 0, 2, s.attach(m));
  if (uv1) {
    q.set_buffer(LTN_BUFFER_UV1, uv1->positions.data(), uv1->positions.size() / 2);
    q.commit();
  }
  s.attach(q);
  return mean_red(d, s, 4);
}

}  // namespace

// The same texels from memory as from a file give the same image.
TEST(MaterialTextures, AnImageFromMemoryEqualsTheSameImageFromAFile) {
  const double from_file = emission_mean([](Material& m) { m.set("emission_texture", constant_pfm("mem", 0.25f, 0.5f, 1.0f).c_str()); });
  const std::vector<float> px = {0.25f, 0.5f, 1.0f, 0.25f, 0.5f, 1.0f, 0.25f, 0.5f, 1.0f, 0.25f, 0.5f, 1.0f};
  const double from_memory = emission_mean([&](Material& m) {
    m.set_image("emission_texture", px.data(), 2, 2, 3, LTN_COLORSPACE_LINEAR);
    EXPECT_EQ(m.get_string("emission_texture"), "<memory>");
  });
  EXPECT_NEAR(from_memory, from_file, 1e-6);
  EXPECT_NEAR(from_memory, 2 * 0.25, 1e-4);
}

// Every format the header says images are read from: an image of constant
// 0.3 written by ltnWriteImage in each (float formats linear, 8-bit ones
// sRGB-encoded) and read back as an emission texture gives 2 x 0.3, within
// an 8-bit sRGB step (0.3 is encoded as 149/255: +-0.4% in linear).
TEST(MaterialTextures, EveryDocumentedImageFormatIsRead) {
  for (const char* ext : {".png", ".jpg", ".exr", ".hdr", ".tif", ".tga", ".bmp"}) {
    const std::string path = std::string(::testing::TempDir()) + "/constant" + ext;
    {
      Device d;
      Scene s(d);
      Material m = new_material(d, "diffuse");
      m.set("base_color", 0.0f, 0.0f, 0.0f).set("emission", 0.3f, 0.3f, 0.3f).commit();
      s.attach(textured_quad(d, 0, 2, s.attach(m)));
      const float eye[3] = {0, 0, 3}, at[3] = {0, 0, 0};
      s.set_camera(look_at(d, eye, at, 0.3f, 0));
      s.commit();
      Renderer r = renderer(d, 8, 8, 1);
      r.render(s);
      r.write_image(path);
    }
    const double mean = emission_mean([&](Material& m) { m.set("emission_texture", path.c_str()); });
    EXPECT_NEAR(mean, 0.6, 0.6 * 0.006) << ext;
  }
}

// sRGB texels are decoded (0.5 -> 0.2140), linear ones are not; grey images
// fill all three channels.
TEST(MaterialTextures, MemoryImagesHonourTheirColourSpace) {
  const float grey[4] = {0.5f, 0.5f, 0.5f, 0.5f};
  const double srgb = emission_mean([&](Material& m) { m.set_image("emission_texture", grey, 2, 2, 1, LTN_COLORSPACE_SRGB); });
  const double linear = emission_mean([&](Material& m) { m.set_image("emission_texture", grey, 2, 2, 1, LTN_COLORSPACE_LINEAR); });
  EXPECT_NEAR(srgb, 2 * 0.21404, 1e-3);
  EXPECT_NEAR(linear, 2 * 0.5, 1e-4);
}

// Rows: an image 1 texel wide, 2 high, white on top. Seen from above with +Y
// up, the top half of the picture is white when the rows are given top down,
// and the bottom half when the same buffer is said to be bottom up (Blender's
// Image.pixels order).
TEST(MaterialTextures, MemoryImageRowOrderIsHonoured) {
  for (LTNRowOrder order : {LTN_ROWS_TOP_DOWN, LTN_ROWS_BOTTOM_UP}) {
    Device d;
    Scene s(d);
    const float px[2] = {1.0f, 0.0f};  // the buffer's first row is white
    Material m = new_material(d, "diffuse");
    m.set("base_color", 0.0f, 0.0f, 0.0f).set("emission", 1.0f, 1.0f, 1.0f).set_image("emission_texture", px, 1, 2, 1, LTN_COLORSPACE_LINEAR, order);
    m.commit();
    s.attach(textured_quad(d, 0, 0.45f, s.attach(m)));  // about what the camera sees
    const float eye[3] = {0, 0, 3}, at[3] = {0, 0, 0};
    s.set_camera(look_at(d, eye, at, 0.3f, 0));
    s.commit();
    Renderer r = renderer(d, 24, 24, 4);
    r.render(s);
    std::vector<float> img = r.framebuffer();
    double top = 0, bottom = 0;
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 24; ++x) (y < 12 ? top : bottom) += img[4 * (size_t(y) * 24 + x)] / (12.0 * 24);
    if (order == LTN_ROWS_TOP_DOWN) EXPECT_GT(top, bottom + 0.3) << "top " << top << " bottom " << bottom;
    else EXPECT_GT(bottom, top + 0.3) << "top " << top << " bottom " << bottom;
  }
}

// emission_texture_uv = 1 reads the UV1 buffer. UV holds one point on the
// image's white left texel; UV1 spans the whole image (half white).
TEST(MaterialTextures, TheSecondUvSetIsReadWhereASlotAsksForIt) {
  Geometry uv1;
  uv1.positions = {0, 1, 1, 1, 1, 0, 0, 0};
  const float px[2] = {1.0f, 0.0f};  // 2 x 1: white, black
  auto with_uv = [&](int set) {
    return emission_mean(
        [&](Material& m) {
          m.set_image("emission_texture", px, 2, 1, 1, LTN_COLORSPACE_LINEAR).set("emission_texture_uv", set);
        },
        &uv1);
  };
  // textured_quad's UV runs over the whole image too; make UV point at the
  // white texel by giving the quad a constant UV instead.
  const double uv0 = emission_mean([&](Material& m) { m.set_image("emission_texture", px, 2, 1, 1, LTN_COLORSPACE_LINEAR); });
  const double uv_one = with_uv(1);
  std::printf("emission through UV: %.4f, through UV1: %.4f\n", uv0, uv_one);
  EXPECT_NEAR(uv_one, uv0, 1e-6) << "UV1 equals UV here, so the images must agree";
  Geometry white_corner;  // UV1 at the white texel's centre everywhere
  white_corner.positions = {0.25f, 0.5f, 0.25f, 0.5f, 0.25f, 0.5f, 0.25f, 0.5f};
  const double at_white = emission_mean(
      [&](Material& m) { m.set_image("emission_texture", px, 2, 1, 1, LTN_COLORSPACE_LINEAR).set("emission_texture_uv", 1); },
      &white_corner);
  const double uv_zero = emission_mean(
      [&](Material& m) { m.set_image("emission_texture", px, 2, 1, 1, LTN_COLORSPACE_LINEAR).set("emission_texture_uv", 0); },
      &white_corner);
  EXPECT_NEAR(at_white, 2.0, 1e-3) << "UV1 names the white texel";
  EXPECT_NEAR(uv_zero, uv0, 1e-6) << "slot on UV 0 ignores UV1";
  EXPECT_NEAR(uv0, 2 * 0.5, 0.05) << "the whole image: half white";
}

// metallic_roughness_texture's B multiplies metallic: metallic 1 times a
// texture of B = 0 is the dielectric; transmission_texture's R multiplies
// transmission the same way.
TEST(MaterialTextures, DataTexturesMultiplyTheirFactors) {
  auto lit = [](const char* factor, float value, const char* slot, const float* texel) {
    Device d;
    Scene s(d);
    Material m = new_material(d, "principled");
    m.set("base_color", 0.8f, 0.3f, 0.1f).set("roughness", 0.4f).set(factor, value);
    if (slot) m.set_image(slot, texel, 1, 1, 3, LTN_COLORSPACE_LINEAR);
    m.commit();
    s.attach(textured_quad(d, 0, 2, s.attach(m)));
    Light sun = new_light(d, "sun");
    sun.set("direction", 0.3f, 0.2f, -1.0f).set("strength", 2.0f).commit();
    s.attach(sun);
    return mean_red(d, s, 8);
  };
  const float no_metal[3] = {1, 1, 0}, full[3] = {1, 1, 1};
  const double dielectric = lit("metallic", 0, nullptr, nullptr);
  const double metal = lit("metallic", 1, nullptr, nullptr);
  EXPECT_GT(std::abs(metal - dielectric), 0.01) << "the scene tells metal from dielectric";
  EXPECT_NEAR(lit("metallic", 1, "metallic_roughness_texture", no_metal), dielectric, 1e-4);
  EXPECT_NEAR(lit("metallic", 1, "metallic_roughness_texture", full), metal, 1e-4);
  const float opaque[3] = {0, 0, 0};
  const double solid = lit("transmission", 0, nullptr, nullptr);
  EXPECT_GT(std::abs(lit("transmission", 1, nullptr, nullptr) - solid), 0.01);
  EXPECT_NEAR(lit("transmission", 1, "transmission_texture", opaque), solid, 1e-4);
}

TEST(MaterialTextures, BadMemoryImagesAreRefusedByName) {
  Device d;
  Material m = new_material(d, "diffuse");
  const float px[4] = {0, 0, 0, 0};
  EXPECT_EQ(ltnSetMaterialImage(m.get(), "albedo_texture", px, 1, 1, 1, LTN_ROWS_TOP_DOWN, LTN_COLORSPACE_SRGB), LTN_ERROR_UNKNOWN_PARAMETER);
  EXPECT_NE(take_error().find("base_color_texture"), std::string::npos) << "the known slots are listed";
  EXPECT_EQ(ltnSetMaterialImage(m.get(), "base_color_texture", px, 0, 1, 1, LTN_ROWS_TOP_DOWN, LTN_COLORSPACE_SRGB), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("0 x 1"), std::string::npos);
  EXPECT_EQ(ltnSetMaterialImage(m.get(), "base_color_texture", px, 1, 1, 5, LTN_ROWS_TOP_DOWN, LTN_COLORSPACE_SRGB), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("channels = 5"), std::string::npos);
  const float nan_px[1] = {NAN};
  EXPECT_EQ(ltnSetMaterialImage(m.get(), "base_color_texture", nan_px, 1, 1, 1, LTN_ROWS_TOP_DOWN, LTN_COLORSPACE_SRGB), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("NaN"), std::string::npos);
  EXPECT_EQ(ltnSetMaterialImage(m.get(), "base_color_texture", nullptr, 1, 1, 1, LTN_ROWS_TOP_DOWN, LTN_COLORSPACE_SRGB), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
}
