#include "render/film.h"

namespace lantern {

void Film::read_rgba(float* out, bool bottom_up) const {
  const size_t stride = size_t(rendered_.width());
  for (int y = 0; y < height_; ++y) {
    int row = bottom_up ? height_ - 1 - y : y;
    for (int x = 0; x < width_; ++x) {
      float* o = out + (size_t(row) * width_ + x) * 4;
      const int fx = x + origin_x_, fy = y + origin_y_;  // in the frame
      if (!rendered_.contains(fx, fy)) {
        o[0] = o[1] = o[2] = o[3] = 0.0f;
        continue;
      }
      size_t i = size_t(fy - rendered_.y0) * stride + size_t(fx - rendered_.x0);
      uint32_t n = count_[i];
      double inv = n ? exposure_ / n : 0.0;
      o[0] = float(sum_[3 * i] * inv);
      o[1] = float(sum_[3 * i + 1] * inv);
      o[2] = float(sum_[3 * i + 2] * inv);
      o[3] = 1.0f;
    }
  }
}

void Film::read_pass(PassKind k, float* out, bool bottom_up) const {
  const size_t stride = size_t(rendered_.width());
  const int channels = pass_channels(k), offset = pass_offset(k);
  for (int y = 0; y < height_; ++y) {
    int row = bottom_up ? height_ - 1 - y : y;
    for (int x = 0; x < width_; ++x) {
      float* o = out + (size_t(row) * width_ + x) * size_t(channels);
      const int fx = x + origin_x_, fy = y + origin_y_;
      const size_t i = size_t(fy - rendered_.y0) * stride + size_t(fx - rendered_.x0);
      const uint32_t n = rendered_.contains(fx, fy) ? count_[i] : 0;
      for (int c = 0; c < channels; ++c) o[c] = n ? float(pass_sum_[kPassFloats * i + size_t(offset + c)] / n) : 0.0f;
    }
  }
}

}  // namespace lantern
