// Checks shared by the BSDF tests: a chi-square test of bsdf_sample against
// bsdf_pdf (as Mitsuba and pbrt run them), and directional albedos by
// quadrature of bsdf_eval and by sampling.
#pragma once
#include <cmath>
#include <random>
#include <vector>

#include "shading/bsdf.h"

namespace lantern::test {

inline Vec3 direction(float theta, float phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// Regularised upper incomplete gamma Q(a, x): the chi-square p-value is Q(dof/2, chi2/2).
inline double gamma_q(double a, double x) {
  if (x <= 0) return 1;
  double gln = std::lgamma(a);
  if (x < a + 1) {  // series for P
    double sum = 1 / a, term = sum;
    for (int n = 1; n < 1000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-14) break;
    }
    return 1 - sum * std::exp(-x + a * std::log(x) - gln);
  }
  // Lentz's continued fraction for Q
  double b = x + 1 - a, c = 1e300, d = 1 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < 1e-300) d = 1e-300;
    c = b + an / c;
    if (std::abs(c) < 1e-300) c = 1e-300;
    d = 1 / d;
    double del = d * c;
    h *= del;
    if (std::abs(del - 1) < 1e-14) break;
  }
  return std::exp(-x + a * std::log(x) - gln) * h;
}

// Bins the sphere in (theta, phi); compares the histogram of sampled
// directions with bsdf_pdf integrated over each bin.
struct ChiSquare {
  static constexpr int kTheta = 24, kPhi = 48;
  double p_value = 0;
  double max_weight_error = 0;  // |weight - eval / pdf| relative, over the samples

  ChiSquare(const ShadingPoint& sp, Vec3 wo, int samples, uint32_t seed) {
    std::vector<double> observed(kTheta * kPhi, 0.0), expected(kTheta * kPhi, 0.0);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> U(0, 1);
    for (int i = 0; i < samples; ++i) {
      BsdfSample s;
      if (!bsdf_sample(sp, wo, {U(rng), U(rng)}, U(rng), s) || s.delta) continue;
      float theta = std::acos(std::min(1.0f, std::max(-1.0f, s.wi.z)));
      float phi = std::atan2(s.wi.y, s.wi.x);
      if (phi < 0) phi += 2 * kPi;
      int ti = std::min(kTheta - 1, int(theta / kPi * kTheta)), pi = std::min(kPhi - 1, int(phi / (2 * kPi) * kPhi));
      observed[ti * kPhi + pi] += 1;
      Vec3 f = bsdf_eval(sp, wo, s.wi);
      float pdf = bsdf_pdf(sp, wo, s.wi);
      if (pdf > 0) {
        double err = std::abs(double(s.weight.x) - double(f.x) / pdf) / std::max(1e-3, double(f.x) / pdf);
        max_weight_error = std::max(max_weight_error, err);
      }
    }
    // Midpoint rule inside each bin, refined where a narrow lobe makes it
    // disagree with a rule half as fine (roughness 0.1 lobes are ~1 degree wide).
    auto integrate = [&](int ti, int pi, int sub) {
      double sum = 0;
      for (int a = 0; a < sub; ++a)
        for (int b = 0; b < sub; ++b) {
          double th = (ti + (a + 0.5) / sub) * kPi / kTheta, ph = (pi + (b + 0.5) / sub) * 2 * kPi / kPhi;
          sum += bsdf_pdf(sp, wo, direction(float(th), float(ph))) * std::sin(th);
        }
      return sum * (kPi / kTheta) * (2 * kPi / kPhi) / (sub * sub);
    };
    for (int ti = 0; ti < kTheta; ++ti)
      for (int pi = 0; pi < kPhi; ++pi) {
        double coarse = integrate(ti, pi, 8), fine = integrate(ti, pi, 16);
        for (int sub = 32; sub <= 256 && std::abs(fine - coarse) > 1e-4 * std::max(fine, 1e-3); sub *= 2) {
          coarse = fine;
          fine = integrate(ti, pi, sub);
        }
        expected[ti * kPhi + pi] = fine * samples;
      }
    // Pool the bins expected to hold fewer than 5 samples (the test's validity condition).
    double chi2 = 0, pooled_obs = 0, pooled_exp = 0;
    int dof = -1;
    for (size_t i = 0; i < observed.size(); ++i) {
      if (expected[i] < 5) {
        pooled_obs += observed[i];
        pooled_exp += expected[i];
        continue;
      }
      chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
      ++dof;
    }
    if (pooled_exp > 5) {
      chi2 += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
      ++dof;
    } else if (pooled_obs > 20) {
      chi2 = 1e30;  // samples where the pdf says there are none
    }
    p_value = dof > 0 ? gamma_q(0.5 * dof, 0.5 * chi2) : 0;
  }
};

// Directional albedo by quadrature of bsdf_eval over the sphere: the
// expected energy, computed without the sampling code.
inline double albedo_by_quadrature(const ShadingPoint& sp, Vec3 wo) {
  const int nt = 1200, np = 240;
  double sum = 0;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < np; ++j) {
      double th = (i + 0.5) * kPi / nt, ph = (j + 0.5) * 2 * kPi / np;
      sum += bsdf_eval(sp, wo, direction(float(th), float(ph))).x * std::sin(th);
    }
  return sum * (kPi / nt) * (2 * kPi / np);
}

// Monte Carlo directional albedo: the mean red sampling weight over n
// samples from wo, with its standard error.
struct Estimate {
  double mean, se;
};
inline Estimate albedo_by_sampling(const ShadingPoint& sp, Vec3 wo, std::mt19937& rng, int n = 200000) {
  std::uniform_real_distribution<float> U(0, 1);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    BsdfSample s;
    double w = bsdf_sample(sp, wo, {U(rng), U(rng)}, U(rng), s) ? s.weight.x : 0;
    sum += w;
    sum2 += w * w;
  }
  double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

}  // namespace lantern::test
