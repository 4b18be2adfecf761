// A discrete distribution over weights, sampled by inverting its CDF. Used for
// power-proportional light selection and area-proportional triangle choice.
#pragma once
#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace lantern {

// The first index whose cumulative probability cdf(i) exceeds u, stepping
// back over zero-probability entries, with u rescaled in place to [0,1)
// within the entry; cdf(n-1) == 1. One routine for every layout that keeps
// a CDF: Distribution1D's arrays, and the shares a mesh light keeps beside
// its triangles' geometry (Scene::sample_mesh_light).
template <class Cdf, class Pmf>
uint32_t invert_cdf(uint32_t n, const Cdf& cdf, const Pmf& pmf, float& u) {
  uint32_t i = 0;
  if (n <= 8) {
    // A count for the few-entry case (one light, a quad's two triangles): the
    // cdf rises, so the entries at or below u are those before the answer.
    // Unlike a scan that stops there, it has no branch on u to mispredict.
    for (uint32_t k = 0; k + 1 < n; ++k) i += cdf(k) <= u;
  } else {  // bisection: the first of [lo, hi) with cdf > u, the last entry at most
    uint32_t lo = 0, hi = n - 1;
    while (lo < hi) {
      uint32_t mid = lo + (hi - lo) / 2;
      if (cdf(mid) <= u) lo = mid + 1;
      else hi = mid;
    }
    i = lo;
  }
  while (pmf(i) == 0 && i > 0) --i;  // never return a zero-probability entry
  float below = i == 0 ? 0.0f : cdf(i - 1);
  float p = pmf(i);
  u = std::min((u - below) / (p > 1e-30f ? p : 1e-30f), 0x1.fffffep-1f);
  return i;
}

class Distribution1D {
 public:
  Distribution1D() = default;
  explicit Distribution1D(const std::vector<double>& weights);

  bool empty() const { return total_ <= 0; }
  size_t size() const { return pmf_.size(); }
  double total() const { return total_; }
  float pmf(uint32_t i) const { return pmf_[i]; }
  float cdf(uint32_t i) const { return cdf_[i]; }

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
