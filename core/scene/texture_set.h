// A scene's textures, read through OpenImageIO's TextureSystem: each one a
// MIP pyramid built once at commit, looked up through OIIO's tile cache,
// bilinearly at full resolution where a lookup's footprint is under a texel
// (Cycles' Linear) and filtered anisotropically over coarser levels where it
// covers more. The pyramids stay in memory and reach OIIO through a small
// ImageInput of our own (texture_set.cpp), so textures decoded by the glTF
// loader or handed over through the C API need no file.
//
// Texel rows run top to bottom and uv (0,0) is the image's top-left corner,
// as glTF defines and as OIIO's (s, t) reads.
#pragma once
#include <memory>
#include <vector>

#include "math/vec.h"
#include "scene/scene_desc.h"

namespace lantern {

// Where a lookup reads: uv and how uv changes across one pixel of the
// filter footprint (x and y). Zero derivatives read the full-resolution level
// bilinearly, which is what Cycles does everywhere.
struct TextureFootprint {
  Vec2 uv, duvdx, duvdy;
};

class TextureSet {
 public:
  // Validates each texture (throws Error naming the bad one) and clears NaN
  // and negative texels. The coarser MIP levels wait for
  // prepare_mip_levels: a scene that is only loaded, or rendered without
  // filtering, never pays for them.
  explicit TextureSet(const std::vector<TextureDesc>& textures);
  ~TextureSet();
  TextureSet(const TextureSet&) = delete;
  TextureSet& operator=(const TextureSet&) = delete;

  size_t size() const { return textures_.size(); }
  // Builds the coarser levels (once; concurrent callers wait for the first).
  // Until then every lookup reads full resolution. Thread-safe with lookups.
  void prepare_mip_levels() const;
  // Linear RGB at a footprint (8-bit sRGB textures decoded after filtering,
  // as Cycles decodes them).
  Vec3 rgb(uint32_t texture, const TextureFootprint& at) const;
  // Coverage (1 where the texture has no alpha), point-sampled: it decides
  // whether a ray hits at all.
  float alpha(uint32_t texture, Vec2 uv) const;
  // Mean linear RGB over the image (a mesh light's power).
  Vec3 mean(uint32_t texture) const;
  // The pyramids (all levels, built or not), plus the most OIIO's tile cache may hold of them on top
  // (copies of the tiles lookups touched: up to the pyramids' size, and the
  // cache, shared by all scenes, holds 256 MiB at most).
  size_t bytes() const;

  static float decode_srgb(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

  struct Pyramid;  // texture_set.cpp

 private:
  struct Oiio;
  std::vector<std::unique_ptr<Pyramid>> textures_;
  size_t planned_bytes_ = 0, cache_bytes_ = 0;
  std::unique_ptr<Oiio> oiio_;
};

}  // namespace lantern
