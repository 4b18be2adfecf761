#include "sample/pixel_filter.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"
#include "util/number_text.h"

namespace lantern {

namespace {

const char* const kNames[] = {"box", "gaussian", "blackman_harris"};

// Bins of the piecewise-constant density: within a bin the smooth filters
// vary by under 0.1%, and the table (16 KiB) stays in the cache.
constexpr int kDensityBins = 4096;

}  // namespace

const char* pixel_filter_name(PixelFilterType t) { return kNames[int(t)]; }

bool pixel_filter_from_name(const std::string& name, PixelFilterType& out) {
  for (int i = 0; i < 3; ++i)
    if (name == kNames[i]) {
      out = PixelFilterType(i);
      return true;
    }
  return false;
}

std::string pixel_filter_choices() { return std::string(kNames[0]) + "|" + kNames[1] + "|" + kNames[2]; }

float pixel_filter_radius(PixelFilterType t, float width) {
  switch (t) {
    case PixelFilterType::Box: return 0.5f * width;
    case PixelFilterType::Gaussian: return 1.5f * width;
    case PixelFilterType::BlackmanHarris: return width;
  }
  return 0.5f * width;
}

float pixel_filter_profile(PixelFilterType t, float width, float offset) {
  const float r = pixel_filter_radius(t, width);
  if (std::fabs(offset) > r) return 0.0f;
  switch (t) {
    case PixelFilterType::Box: return 1.0f;
    case PixelFilterType::Gaussian: {
      // Cycles' exp(-2 (6 v / (3 width))^2): a Gaussian with sigma = width / 4.
      const float s = 4.0f * offset / width;
      return std::exp(-0.5f * s * s);
    }
    case PixelFilterType::BlackmanHarris: {
      // The 4-term Blackman-Harris window (Harris 1978) centred on the pixel,
      // spanning [-r, r]: its odd cosine terms change sign with the centring.
      const float a = kPi * offset / r;
      return 0.35875f + 0.48829f * std::cos(a) + 0.14128f * std::cos(2.0f * a) + 0.01168f * std::cos(3.0f * a);
    }
  }
  return 1.0f;
}

PixelFilter::PixelFilter(PixelFilterType type, float width) : type_(type), radius_(pixel_filter_radius(type, width)) {
  if (!(width > 0.0f) || !std::isfinite(width))
    throw Error(ErrorCode::InvalidArgument, "filter_width = " + number_text(width) + " must be positive");
  // A box's density is one bin: its inverse is the line -r + 2 r u, and a box
  // of width 1 gives centre + (u - 0.5), the uniform jitter over the pixel
  // Lantern has always used, bit for bit.
  bins_ = type == PixelFilterType::Box ? 1 : kDensityBins;
  bin_ = 2.0f * radius_ / float(bins_);
  // The profile at each bin's midpoint, accumulated in double and normalised,
  // so the last entry is exactly 1.
  std::vector<double> sum(size_t(bins_) + 1, 0.0);
  for (int i = 0; i < bins_; ++i)
    sum[i + 1] = sum[i] + std::fabs(pixel_filter_profile(type, width, -radius_ + (float(i) + 0.5f) * bin_));
  cdf_.resize(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) cdf_[i] = float(sum[i] / sum[size_t(bins_)]);
  cdf_.back() = 1.0f;
}

}  // namespace lantern
