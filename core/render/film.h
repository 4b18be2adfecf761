// The image being accumulated: per-pixel sums and sample counts, so a pass
// interrupted by cancel or a time limit still leaves a correct average.
// Only the render border's pixels are kept (render/border.h); the image a
// host reads is the whole frame, or the border alone when cropped.
#pragma once
#include <cstdint>
#include <vector>

#include "math/vec.h"
#include "render/border.h"
#include "render/passes.h"

namespace lantern {

class Film {
 public:
  Film(int width, int height) : Film(width, height, PixelRect{0, 0, width, height}, false, 1.0f, {}) {}
  // A frame_width x frame_height frame of which `rendered` is traced; with
  // `crop` the image is `rendered` alone, else the frame with zeros around it.
  // `exposure` (Cycles' film_exposure) scales the colour the host reads;
  // `passes` says which first-hit passes are kept (render/passes.h).
  Film(int frame_width, int frame_height, PixelRect rendered, bool crop, float exposure, const bool (&passes)[kPassKinds])
      : rendered_(rendered),
        exposure_(exposure),
        origin_x_(crop ? rendered.x0 : 0),
        origin_y_(crop ? rendered.y0 : 0),
        width_(crop ? rendered.width() : frame_width),
        height_(crop ? rendered.height() : frame_height),
        sum_(size_t(rendered.width()) * rendered.height() * 3, 0.0),
        count_(size_t(rendered.width()) * rendered.height(), 0) {
    bool any = false;
    for (int k = 0; k < kPassKinds; ++k) any |= (pass_on_[k] = passes[k]);
    if (any) pass_sum_.assign(count_.size() * kPassFloats, 0.0);
  }
  bool has_passes() const { return !pass_sum_.empty(); }
  bool has_pass(PassKind k) const { return pass_on_[int(k)]; }
  // The image a host reads, in pixels.
  int width() const { return width_; }
  int height() const { return height_; }
  const PixelRect& rendered() const { return rendered_; }
  // (x, y): a pixel of the frame inside rendered(). Called by exactly one
  // thread per pixel at a time (tiles do not overlap).
  void add(int x, int y, Vec3 v, uint32_t samples) {
    size_t i = size_t(y - rendered_.y0) * size_t(rendered_.width()) + size_t(x - rendered_.x0);
    sum_[3 * i] += v.x;
    sum_[3 * i + 1] += v.y;
    sum_[3 * i + 2] += v.z;
    count_[i] += samples;
  }
  // The sums of a pixel's first-hit pass values (render/passes.h), for the
  // samples add() counted.
  void add_passes(int x, int y, const double sums[kPassFloats]) {
    size_t i = size_t(y - rendered_.y0) * size_t(rendered_.width()) + size_t(x - rendered_.x0);
    for (int c = 0; c < kPassFloats; ++c) pass_sum_[kPassFloats * i + size_t(c)] += sums[c];
  }
  // RGBA float32, width() x height(): the mean of each pixel's samples times
  // the exposure (alpha is not scaled, as in Cycles). Rendered pixels have
  // alpha 1 (black while they have no sample); those outside the border are
  // 0, alpha 0, as Blender leaves them.
  void read_rgba(float* out, bool bottom_up) const;
  // A first-hit pass, pass_channels(k) floats per pixel, width() x height(),
  // not scaled by the exposure; 0 outside the border. The pass must be kept.
  void read_pass(PassKind k, float* out, bool bottom_up) const;
  size_t bytes() const { return (sum_.size() + pass_sum_.size()) * sizeof(double) + count_.size() * sizeof(uint32_t); }
  static size_t bytes_for(int width, int height) { return size_t(width) * height * (3 * sizeof(double) + sizeof(uint32_t)); }

 private:
  PixelRect rendered_;
  double exposure_;  // applied when read, so the sums stay the samples' own
  int origin_x_, origin_y_;  // the image's top-left pixel in the frame
  int width_, height_;
  std::vector<double> sum_;
  std::vector<uint32_t> count_;
  bool pass_on_[kPassKinds] = {};
  std::vector<double> pass_sum_;  // kPassFloats per rendered pixel, when any pass is kept
};

}  // namespace lantern
