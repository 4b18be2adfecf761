// The pixel filter's importance sampling (core/sample/pixel_filter.h) against
// the filters as Cycles defines them (scene/film.cpp), written out here
// again in Cycles' own form so the test does not reuse the code it checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "render/params.h"
#include "render/settings.h"
#include "sample/pixel_filter.h"
#include "sample/sampler.h"

using namespace lantern;

namespace {

const double kPi = 3.14159265358979323846;

// Cycles: filter_table() widens the table (Gaussian x3, Blackman-Harris x2)
// and evaluates the profile on [-w/2, w/2] of the widened w.
double cycles_support(PixelFilterType t, double width) {
  return t == PixelFilterType::Gaussian ? 3 * width : t == PixelFilterType::BlackmanHarris ? 2 * width : width;
}
double cycles_profile(PixelFilterType t, double width, double v) {
  const double w = cycles_support(t, width);
  if (std::fabs(v) > 0.5 * w) return 0;
  if (t == PixelFilterType::Gaussian) {
    v *= 6.0 / w;
    return std::exp(-2.0 * v * v);
  }
  if (t == PixelFilterType::BlackmanHarris) {
    v = 2 * kPi * (v / w + 0.5);
    return 0.35875 - 0.48829 * std::cos(v) + 0.14128 * std::cos(2 * v) - 0.01168 * std::cos(3 * v);
  }
  return 1;
}
// Integral of the profile over [a, b] (Simpson, 64 panels).
double integral(PixelFilterType t, double width, double a, double b) {
  const int n = 64;
  const double h = (b - a) / n;
  double s = cycles_profile(t, width, a) + cycles_profile(t, width, b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * cycles_profile(t, width, a + i * h);
  return s * h / 3;
}

// Uniform floats in [0, 1) as the sampler makes them, from a fixed seed.
struct Uniform {
  std::mt19937 rng{20240601u};
  float operator()() { return u32_to_unit_float(uint32_t(rng())); }
};

const PixelFilterType kTypes[] = {PixelFilterType::Box, PixelFilterType::Gaussian, PixelFilterType::BlackmanHarris};

}  // namespace

// Chi-square of 400000 offsets in 48 equal bins over the support against the
// normalised profile; bins expecting fewer than 5 samples (the Gaussian's
// tails) are pooled into one cell. The bound is the degrees of freedom plus
// 6 of chi-square's standard deviations (sqrt(2 dof)): a correct table fails
// with probability below 1e-6, and the seed is fixed. A 2% error in the
// shape (a Gaussian's sigma 2% off) adds about N * 0.02^2 = 160 to chi-square.
TEST(PixelFilter, OffsetsFollowTheFilter) {
  for (PixelFilterType t : kTypes)
    for (double width : {1.5, 2.7}) {
      SCOPED_TRACE(std::string(pixel_filter_name(t)) + " width " + std::to_string(width));
      const PixelFilter filter(t, float(width));
      const double r = 0.5 * cycles_support(t, width);
      const int bins = 48, n = 400000;
      std::vector<double> p(bins);
      double total = 0;
      for (int b = 0; b < bins; ++b) total += p[b] = integral(t, width, -r + 2 * r * b / bins, -r + 2 * r * (b + 1) / bins);
      std::vector<int> count(bins, 0);
      Uniform u;
      for (int i = 0; i < n; ++i) {
        const float o = filter.offset(u());
        ASSERT_GE(o, -r * (1 + 1e-6));
        ASSERT_LE(o, r * (1 + 1e-6));
        ++count[std::min(bins - 1, std::max(0, int((o + r) / (2 * r) * bins)))];
      }
      double chi2 = 0, pooled_expected = 0, pooled_count = 0;
      int cells = 0;
      for (int b = 0; b < bins; ++b) {
        const double expected = n * p[b] / total;
        if (expected < 5) {
          pooled_expected += expected;
          pooled_count += count[b];
          continue;
        }
        chi2 += (count[b] - expected) * (count[b] - expected) / expected;
        ++cells;
      }
      if (pooled_expected > 0) {
        chi2 += (pooled_count - pooled_expected) * (pooled_count - pooled_expected) / pooled_expected;
        ++cells;
      }
      const double dof = cells - 1;
      EXPECT_LT(chi2, dof + 6 * std::sqrt(2 * dof));
    }
}

// A box 1 pixel wide is the uniform jitter Lantern has always used: the
// position centre + offset is x + u exactly, so old images are unchanged.
TEST(PixelFilter, BoxOfWidthOneIsTheOldUniformJitter) {
  const PixelFilter box(PixelFilterType::Box, 1.0f);
  EXPECT_EQ(box.offset(0.0f), -0.5f);
  EXPECT_EQ(box.offset(1.0f), 0.5f);
  Uniform u;
  for (int i = 0; i < 100000; ++i) {
    const float v = u();
    const int x = int(i % 4096);
    ASSERT_EQ(float(x) + 0.5f + box.offset(v), float(x) + v) << "u = " << v;
  }
}

// Each filter's offsets spread over its support and have the profile's
// variance at every width: a width ignored, or applied twice, moves it by
// the square of the ratio.
TEST(PixelFilter, WidthsAreHonoured) {
  for (PixelFilterType t : kTypes)
    for (double width : {0.01, 0.5, 1.0, 1.5, 3.0, 10.0}) {
      SCOPED_TRACE(std::string(pixel_filter_name(t)) + " width " + std::to_string(width));
      const PixelFilter filter(t, float(width));
      const double r = 0.5 * cycles_support(t, width);
      // The ends of u reach the ends of the support (a Gaussian's CDF, in
      // floats, is 1 beyond 5.3 sigma = 0.88 r: no sample lands further out).
      EXPECT_GE(filter.offset(0.0f), -r * (1 + 1e-6));
      EXPECT_LE(filter.offset(1.0f), r * (1 + 1e-6));
      EXPECT_LT(filter.offset(0.0f), -0.85 * r);
      EXPECT_GT(filter.offset(1.0f), 0.85 * r);
      // The profile's variance, by Simpson over 512 panels.
      double m0 = 0, m2 = 0;
      for (int i = 0; i < 512; ++i) {
        const double a = -r + 2 * r * i / 512, b = a + 2 * r / 512, c = 0.5 * (a + b);
        const double w = integral(t, width, a, b);
        m0 += w;
        m2 += w * c * c;
      }
      const double variance = m2 / m0;
      double s2 = 0;
      const int n = 200000;
      Uniform u;
      for (int i = 0; i < n; ++i) {
        const double o = filter.offset(u());
        s2 += o * o;
      }
      EXPECT_NEAR(s2 / n / variance, 1.0, 0.01);  // the estimate's own error is about 0.3%
    }
  // Cycles' own numbers: a box has variance width^2 / 12, a Gaussian sigma width / 4.
  const PixelFilter box(PixelFilterType::Box, 3.0f), gauss(PixelFilterType::Gaussian, 2.0f);
  double b2 = 0, g2 = 0;
  Uniform u;
  for (int i = 0; i < 200000; ++i) {
    const double ob = box.offset(u()), og = gauss.offset(u());
    b2 += ob * ob;
    g2 += og * og;
  }
  EXPECT_NEAR(b2 / 200000, 9.0 / 12, 0.01);
  EXPECT_NEAR(std::sqrt(g2 / 200000), 0.5, 0.005);
}

TEST(PixelFilter, BadWidthNamesTheParameter) {
  for (float w : {0.0f, -1.0f, NAN}) {
    try {
      PixelFilter f(PixelFilterType::Gaussian, w);
      FAIL() << "width " << w << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("filter_width"), std::string::npos) << e.what();
    }
  }
}

// The renderer's parameters: Blender's enum items in lower case, Cycles' range.
TEST(PixelFilter, RendererParameters) {
  ParamSet p(&renderer_param_specs());
  RenderSettings d = render_settings(p);
  EXPECT_EQ(d.filter_type, PixelFilterType::Box);
  EXPECT_EQ(d.filter_width, 1.0f);
  p.set_string("filter_type", "blackman_harris");
  p.set_number("filter_width", ParamType::Float, 1.5);
  RenderSettings s = render_settings(p);
  EXPECT_EQ(s.filter_type, PixelFilterType::BlackmanHarris);
  EXPECT_EQ(s.filter_width, 1.5f);
  p.set_string("filter_type", "gaussian");
  EXPECT_EQ(render_settings(p).filter_type, PixelFilterType::Gaussian);
  EXPECT_THROW(p.set_string("filter_type", "BLACKMAN_HARRIS"), Error);
  EXPECT_THROW(p.set_number("filter_width", ParamType::Float, 0.001), Error);
  EXPECT_THROW(p.set_number("filter_width", ParamType::Float, 10.5), Error);
}
