// The sampler is deterministic and stratified: the first 2^m samples of any
// dimension pair form a (0, m, 2)-net, i.e. each elementary interval of area
// 2^-m holds exactly one point (what Owen-scrambled Sobol guarantees).
#include <gtest/gtest.h>

#include <set>

#include "sample/sampler.h"

using namespace lantern;

TEST(Sampler, ValuesAreInUnitIntervalAndDeterministic) {
  for (uint32_t i = 0; i < 1000; ++i) {
    Sampler a(7, 3, 4, i), b(7, 3, 4, i);
    for (int d = 0; d < 20; ++d) {
      Vec2 u = a.next_2d(), v = b.next_2d();
      ASSERT_GE(u.x, 0.0f);
      ASSERT_LT(u.x, 1.0f);
      ASSERT_GE(u.y, 0.0f);
      ASSERT_LT(u.y, 1.0f);
      ASSERT_EQ(u.x, v.x);
      ASSERT_EQ(u.y, v.y);
    }
  }
}

TEST(Sampler, FirstPowerOfTwoSamplesFormANetInEveryDimensionPair) {
  const int m = 8, n = 1 << m;
  for (int dim = 0; dim < 6; ++dim) {
    for (int split = 0; split <= m; ++split) {  // intervals 2^-split x 2^-(m-split)
      std::set<std::pair<int, int>> cells;
      for (int i = 0; i < n; ++i) {
        Sampler s(1, 10, 20, uint32_t(i));
        Vec2 u;
        for (int d = 0; d <= dim; ++d) u = s.next_2d();
        cells.insert({int(u.x * (1 << split)), int(u.y * (1 << (m - split)))});
      }
      EXPECT_EQ(int(cells.size()), n) << "dimension pair " << dim << ", split " << split;
    }
  }
}

TEST(Sampler, PixelsAndSeedsDecorrelate) {
  Sampler a(1, 0, 0, 0), b(1, 1, 0, 0), c(2, 0, 0, 0);
  Vec2 ua = a.next_2d(), ub = b.next_2d(), uc = c.next_2d();
  EXPECT_NE(ua.x, ub.x);
  EXPECT_NE(ua.x, uc.x);
}

// The table form of the second Sobol dimension equals the generator matrix
// applied bit by bit.
TEST(Sampler, SobolSecondDimensionTableMatchesBitLoop) {
  for (uint32_t i : {0u, 1u, 2u, 3u, 255u, 256u, 65535u, 0x12345678u, 0xffffffffu}) {
    uint32_t r = 0, x = i;
    for (uint32_t v = 1u << 31; x; x >>= 1, v ^= v >> 1)
      if (x & 1) r ^= v;
    EXPECT_EQ(sobol_dim1(i), r) << i;
  }
}

// The fast form of next_2d equals Burley's definition written out.
TEST(Sampler, FastPathEqualsTheDefinition) {
  for (uint32_t index : {0u, 1u, 7u, 1000u, 123456u}) {
    Sampler s(3, 5, 9, index);
    uint32_t pixel_seed = hash_combine(hash_combine(hash_u32(3), 5), 9);
    for (uint32_t dim = 1; dim <= 6; ++dim) {
      uint32_t seed = hash_u32(pixel_seed + 0x68e31da4u * dim);
      uint32_t sx = hash_u32(seed), sy = hash_u32(sx);
      uint32_t i = nested_uniform_scramble(index, seed);
      float x = u32_to_unit_float(nested_uniform_scramble(sobol_dim0(i), sx));
      float y = u32_to_unit_float(nested_uniform_scramble(sobol_dim1(i), sy));
      Vec2 u = s.next_2d();
      ASSERT_EQ(u.x, x);
      ASSERT_EQ(u.y, y);
    }
  }
}

// A seed cache changes no value: samples of pixels in turn (so the cache is
// reset and refilled), with paths longer than the cache holds, give exactly
// what samplers without one give.
TEST(Sampler, SeedCacheGivesTheSameNumbers) {
  SeedCache cache;
  for (uint32_t px = 0; px < 6; ++px)
    for (uint32_t i = 0; i < 40; ++i) {
      Sampler cached(5, px % 3, px, i, &cache), plain(5, px % 3, px, i);
      const int dims = 10 + int((i * 7 + px) % 80);  // some beyond SeedCache::kDimensions
      for (int d = 0; d < dims; ++d) {
        if ((d + i) % 3 == 0) {
          ASSERT_EQ(cached.next_1d(), plain.next_1d()) << px << " " << i << " " << d;
        } else {
          Vec2 a = cached.next_2d(), b = plain.next_2d();
          ASSERT_EQ(a.x, b.x) << px << " " << i << " " << d;
          ASSERT_EQ(a.y, b.y) << px << " " << i << " " << d;
        }
      }
    }
}

// next_2d_if computes only the wanted coordinates, those exactly as
// next_2d() would, and spends the dimension either way: every later number
// is unchanged, so leaving an unread number out cannot change an image.
TEST(Sampler, NextIfGivesTheWantedCoordinatesAndKeepsLaterDimensions) {
  for (uint32_t i = 0; i < 500; ++i) {
    Sampler full(9, 2, 3, i), partial(9, 2, 3, i);
    for (int d = 0; d < 12; ++d) {
      const bool want_x = (i >> (d % 8)) & 1, want_y = (i >> ((d + 3) % 8)) & 1;
      Vec2 a = full.next_2d(), b = partial.next_2d_if(want_x, want_y);
      ASSERT_EQ(b.x, want_x ? a.x : 0.0f) << i << " " << d;
      ASSERT_EQ(b.y, want_y ? a.y : 0.0f) << i << " " << d;
    }
    ASSERT_EQ(full.next_1d(), partial.next_1d_if(true));
  }
}
