// Warping of uniform samples to the distributions the integrators need, each
// with its density.
#pragma once
#include "math/vec.h"

namespace lantern {

// sin and cos of x in [-pi/4, pi/4], by their Taylor series to x^9 and x^8
// (truncation errors below 2e-9 and 3e-8, under float rounding): libm's
// sincosf, range reduction for any angle and a call, was 2% of a
// path-traced render, all of it in concentric_disk.
inline void sincos_quarter_turn(float x, float& s, float& c) {
  const float x2 = x * x;
  s = x * (1 + x2 * (-1.0f / 6 + x2 * (1.0f / 120 + x2 * (-1.0f / 5040 + x2 * (1.0f / 362880)))));
  c = 1 + x2 * (-0.5f + x2 * (1.0f / 24 + x2 * (-1.0f / 720 + x2 * (1.0f / 40320))));
}

// Uniform point on the unit disk (Shirley and Chiu's concentric map). Which
// of the two wedge pairs u falls in is a coin toss, so it is chosen by
// selects, not a branch: phi = pi/4 t in one pair, pi/2 - pi/4 t in the
// other, whose cos and sin are the sin and cos of pi/4 t.
inline Vec2 concentric_disk(Vec2 u) {
  const float a = 2 * u.x - 1, b = 2 * u.y - 1;
  if (a == 0 && b == 0) return {0, 0};
  const bool wide = std::abs(a) > std::abs(b);
  const float r = wide ? a : b, t = (wide ? b : a) / r;
  float s, c;
  sincos_quarter_turn((kPi / 4) * t, s, c);
  return {r * (wide ? c : s), r * (wide ? s : c)};
}
inline Vec3 cosine_hemisphere(Vec2 u) {
  Vec2 d = concentric_disk(u);
  float z = std::sqrt(std::max(0.0f, 1 - d.x * d.x - d.y * d.y));
  return {d.x, d.y, z};
}
inline float cosine_hemisphere_pdf(float cos_theta) { return cos_theta * kInvPi; }

// Uniform point on a triangle as barycentrics (b1, b2) (Heitz 2019 low-distortion map).
// Written with selects, not branches: u.x < u.y is a coin toss, and its
// mispredictions were a third of sampling a point on a mesh light.
inline Vec2 uniform_triangle(Vec2 u) {
  const bool lower = u.x < u.y;
  const float half = (lower ? u.x : u.y) / 2;
  return {lower ? half : u.x - half, lower ? u.y - half : half};
}

// Uniform direction in the cone of half-angle acos(cos_max) around +z.
inline Vec3 uniform_cone(Vec2 u, float cos_max) {
  float cos_t = 1 - u.x * (1 - cos_max);
  float sin_t = std::sqrt(std::max(0.0f, 1 - cos_t * cos_t));
  float phi = 2 * kPi * u.y;
  return {sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t};
}
inline float uniform_cone_pdf(float cos_max) { return 1 / (2 * kPi * (1 - cos_max)); }

inline Vec3 uniform_sphere(Vec2 u) {
  float z = 1 - 2 * u.x;
  float r = std::sqrt(std::max(0.0f, 1 - z * z));
  float phi = 2 * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Power heuristic (beta = 2) for multiple importance sampling (Veach 1997, 9.2.4).
inline float power_heuristic(float pdf_a, float pdf_b) {
  float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a / (a + b);
}

}  // namespace lantern
