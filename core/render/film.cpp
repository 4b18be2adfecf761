#include "render/film.h"

namespace lantern {

void Film::read_rgba(float* out, bool bottom_up) const {
  for (int y = 0; y < height_; ++y) {
    int row = bottom_up ? height_ - 1 - y : y;
    for (int x = 0; x < width_; ++x) {
      size_t i = size_t(y) * width_ + x;
      float* o = out + (size_t(row) * width_ + x) * 4;
      uint32_t n = count_[i];
      double inv = n ? 1.0 / n : 0.0;
      o[0] = float(sum_[3 * i] * inv);
      o[1] = float(sum_[3 * i + 1] * inv);
      o[2] = float(sum_[3 * i + 2] * inv);
      o[3] = 1.0f;
    }
  }
}

}  // namespace lantern
