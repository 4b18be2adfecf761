// Committed materials and textures (read-only during rendering).
#pragma once
#include <vector>

#include "math/vec.h"
#include "scene/scene_desc.h"

namespace lantern {

struct Material {
  MaterialKind kind = MaterialKind::Diffuse;
  Vec3 base_color{0.8f};
  int32_t base_color_texture = -1;
  float ior = 1.5f;
  Vec3 emission{0.0f};
  bool is_delta() const { return kind != MaterialKind::Diffuse; }
};

// Bilinearly filtered, repeating RGB texture; texel rows run top to bottom and
// uv (0,0) is the image's top-left corner, as glTF defines.
struct Texture {
  int width = 0, height = 0;
  std::vector<float> rgb;

  Vec3 texel(int x, int y) const {
    x = ((x % width) + width) % width;
    y = ((y % height) + height) % height;
    const float* t = &rgb[(size_t(y) * width + x) * 3];
    return {t[0], t[1], t[2]};
  }
  Vec3 lookup(Vec2 uv) const {
    float fx = uv.x * width - 0.5f, fy = uv.y * height - 0.5f;
    float x0 = std::floor(fx), y0 = std::floor(fy);
    float ax = fx - x0, ay = fy - y0;
    int ix = int(x0), iy = int(y0);
    return (texel(ix, iy) * (1 - ax) + texel(ix + 1, iy) * ax) * (1 - ay) +
           (texel(ix, iy + 1) * (1 - ax) + texel(ix + 1, iy + 1) * ax) * ay;
  }
};

}  // namespace lantern
