// The pixel filter, importance sampled as Cycles does it (scene/film.cpp,
// kernel/camera/camera.h): each sample's offset from the pixel centre is
// drawn from the filter itself, x and y separately from the one-dimensional
// profile, so every sample weighs 1 and the film stays a plain average (no
// splatting into neighbours, no weights to normalise, no negative lobes).
// The offsets invert the CDF of the profile tabulated over equal bins, built
// once per render; sampling bisects the table and allocates nothing. (Cycles
// tabulates the inverse at equal steps of u instead; its few entries in a
// Gaussian's tails stretch 1/1024 of the samples uniformly from 3 to 6 sigma,
// which adds 2% to the variance. Equal bins in x keep the tails' shape.)
#pragma once
#include <string>
#include <vector>

#include "math/vec.h"

namespace lantern {

// Cycles' FilterType; the names are the lower-case forms of Blender's
// scene.cycles.pixel_filter_type items (BOX, GAUSSIAN, BLACKMAN_HARRIS).
enum class PixelFilterType { Box = 0, Gaussian = 1, BlackmanHarris = 2 };

const char* pixel_filter_name(PixelFilterType t);
// False for an unknown name (the parameter table admits only the known ones).
bool pixel_filter_from_name(const std::string& name, PixelFilterType& out);
std::string pixel_filter_choices();  // "box|gaussian|blackman_harris"

// Half the support of a filter `width` pixels wide, in pixels. Cycles widens
// the table for the smooth filters: a Gaussian reaches 1.5 widths either side
// (its sigma is width / 4, so that is 6 sigma), Blackman-Harris one width
// either side; a box reaches half its width.
float pixel_filter_radius(PixelFilterType t, float width);
// The profile at `offset` pixels from the centre, unnormalised, 0 outside
// the support.
float pixel_filter_profile(PixelFilterType t, float width, float offset);

class PixelFilter {
 public:
  // Throws Error naming filter_width when width is not positive.
  PixelFilter(PixelFilterType type, float width);
  // u in [0, 1] -> offset from the pixel centre, in pixels, distributed as
  // the profile. Monotone in u, so the sampler's stratification survives.
  float offset(float u) const {
    // The bin whose CDF range holds u (bisection: 12 steps for 4096 bins),
    // then linear within it, as the density is constant there.
    int lo = 0, hi = bins_ - 1;
    while (lo < hi) {
      const int mid = (lo + hi) >> 1;
      if (cdf_[mid + 1] <= u) lo = mid + 1;
      else hi = mid;
    }
    const float span = cdf_[lo + 1] - cdf_[lo];
    const float f = span > 0.0f ? (u - cdf_[lo]) / span : 0.0f;
    return -radius_ + (float(lo) + f) * bin_;
  }
  Vec2 offset(Vec2 u) const { return Vec2{offset(u.x), offset(u.y)}; }
  PixelFilterType type() const { return type_; }
  float radius() const { return radius_; }

 private:
  PixelFilterType type_;
  float radius_;
  int bins_;
  float bin_;               // a bin's width in pixels
  std::vector<float> cdf_;  // bins_ + 1 entries, 0 ... 1
};

}  // namespace lantern
