// Committed materials and textures (read-only during rendering).
#pragma once
#include <vector>

#include "math/vec.h"
#include "scene/scene_desc.h"

namespace lantern {

// Below this roughness a lobe is an exact delta (mirror, smooth glass):
// GGX at alpha < 1e-4 is a delta in all but floating-point trouble.
constexpr float kDeltaRoughness = 0.01f;

struct Material {
  MaterialKind kind = MaterialKind::Diffuse;
  Vec3 base_color{0.8f};
  TextureRef base_color_texture, metallic_roughness_texture, normal_texture, emission_texture, transmission_texture;
  float normal_scale = 1;
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha = 1, alpha_cutoff = 0.5f;
  float roughness = 0, metallic = 0, specular = 0.5f, transmission = 0, transmission_roughness = 0;
  float ior = 1.5f;
  Vec3 emission{0.0f};

  // Every lobe is a delta: no light sampling, no photons stored, no MIS.
  bool is_delta() const {
    switch (kind) {
      case MaterialKind::Diffuse: return false;
      case MaterialKind::Glossy:
      case MaterialKind::Glass: return roughness < kDeltaRoughness;
      case MaterialKind::Principled:
        // A texture can lower metallic or transmission and bring in a diffuse lobe.
        if (metallic_roughness_texture.valid() || transmission_texture.valid()) return false;
        return roughness < kDeltaRoughness && (metallic >= 1 || transmission >= 1) &&
               (transmission_roughness < kDeltaRoughness || metallic >= 1);
    }
    return false;
  }
  // Rough enough for a photon map to hold what it reflects (photon.glossy_threshold):
  // photons are stored here and the radiance estimate evaluates this BSDF;
  // smoother surfaces pass photons on, as specular ones do, so caustics
  // through them survive (they are caustic paths).
  // Transmissive surfaces never hold photons: an estimate counts photons on
  // the viewer's side only, and the light they pass is what matters.
  // Textures change roughness, metallic and transmission point by point, so
  // the integrators ask per point, with a ShadingPoint's values
  // (holds_photons in bsdf.h); this is the untextured material's answer.
  bool holds_photons(float glossy_threshold) const {
    return holds_photons(kind, roughness, metallic, transmission, glossy_threshold);
  }
  static bool holds_photons(MaterialKind kind, float roughness, float metallic, float transmission, float glossy_threshold) {
    switch (kind) {
      case MaterialKind::Diffuse: return true;
      case MaterialKind::Glass: return false;
      case MaterialKind::Glossy: return roughness >= glossy_threshold && roughness >= kDeltaRoughness;
      case MaterialKind::Principled:
        if (transmission > 0 && metallic < 1) return false;
        return metallic < 1 || roughness >= glossy_threshold;  // a diffuse base holds them
    }
    return false;
  }
};

// An RGB(A) texture, bilinear or nearest, with glTF's wrap modes; texel rows
// run top to bottom and uv (0,0) is the image's top-left corner, as glTF
// defines.
struct Texture {
  int width = 0, height = 0;
  bool srgb = false;  // texels sRGB-encoded, decoded after filtering
  bool nearest = false;
  TextureWrap wrap_u = TextureWrap::Repeat, wrap_v = TextureWrap::Repeat;
  std::vector<float> rgb;
  std::vector<float> alpha;  // empty: opaque

  Vec3 lookup(Vec2 uv) const {
    Vec3 v = filter<3>(rgb.data(), uv);
    if (srgb) v = {decode(v.x), decode(v.y), decode(v.z)};
    return v;
  }
  float alpha_lookup(Vec2 uv) const { return alpha.empty() ? 1.0f : filter<1>(alpha.data(), uv).x; }

  static float decode(float v) {  // the sRGB transfer function
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
  }

 private:
  // Texel index along an axis of size n under a wrap mode.
  static int wrap(int i, int n, TextureWrap mode) {
    switch (mode) {
      case TextureWrap::Clamp: return std::min(std::max(i, 0), n - 1);
      case TextureWrap::Mirror: {
        int m = ((i % (2 * n)) + 2 * n) % (2 * n);
        return m < n ? m : 2 * n - 1 - m;
      }
      case TextureWrap::Repeat: break;
    }
    return ((i % n) + n) % n;
  }
  // Brings a coordinate into one period first: huge or non-finite uv (a
  // fuzzer's NaN) must not reach the integer conversions below.
  static float reduce(float x, TextureWrap mode) {
    if (!std::isfinite(x)) return 0;
    switch (mode) {
      case TextureWrap::Clamp: return std::min(std::max(x, 0.0f), 1.0f);
      case TextureWrap::Mirror: return x - 2 * std::floor(0.5f * x);
      case TextureWrap::Repeat: break;
    }
    return x - std::floor(x);
  }
  template <int C>
  Vec3 texel(const float* data, int x, int y) const {
    const float* t = &data[(size_t(wrap(y, height, wrap_v)) * width + wrap(x, width, wrap_u)) * C];
    if constexpr (C == 3) return {t[0], t[1], t[2]};
    else return {t[0], 0, 0};
  }
  template <int C>
  Vec3 filter(const float* data, Vec2 uv) const {
    float fx = reduce(uv.x, wrap_u) * width, fy = reduce(uv.y, wrap_v) * height;
    if (nearest) return texel<C>(data, int(std::floor(fx)), int(std::floor(fy)));
    fx -= 0.5f;
    fy -= 0.5f;
    float x0 = std::floor(fx), y0 = std::floor(fy);
    float ax = fx - x0, ay = fy - y0;
    int ix = int(x0), iy = int(y0);
    return (texel<C>(data, ix, iy) * (1 - ax) + texel<C>(data, ix + 1, iy) * ax) * (1 - ay) +
           (texel<C>(data, ix, iy + 1) * (1 - ax) + texel<C>(data, ix + 1, iy + 1) * ax) * ay;
  }
};

}  // namespace lantern
