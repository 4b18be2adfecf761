// The render border (render/border.h) through a whole RenderJob: only the
// border is traced, its pixels are the full render's, the rest is 0.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cornell_fixture.h"
#include "io/gltf_loader.h"
#include "render/params.h"
#include "render/renderer.h"
#include "render/settings.h"
#include "scene/scene.h"

using namespace lantern;

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;
  RenderStats stats;
};

struct BorderFixture : CornellFixture {
  // A 40 x 30 render at 3 spp with the numeric parameters `sets` applied.
  Image render(const std::vector<std::pair<std::string, double>>& sets, const std::string& integrator = "path",
               int threads = 2) {
    ParamSet p(&renderer_param_specs());
    p.set_string("integrator", integrator);
    p.set_number("width", ParamType::Int, 40);
    p.set_number("height", ParamType::Int, 30);
    p.set_number("spp", ParamType::Int, 3);
    p.set_number("seed", ParamType::Int, 7);
    p.set_number("threads", ParamType::Int, threads);
    p.set_number("photon.count", ParamType::Int, 20000);
    p.set_number("light.photons", ParamType::Int, 20000);
    p.set_number("photon.retrace_spp", ParamType::Int, 1);  // retraced every sample: the schedule is the same
    for (const auto& [name, value] : sets) p.set_number(name, p.spec(name).type, value);
    RenderJob job(scene, render_settings(p));
    job.run();
    Image f;
    f.width = job.film().width();
    f.height = job.film().height();
    f.rgba.resize(size_t(f.width) * f.height * 4);
    job.film().read_rgba(f.rgba.data(), false);
    f.stats = job.stats();
    return f;
  }
};

// Blender's border: x 0.25..0.75 of 40 is columns 10..29; y 0.5..1.0 from
// the bottom of 30 is rows 15..29 from the bottom, the top rows 0..14.
const std::vector<std::pair<std::string, double>> kBorder = {
    {"use_border", 1}, {"border_min_x", 0.25}, {"border_max_x", 0.75}, {"border_min_y", 0.5}, {"border_max_y", 1.0}};
const PixelRect kInside{10, 0, 30, 15};

}  // namespace

TEST_F(BorderFixture, InsideIsTheFullRenderOutsideIsZero) {
  for (const std::string integrator : {"path", "photon"}) {
    SCOPED_TRACE(integrator);
    const Image full = render({}, integrator, 2);
    const Image part = render(kBorder, integrator, 1);  // another thread count too
    ASSERT_EQ(part.width, 40);
    ASSERT_EQ(part.height, 30);
    int inside = 0;
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 40; ++x) {
        const float* a = &full.rgba[(size_t(y) * 40 + x) * 4];
        const float* b = &part.rgba[(size_t(y) * 40 + x) * 4];
        if (kInside.contains(x, y)) {
          ++inside;
          ASSERT_EQ(std::memcmp(a, b, 4 * sizeof(float)), 0) << "pixel " << x << ", " << y << " differs from the full render";
          ASSERT_EQ(b[3], 1.0f);
        } else {
          for (int c = 0; c < 4; ++c) ASSERT_EQ(b[c], 0.0f) << "pixel " << x << ", " << y << " outside the border";
        }
      }
    EXPECT_EQ(inside, 20 * 15);
    // Only the border is traced: its samples, and fewer rays.
    EXPECT_EQ(part.stats.samples, uint64_t(20 * 15 * 3));
    EXPECT_EQ(full.stats.samples, uint64_t(40 * 30 * 3));
    EXPECT_LT(part.stats.rays, full.stats.rays);
  }
}

TEST_F(BorderFixture, CropToBorderDeliversTheBorderAlone) {
  const Image full = render({});
  std::vector<std::pair<std::string, double>> sets = kBorder;
  sets.push_back({"use_crop_to_border", 1});
  const Image crop = render(sets);
  ASSERT_EQ(crop.width, 20);
  ASSERT_EQ(crop.height, 15);
  for (int y = 0; y < 15; ++y)
    for (int x = 0; x < 20; ++x)
      ASSERT_EQ(std::memcmp(&crop.rgba[(size_t(y) * 20 + x) * 4],
                            &full.rgba[(size_t(y + kInside.y0) * 40 + x + kInside.x0) * 4], 4 * sizeof(float)),
                0)
          << "pixel " << x << ", " << y;
  // Crop without use_border is the whole frame, as in Blender.
  const Image whole = render({{"use_crop_to_border", 1}});
  EXPECT_EQ(whole.width, 40);
  EXPECT_EQ(whole.height, 30);
  EXPECT_EQ(whole.rgba, full.rgba);
}

TEST(Border, PixelsAsBlenderCountsThem) {
  RenderSettings s;
  s.width = 100;
  s.height = 50;
  PixelRect r = border_pixels(s);
  EXPECT_EQ(r.x0, 0);
  EXPECT_EQ(r.x1, 100);
  EXPECT_EQ(r.y0, 0);
  EXPECT_EQ(r.y1, 50);
  s.use_border = true;
  s.border_min_x = 0.105f;  // 10.5 -> 10
  s.border_max_x = 0.999f;  // 99.9 -> 99
  s.border_min_y = 0.0f;    // the bottom row ...
  s.border_max_y = 0.2f;    // ... up to row 10 from the bottom: the frame's rows 40..49
  r = border_pixels(s);
  EXPECT_EQ(r.x0, 10);
  EXPECT_EQ(r.x1, 99);
  EXPECT_EQ(r.y0, 40);
  EXPECT_EQ(r.y1, 50);
}

TEST(Border, EmptyBordersNameTheirParameters) {
  auto message = [](float min_x, float max_x, float min_y, float max_y) {
    ParamSet p(&renderer_param_specs());
    p.set_number("use_border", ParamType::Bool, 1);
    p.set_number("border_min_x", ParamType::Float, min_x);
    p.set_number("border_max_x", ParamType::Float, max_x);
    p.set_number("border_min_y", ParamType::Float, min_y);
    p.set_number("border_max_y", ParamType::Float, max_y);
    try {
      render_settings(p);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(0.6f, 0.4f, 0, 1).find("border_min_x = 0.6 is not below border_max_x = 0.4"), std::string::npos);
  EXPECT_NE(message(0.5f, 0.5f, 0, 1).find("border_min_x"), std::string::npos);
  EXPECT_NE(message(0, 1, 0.7f, 0.2f).find("border_min_y = 0.7 is not below border_max_y = 0.2"), std::string::npos);
  // 640 x 480 by default: 0.5..0.501 of the width holds no whole pixel.
  EXPECT_NE(message(0.5f, 0.501f, 0, 1).find("hold no whole pixel"), std::string::npos);
  EXPECT_EQ(message(0.2f, 0.4f, 0.1f, 0.9f), "");
  // Without use_border the values are not used and not refused (Blender keeps them).
  ParamSet off(&renderer_param_specs());
  off.set_number("border_min_x", ParamType::Float, 0.9);
  off.set_number("border_max_x", ParamType::Float, 0.1);
  EXPECT_NO_THROW(render_settings(off));
}
