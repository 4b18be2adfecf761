// Build-time generator of the GGX albedo tables that Principled v2 reads
// (ggx_albedo.h): Cycles 4.x's tables (kernel/tables.h, made offline by
// app/cycles_precompute.cpp), with their axes, sizes and definitions,
// computed here rather than copied:
//   ggx_E(roughness, mu)               single-scattering albedo of GGX reflection, F = 1
//   ggx_Eavg(roughness)                its cosine-weighted average, integral of 2 mu E dmu
//   ggx_glass_E(roughness, mu, z)      GGX glass (reflection + refraction, dielectric
//   ggx_glass_inv_E(...)                 Fresnel at the microfacet), IOR > 1 and its inverse
//   ggx_glass_Eavg, ggx_glass_inv_Eavg its average over mu
//   ggx_gen_schlick_ior_s(r, mu, z)    where between F0 and 1 a GGX reflection's albedo lies
//                                      with Cycles' "real Fresnel, remapped" generalized Schlick
//   ggx_schlick5_s(r, mu)              the same for Schlick's (1 - cos)^5 weight (F82 metals)
// Axes as in Cycles: roughness = sqrt(alpha) = i / (n - 1) (at least 1e-4),
// mu = cos(theta_o) = j / (n - 1) (at least 1e-4), z = k / (n - 1) in
// [1e-4, 0.99] with IOR = ior_from_F0(z^4) (z = sqrt|(ior - 1)/(ior + 1)|).
// Masking-shadowing is the height-correlated Smith G2 = 1 / (1 + L(o) + L(i))
// of Cycles 4.x, normals are visible normals (Heitz 2018).
//
// Each entry is the expected weight G2 / G1(wo) (times Fresnel) of a visible
// normal, integrated over the sampler's unit square by jittered stratified
// sampling: n x n strata, one point each, a fixed seed. The integrand jumps
// where reflected light goes below the horizon; stratification makes that
// edge cost O(n^-1.5) (n = 128: 2e-4 on E, against a 1024 x 1024 run), where
// a midpoint rule aligned with the edge was off by 1% at normal incidence.
//
//   ggx_albedo_gen OUTPUT.inc     (the build runs it; see core/CMakeLists.txt)
//
// It is double precision and shares no code with the renderer's float GGX,
// so the furnace tests compare two implementations.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

struct V {
  double x, y, z;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(V a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V normalize(V a) { return a * (1 / std::sqrt(dot(a, a))); }
V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// PCG-style 64-bit LCG: a fixed, portable sequence.
struct Rng {
  uint64_t s;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

double lambda(double alpha, V w) {
  double c2 = w.z * w.z;
  if (c2 >= 1) return 0;
  if (c2 <= 0) return 1e300;
  return 0.5 * (std::sqrt(1 + alpha * alpha * (1 - c2) / c2) - 1);
}

// Heitz 2018, listing 1.
V visible_normal(double alpha, V wo, double u1, double u2) {
  V v = normalize({alpha * wo.x, alpha * wo.y, wo.z});
  double len2 = v.x * v.x + v.y * v.y;
  V t1 = len2 > 0 ? V{-v.y, v.x, 0} * (1 / std::sqrt(len2)) : V{1, 0, 0};
  V t2 = cross(v, t1);
  double r = std::sqrt(u1), phi = 2 * M_PI * u2;
  double p1 = r * std::cos(phi), p2 = r * std::sin(phi), s = 0.5 * (1 + v.z);
  p2 = (1 - s) * std::sqrt(std::max(0.0, 1 - p1 * p1)) + s * p2;
  V nh = t1 * p1 + t2 * p2 + v * std::sqrt(std::max(0.0, 1 - p1 * p1 - p2 * p2));
  return normalize({alpha * nh.x, alpha * nh.y, std::max(1e-12, nh.z)});
}

// Unpolarised dielectric Fresnel; c = cos to the microfacet on wo's side, eta = n beyond / n on wo's side.
double fresnel(double c, double eta, double* cos_t) {
  double s2 = (1 - c * c) / (eta * eta);
  if (s2 >= 1) return 1;
  double t = std::sqrt(1 - s2);
  *cos_t = t;
  double rs = (c - eta * t) / (c + eta * t), rp = (eta * c - t) / (eta * c + t);
  return 0.5 * (rs * rs + rp * rp);
}

double f0_from_ior(double ior) { return ((ior - 1) / (ior + 1)) * ((ior - 1) / (ior + 1)); }
double ior_from_f0(double f0) {
  double s = std::sqrt(std::min(0.99, std::max(0.0, f0)));
  return (1 + s) / (1 - s);
}
double ior_of_z(double z) { return ior_from_f0(z * z * z * z); }

// What each visible normal h contributes, for one table.
enum class Term { E, Glass, SchlickIor, Schlick5 };

struct Sample {
  double value = 0, weight = 0;  // value: the table's integrand; weight: plain G2 / G1 (the ratio tables' denominator)
};

Sample contribution(Term term, double alpha, V wo, double lo, double eta, V h) {
  Sample s;
  double c = dot(wo, h);
  if (c <= 0) return s;
  V r = h * (2 * c) - wo;
  double wr = r.z > 0 ? (1 + lo) / (1 + lo + lambda(alpha, r)) : 0;
  switch (term) {
    case Term::E: s.value = wr; break;
    case Term::Glass: {
      if (std::abs(eta - 1) < 1e-4) {  // Cycles: a singular, straight pass (no masking)
        s.value = 1;
        break;
      }
      double cos_t = 0, F = fresnel(c, eta, &cos_t);
      double wt = 0;
      if (F < 1) {
        V t = h * (c / eta - cos_t) - wo * (1 / eta);
        if (t.z < 0) wt = (1 + lo) / (1 + lo + lambda(alpha, t));
      }
      s.value = F * wr + (1 - F) * wt;
      break;
    }
    case Term::SchlickIor: {
      double cos_t = 0, F0 = f0_from_ior(eta);
      double t = std::min(1.0, std::max(0.0, (fresnel(c, eta, &cos_t) - F0) / (1 - F0)));
      s.value = wr * t;
      s.weight = wr;
      break;
    }
    case Term::Schlick5: {
      double m = std::min(1.0, std::max(0.0, 1 - c));
      s.value = wr * m * m * m * m * m;
      s.weight = wr;
      break;
    }
  }
  return s;
}

double integrate(Term term, double roughness, double mu, double eta, int n, uint64_t seed) {
  double alpha = roughness * roughness;
  V wo{std::sqrt(std::max(0.0, 1 - mu * mu)), 0, mu};
  double lo = lambda(alpha, wo);
  Rng rng{seed * 0x9E3779B97F4A7C15ULL + 1};
  double value = 0, weight = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double u1 = (i + rng.next()) / n, u2 = (j + rng.next()) / n;
      Sample s = contribution(term, alpha, wo, lo, eta, visible_normal(alpha, wo, u1, u2));
      value += s.value;
      weight += s.weight;
    }
  if (term == Term::SchlickIor || term == Term::Schlick5) return weight > 0 ? value / weight : 0;
  return value / (double(n) * n);
}

double clamp_axis(int i, int n, double lo, double hi) { return std::min(hi, std::max(lo, double(i) / (n - 1))); }

// Gauss-Legendre nodes and weights on [0, 1] (Newton on P_n).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = t;
      for (int k = 2; k <= n; ++k) {
        double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1);
      double dt = p1 / dp;
      t -= dt;
      if (std::abs(dt) < 1e-15) break;
    }
    x[i] = 0.5 * (1 - t);
    w[i] = 1 / ((1 - t * t) * dp * dp);  // 2 / ((1 - t^2) P'^2), halved for [0, 1]
  }
}

void write(FILE* f, const char* name, const std::vector<double>& v, const char* what) {
  std::fprintf(f, "// %s\nconstexpr float %s[%zu] = {", what, name, v.size());
  for (size_t i = 0; i < v.size(); ++i) std::fprintf(f, "%s%.7ef", i % 8 ? ", " : (i ? ",\n    " : "\n    "), float(v[i]));
  std::fprintf(f, "};\n\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: ggx_albedo_gen OUTPUT.inc\n");
    return 2;
  }
  const int kE = 32, kG = 16;                  // Cycles' table sizes
  const int kStrataE = 128, kStrata3 = 48;     // strata per side: 2D tables, 3D tables
  const int kAvgNodes = 24, kStrataAvg = 64;   // ggx_Eavg's quadrature over mu
  uint64_t seed = 1;
  std::vector<double> E(kE * kE), Eavg(kE);
  for (int y = 0; y < kE; ++y)
    for (int x = 0; x < kE; ++x)
      E[y * kE + x] = std::min(1.0, integrate(Term::E, clamp_axis(x, kE, 1e-4, 1), clamp_axis(y, kE, 1e-4, 1), 1, kStrataE, seed++));
  std::vector<double> gx, gw;
  gauss_legendre(kAvgNodes, gx, gw);
  for (int x = 0; x < kE; ++x) {
    double sum = 0;
    for (int k = 0; k < kAvgNodes; ++k)
      sum += gw[k] * 2 * gx[k] * integrate(Term::E, clamp_axis(x, kE, 1e-4, 1), gx[k], 1, kStrataAvg, seed++);
    Eavg[x] = std::min(1.0, sum);
  }
  // Glass: its E per (roughness, mu, z); the average over mu by the
  // trapezoid rule on 2 mu E over the table's own mu nodes (E is smooth in
  // mu but for the critical angle inside, where 2 mu is small).
  auto glass = [&](bool inverse, std::vector<double>& e, std::vector<double>& avg) {
    e.assign(kG * kG * kG, 0);
    avg.assign(kG * kG, 0);
    for (int z = 0; z < kG; ++z) {
      double ior = ior_of_z(clamp_axis(z, kG, 1e-4, 0.99));
      double eta = inverse ? 1 / ior : ior;
      for (int y = 0; y < kG; ++y)
        for (int x = 0; x < kG; ++x)
          e[(z * kG + y) * kG + x] =
              std::min(1.0, integrate(Term::Glass, clamp_axis(x, kG, 1e-4, 1), clamp_axis(y, kG, 1e-4, 1), eta, kStrata3, seed++));
      for (int x = 0; x < kG; ++x) {
        double sum = 0;
        for (int y = 0; y + 1 < kG; ++y) {
          double m0 = double(y) / (kG - 1), m1 = double(y + 1) / (kG - 1);
          sum += 0.5 * (m1 - m0) * (2 * m0 * e[(z * kG + y) * kG + x] + 2 * m1 * e[(z * kG + y + 1) * kG + x]);
        }
        avg[z * kG + x] = std::min(1.0, sum);
      }
    }
  };
  std::vector<double> gE, gEavg, giE, giEavg;
  glass(false, gE, gEavg);
  glass(true, giE, giEavg);
  std::vector<double> s_ior(kG * kG * kG), s5(kG * kG);
  for (int z = 0; z < kG; ++z) {
    double ior = ior_of_z(clamp_axis(z, kG, 1e-4, 0.99));
    for (int y = 0; y < kG; ++y)
      for (int x = 0; x < kG; ++x)
        s_ior[(z * kG + y) * kG + x] =
            integrate(Term::SchlickIor, clamp_axis(x, kG, 1e-4, 1), clamp_axis(y, kG, 1e-4, 1), ior, kStrata3, seed++);
  }
  for (int y = 0; y < kG; ++y)
    for (int x = 0; x < kG; ++x)
      s5[y * kG + x] = integrate(Term::Schlick5, clamp_axis(x, kG, 1e-4, 1), clamp_axis(y, kG, 1e-4, 1), 1, kStrata3, seed++);

  const std::string tmp = std::string(argv[1]) + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) {
    std::perror(tmp.c_str());
    return 1;
  }
  std::fprintf(f, "// Generated by core/shading/ggx_albedo_gen.cpp at build time: do not edit.\n\n");
  write(f, "kGgxE", E, "[mu][roughness], 32 x 32");
  write(f, "kGgxEavg", Eavg, "[roughness], 32");
  write(f, "kGlassE", gE, "[z][mu][roughness], 16^3, IOR > 1");
  write(f, "kGlassEavg", gEavg, "[z][roughness], 16^2, IOR > 1");
  write(f, "kGlassInvE", giE, "[z][mu][roughness], 16^3, IOR < 1");
  write(f, "kGlassInvEavg", giEavg, "[z][roughness], 16^2, IOR < 1");
  write(f, "kSchlickIorS", s_ior, "[z][mu][roughness], 16^3");
  write(f, "kSchlick5S", s5, "[mu][roughness], 16^2");
  if (std::fclose(f) != 0 || std::rename(tmp.c_str(), argv[1]) != 0) {
    std::perror(argv[1]);
    return 1;
  }
  return 0;
}
