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
  PrincipledV2Inputs v2;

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
      case MaterialKind::PrincipledV2:
        // Sheen is a broad lobe; a rough coat is one too.
        if (metallic_roughness_texture.valid() || transmission_texture.valid()) return false;
        if (v2.sheen_weight > 0 || (v2.coat_weight > 0 && v2.coat_roughness >= kDeltaRoughness)) return false;
        return roughness < kDeltaRoughness && (metallic >= 1 || transmission >= 1);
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
    return holds_photons_at(roughness, metallic, transmission, glossy_threshold);
  }
  // The same with a point's (textured) roughness, metallic and transmission.
  bool holds_photons_at(float roughness, float metallic, float transmission, float glossy_threshold) const {
    switch (kind) {
      case MaterialKind::Diffuse: return true;
      case MaterialKind::Glass: return false;
      case MaterialKind::Glossy: return roughness >= glossy_threshold && roughness >= kDeltaRoughness;
      case MaterialKind::Principled:
        if (transmission > 0 && metallic < 1) return false;
        return metallic < 1 || roughness >= glossy_threshold;  // a diffuse base holds them
      case MaterialKind::PrincipledV2:
        // As v1: a diffuse base holds them, under a coat of any roughness;
        // so does a sheen, which lies over everything; a metal only when
        // it (or its coat) is rough enough.
        if (transmission > 0 && metallic < 1) return false;
        if (metallic < 1 || v2.sheen_weight > 0) return true;
        return roughness >= glossy_threshold || (v2.coat_weight > 0 && v2.coat_roughness >= glossy_threshold);
    }
    return false;
  }
};

}  // namespace lantern
