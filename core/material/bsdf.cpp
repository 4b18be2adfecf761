#include "material/bsdf.h"

#include "sample/warp.h"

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

// A diffuse lobe lives on the side wo leaves from; a shading normal must not
// let light through a surface the geometric normal says it cannot cross.
bool same_side(const ShadingPoint& sp, Vec3 wo, Vec3 wi) { return dot(wo, sp.ng) * dot(wi, sp.ng) > 0; }

Vec3 reflect(Vec3 w, Vec3 n) { return n * (2 * dot(w, n)) - w; }

}  // namespace

Vec3 bsdf_eval(const ShadingPoint& sp, Vec3 wo, Vec3 wi) {
  if (sp.material->kind != MaterialKind::Diffuse || !same_side(sp, wo, wi)) return Vec3(0.0f);
  return sp.base_color * (kInvPi * std::abs(dot(wi, sp.ns)));
}

float bsdf_pdf(const ShadingPoint& sp, Vec3 wo, Vec3 wi) {
  if (sp.material->kind != MaterialKind::Diffuse || !same_side(sp, wo, wi)) return 0;
  return cosine_hemisphere_pdf(std::abs(dot(wi, sp.ns)));
}

bool bsdf_sample(const ShadingPoint& sp, Vec3 wo, Vec2 u, float uc, Transport mode, BsdfSample& s) {
  bool outside = dot(wo, sp.ng) > 0;
  Vec3 n = outside ? sp.ns : -sp.ns;  // shading normal on wo's side
  switch (sp.material->kind) {
    case MaterialKind::Diffuse: {
      Vec3 local = cosine_hemisphere(u);
      s.wi = Frame(n).to_world(local);
      if (!same_side(sp, wo, s.wi) || local.z <= 0) return false;
      s.pdf = cosine_hemisphere_pdf(local.z);
      s.weight = sp.base_color;  // (rho/pi * cos) / (cos/pi)
      s.delta = false;
      s.transmitted = false;
      return true;
    }
    case MaterialKind::Mirror: {
      s.wi = reflect(wo, n);
      if (!same_side(sp, wo, s.wi)) return false;
      s.weight = sp.base_color;
      s.pdf = 1;
      s.delta = true;
      s.transmitted = false;
      return true;
    }
    case MaterialKind::Glass: {
      // eta relates the side wo is on to the other side: entering if outside.
      float eta = outside ? sp.material->ior : 1 / sp.material->ior;
      float cos_o = dot(wo, n);
      float F = fresnel_dielectric(cos_o, eta);
      s.delta = true;
      s.pdf = 1;
      if (uc < F) {
        s.wi = reflect(wo, n);
        s.weight = sp.base_color;  // (F * tint / cos) * cos / F
        s.transmitted = false;
        return same_side(sp, wo, s.wi);
      }
      float sin2_t = (1 - cos_o * cos_o) / (eta * eta);
      float cos_t = std::sqrt(std::max(0.0f, 1 - sin2_t));
      s.wi = normalize(-wo / eta + n * (cos_o / eta - cos_t));
      if (same_side(sp, wo, s.wi)) return false;  // the shading normal bent it back
      s.weight = sp.base_color;
      if (mode == Transport::Radiance) s.weight *= 1 / (eta * eta);
      s.transmitted = true;
      s.eta = eta;
      return true;
    }
  }
  return false;
}

}  // namespace lantern
