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
