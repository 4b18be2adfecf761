// A discrete distribution over weights, sampled by inverting its CDF. Used for
// power-proportional light selection and area-proportional triangle choice.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lantern {

class Distribution1D {
 public:
  Distribution1D() = default;
  explicit Distribution1D(const std::vector<double>& weights);

  bool empty() const { return total_ <= 0; }
  size_t size() const { return pmf_.size(); }
  double total() const { return total_; }
  float pmf(uint32_t i) const { return pmf_[i]; }

  // Picks an index with probability pmf(i); `u` in [0,1) is rescaled in place so
  // the same number can drive a second, independent decision.
  uint32_t sample(float& u) const;

  // Picks an index as sample() would with the entries `excluded` (ascending,
  // together holding probability `excluded_mass`) taken out: an index i not
  // excluded comes with probability pmf(i) / (1 - excluded_mass). False when
  // rounding lands on an excluded entry (probability ~1e-7).
  bool sample_excluding(float u, const uint32_t* excluded, int count, double excluded_mass, uint32_t& index) const;

  size_t bytes() const { return cdf_.capacity() * sizeof(float) + pmf_.capacity() * sizeof(float); }

 private:
  std::vector<float> cdf_;  // cdf_[i] = P(index <= i), cdf_.back() == 1
  std::vector<float> pmf_;
  double total_ = 0;
};

}  // namespace lantern
