#include "shading/ggx_albedo.h"

#include <algorithm>
#include <cmath>

namespace lantern::ggx_albedo {

namespace {

#include "ggx_albedo_tables.inc"

float saturate(float x) { return std::min(1.0f, std::max(0.0f, x)); }

// Cycles' lookup_table_read: linear in x over `size` nodes spanning [0, 1].
float read_1d(const float* t, float x, int size) {
  x = saturate(x) * float(size - 1);
  int i = std::min(int(x), size - 1), j = std::min(i + 1, size - 1);
  float f = x - float(i);
  return f == 0 ? t[i] : (1 - f) * t[i] + f * t[j];
}
float read_2d(const float* t, float x, float y, int nx, int ny) {
  y = saturate(y) * float(ny - 1);
  int i = std::min(int(y), ny - 1), j = std::min(i + 1, ny - 1);
  float f = y - float(i);
  float a = read_1d(t + nx * i, x, nx);
  return f == 0 ? a : (1 - f) * a + f * read_1d(t + nx * j, x, nx);
}
float read_3d(const float* t, float x, float y, float z, int n) {
  z = saturate(z) * float(n - 1);
  int i = std::min(int(z), n - 1), j = std::min(i + 1, n - 1);
  float f = z - float(i);
  float a = read_2d(t + n * n * i, x, y, n, n);
  return f == 0 ? a : (1 - f) * a + f * read_2d(t + n * n * j, x, y, n, n);
}

// The IOR axis: z = sqrt|(eta - 1) / (eta + 1)|, the same for eta and 1 / eta.
float z_of(float eta) { return std::sqrt(std::abs((eta - 1) / (eta + 1))); }

}  // namespace

float E(float roughness, float mu) { return read_2d(kGgxE, roughness, mu, 32, 32); }
float E_avg(float roughness) { return read_1d(kGgxEavg, roughness, 32); }

float glass_E(float roughness, float mu, float eta) {
  return read_3d(eta < 1 ? kGlassInvE : kGlassE, roughness, mu, z_of(eta < 1 ? 1 / eta : eta), 16);
}
float glass_E_avg(float roughness, float eta) {
  return read_2d(eta < 1 ? kGlassInvEavg : kGlassEavg, roughness, z_of(eta < 1 ? 1 / eta : eta), 16, 16);
}

float schlick_ior_s(float roughness, float mu, float eta) { return read_3d(kSchlickIorS, roughness, mu, z_of(eta), 16); }
float schlick5_s(float roughness, float mu) { return read_2d(kSchlick5S, roughness, mu, 16, 16); }

}  // namespace lantern::ggx_albedo
