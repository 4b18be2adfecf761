#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sample/distribution.h"

using namespace lantern;

// Chi-square goodness of fit of sampled frequencies against the pmf. With
// k-1 = 4 degrees of freedom, P(chi2 > 18.47) = 0.001: a correct sampler fails
// one seed in a thousand, and the seed is fixed.
TEST(Distribution1D, SamplesFollowTheWeights) {
  std::vector<double> w = {1, 0, 3, 0.5, 2, 0.25};
  Distribution1D d(w);
  double total = 6.75;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> U(0, 1);
  const int n = 200000;
  std::vector<int> count(w.size(), 0);
  for (int i = 0; i < n; ++i) {
    float u = U(rng);
    uint32_t k = d.sample(u);
    ASSERT_LT(k, w.size());
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    ++count[k];
  }
  EXPECT_EQ(count[1], 0) << "a zero weight was sampled";
  double chi2 = 0;
  for (size_t k = 0; k < w.size(); ++k) {
    if (w[k] == 0) continue;
    double expected = n * w[k] / total;
    EXPECT_NEAR(d.pmf(uint32_t(k)), w[k] / total, 1e-6);
    chi2 += (count[k] - expected) * (count[k] - expected) / expected;
  }
  EXPECT_LT(chi2, 18.47);
}

TEST(Distribution1D, RescaledNumberIsUniform) {
  Distribution1D d({1, 1});
  float u = 0.75f;
  EXPECT_EQ(d.sample(u), 1u);
  EXPECT_NEAR(u, 0.5f, 1e-6);
}

TEST(Distribution1D, AllZeroIsEmpty) {
  Distribution1D d({0, 0});
  EXPECT_TRUE(d.empty());
}

// Past 8 entries the inversion bisects; it must pick the entry a plain scan
// of the CDF picks (the first whose cdf exceeds u, stepped back over
// zero-probability entries), with u rescaled into that entry.
TEST(Distribution1D, BisectionPicksWhatAScanPicks) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> U(0, 1);
  std::vector<double> w(1000);
  for (size_t i = 0; i < w.size(); ++i) w[i] = (i / 37) % 3 == 1 ? 0.0 : double(U(rng));  // runs of zeros
  Distribution1D d(w);
  for (int n = 0; n < 100000; ++n) {
    const float u0 = U(rng);
    uint32_t scan = 0;
    while (scan + 1 < d.size() && d.cdf(scan) <= u0) ++scan;
    while (d.pmf(scan) == 0 && scan > 0) --scan;
    float u = u0;
    ASSERT_EQ(d.sample(u), scan) << "u = " << u0;
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
  }
}
