#include "shading/bsdf.h"

#include "shading/microfacet.h"
#include "shading/principled_v2.h"
#include "sample/warp.h"

#include <variant>

namespace lantern {

float fresnel_dielectric(float cos_i, float eta) {
  if (cos_i < 0) {
    eta = 1 / eta;
    cos_i = -cos_i;
  }
  float sin2_t = (1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return 1;  // total internal reflection
  float cos_t = std::sqrt(1 - sin2_t);
  float rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  float rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return 0.5f * (rs * rs + rp * rp);
}

namespace {

// ---- the lobes, in a local frame: +z is the shading normal on wo's side ----

Vec3 reflect_z(Vec3 w, Vec3 h) { return h * (2 * dot(w, h)) - w; }

// Refraction of w about h (w on h's side); eta = n beyond / n on w's side.
bool refract(Vec3 w, Vec3 h, float eta, Vec3& out) {
  float c = dot(w, h);
  float sin2_t = (1 - c * c) / (eta * eta);
  if (sin2_t >= 1) return false;
  float cos_t = std::sqrt(1 - sin2_t);
  out = normalize(-w / eta + h * (c / eta - cos_t));
  return true;
}

float schlick_weight(float c) {
  float m = std::min(1.0f, std::max(0.0f, 1 - c));
  float m2 = m * m;
  return m2 * m2 * m;
}

// Cycles' Principled diffuse (Burley 2015, "Extending the Disney BRDF",
// section 2.3: a Lambert part and a retro-reflection part), without the
// base colour: value times cos(wi).
float principled_diffuse(float roughness, Vec3 wo, Vec3 wi) {
  if (wi.z <= 0 || wo.z <= 0) return 0;
  float fl = schlick_weight(wi.z), fv = schlick_weight(wo.z);
  float rr = roughness * (dot(wi, wo) + 1);  // 2 roughness cos^2(theta_d)
  float f = (1 - 0.5f * fv) * (1 - 0.5f * fl) + rr * (fl + fv + fl * fv * (rr - 1));
  return f * kInvPi * wi.z;
}

// The Principled specular layer's Fresnel (Cycles' interpolate_fresnel_color):
// the dielectric Fresnel of the IOR the Specular input implies, rescaled to
// run from the layer's F0 (0.08 x specular, or the base colour for metals) to 1.
struct SpecularFresnel {
  Vec3 f0;
  float ior;
  Vec3 operator()(float cos_h) const {
    float fd0 = fresnel_dielectric(1, ior);
    float fh = fd0 < 1 ? std::max(0.0f, (fresnel_dielectric(cos_h, ior) - fd0) / (1 - fd0)) : 0;
    return f0 * (1 - fh) + Vec3(fh);
  }
};

// GGX reflection with Fresnel F: f cos(wi), and its sampling density.
template <class Fresnel>
Vec3 ggx_reflection_eval(const Ggx& g, const Fresnel& F, Vec3 wo, Vec3 wi, float& pdf) {
  pdf = 0;
  if (wo.z <= 0 || wi.z <= 0) return Vec3(0.0f);
  Vec3 h = normalize(wo + wi);
  float d = g.D(h);
  pdf = g.pdf_visible(wo, h) / (4 * dot(wo, h));
  return F(dot(wo, h)) * (d * g.G2(wo, wi) / (4 * wo.z));
}

// A rough dielectric: Walter et al. 2007's microfacet reflection and
// refraction (GGX, their eq. 21 for the refraction Jacobian), with visible-
// normal sampling. The Fresnel split is Cycles 3.4's (its Glass BSDF and
// Principled transmission): reflection weighted by the smooth-surface
// Fresnel F(n.wo), refraction by 1 - F(n.wo), neither lobe with a Fresnel
// of its own. (Walter's own F(wo.h) is reciprocal; it differed from Cycles
// by 2.9% on a roughness-0.3 glass sphere, this matches it.)
// eta = n beyond the surface / n on wo's side.
struct RoughDielectric {
  Ggx g;
  float eta;
  Vec3 reflect_tint, refract_tint;

  float fresnel(Vec3 wo) const { return fresnel_dielectric(wo.z, eta); }

  Vec3 eval(Vec3 wo, Vec3 wi, float& pdf) const {
    pdf = 0;
    if (wo.z <= 0 || wi.z == 0) return Vec3(0.0f);
    float F = fresnel(wo);
    if (wi.z > 0) {
      Vec3 h = normalize(wo + wi);
      pdf = F * g.pdf_visible(wo, h) / (4 * dot(wo, h));
      return reflect_tint * (F * g.D(h) * g.G2(wo, wi) / (4 * wo.z));
    }
    Vec3 h = wi * eta + wo;
    if (dot(h, h) == 0) return Vec3(0.0f);
    h = normalize(h);
    if (h.z < 0) h = -h;
    if (dot(h, wi) >= 0 || dot(h, wo) <= 0) return Vec3(0.0f);  // back-facing microfacets
    float denom = dot(wi, h) + dot(wo, h) / eta;
    denom *= denom;
    pdf = (1 - F) * g.pdf_visible(wo, h) * std::abs(dot(wi, h)) / denom;
    float ft = (1 - F) * g.D(h) * g.G2(wo, wi) * std::abs(dot(wi, h) * dot(wo, h) / (wo.z * denom));
    return refract_tint * ft;
  }

  bool sample(Vec3 wo, Vec2 u, float uc, Vec3& wi, Vec3& value, float& pdf, bool& transmitted) const {
    Vec3 h = g.sample_visible(wo, u);
    if (uc < fresnel(wo)) {
      wi = reflect_z(wo, h);
      transmitted = false;
      if (wi.z <= 0) return false;
    } else {
      if (!refract(wo, h, eta, wi)) return false;  // total internal reflection at the microfacet: lost, as in Cycles
      transmitted = true;
      if (wi.z >= 0) return false;
    }
    value = eval(wo, wi, pdf);
    return pdf > 0;
  }
};

// ---- a material's lobes at one shading point ------------------------------

// The lobes of a material, weighted as Blender mixes them, with the
// probability of sampling each.
struct Lobes {
  // Weights (Cycles' closure weights): diffuse, specular layer, dielectric.
  Vec3 diffuse{0.0f};
  float specular = 0, dielectric = 0;
  float p_diffuse = 0, p_specular = 0, p_dielectric = 0;
  bool diffuse_lambert = false;
  float roughness = 0;
  Ggx spec{1}, glass{1};
  bool spec_delta = false, glass_delta = false;
  SpecularFresnel spec_fresnel{Vec3(0.0f), 1};
  Vec3 glass_reflect_tint{1.0f}, glass_refract_tint{1.0f};
  float ior = 1.5f;
};

float clamp01(float x) { return std::min(1.0f, std::max(0.0f, x)); }
float alpha_of(float roughness) { return std::max(1e-4f, roughness * roughness); }

Lobes lobes_of(const ShadingPoint& sp, float cos_o) {
  const Material& m = *sp.material;
  Lobes l;
  l.roughness = clamp01(sp.roughness);
  l.ior = m.ior;
  switch (m.kind) {
    case MaterialKind::Diffuse:
      l.diffuse = sp.base_color;
      l.diffuse_lambert = true;
      break;
    case MaterialKind::Glossy:
      l.specular = 1;
      l.spec_fresnel = SpecularFresnel{sp.base_color, 1};  // no Fresnel: F = base colour
      break;
    case MaterialKind::Glass:
      l.dielectric = 1;
      l.glass_reflect_tint = l.glass_refract_tint = sp.base_color;
      break;
    case MaterialKind::Principled: {
      float metallic = clamp01(sp.metallic), transmission = clamp01(sp.transmission) * (1 - metallic);
      l.diffuse = sp.base_color * ((1 - metallic) * (1 - clamp01(sp.transmission)));
      l.specular = 1 - transmission;
      float spec = clamp01(m.specular);
      // Cycles: ior = 2 / (1 - sqrt(0.08 specular)) - 1, F0 = lerp(0.08 specular, base, metallic).
      float ior = 2 / (1 - std::sqrt(0.08f * spec)) - 1;
      l.spec_fresnel = SpecularFresnel{Vec3(0.08f * spec) * (1 - metallic) + sp.base_color * metallic, ior};
      if (spec <= 0 && metallic <= 0) l.specular = 0;
      l.dielectric = transmission;
      l.glass_reflect_tint = Vec3(1.0f);
      l.glass_refract_tint = sp.base_color;
      // Cycles' GGX: refraction roughness 1 - (1 - roughness)(1 - transmission roughness).
      float tr = 1 - (1 - l.roughness) * (1 - clamp01(m.transmission_roughness));
      l.glass = Ggx{alpha_of(tr)};
      l.glass_delta = tr < kDeltaRoughness;
      break;
    }
    case MaterialKind::PrincipledV2: break;  // its own lobes (principled_v2.h), set up by FixedWo
  }
  l.spec = Ggx{alpha_of(l.roughness)};
  l.spec_delta = l.roughness < kDeltaRoughness;
  if (m.kind != MaterialKind::Principled) {
    l.glass = l.spec;
    l.glass_delta = l.spec_delta;
  }
  // Sampling probabilities: each lobe's weight times its expected albedo.
  float wd = average(l.diffuse);
  float ws = l.specular > 0 ? l.specular * average(l.spec_fresnel(std::max(0.0f, cos_o))) : 0;
  float wt = l.dielectric * std::max(average(l.glass_reflect_tint), average(l.glass_refract_tint));
  float sum = wd + ws + wt;
  if (sum > 0) {
    l.p_diffuse = wd / sum;
    l.p_specular = ws / sum;
    l.p_dielectric = wt / sum;
  }
  return l;
}

// The local frame of a hit: +z is the shading normal on wo's side.
// A shading normal (normal maps, interpolated normals) can face away from
// a view the geometric normal sees, which would leave the surface black
// there. As Cycles' ensure_valid_reflection does, the normal is bent towards
// the geometric one until wo's mirror direction clears the surface.
Vec3 valid_shading_normal(Vec3 ng, Vec3 ns, Vec3 wo) {
  float threshold = std::min(0.9f * dot(ng, wo), 0.01f);
  auto reflects_above = [&](Vec3 n) { return dot(ng, n * (2 * dot(n, wo)) - wo) >= threshold; };
  if (reflects_above(ns)) return ns;
  float lo = 0, hi = 1;  // blend weight of ng: hi always valid (ng itself)
  for (int i = 0; i < 12; ++i) {
    float mid = 0.5f * (lo + hi);
    if (reflects_above(normalize(ns * (1 - mid) + ng * mid))) hi = mid;
    else lo = mid;
  }
  return normalize(ns * (1 - hi) + ng * hi);
}

// The frame's normal alone (the Lambert fast path needs no more of it).
Vec3 local_normal(const ShadingPoint& sp, Vec3 wo) {
  bool outside = dot(wo, sp.ng) > 0;
  return valid_shading_normal(outside ? sp.ng : -sp.ng, outside ? sp.ns : -sp.ns, wo);
}

struct LocalFrame {
  Frame frame;
  bool outside;  // wo is on the side the geometric normal points to
  LocalFrame(const ShadingPoint& sp, Vec3 wo) : frame(local_normal(sp, wo)), outside(dot(wo, sp.ng) > 0) {}
};

// Cycles' bump shadowing term (Chiang, Li and Burley 2019, "Taming the
// Shadow Terminator"), which Cycles 3.4 applies to diffuse lobes whose normal
// a normal map moved off the interpolated one: light that grazes the smooth
// surface reaches a bump tilted towards it only partly. g is the ratio of the
// cosine the smooth surface sees to the one the bump sees (divided by the
// tilt's cosine); below 1 it fades smoothly (g + g^2 - g^3) to 0. It scales f
// only, not the sampling density. Where no map moved the normal, 1.
float bump_shadowing(const ShadingPoint& sp, const LocalFrame& f, Vec3 wi) {
  if (is_black(sp.ns - sp.ns_smooth)) return 1;
  Vec3 smooth = f.outside ? sp.ns_smooth : -sp.ns_smooth, n = f.frame.n;
  float denominator = dot(n, wi) * dot(smooth, n);
  float g = denominator > 0 ? dot(smooth, wi) / denominator : 0;
  if (g >= 1) return 1;
  if (g <= 0) return 0;
  return g + g * g - g * g * g;
}

// A lobe must not send light through a surface the geometric normal says it
// cannot cross (reflection), or keep it on wo's side (refraction).
bool reflects(const ShadingPoint& sp, Vec3 wo, Vec3 wi) { return dot(wo, sp.ng) * dot(wi, sp.ng) > 0; }

float dielectric_eta(const LocalFrame& f, float ior) { return f.outside ? ior : 1 / ior; }

// ---- Lambert alone: the walls of nearly every scene ------------------------
// A Diffuse material without a normal map has one lobe, so evaluation and
// sampling need only the frame's normal, not FixedWo's general set-up of
// every lobe (with the calls around it, a tenth of a path-traced
// cornell-box). Each step is the general path's own arithmetic, in the same
// order, so images are bit-identical; Bsdf.LambertFastPathMatchesTheGeneralOne
// checks it.
bool plain_lambert(const ShadingPoint& sp) {
  return sp.material->kind == MaterialKind::Diffuse && is_black(sp.ns - sp.ns_smooth);
}

// `n`: local_normal(sp, wo); `lit`: whether wo is above it and the colour
// not black (else the general path has no lobe to evaluate or pick).
Vec3 lambert_eval(const ShadingPoint& sp, Vec3 n, bool lit, Vec3 wo, Vec3 wi, float& pdf) {
  pdf = 0;
  if (!lit) return Vec3(0.0f);
  if (!reflects(sp, wo, wi)) return Vec3(0.0f);
  float c = dot(wi, n);  // li.z
  if (!(c > 0)) return Vec3(0.0f);
  pdf = cosine_hemisphere_pdf(c);
  return sp.base_color * (c * kInvPi);
}

bool lambert_sample(const ShadingPoint& sp, Vec3 n, bool lit, Vec3 wo, Vec2 u, float uc, BsdfSample& s) {
  if (!lit || !(uc < 1)) return false;  // the general path's lobe choice
  s.delta = false;
  s.transmitted = false;
  Vec3 li = cosine_hemisphere(u);
  if (li.z <= 0) return false;
  s.wi = Frame(n).to_world(li);
  if (!reflects(sp, wo, s.wi)) return false;
  s.pdf = cosine_hemisphere_pdf(li.z);
  s.weight = sp.base_color;
  return !is_black(s.weight);
}

// What a BSDF evaluation needs of wo alone: the frame, wo in it, the lobes
// (Principled v2's in `v2`, every other kind's in `l`).
// Only the kind's own lobes are built: every evaluation makes a FixedWo, and
// clearing v2's ~200 bytes for the other kinds cost Principled v1 scenes 3-4%
// of their render time (bench/results/ab_principled_v2_*.md).
struct FixedWo {
  LocalFrame f;
  Vec3 wo, lo;
  bool v2_kind;
  std::variant<Lobes, PrincipledV2> lobes;
  FixedWo(const ShadingPoint& sp, Vec3 wo_)
      : f(sp, wo_), wo(wo_), lo(f.frame.to_local(wo_)), v2_kind(sp.material->kind == MaterialKind::PrincipledV2) {
    if (!(lo.z > 0)) return;
    if (v2_kind) lobes.emplace<PrincipledV2>(principled_v2(sp, lo, f.outside));
    else lobes = lobes_of(sp, lo.z);
  }
  // Valid where lo.z > 0, for the kind's own (v2_kind says which).
  const Lobes& l() const { return *std::get_if<Lobes>(&lobes); }
  const PrincipledV2& v2() const { return *std::get_if<PrincipledV2>(&lobes); }
};

// f cos and pdf of the non-delta lobes.
Vec3 eval_lobes(const ShadingPoint& sp, const FixedWo& o, Vec3 wi, float& pdf) {
  pdf = 0;
  const LocalFrame& f = o.f;
  const Vec3 wo = o.wo, lo = o.lo, li = f.frame.to_local(wi);
  if (lo.z <= 0) return Vec3(0.0f);
  bool same = reflects(sp, wo, wi);
  if (o.v2_kind) {
    const PrincipledV2& v2 = o.v2();
    const bool broad = v2.active[PrincipledV2::kDiffuse] || v2.active[PrincipledV2::kSheen];
    return principled_v2_eval(v2, lo, li, same, broad && same && li.z > 0 ? bump_shadowing(sp, f, wi) : 1, pdf);
  }
  const Lobes& l = o.l();
  Vec3 value(0.0f);
  if (l.p_diffuse > 0 && same && li.z > 0) {
    float v = l.diffuse_lambert ? li.z * kInvPi : principled_diffuse(l.roughness, lo, li);
    value += l.diffuse * (v * bump_shadowing(sp, f, wi));
    pdf += l.p_diffuse * cosine_hemisphere_pdf(li.z);
  }
  if (l.specular > 0 && !l.spec_delta && same) {
    float p;
    value += ggx_reflection_eval(l.spec, l.spec_fresnel, lo, li, p) * l.specular;
    pdf += l.p_specular * p;
  }
  if (l.dielectric > 0 && !l.glass_delta && (li.z > 0) == same) {
    RoughDielectric d{l.glass, dielectric_eta(f, l.ior), l.glass_reflect_tint, l.glass_refract_tint};
    float p;
    value += d.eval(lo, li, p) * l.dielectric;
    pdf += l.p_dielectric * p;
  }
  return value;
}

}  // namespace

BsdfAt::BsdfAt(const ShadingPoint& sp, Vec3 wo) : sp_(sp), wo_(wo), lambert_(plain_lambert(sp)) {
  if (lambert_) {
    n_ = local_normal(sp, wo);
    // lo.z not <= 0 (as the general path tests it); lobes_of has a lobe to pick.
    lit_ = !(dot(wo, n_) <= 0) && average(sp.base_color) > 0;
  }
}

Vec3 BsdfAt::eval(Vec3 wi, float& pdf) const {
  return lambert_ ? lambert_eval(sp_, n_, lit_, wo_, wi, pdf) : eval_lobes(sp_, FixedWo(sp_, wo_), wi, pdf);
}

bool BsdfAt::sample(Vec2 u, float uc, BsdfSample& s) const {
  return lambert_ ? lambert_sample(sp_, n_, lit_, wo_, u, uc, s) : bsdf_sample_all_lobes(sp_, wo_, u, uc, s);
}

void bsdf_eval_directions(const ShadingPoint& sp, Vec3 wo, const Vec3* wi, int count, Vec3* f) {
  const FixedWo o(sp, wo);
  float pdf;
  for (int i = 0; i < count; ++i) f[i] = eval_lobes(sp, o, wi[i], pdf);
}

float glossiness(const ShadingPoint& sp, Vec3 wo) {
  if (sp.material->kind == MaterialKind::Diffuse) return 0;
  if (sp.material->kind == MaterialKind::PrincipledV2) {
    const FixedWo o(sp, wo);
    return o.lo.z > 0 ? principled_v2_glossiness(o.v2()) : 0;
  }
  Lobes l = lobes_of(sp, std::abs(dot(wo, sp.ns)));
  return (l.p_specular + l.p_dielectric) * (1 - l.roughness);
}

Vec3 bsdf_eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi) {
  float pdf;
  return BsdfAt(sp, wo).eval(wi, pdf);
}

float bsdf_pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi) {
  float pdf;
  BsdfAt(sp, wo).eval(wi, pdf);
  return pdf;
}

Vec3 bsdf_eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi, float& pdf) { return BsdfAt(sp, wo).eval(wi, pdf); }

bool bsdf_chooses_lobe(const ShadingPoint& sp) { return sp.material->kind != MaterialKind::Diffuse; }

Vec3 bsdf_eval_all_lobes(const ShadingPoint& sp, Vec3 wo, Vec3 wi, float& pdf) {
  return eval_lobes(sp, FixedWo(sp, wo), wi, pdf);
}

bool bsdf_sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, float uc, BsdfSample& s) {
  return BsdfAt(sp, wo).sample(u, uc, s);
}

bool bsdf_sample_all_lobes(const ShadingPoint& sp, Vec3 wo, Vec2 u, float uc, BsdfSample& s) {
  const FixedWo o(sp, wo);
  const LocalFrame& f = o.f;
  const Vec3 lo = o.lo;
  if (lo.z <= 0) return false;
  s.delta = false;
  s.transmitted = false;
  if (o.v2_kind) {
    Vec3 li, delta_weight;
    bool delta, transmitted;
    if (!principled_v2_sample(o.v2(), lo, u, uc, li, delta, delta_weight, transmitted)) return false;
    s.wi = f.frame.to_world(li);
    if (reflects(sp, wo, s.wi) == transmitted) return false;  // the shading normal bent it through the surface
    s.transmitted = transmitted;
    if (delta) {
      s.delta = true;
      s.pdf = 1;
      s.weight = delta_weight;
      return !is_black(s.weight);
    }
    Vec3 value = eval_lobes(sp, o, s.wi, s.pdf);
    if (!(s.pdf > 0)) return false;
    s.weight = value / s.pdf;
    return true;
  }
  const Lobes& l = o.l();
  // Pick a lobe with uc, then reuse uc's remainder within it.
  if (uc < l.p_diffuse) {
    Vec3 li = cosine_hemisphere(u);
    if (li.z <= 0) return false;
    s.wi = f.frame.to_world(li);
    if (!reflects(sp, wo, s.wi)) return false;
    if (l.diffuse_lambert && l.p_diffuse == 1) {
      // Lambert alone: f cos / pdf is the colour, no mixture to weigh.
      s.pdf = l.p_diffuse * cosine_hemisphere_pdf(li.z);
      s.weight = l.diffuse * bump_shadowing(sp, f, s.wi);
      return !is_black(s.weight);
    }
  } else if (uc < l.p_diffuse + l.p_specular) {
    if (l.spec_delta) {
      Vec3 li(-lo.x, -lo.y, lo.z);
      s.wi = f.frame.to_world(li);
      if (!reflects(sp, wo, s.wi)) return false;
      s.delta = true;
      s.pdf = 1;
      s.weight = l.spec_fresnel(lo.z) * (l.specular / l.p_specular);
      return true;
    }
    Vec3 h = l.spec.sample_visible(lo, u);
    Vec3 li = reflect_z(lo, h);
    if (li.z <= 0) return false;
    s.wi = f.frame.to_world(li);
    if (!reflects(sp, wo, s.wi)) return false;
  } else if (l.p_dielectric > 0) {
    float eta = dielectric_eta(f, l.ior);
    float ut = std::min(0.99999994f, (uc - l.p_diffuse - l.p_specular) / l.p_dielectric);
    if (l.glass_delta) {
      float F = fresnel_dielectric(lo.z, eta);
      s.delta = true;
      s.pdf = 1;
      if (ut < F) {
        s.wi = f.frame.to_world(Vec3(-lo.x, -lo.y, lo.z));
        s.weight = l.glass_reflect_tint * (l.dielectric / l.p_dielectric);
        return reflects(sp, wo, s.wi);
      }
      Vec3 li;
      if (!refract(lo, Vec3(0, 0, 1), eta, li)) return false;
      s.wi = f.frame.to_world(li);
      if (reflects(sp, wo, s.wi)) return false;  // the shading normal bent it back
      s.weight = l.glass_refract_tint * (l.dielectric / l.p_dielectric);
      s.transmitted = true;
      return true;
    }
    RoughDielectric d{l.glass, eta, l.glass_reflect_tint, l.glass_refract_tint};
    Vec3 li, value;
    float p;
    bool transmitted;
    if (!d.sample(lo, u, ut, li, value, p, transmitted)) return false;
    s.wi = f.frame.to_world(li);
    if (reflects(sp, wo, s.wi) == transmitted) return false;
    s.transmitted = transmitted;
    if (l.p_dielectric == 1) {
      // The only lobe (Glass): its own value and density are the mixture's.
      s.pdf = p;
      s.weight = value * (l.dielectric / p);
      return true;
    }
  } else {
    return false;
  }
  // A non-delta direction: weigh it by every non-delta lobe (the mixture's
  // density), so that sampling agrees with bsdf_eval and bsdf_pdf.
  Vec3 value = eval_lobes(sp, o, s.wi, s.pdf);
  if (!(s.pdf > 0)) return false;
  s.weight = value / s.pdf;
  return true;
}

Vec3 reflectance_sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, float uc) {
  if (sp.material->kind == MaterialKind::Diffuse) return sp.base_color;  // Lambert: exact, no noise
  BsdfSample bs;
  if (!bsdf_sample(sp, wo, u, uc, bs) || bs.transmitted) return Vec3(0.0f);
  return bs.weight;
}

}  // namespace lantern
