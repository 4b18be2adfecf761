#include "integrator/integrator.h"

#include "integrator/path.h"
#include "integrator/photon.h"
#include "material/bsdf.h"
#include "render/settings.h"
#include "scene/scene.h"
#include "util/error.h"

namespace lantern {

std::unique_ptr<Integrator> make_integrator(const RenderSettings& s) {
  if (s.integrator == "path") return std::make_unique<PathIntegrator>(s);
  if (s.integrator == "photon") return std::make_unique<PhotonIntegrator>(s);
  throw Error(ErrorCode::InvalidArgument, "unknown integrator '" + s.integrator + "' (available: path, photon)");
}

ShadingPoint shading_point(const Scene& scene, const SurfaceHit& hit) {
  ShadingPoint sp;
  sp.material = &scene.material(hit.material);
  sp.base_color = sp.material->base_color;
  if (sp.material->base_color_texture >= 0)
    sp.base_color *= scene.texture(uint32_t(sp.material->base_color_texture)).lookup(hit.uv);
  sp.ng = hit.ng;
  sp.ns = hit.ns;
  return sp;
}

bool follow_specular(const SurfaceHit& hit, const ShadingPoint& sp, Sampler& sampler, Transport mode, Vec3& weight, Ray& ray) {
  Vec2 u = sampler.next_2d();
  BsdfSample bs;
  if (!bsdf_sample(sp, -ray.d, u, u.x, mode, bs)) return false;
  weight *= bs.weight;
  if (is_black(weight)) return false;
  ray = Ray{Scene::offset_origin(hit.p, hit.ng, bs.wi), bs.wi, 1e30f};
  return true;
}

}  // namespace lantern
