// The photon record: 24 bytes, light id included (Keller-Wald 3 needs it).
//   position 12 B | power, shared-exponent RGB (Ward's RGBE) 4 B |
//   incoming direction, octahedral 8+8 bit 2 B | flags 2 B | light id 4 B
#pragma once
#include <cmath>
#include <cstdint>

#include "math/vec.h"

namespace lantern {

enum PhotonFlags : uint16_t {
  kPhotonCaustic = 1,  // the last scattering before this diffuse hit was specular
  kPhotonPrimary = 2,  // first hit after leaving the light (direct light): `light` is valid
};

struct Photon {
  float pos[3];
  uint32_t power_rgbe;
  uint16_t direction;  // towards where the photon came from
  uint16_t flags;
  uint32_t light;

  Vec3 position() const { return {pos[0], pos[1], pos[2]}; }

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

  // Octahedral mapping of a unit vector to 2 x 8 bits.
  static uint16_t encode_direction(Vec3 d) {
    float s = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    float u = d.x / s, v = d.y / s;
    if (d.z < 0) {
      float ou = u;
      u = (1 - std::abs(v)) * (ou >= 0 ? 1.0f : -1.0f);
      v = (1 - std::abs(ou)) * (v >= 0 ? 1.0f : -1.0f);
    }
    auto q = [](float x) { return uint16_t(std::lround((x * 0.5f + 0.5f) * 255.0f)); };
    return uint16_t(q(u) | q(v) << 8);
  }
  Vec3 incoming() const {
    float u = (direction & 255) / 255.0f * 2 - 1, v = (direction >> 8) / 255.0f * 2 - 1;
    Vec3 d(u, v, 1 - std::abs(u) - std::abs(v));
    if (d.z < 0) {
      float ou = d.x;
      d.x = (1 - std::abs(d.y)) * (ou >= 0 ? 1.0f : -1.0f);
      d.y = (1 - std::abs(ou)) * (d.y >= 0 ? 1.0f : -1.0f);
    }
    return normalize(d);
  }

  static Photon make(Vec3 p, Vec3 power, Vec3 incoming, uint16_t flags, uint32_t light) {
    return Photon{{p.x, p.y, p.z}, encode_rgbe(power), encode_direction(incoming), flags, light};
  }
};
static_assert(sizeof(Photon) == 24, "the photon record must stay at 24 bytes");

}  // namespace lantern
