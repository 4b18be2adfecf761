// film_exposure (Cycles' film exposure): a linear scale of the image a host
// reads, applied to the colour and not to alpha.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "io/gltf_loader.h"
#include "render/params.h"
#include "render/renderer.h"
#include "render/settings.h"
#include "scene/scene.h"

using namespace lantern;

TEST(FilmExposure, TwoIsTwiceTheImageAtOne) {
  RTCDevice device = rtcNewDevice("verbose=0");
  {
    SceneDesc d;
    load_gltf(std::string(LANTERN_SCENES_DIR) + "/cornell-box.gltf", GltfLoadOptions{}, Warnings{}, d);
    auto scene = std::make_shared<const Scene>(device, d, Warnings{});
    auto render = [&](double exposure) {
      ParamSet p(&renderer_param_specs());
      p.set_string("integrator", "path");
      p.set_number("width", ParamType::Int, 32);
      p.set_number("height", ParamType::Int, 24);
      p.set_number("spp", ParamType::Int, 2);
      p.set_number("seed", ParamType::Int, 3);
      p.set_number("film_exposure", ParamType::Float, exposure);
      RenderJob job(scene, render_settings(p));
      job.run();
      std::vector<float> rgba(size_t(32) * 24 * 4);
      job.film().read_rgba(rgba.data(), false);
      return rgba;
    };
    const std::vector<float> one = render(1.0), two = render(2.0), zero = render(0.0);
    double sum = 0;
    for (size_t i = 0; i < one.size(); ++i) {
      const bool alpha = i % 4 == 3;
      // Scaling by 2 is exact in floating point: the images agree to the bit.
      ASSERT_EQ(two[i], alpha ? one[i] : 2.0f * one[i]) << "value " << i;
      ASSERT_EQ(zero[i], alpha ? 1.0f : 0.0f) << "value " << i;
      if (!alpha) sum += one[i];
    }
    EXPECT_GT(sum, 0.0);  // not a black image, where any scale would pass
  }
  rtcReleaseDevice(device);
}

TEST(FilmExposure, RangeIsCycles) {
  ParamSet p(&renderer_param_specs());
  EXPECT_EQ(render_settings(p).film_exposure, 1.0f);
  EXPECT_THROW(p.set_number("film_exposure", ParamType::Float, -0.1), Error);
  EXPECT_THROW(p.set_number("film_exposure", ParamType::Float, 10.5), Error);
  p.set_number("film_exposure", ParamType::Float, 10);
  EXPECT_EQ(render_settings(p).film_exposure, 10.0f);
}
