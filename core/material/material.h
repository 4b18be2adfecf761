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
  int32_t base_color_texture = -1, metallic_roughness_texture = -1, normal_texture = -1;
  float normal_scale = 1;
  TextureTransform base_color_transform, metallic_roughness_transform, normal_transform;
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
  bool holds_photons(float glossy_threshold) const {
    switch (kind) {
      case MaterialKind::Diffuse: return true;
      case MaterialKind::Glass: return false;
      case MaterialKind::Glossy: return roughness >= glossy_threshold && !is_delta();
      case MaterialKind::Principled:
        if (transmission > 0 && metallic < 1) return false;
        return metallic < 1 || roughness >= glossy_threshold;  // a diffuse base holds them
    }
    return false;
  }
};

// Bilinearly filtered, repeating RGB texture; texel rows run top to bottom and
// uv (0,0) is the image's top-left corner, as glTF defines.
struct Texture {
  int width = 0, height = 0;
  bool srgb = false;  // texels sRGB-encoded, decoded after filtering
  std::vector<float> rgb;

  Vec3 texel(int x, int y) const {
    x = ((x % width) + width) % width;
    y = ((y % height) + height) % height;
    const float* t = &rgb[(size_t(y) * width + x) * 3];
    return {t[0], t[1], t[2]};
  }
  Vec3 lookup(Vec2 uv) const {
    // Repeat first: huge or non-finite coordinates (a fuzzer's uv of NaN)
    // must not reach the integer conversion below.
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) uv = {0, 0};
    uv = {uv.x - std::floor(uv.x), uv.y - std::floor(uv.y)};
    float fx = uv.x * width - 0.5f, fy = uv.y * height - 0.5f;
    float x0 = std::floor(fx), y0 = std::floor(fy);
    float ax = fx - x0, ay = fy - y0;
    int ix = int(x0), iy = int(y0);
    Vec3 v = (texel(ix, iy) * (1 - ax) + texel(ix + 1, iy) * ax) * (1 - ay) +
             (texel(ix, iy + 1) * (1 - ax) + texel(ix + 1, iy + 1) * ax) * ay;
    if (srgb) v = {decode(v.x), decode(v.y), decode(v.z)};
    return v;
  }
  static float decode(float v) {  // the sRGB transfer function
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
  }
};

}  // namespace lantern
