#include "shading/shading_point.h"

#include "sample/sampler.h"
#include "scene/scene.h"
#include "shading/bsdf.h"

namespace lantern {

ShadingPoint shading_point(const Scene& scene, const SurfaceHit& hit) {
  const Material& m = scene.material(hit.material);
  ShadingPoint sp = ShadingPoint::of(m, hit.ng, hit.ns);
  if (m.base_color_texture.valid()) sp.base_color *= scene.texture_value(m.base_color_texture, hit);
  if (m.metallic_roughness_texture.valid()) {  // glTF: roughness in G, metallic in B
    Vec3 t = scene.texture_value(m.metallic_roughness_texture, hit);
    sp.roughness = std::min(1.0f, std::max(0.0f, sp.roughness * t.y));
    sp.metallic = std::min(1.0f, std::max(0.0f, sp.metallic * t.z));
  }
  if (m.transmission_texture.valid())
    sp.transmission = std::min(1.0f, std::max(0.0f, sp.transmission * scene.texture_value(m.transmission_texture, hit).x));
  if (!m.normal_texture.valid()) return sp;  // (the tangent's length below is a square root per hit)
  Vec3 tangent = length(hit.tangent) > 0 ? hit.tangent : hit.dpdu;
  if (length(tangent) > 0) {
    // Tangent space as glTF defines it (and Blender's MikkTSpace): X the
    // interpolated vertex tangent (Scene::build_tangents), along increasing
    // u; Y towards decreasing glTF v (the image's up), its sign per
    // triangle; Z the interpolated normal.
    Vec3 t = tangent - hit.ns * dot(hit.ns, tangent);
    if (length(t) > 0) {
      t = normalize(t);
      Vec3 b = cross(hit.ns, t);
      if (dot(b, hit.dpdv) > 0) b = -b;
      // Normal maps are read at full resolution whatever the footprint:
      // averaged normals flatten the bumps a pixel's samples would shade
      // one by one (textured-floor's photon render 0.5% off Cycles with
      // them filtered), and Cycles does not filter them either.
      Vec3 c = scene.texture_value(m.normal_texture, hit, false);
      Vec3 n = t * ((2 * c.x - 1) * m.normal_scale) + b * ((2 * c.y - 1) * m.normal_scale) + hit.ns * (2 * c.z - 1);
      if (length(n) > 0) {
        n = normalize(n);
        if (dot(n, hit.ng) > 0.01f) sp.ns = n;  // a map that tips the normal below the surface is ignored there
      }
    }
  }
  return sp;
}

bool follow_specular(const SurfaceHit& hit, const ShadingPoint& sp, Sampler& sampler, Vec3& weight, Ray& ray) {
  Vec2 u = sampler.next_2d();
  // Delta lobes leave u free for the lobe choice; rough ones need their own number.
  float uc = sp.material->is_delta() ? u.x : sampler.next_1d();
  BsdfSample bs;
  if (!bsdf_sample(sp, -ray.d, u, uc, bs)) return false;
  weight *= bs.weight;
  if (is_black(weight)) return false;
  ray = Ray{Scene::offset_origin(hit.p, hit.ng, bs.wi), bs.wi, 1e30f};
  return true;
}

}  // namespace lantern
