// Deterministic per-pixel sample generator: Owen-scrambled Sobol (0,2)-sequence
// pairs, padded across dimensions by independent shuffles (Burley 2020,
// "Practical Hash-based Owen Scrambling"). A value depends only on
// (seed, pixel, sample index, dimension), never on which thread asks, so a
// render is bit-identical at any thread count.
#pragma once
#include <cstdint>

#include "math/vec.h"

namespace lantern {

inline uint32_t reverse_bits(uint32_t x) {
  // Bytes in reverse order (one instruction), then the bits within each byte.
  x = __builtin_bswap32(x);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  return ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
}

// 32-bit integer hash (a murmur3-style finaliser) for seeds.
inline uint32_t hash_u32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}
inline uint32_t hash_combine(uint32_t seed, uint32_t v) { return hash_u32(seed ^ (v + 0x9e3779b9u + (seed << 6) + (seed >> 2))); }

// Laine-Karras style permutation: an Owen scramble of bit-reversed input.
inline uint32_t laine_karras_permutation(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}
inline uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

// First two Sobol dimensions: van der Corput, and the Pascal-matrix dimension.
inline uint32_t sobol_dim0(uint32_t i) { return reverse_bits(i); }
// The Pascal-matrix dimension, byte by byte from tables: indices are full
// 32-bit numbers after the shuffle, and a bit loop would cost 32 steps. The
// `reversed` tables hold bit-reversed entries: reversal commutes with XOR, so
// they give reverse_bits(sobol_dim1(i)) at no extra cost.
struct SobolDim1Table {
  uint32_t byte[4][256], reversed[4][256];
  SobolDim1Table() {
    uint32_t dir[32];
    uint32_t v = 1u << 31;
    for (int k = 0; k < 32; ++k, v ^= v >> 1) dir[k] = v;
    for (int b = 0; b < 4; ++b)
      for (uint32_t x = 0; x < 256; ++x) {
        uint32_t r = 0;
        for (int k = 0; k < 8; ++k)
          if (x >> k & 1) r ^= dir[8 * b + k];
        byte[b][x] = r;
        reversed[b][x] = reverse_bits(r);
      }
  }
  static const SobolDim1Table& get() {
    static const SobolDim1Table t;
    return t;
  }
};
inline uint32_t sobol_dim1(uint32_t i) {
  const SobolDim1Table& t = SobolDim1Table::get();
  return t.byte[0][i & 255] ^ t.byte[1][(i >> 8) & 255] ^ t.byte[2][(i >> 16) & 255] ^ t.byte[3][i >> 24];
}
inline uint32_t sobol_dim1_reversed(uint32_t i) {
  const SobolDim1Table& t = SobolDim1Table::get();
  return t.reversed[0][i & 255] ^ t.reversed[1][(i >> 8) & 255] ^ t.reversed[2][(i >> 16) & 255] ^ t.reversed[3][i >> 24];
}

inline float u32_to_unit_float(uint32_t x) { return float(x >> 8) * 0x1p-24f; }  // in [0, 1)

// The scramble seeds of one pixel's dimensions, kept for its next samples.
// Each dimension's three seeds are hashes of the pixel and the dimension
// alone, not of the sample index, so every sample of a pixel would hash the
// same ones again: that was a third of the sampler's multiplies and the
// start of each value's dependency chain. A Sampler given a cache fills it
// as its dimensions are first reached and reads it after; the values are
// the same either way.
struct SeedCache {
  static constexpr uint32_t kDimensions = 64;  // a path of ~12 bounces; deeper dimensions are hashed as before
  uint32_t pixel_seed = 0;
  uint32_t filled = 0;  // dimensions 1 .. filled are in the arrays, at index dimension - 1
  uint32_t s[kDimensions], sx[kDimensions], sy[kDimensions];
};

class Sampler {
 public:
  Sampler(uint32_t seed, uint32_t px, uint32_t py, uint32_t sample_index, SeedCache* cache = nullptr)
      : pixel_seed_(hash_combine(hash_combine(hash_u32(seed), px), py)), reversed_index_(reverse_bits(sample_index)),
        cache_(cache) {
    if (cache_ && cache_->pixel_seed != pixel_seed_) {
      cache_->pixel_seed = pixel_seed_;
      cache_->filled = 0;
    }
  }

  // The next 2D sample: one (0,2)-sequence pair per call, each pair with its
  // own index shuffle and value scrambles. In reversed bit order the
  // reversals cancel: shuffled i = reverse(LK(reverse(index))), and
  // owen(sobol0(i)) = reverse(LK(i)), owen(sobol1(i)) = reverse(LK(reverse(sobol1(i)))).
  Vec2 next_2d() {
    uint32_t s, sx, sy;
    next_seeds(s, sx, sy, true);
    uint32_t i = shuffled_index(s);
    uint32_t x = reverse_bits(laine_karras_permutation(i, sx));
    uint32_t y = reverse_bits(laine_karras_permutation(sobol_dim1_reversed(i), sy));
    return {u32_to_unit_float(x), u32_to_unit_float(y)};
  }
  // next_2d(), computing only the coordinates a caller will read (the others
  // are 0): a dimension is spent whether or not its numbers are wanted, so
  // every later dimension, and so the image, is the same as with next_2d().
  // The sampler is a sixth of a path-traced render, and at a Lambert vertex
  // of a one-light scene two of its five calls would go unread.
  Vec2 next_2d_if(bool want_x, bool want_y) {
    if (want_x && want_y) return next_2d();
    if (want_x) return {next_1d(), 0.0f};
    uint32_t s, sx, sy;
    next_seeds(s, sx, sy, want_y);
    if (!want_y) return {};
    uint32_t i = shuffled_index(s);
    return {0.0f, u32_to_unit_float(reverse_bits(laine_karras_permutation(sobol_dim1_reversed(i), sy)))};
  }
  float next_1d_if(bool wanted) { return next_2d_if(wanted, false).x; }
  // next_2d().x, without the second coordinate's work: half the sampler's
  // calls want one number.
  float next_1d() {
    uint32_t s, sx, sy;
    next_seeds(s, sx, sy, false);
    return u32_to_unit_float(reverse_bits(laine_karras_permutation(shuffled_index(s), sx)));
  }

 private:
  // The next dimension's index-shuffle seed s and value-scramble seeds sx, sy
  // (sy only when `need_y` or when it goes into the cache).
  void next_seeds(uint32_t& s, uint32_t& sx, uint32_t& sy, bool need_y) {
    const uint32_t d = ++dimension_;
    if (cache_ && d <= cache_->filled) {
      s = cache_->s[d - 1];
      sx = cache_->sx[d - 1];
      sy = cache_->sy[d - 1];
      return;
    }
    s = hash_u32(pixel_seed_ + 0x68e31da4u * d);
    sx = hash_u32(s);
    // Dimensions are reached in order, so an unknown one is the next to keep.
    const bool keep = cache_ && d == cache_->filled + 1 && d <= SeedCache::kDimensions;
    sy = need_y || keep ? hash_u32(sx) : 0;
    if (keep) {
      cache_->s[d - 1] = s;
      cache_->sx[d - 1] = sx;
      cache_->sy[d - 1] = sy;
      cache_->filled = d;
    }
  }
  uint32_t shuffled_index(uint32_t s) const { return reverse_bits(laine_karras_permutation(reversed_index_, s)); }

  uint32_t pixel_seed_;
  uint32_t reversed_index_;
  SeedCache* cache_;
  uint32_t dimension_ = 0;
};

}  // namespace lantern
