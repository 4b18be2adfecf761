#include "sample/distribution.h"

#include <algorithm>

namespace lantern {

Distribution1D::Distribution1D(const std::vector<double>& weights) {
  total_ = 0;
  for (double w : weights) total_ += w > 0 ? w : 0;
  cdf_.resize(weights.size());
  pmf_.resize(weights.size());
  if (total_ <= 0) return;
  double running = 0;
  for (size_t i = 0; i < weights.size(); ++i) {
    double w = weights[i] > 0 ? weights[i] : 0;
    pmf_[i] = float(w / total_);
    running += w;
    cdf_[i] = float(running / total_);
  }
  // Make the last non-zero entry exactly 1 so every u < 1 finds an index.
  for (size_t i = cdf_.size(); i-- > 0;) {
    if (pmf_[i] > 0) {
      for (size_t j = i; j < cdf_.size(); ++j) cdf_[j] = 1.0f;
      break;
    }
  }
}

uint32_t Distribution1D::sample(float& u) const {
  return invert_cdf(uint32_t(cdf_.size()), [this](uint32_t i) { return cdf_[i]; },
                    [this](uint32_t i) { return pmf_[i]; }, u);
}

bool Distribution1D::sample_excluding(float u, const uint32_t* excluded, int count, double excluded_mass,
                                      uint32_t& index) const {
  // Map u onto the CDF with the excluded intervals cut out: walk them in
  // order, stepping over each one that starts at or before the point reached.
  double x = double(u) * (1 - excluded_mass);
  for (int j = 0; j < count; ++j) {
    uint32_t e = excluded[j];
    double start = e == 0 ? 0.0 : cdf_[e - 1];
    if (x >= start) x += pmf_[e];
    else break;
  }
  float v = float(std::min(x, double(0x1.fffffep-1f)));
  index = sample(v);
  return !std::binary_search(excluded, excluded + count, index);
}

}  // namespace lantern
