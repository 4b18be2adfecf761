// TextureSet: OpenImageIO's TextureSystem over our MIP pyramids. Answers are
// worked out by hand: bilinear weights at full resolution, and the mean a
// footprint wide enough to cover many texels must read.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/texture_set.h"

namespace lantern {
namespace {

TextureDesc grey(int w, int h, std::vector<float> values) {
  TextureDesc t;
  t.name = "test";
  t.width = w;
  t.height = h;
  for (float v : values) t.rgb.insert(t.rgb.end(), {v, v, v});
  return t;
}

// A one-texel checker of a and b.
TextureDesc checker(int n, float a, float b) {
  std::vector<float> v;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) v.push_back((x + y) % 2 ? b : a);
  return grey(n, n, v);
}

float read(const TextureSet& set, Vec2 uv, Vec2 dx = {}, Vec2 dy = {}) { return set.rgb(0, {uv, dx, dy}).x; }

TEST(TextureSet, PointLookupsAreBilinearAtFullResolution) {
  TextureSet set({grey(2, 2, {0.0f, 1.0f, 0.5f, 0.25f})});  // rows top to bottom
  EXPECT_NEAR(read(set, {0.25f, 0.25f}), 0.0f, 1e-5f);   // texel centres read the texel
  EXPECT_NEAR(read(set, {0.75f, 0.25f}), 1.0f, 1e-5f);
  EXPECT_NEAR(read(set, {0.25f, 0.75f}), 0.5f, 1e-5f);
  EXPECT_NEAR(read(set, {0.5f, 0.25f}), 0.5f, 1e-5f);    // halfway along the top row
  EXPECT_NEAR(read(set, {0.375f, 0.25f}), 0.25f, 1e-5f); // a quarter of the way
  EXPECT_NEAR(read(set, {0.5f, 0.5f}), (0.0f + 1.0f + 0.5f + 0.25f) / 4, 1e-5f);
  // Repeat wraps between the last texel and the first: uv 0 is halfway
  // between texel 1 and texel 0 of the next period.
  EXPECT_NEAR(read(set, {0.0f, 0.25f}), 0.5f, 1e-5f);
  EXPECT_NEAR(read(set, {1.25f, 0.25f}), 0.0f, 1e-5f);
}

TEST(TextureSet, WrapModesAndNearest) {
  TextureDesc clamp = grey(2, 1, {0.0f, 1.0f});
  clamp.wrap_u = TextureWrap::Clamp;
  TextureDesc mirror = grey(2, 1, {0.0f, 1.0f});
  mirror.wrap_u = TextureWrap::Mirror;
  TextureDesc nearest = grey(2, 1, {0.0f, 1.0f});
  nearest.nearest = true;
  TextureSet set({clamp, mirror, nearest});
  EXPECT_NEAR(set.rgb(0, {{-0.5f, 0.5f}, {}, {}}).x, 0.0f, 1e-5f);
  EXPECT_NEAR(set.rgb(0, {{1.7f, 0.5f}, {}, {}}).x, 1.0f, 1e-5f);
  EXPECT_NEAR(set.rgb(1, {{1.25f, 0.5f}, {}, {}}).x, 1.0f, 1e-5f);  // the mirrored period runs backwards
  EXPECT_NEAR(set.rgb(1, {{1.75f, 0.5f}, {}, {}}).x, 0.0f, 1e-5f);
  EXPECT_NEAR(set.rgb(2, {{0.45f, 0.5f}, {}, {}}).x, 0.0f, 1e-6f);  // no blend across the texel edge
  EXPECT_NEAR(set.rgb(2, {{0.55f, 0.5f}, {}, {}}).x, 1.0f, 1e-6f);
}

TEST(TextureSet, FootprintsReadFullResolutionUntilTheLevelsArePrepared) {
  TextureSet set({checker(256, 0.0f, 1.0f)});
  Vec2 uv{0.5f / 256, 0.5f / 256}, dx{16.0f / 256, 0}, dy{0, 16.0f / 256};
  EXPECT_NEAR(read(set, uv, dx, dy), 0.0f, 1e-5f);  // the texel under uv
  set.prepare_mip_levels();
  EXPECT_NEAR(read(set, uv, dx, dy), 0.5f, 0.02f);  // the mean over the footprint
  set.prepare_mip_levels();                          // once only
  EXPECT_NEAR(read(set, uv, dx, dy), 0.5f, 0.02f);
}

TEST(TextureSet, SrgbTexelsAreDecodedAfterFiltering) {
  TextureDesc t = grey(2, 1, {0.0f, 1.0f});
  t.srgb = true;
  TextureSet set({t});
  // Cycles filters the encoded 8-bit values and then decodes.
  EXPECT_NEAR(read(set, {0.5f, 0.5f}), TextureSet::decode_srgb(0.5f), 1e-4f);
  EXPECT_NEAR(read(set, {0.25f, 0.5f}), 0.0f, 1e-6f);
  EXPECT_NEAR(read(set, {0.75f, 0.5f}), 1.0f, 1e-5f);
}

TEST(TextureSet, WideFootprintsReadTheMeanOfWhatTheyCover) {
  TextureSet set({checker(256, 0.0f, 1.0f)});
  set.prepare_mip_levels();
  // Full resolution sees the texels...
  EXPECT_NEAR(read(set, {0.5f / 256, 0.5f / 256}), 0.0f, 1e-5f);
  EXPECT_NEAR(read(set, {1.5f / 256, 0.5f / 256}), 1.0f, 1e-5f);
  // ...a footprint 16 texels wide their mean, wherever it lands.
  Vec2 dx{16.0f / 256, 0}, dy{0, 16.0f / 256};
  for (float u : {0.1f, 0.37f, 0.8f}) EXPECT_NEAR(read(set, {u, 0.6f}, dx, dy), 0.5f, 0.02f) << u;
  // A footprint elongated along x (a floor at a grazing angle) averages as well.
  EXPECT_NEAR(read(set, {0.3f, 0.3f}, {64.0f / 256, 0}, {0, 2.0f / 256}), 0.5f, 0.02f);
}

// The mean of full-resolution point lookups over the whole texture (what a
// pixel covering it all converges to without filtering, and Cycles shows).
float point_lookup_mean(const TextureSet& set) {
  double sum = 0;
  const int n = 512;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) sum += read(set, {(x + 0.5f) / n, (y + 0.5f) / n});
  return float(sum / (n * n));
}

// 8-texel checks of encoded black and white, like bench/texture_filter.py's.
TextureDesc srgb_checker() {
  std::vector<float> v;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) v.push_back((x / 8 + y / 8) % 2 ? 1.0f : 0.0f);
  TextureDesc t = grey(64, 64, v);
  t.srgb = true;
  return t;
}

TEST(TextureSet, CoarseLevelsOfSrgbTexturesAverageWhatFullResolutionShows) {
  TextureSet set({srgb_checker()});
  set.prepare_mip_levels();
  float full = point_lookup_mean(set);
  // Decoding after bilinear filtering makes each dark-to-bright ramp sag, so
  // the picture's mean lies below the texels' (0.5); averaging encoded
  // texels would be far darker still (decode(0.5) = 0.21).
  EXPECT_LT(full, 0.48f);
  EXPECT_GT(full, 0.40f);
  for (float width : {16.0f, 32.0f, 64.0f}) {
    float far = read(set, {0.4f, 0.4f}, {width / 64, 0}, {0, width / 64});
    EXPECT_NEAR(far, full, 0.01f) << width << " texels";
  }
  EXPECT_NEAR(set.mean(0).x, 0.5f, 1e-5f);  // a mesh light's power: the texels' mean
}

TEST(TextureSet, OddSizesKeepTheirMeanDownThePyramid) {
  // 3 x 3 with one bright texel in the corner: the 1 x 1 level must be the
  // mean of all nine (a repeating bilinear picture's mean is its texels'),
  // not of a 2 x 2 corner.
  TextureSet set({grey(3, 3, {9, 0, 0, 0, 0, 0, 0, 0, 0})});
  set.prepare_mip_levels();
  EXPECT_NEAR(read(set, {0.5f, 0.5f}, {1, 0}, {0, 1}), 1.0f, 0.01f);
  EXPECT_NEAR(set.mean(0).x, 1.0f, 1e-5f);
}

TEST(TextureSet, BadNumbersGiveFiniteValues) {
  TextureDesc t = grey(2, 2, {std::nanf(""), -1.0f, INFINITY, 0.5f});
  TextureSet set({t});
  float nan = std::nanf("");
  for (Vec2 uv : {Vec2{nan, 0.5f}, Vec2{1e30f, -1e30f}, Vec2{INFINITY, 0.2f}}) {
    float v = read(set, uv, {nan, INFINITY}, {1e30f, 0});
    EXPECT_TRUE(std::isfinite(v) && v >= 0) << uv.x << " " << uv.y << " -> " << v;
  }
  EXPECT_NEAR(read(set, {0.25f, 0.25f}), 0.0f, 1e-6f);  // NaN and negative texels are cleared
  EXPECT_NEAR(read(set, {0.75f, 0.25f}), 0.0f, 1e-6f);
}

TEST(TextureSet, InconsistentSizesAreRefusedByName) {
  TextureDesc t = grey(2, 2, {0, 0, 0});
  t.name = "broken.png";
  try {
    TextureSet set({t});
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("broken.png"), std::string::npos) << e.what();
  }
}

TEST(TextureSet, AlphaIsPointSampled) {
  TextureDesc t = grey(2, 1, {1.0f, 1.0f});
  t.alpha = {0.0f, 1.0f};
  TextureSet set({t, grey(1, 1, {1.0f})});
  EXPECT_NEAR(set.alpha(0, {0.25f, 0.5f}), 0.0f, 1e-6f);
  EXPECT_NEAR(set.alpha(0, {0.5f, 0.5f}), 0.5f, 1e-5f);
  EXPECT_EQ(set.alpha(1, {0.5f, 0.5f}), 1.0f);  // no alpha: opaque
}

}  // namespace
}  // namespace lantern
