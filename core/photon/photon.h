// The photon record: 24 bytes, light id included (Keller-Wald 3 needs it).
//   position 12 B | power, shared-exponent RGB (Ward's RGBE) 4 B |
//   incoming direction, octahedral 8+8 bit 2 B |
//   side: the surface normal it arrived on, octahedral 7+7 bit, and 2 flag bits 2 B | light id 4 B
#pragma once
#include <cmath>
#include <cstdint>

#include "math/vec.h"

namespace lantern {

enum PhotonFlags : uint16_t {
  kPhotonCaustic = 1,  // the last scattering before this diffuse hit was specular
  kPhotonPrimary = 2,  // first hit after leaving the light (direct light): `light` is valid
};

// Octahedral mapping of a unit vector to two `bits`-bit integers (Meyer et
// al. 2010, "On floating-point normal vectors"): u in the low bits, v above.
template <int bits>
inline uint32_t encode_octahedral(Vec3 d) {
  constexpr float kMax = float((1 << bits) - 1);
  float s = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
  float u = d.x / s, v = d.y / s;
  if (d.z < 0) {
    float ou = u;
    u = (1 - std::abs(v)) * (ou >= 0 ? 1.0f : -1.0f);
    v = (1 - std::abs(ou)) * (v >= 0 ? 1.0f : -1.0f);
  }
  auto q = [](float x) { return uint32_t(std::lround((x * 0.5f + 0.5f) * kMax)); };
  return q(u) | q(v) << bits;
}

template <int bits>
inline Vec3 decode_octahedral(uint32_t code) {
  constexpr uint32_t kMask = (1u << bits) - 1;
  constexpr float kMax = float(kMask);
  float u = float(code & kMask) / kMax * 2 - 1, v = float((code >> bits) & kMask) / kMax * 2 - 1;
  Vec3 d(u, v, 1 - std::abs(u) - std::abs(v));
  if (d.z < 0) {
    float ou = d.x;
    d.x = (1 - std::abs(d.y)) * (ou >= 0 ? 1.0f : -1.0f);
    d.y = (1 - std::abs(ou)) * (d.y >= 0 ? 1.0f : -1.0f);
  }
  return normalize(d);
}

struct Photon {
  float pos[3];
  uint32_t power_rgbe;
  uint16_t direction;  // towards where the photon came from
  uint16_t side;       // bits 0-1: PhotonFlags; bits 2-15: the side's normal (octahedral, 7+7 bits)
  uint32_t light;

  Vec3 position() const { return {pos[0], pos[1], pos[2]}; }
  uint16_t flags() const { return side & 3u; }

  static uint32_t encode_rgbe(Vec3 c) {
    float m = max_component(c);
    if (!(m > 1e-32f)) return 0;
    int e;
    float scale = std::frexp(m, &e) * 256.0f / m;
    auto q = [&](float v) { return uint32_t(std::min(255.0f, std::max(0.0f, v * scale))); };
    return q(c.x) | q(c.y) << 8 | q(c.z) << 16 | uint32_t(e + 128) << 24;
  }
  Vec3 power() const {
    uint32_t e = power_rgbe >> 24;
    if (!e) return Vec3(0.0f);
    float f = std::ldexp(1.0f, int(e) - (128 + 8));
    // +0.5: the centre of the quantisation bin, so rounding is unbiased on average
    return {((power_rgbe & 255) + 0.5f) * f, (((power_rgbe >> 8) & 255) + 0.5f) * f, (((power_rgbe >> 16) & 255) + 0.5f) * f};
  }

  static uint16_t encode_direction(Vec3 d) { return uint16_t(encode_octahedral<8>(d)); }
  Vec3 incoming() const { return decode_octahedral<8>(direction); }
  // The geometric normal of the surface the photon landed on, turned to the
  // side it arrived from: a photon belongs to that side of that surface
  // (within 2 degrees; 7 bits an axis, 1.9 degrees at worst near the
  // octahedron's folds).
  Vec3 normal() const { return decode_octahedral<7>(uint32_t(side) >> 2); }

  static Photon make(Vec3 p, Vec3 power, Vec3 incoming, Vec3 normal, uint16_t flags, uint32_t light) {
    const uint16_t side = uint16_t(encode_octahedral<7>(normal) << 2 | (flags & 3u));
    return Photon{{p.x, p.y, p.z}, encode_rgbe(power), encode_direction(incoming), side, light};
  }
};
static_assert(sizeof(Photon) == 24, "the photon record must stay at 24 bytes");

}  // namespace lantern
