#include "shading/principled_v2.h"

#include "sample/warp.h"
#include "shading/bsdf.h"
#include "shading/ggx_albedo.h"

namespace lantern {

namespace {

// Cycles' CLOSURE_WEIGHT_CUTOFF: lighter closures are not made at all.
constexpr float kWeightCutoff = 1e-5f;

float saturate(float x) { return std::min(1.0f, std::max(0.0f, x)); }
Vec3 saturate(Vec3 v) { return {saturate(v.x), saturate(v.y), saturate(v.z)}; }
Vec3 mix(Vec3 a, Vec3 b, float t) { return a + (b - a) * t; }
Vec3 sqrt3(Vec3 v) { return {std::sqrt(v.x), std::sqrt(v.y), std::sqrt(v.z)}; }
float f0_from_ior(float ior) {
  float r = (ior - 1) / (ior + 1);
  return r * r;
}
float ior_from_f0(float f0) {
  float s = std::sqrt(std::min(0.99f, std::max(0.0f, f0)));
  return (1 + s) / (1 - s);
}
float alpha_of(float roughness) { return std::max(1e-4f, roughness * roughness); }
Vec3 reflect_z(Vec3 w, Vec3 h) { return h * (2 * dot(w, h)) - w; }
bool refract(Vec3 w, Vec3 h, float eta, Vec3& out) {
  float c = dot(w, h);
  float sin2_t = (1 - c * c) / (eta * eta);
  if (sin2_t >= 1) return false;
  out = normalize(-w / eta + h * (c / eta - std::sqrt(1 - sin2_t)));
  return true;
}

// Cycles' closure_layering_weight: what a layer of (per unit weight)
// albedo `albedo` leaves to the layers below w. A channel w lacks takes no
// part (Cycles' safe_divide_color gives it 0).
Vec3 layered_below(Vec3 w, Vec3 albedo) {
  float m = 0;
  for (int c = 0; c < 3; ++c)
    if (w[c] != 0) m = std::max(m, albedo[c]);
  return w * saturate(1 - m);
}

// microfacet_ggx_preserve_energy: the single-scattering lobe times
// 1 + Fms (1 - E) / E, Fms = Fss E_avg / (1 - Fss (1 - E_avg)) (Kulla and
// Conty 2017, appendix; for Fss = 1 this is 1 / E). `darkening` is the
// part Cycles folds into the closure's weight, which its albedo estimate,
// and so the layering below a specular layer, sees.
struct Compensation {
  Vec3 scale, darkening;
};
Compensation energy_compensation(float E, float E_avg, Vec3 Fss) {
  E = std::max(E, 1e-4f);
  float missing = (1 - E) / E;
  Compensation c;
  for (int i = 0; i < 3; ++i) {
    float fms = Fss[i] * E_avg / (1 - Fss[i] * (1 - E_avg));
    c.scale[i] = 1 + fms * missing;
  }
  c.darkening = c.scale / (1 + missing);
  return c;
}

// Cycles' "real Fresnel, remapped" generalized Schlick (exponent < 0):
// F = mix(f0, 1, s), s the exact dielectric Fresnel of eta rescaled from
// [F0(eta), 1] to [0, 1].
Vec3 remapped_fresnel(Vec3 f0, float eta, float cos_h) {
  float F0 = f0_from_ior(eta);
  float s = F0 < 1 ? saturate((fresnel_dielectric(cos_h, eta) - F0) / (1 - F0)) : 1;
  return mix(f0, Vec3(1.0f), s);
}

// Fss of remapped_fresnel, its hemispherical average (2 integral of F cos):
// Kulla and Conty 2017's fit of the exact Fresnel's, remapped as F is.
Vec3 average_remapped_fresnel(Vec3 f0, float eta) {
  const float real_f0 = f0_from_ior(eta);
  const float real_fss = eta < 1 ? 0.997118f + eta * (0.1014f - eta * (0.965241f + eta * 0.130607f))
                                 : (eta - 1) / (4.08567f + 1.00071f * eta);
  return mix(f0, Vec3(1.0f), real_f0 < 1 ? saturate((real_fss - real_f0) / (1 - real_f0)) : 1);
}

// F82-tint (Kutz et al.): Schlick's F0 -> 1 less b cos (1 - cos)^6.
Vec3 f82_fresnel(Vec3 f0, Vec3 b, float cos_h) {
  float m = saturate(1 - cos_h), m5 = m * m * m * m * m;
  return saturate(mix(f0, Vec3(1.0f), m5) - b * (cos_h * m5 * m));
}

// GGX reflection's D G2 / (4 cos_o) (f cos without Fresnel) and its visible-normal density.
float ggx_reflection(const Ggx& g, Vec3 wo, Vec3 wi, Vec3 h, float& pdf) {
  pdf = g.pdf_visible(wo, h) / (4 * dot(wo, h));
  return g.D(h) * g.G2_correlated(wo, wi) / (4 * wo.z);
}

// The sheen lobe's f cos, which is also its density (an LTC is normalised).
float sheen_value(const PrincipledV2& p, Vec3 wi) {
  if (wi.z <= 0) return 0;
  float x = wi.x * p.sheen_x.x + wi.y * p.sheen_x.y, y = wi.y * p.sheen_x.x - wi.x * p.sheen_x.y;
  float ax = p.sheen.a * x + p.sheen.b * wi.z, ay = p.sheen.a * y;
  float len2 = ax * ax + ay * ay + wi.z * wi.z;
  float q = p.sheen.a / len2;
  return kInvPi * wi.z * q * q;
}

// The glass lobe's reflectance and transmittance at a microfacet.
void glass_fresnel(const PrincipledV2& p, float cos_h, Vec3& R, Vec3& T) {
  R = remapped_fresnel(p.glass_f0, p.glass_eta, cos_h);
  T = (Vec3(1.0f) - R) * p.glass_tint;
}

float share_reflected(Vec3 R, Vec3 T) {
  float s = average(R) + average(T);
  return s > 0 ? average(R) / s : 0;
}

}  // namespace

SheenLtc sheen_ltc(float x, float y) {
  x = saturate(x);
  SheenLtc l;
  l.a = (2.58126f * x + 0.813703f * y) * y / (1 + 0.310327f * x * x + 2.60994f * x * y);
  l.b = std::sqrt(1 - x) * (y - 1) * y * y * y / (0.0000254053f + 1.71228f * x - 1.71506f * x * y + 1.34174f * y * y);
  float s = y * (0.0206607f + 1.58491f * y) / (0.0379424f + y * (1.32227f + y));
  float m = y * (-0.193854f + y * (-1.14885f + y * (1.7932f - 0.95943f * y * y))) / (0.046391f + y);
  float o = y * (0.000654023f + (-0.0207818f + 0.119681f * y) * y) / (1.26264f + y * (-1.92021f + y));
  float d = (x - m) / s;
  l.albedo = saturate(std::exp(-0.5f * d * d) / (s * std::sqrt(2 * kPi)) + o);
  return l;
}

PrincipledV2 principled_v2(const ShadingPoint& sp, Vec3 wo, bool outside) {
  const PrincipledV2Inputs& m = sp.material->v2;
  PrincipledV2 p;
  const float mu = wo.z;
  const Vec3 base = vmax(sp.base_color, Vec3(0.0f)), clamped_base = vmin(base, Vec3(1.0f));
  const Vec3 specular_tint = vmax(m.specular_tint, Vec3(0.0f));
  p.roughness = saturate(sp.roughness);
  p.base = Ggx{alpha_of(p.roughness)};
  p.base_delta = p.roughness < kDeltaRoughness;
  Vec3 w(1.0f);           // what the layers above leave
  Vec3 albedo[PrincipledV2::kLobes];  // each lobe's albedo estimate, for the lobe choice

  // Sheen (bsdf_sheen_setup): its weight carries its albedo already.
  const float sheen_weight = std::max(0.0f, m.sheen_weight);
  if (sheen_weight > kWeightCutoff) {
    p.sheen = sheen_ltc(mu, std::min(1.0f, std::max(1e-3f, m.sheen_roughness)));
    if (std::abs(p.sheen.a) >= 1e-5f && p.sheen.albedo >= 1e-5f) {
      float len = std::sqrt(wo.x * wo.x + wo.y * wo.y);
      p.sheen_x = len > 1e-7f ? Vec2{wo.x / len, wo.y / len} : Vec2{1, 0};
      const Vec3 sheen = vmax(m.sheen_tint, Vec3(0.0f)) * (sheen_weight * p.sheen.albedo);
      p.active[PrincipledV2::kSheen] = true;
      p.weight[PrincipledV2::kSheen] = sheen * w;
      albedo[PrincipledV2::kSheen] = Vec3(1.0f);
      w = layered_below(w, sheen);
    }
  }
  // Coat: a GGX dielectric of coat_ior on either side (Cycles does not
  // invert it from inside); its albedo estimate is the smooth surface's F.
  const float coat_weight = std::max(0.0f, m.coat_weight);
  if (coat_weight > kWeightCutoff) {
    p.coat_ior = std::max(1.0f, m.coat_ior);
    p.coat_roughness = saturate(m.coat_roughness);
    p.coat = Ggx{alpha_of(p.coat_roughness)};
    p.coat_delta = p.coat_roughness < kDeltaRoughness;
    const float F = fresnel_dielectric(mu, p.coat_ior);
    p.active[PrincipledV2::kCoat] = true;
    p.weight[PrincipledV2::kCoat] = w * coat_weight;
    albedo[PrincipledV2::kCoat] = Vec3(F);
    w = layered_below(w, Vec3(coat_weight * F));
    const Vec3 tint = vmax(m.coat_tint, Vec3(0.0f));
    if (!(tint.x == 1 && tint.y == 1 && tint.z == 1)) {
      // Beer's law through a coat of unit thickness along the refracted view
      // (tint is the colour at normal incidence), mixed in by coat_weight.
      float inv = 1 / p.coat_ior;
      float cos_t = std::sqrt(std::max(0.0f, 1 - inv * inv * (1 - mu * mu)));
      float depth = 1 / std::max(cos_t, 1e-6f);
      Vec3 through{std::pow(tint.x, depth), std::pow(tint.y, depth), std::pow(tint.z, depth)};
      w *= mix(Vec3(1.0f), through, coat_weight);
    }
  }
  // Metal: F82-tint, its b solved so that F(acos(1/7)) = Schlick there x tint.
  const float metallic = saturate(sp.metallic);
  if (metallic > kWeightCutoff) {
    p.metal_f0 = clamped_base;
    const Vec3 f82 = vmin(specular_tint, Vec3(1.0f));
    if (!(f82.x == 1 && f82.y == 1 && f82.z == 1)) {
      const float f = 6.0f / 7.0f, f5 = f * f * f * f * f;
      p.metal_b = mix(p.metal_f0, Vec3(1.0f), f5) * (7 / (f5 * f)) * (Vec3(1.0f) - f82);
    }
    // Fss: the F82-tint Fresnel's hemispherical average, 2 integral of F cos.
    const Vec3 fss = mix(p.metal_f0, Vec3(1.0f), 1.0f / 21) - p.metal_b * (1.0f / 126);
    const Compensation c = energy_compensation(ggx_albedo::E(p.roughness, mu), ggx_albedo::E_avg(p.roughness), fss);
    p.active[PrincipledV2::kMetal] = true;
    p.weight[PrincipledV2::kMetal] = w * c.scale * metallic;
    albedo[PrincipledV2::kMetal] = mix(p.metal_f0, Vec3(1.0f), ggx_albedo::schlick5_s(p.roughness, mu));
    w *= 1 - metallic;
  }
  // Glass.
  const float transmission = saturate(sp.transmission);
  const float ior = std::max(1e-5f, sp.material->ior);
  if (transmission > kWeightCutoff) {
    p.glass_eta = outside ? ior : 1 / ior;
    p.glass_f0 = saturate(specular_tint * f0_from_ior(ior));
    p.glass_tint = sqrt3(clamped_base);
    // Cycles: a transmitting lobe's Fss is its transmission tint (a black
    // one leaves reflection alone, whose Fss is the specular layer's kind).
    const Vec3 fss = is_black(p.glass_tint) ? average_remapped_fresnel(p.glass_f0, p.glass_eta) : p.glass_tint;
    const Compensation c = energy_compensation(ggx_albedo::glass_E(p.roughness, mu, p.glass_eta),
                                               ggx_albedo::glass_E_avg(p.roughness, p.glass_eta), fss);
    p.active[PrincipledV2::kGlass] = true;
    p.weight[PrincipledV2::kGlass] = w * c.scale * transmission;
    Vec3 R, T;
    glass_fresnel(p, mu, R, T);
    albedo[PrincipledV2::kGlass] = mix(p.glass_f0, Vec3(1.0f), ggx_albedo::schlick_ior_s(p.roughness, mu, p.glass_eta)) + T;
    w *= 1 - transmission;
  }
  // The specular layer: F0 of the IOR scaled by 2 x specular_ior_level, the
  // IOR re-derived from it (Cycles' "IOR adjustment").
  float eta = ior, f0 = f0_from_ior(ior);
  const float level = std::max(0.0f, m.specular_ior_level);
  if (level != 0.5f) {
    f0 *= 2 * level;
    eta = ior_from_f0(f0);
    if (ior < 1) eta = 1 / eta;
  }
  if (eta != 1 && !is_black(w)) {
    p.spec_eta = eta;
    p.spec_f0 = saturate(specular_tint * f0);
    const Compensation c = energy_compensation(ggx_albedo::E(p.roughness, mu), ggx_albedo::E_avg(p.roughness),
                                               average_remapped_fresnel(p.spec_f0, eta));
    const Vec3 estimate = mix(p.spec_f0, Vec3(1.0f), ggx_albedo::schlick_ior_s(p.roughness, mu, eta));
    p.active[PrincipledV2::kSpecular] = true;
    p.weight[PrincipledV2::kSpecular] = w * c.scale;
    albedo[PrincipledV2::kSpecular] = estimate;
    w = layered_below(w, c.darkening * estimate);
  }
  // Diffuse, and subsurface's share as diffuse with the clamped colour.
  const float subsurface = saturate(m.subsurface_weight);
  const Vec3 diffuse = (base * (1 - subsurface) + clamped_base * subsurface) * w;
  if (max_component(diffuse) > 0) {
    p.active[PrincipledV2::kDiffuse] = true;
    p.weight[PrincipledV2::kDiffuse] = diffuse;
    albedo[PrincipledV2::kDiffuse] = Vec3(1.0f);
  }
  // Sampling: each lobe by its weight times its albedo estimate, and never
  // less than a thousandth of its weight: an estimate can be 0 where the
  // lobe is not (a black-tinted specular layer seen head-on still reflects
  // from tilted microfacets), and a lobe never sampled is a biased one.
  float sum = 0;
  for (int i = 0; i < PrincipledV2::kLobes; ++i) {
    if (!p.active[i]) continue;
    p.pick[i] = std::max(average(p.weight[i] * albedo[i]), 1e-3f * std::max(0.0f, average(p.weight[i])));
    sum += p.pick[i];
  }
  for (int i = 0; i < PrincipledV2::kLobes; ++i) p.pick[i] = sum > 0 ? p.pick[i] / sum : 0;
  return p;
}

Vec3 principled_v2_eval(const PrincipledV2& p, Vec3 wo, Vec3 wi, bool reflects, float bump, float& pdf) {
  pdf = 0;
  Vec3 value(0.0f);
  if (wo.z <= 0 || wi.z == 0) return value;
  if (wi.z > 0) {
    if (!reflects) return value;
    if (p.pick[PrincipledV2::kSheen] > 0) {
      float v = sheen_value(p, wi);
      value += p.weight[PrincipledV2::kSheen] * (v * bump);
      pdf += p.pick[PrincipledV2::kSheen] * v;
    }
    if (p.pick[PrincipledV2::kDiffuse] > 0) {
      value += p.weight[PrincipledV2::kDiffuse] * (wi.z * kInvPi * bump);
      pdf += p.pick[PrincipledV2::kDiffuse] * cosine_hemisphere_pdf(wi.z);
    }
    const Vec3 h = normalize(wo + wi);
    const float cos_h = dot(wo, h);
    if (cos_h <= 0) return value;
    if (p.active[PrincipledV2::kCoat] && !p.coat_delta) {
      float q, v = ggx_reflection(p.coat, wo, wi, h, q);
      value += p.weight[PrincipledV2::kCoat] * (fresnel_dielectric(cos_h, p.coat_ior) * v);
      pdf += p.pick[PrincipledV2::kCoat] * q;
    }
    if (p.base_delta) return value;
    const bool metal = p.active[PrincipledV2::kMetal], glass = p.active[PrincipledV2::kGlass],
               spec = p.active[PrincipledV2::kSpecular];
    if (!metal && !glass && !spec) return value;
    float q, v = ggx_reflection(p.base, wo, wi, h, q);
    if (metal) {
      value += p.weight[PrincipledV2::kMetal] * f82_fresnel(p.metal_f0, p.metal_b, cos_h) * v;
      pdf += p.pick[PrincipledV2::kMetal] * q;
    }
    if (spec) {
      value += p.weight[PrincipledV2::kSpecular] * remapped_fresnel(p.spec_f0, p.spec_eta, cos_h) * v;
      pdf += p.pick[PrincipledV2::kSpecular] * q;
    }
    if (glass) {
      Vec3 R, T;
      glass_fresnel(p, cos_h, R, T);
      value += p.weight[PrincipledV2::kGlass] * R * v;
      pdf += p.pick[PrincipledV2::kGlass] * share_reflected(R, T) * q;
    }
    return value;
  }
  // Refraction: the glass lobe alone (Walter et al. 2007, eq. 21's Jacobian;
  // Cycles' radiance convention, no 1/eta^2: bsdf.h).
  if (reflects || !p.active[PrincipledV2::kGlass] || p.base_delta || std::abs(p.glass_eta - 1) < 1e-4f) return value;
  const float eta = p.glass_eta;
  Vec3 h = wi * eta + wo;
  if (dot(h, h) == 0) return value;
  h = normalize(h);
  if (h.z < 0) h = -h;
  if (dot(h, wi) >= 0 || dot(h, wo) <= 0) return value;  // back-facing microfacets
  Vec3 R, T;
  glass_fresnel(p, dot(wo, h), R, T);
  float denom = dot(wi, h) + dot(wo, h) / eta;
  denom *= denom;
  const Ggx& g = p.base;
  float ft = g.D(h) * g.G2_correlated(wo, wi) * std::abs(dot(wi, h) * dot(wo, h) / (wo.z * denom));
  value += p.weight[PrincipledV2::kGlass] * T * ft;
  pdf += p.pick[PrincipledV2::kGlass] * (1 - share_reflected(R, T)) * g.pdf_visible(wo, h) * std::abs(dot(wi, h)) / denom;
  return value;
}

bool principled_v2_sample(const PrincipledV2& p, Vec3 wo, Vec2 u, float uc, Vec3& wi, bool& delta, Vec3& delta_weight,
                          bool& transmitted) {
  delta = transmitted = false;
  if (wo.z <= 0) return false;
  int lobe = -1;
  float start = 0;
  bool found = false;
  for (int i = 0; i < PrincipledV2::kLobes && !found; ++i) {
    if (p.pick[i] <= 0) continue;
    lobe = i;
    found = uc < start + p.pick[i];
    if (!found) start += p.pick[i];
  }
  if (lobe < 0) return false;
  if (!found) start -= p.pick[lobe];  // uc beyond the sum's rounding: the last lobe
  const float pick = p.pick[lobe];
  const float ut = std::min(0.99999994f, std::max(0.0f, (uc - start) / pick));
  switch (lobe) {
    case PrincipledV2::kSheen: {
      // Cycles' bsdf_sheen_sample: a cosine on the disk, through M.
      Vec2 d = concentric_disk(u);
      float z = std::sqrt(std::max(0.0f, 1 - d.x * d.x - d.y * d.y));
      Vec3 l = normalize(Vec3(d.x - z * p.sheen.b, d.y, z * p.sheen.a));
      wi = Vec3(l.x * p.sheen_x.x - l.y * p.sheen_x.y, l.x * p.sheen_x.y + l.y * p.sheen_x.x, l.z);
      return wi.z > 0;
    }
    case PrincipledV2::kDiffuse:
      wi = cosine_hemisphere(u);
      return wi.z > 0;
    case PrincipledV2::kCoat:
    case PrincipledV2::kMetal:
    case PrincipledV2::kSpecular: {
      const bool is_delta = lobe == PrincipledV2::kCoat ? p.coat_delta : p.base_delta;
      if (is_delta) {
        wi = Vec3(-wo.x, -wo.y, wo.z);
        delta = true;
        Vec3 F = lobe == PrincipledV2::kCoat ? Vec3(fresnel_dielectric(wo.z, p.coat_ior))
                 : lobe == PrincipledV2::kMetal ? f82_fresnel(p.metal_f0, p.metal_b, wo.z)
                                                : remapped_fresnel(p.spec_f0, p.spec_eta, wo.z);
        delta_weight = p.weight[lobe] * F / pick;
        return true;
      }
      Vec3 h = (lobe == PrincipledV2::kCoat ? p.coat : p.base).sample_visible(wo, u);
      wi = reflect_z(wo, h);
      return wi.z > 0;
    }
    case PrincipledV2::kGlass: {
      const float eta = p.glass_eta;
      if (std::abs(eta - 1) < 1e-4f) {  // Cycles: an IOR this close to 1 passes light straight on, singular
        Vec3 R, T;
        glass_fresnel(p, wo.z, R, T);
        wi = -wo;
        delta = transmitted = true;
        delta_weight = p.weight[lobe] * T / pick;
        return !is_black(delta_weight);
      }
      Vec3 h = p.base_delta ? Vec3(0, 0, 1) : p.base.sample_visible(wo, u);
      Vec3 R, T;
      glass_fresnel(p, dot(wo, h), R, T);
      const float pr = share_reflected(R, T);
      if (ut < pr) {
        wi = reflect_z(wo, h);
        if (p.base_delta) {
          delta = true;
          delta_weight = p.weight[lobe] * R / (pick * pr);
        }
        return wi.z > 0;
      }
      if (!refract(wo, h, eta, wi)) return false;
      transmitted = true;
      if (p.base_delta) {
        delta = true;
        delta_weight = p.weight[lobe] * T / (pick * (1 - pr));
      }
      return wi.z < 0;
    }
  }
  return false;
}

float principled_v2_glossiness(const PrincipledV2& p) {
  return p.pick[PrincipledV2::kCoat] * (1 - p.coat_roughness) +
         (p.pick[PrincipledV2::kMetal] + p.pick[PrincipledV2::kGlass] + p.pick[PrincipledV2::kSpecular]) * (1 - p.roughness);
}

}  // namespace lantern
