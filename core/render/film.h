// The image being accumulated: per-pixel sums and sample counts, so a pass
// interrupted by cancel or a time limit still leaves a correct average.
#pragma once
#include <cstdint>
#include <vector>

#include "math/vec.h"

namespace lantern {

class Film {
 public:
  Film(int width, int height) : width_(width), height_(height), sum_(size_t(width) * height * 3, 0.0), count_(size_t(width) * height, 0) {}
  int width() const { return width_; }
  int height() const { return height_; }
  // Called by exactly one thread per pixel at a time (tiles do not overlap).
  void add(int x, int y, Vec3 v, uint32_t samples) {
    size_t i = size_t(y) * width_ + x;
    sum_[3 * i] += v.x;
    sum_[3 * i + 1] += v.y;
    sum_[3 * i + 2] += v.z;
    count_[i] += samples;
  }
  // RGBA float32, alpha 1; pixels without samples are black.
  void read_rgba(float* out, bool bottom_up) const;
  static size_t bytes_for(int width, int height) { return size_t(width) * height * (3 * sizeof(double) + sizeof(uint32_t)); }

 private:
  int width_, height_;
  std::vector<double> sum_;
  std::vector<uint32_t> count_;
};

}  // namespace lantern
