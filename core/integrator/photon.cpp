// Integrator `photon`: two-pass photon mapping (Jensen) with Keller & Wald's
// importance-driven deposition and automatic caustics.
//   preprocess: importons -> importance map -> photons (deposition by
//               importance, caustic/global split, q) -> two kd-trees
//   per camera path: emission and specular chains exactly; at the first
//               diffuse hit direct light by light sampling, caustics from the
//               caustic map, indirect light by final gathering whose diffuse
//               hits read the maps directly (ALGORITHM.md section 4).
#include "integrator/photon.h"

#include "light/direct_light.h"
#include "light/light_sampler.h"
#include "material/bsdf.h"
#include "render/settings.h"
#include "sample/warp.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace lantern {

PhotonIntegrator::PhotonIntegrator(const RenderSettings& s)
    : gather_rays_(s.photon.gather_rays), visualize_(s.photon.visualize), precompute_(s.photon.precompute) {
  global_est_.neighbours = s.photon.global_neighbours;
  caustic_est_.neighbours = s.photon.caustic_neighbours;
}

void PhotonIntegrator::preprocess(const Scene& scene, const RenderSettings& s, PreprocessContext& ctx) {
  const PhotonParams& p = s.photon;
  float radius = p.max_radius > 0 ? p.max_radius : 0.05f * scene.bounding_radius();
  global_est_.max_radius = radius;
  caustic_est_.max_radius = 0.5f * radius;
  global_est_.visibility = &scene;  // the global map's estimates: no light through thin walls
  indirect_est_ = global_est_;
  indirect_est_.skip_primary = true;
  if (scene.lights().empty()) return;
  if (p.importance) {
    ctx.set_phase(Phase::Importons, 1);
    ImportanceSettings is;
    is.count = p.importons > 0 ? uint64_t(p.importons) : uint64_t(s.width) * s.height;
    is.neighbours = p.importon_neighbours;
    is.max_radius = radius * 4;
    is.seed = s.seed;
    Camera camera(scene.camera_desc(), s.width, s.height);
    importance_ = std::make_unique<ImportanceMap>(scene, camera, s.width, s.height, is, ctx.cancel);
    stats_.importons = importance_->size();
    stats_.importon_bytes = importance_->bytes();
    stats_.importance_scale = importance_->scale();
  }
  if (ctx.cancel.load()) return;
  ctx.set_phase(Phase::Photons, p.count);
  PhotonSettings ps;
  ps.count = uint64_t(p.count);
  ps.q = p.q;
  ps.eps = p.eps;
  ps.eps_discard = p.eps_discard;
  ps.seed = s.seed;
  maps_ = trace_photons(scene, importance_.get(), ps, ctx.cancel, ctx.done);
  stats_.photons_traced = maps_.traced;
  stats_.photon_trace_seconds = maps_.trace_seconds;
  stats_.photon_build_seconds = maps_.build_seconds;
  stats_.global_photons = maps_.global.size();
  stats_.caustic_photons = maps_.caustic.size();
  if (ctx.cancel.load()) return;
  ctx.set_phase(Phase::Build, maps_.cache_sites.size());
  cache_ = RadianceCache(maps_.cache_sites, maps_.global, maps_.caustic, global_est_, caustic_est_, ctx.cancel);
  maps_.cache_sites = {};
  stats_.photon_bytes = maps_.global.bytes() + maps_.caustic.bytes() + cache_.bytes();
  bool any_diffuse = false;
  for (uint32_t i = 0; i < scene.stats().materials && !any_diffuse; ++i) any_diffuse = !scene.material(i).is_delta();
  if (!any_diffuse) ctx.warn("the scene has no diffuse surface: photon maps stay empty and only specular paths render");
}

Vec3 PhotonIntegrator::map_radiance(const SurfaceHit& hit, const ShadingPoint& sp, Vec3 wo, bool include_global) const {
  Vec3 n = facing(hit.ng, wo);
  Vec3 L = diffuse_radiance_estimate(maps_.caustic, hit.p, n, sp.base_color, caustic_est_);
  if (include_global) L += diffuse_radiance_estimate(maps_.global, hit.p, n, sp.base_color, global_est_);
  return L;
}

Vec3 PhotonIntegrator::radiance(const Scene& scene, const Ray& camera_ray, Sampler& sampler, RayCounter& counter) const {
  Vec3 L(0.0f), beta(1.0f);
  Ray ray = camera_ray;
  for (int depth = 0; depth < 32; ++depth) {
    SurfaceHit hit;
    ++counter.rays;
    if (!scene.intersect(ray, hit)) {
      L += beta * escaped_radiance(scene, ray.d, nullptr, nullptr, 0);
      break;
    }
    // Emission and specular chains are traced exactly: no MIS partner here.
    if (hit.light >= 0) L += beta * surface_light_radiance(scene.lights()[hit.light], hit.ng, ray.d);
    if (hit.is_area_light) break;
    ShadingPoint sp = shading_point(scene, hit);
    Vec3 wo = -ray.d;
    if (sp.material->is_delta()) {
      if (!follow_specular(hit, sp, sampler, Transport::Radiance, beta, ray)) break;
      continue;
    }
    // The first diffuse hit.
    if (visualize_) {  // the paper's figures: the maps' estimate, no gathering
      L += beta * map_radiance(hit, sp, wo, true);
      break;
    }
    LightSet set;
    L += beta * sample_direct_light(scene, lights(), hit, sp, wo, sampler, counter, set, false);
    L += beta * map_radiance(hit, sp, wo, false);  // caustics
    // Final gathering: cosine-distributed rays; their diffuse hits read both
    // maps (global + caustic there). Specular hits are left out: light that
    // reaches x through a specular bounce is the caustic map's at x.
    Frame frame(facing(hit.ns, wo));
    Vec3 gathered(0.0f);
    for (int g = 0; g < gather_rays_; ++g) {
      Vec3 wi = frame.to_world(cosine_hemisphere(sampler.next_2d()));
      if (dot(wi, hit.ng) * dot(wo, hit.ng) <= 0) continue;
      Ray gr{Scene::offset_origin(hit.p, hit.ng, wi), wi, 1e30f};
      SurfaceHit gh;
      ++counter.rays;
      if (!scene.intersect(gr, gh)) {
        gathered += scene.world_color();  // direct light from the world (suns are light-sampled)
        continue;
      }
      if (gh.is_area_light) continue;
      ShadingPoint gsp = shading_point(scene, gh);
      if (gsp.material->is_delta()) continue;
      // Christensen's precomputed estimate where a site agrees, the maps otherwise.
      Vec3 gn = facing(gh.ng, -wi), E;
      if (precompute_ && cache_.lookup(gh.p, gn, E, &scene))
        gathered += gsp.base_color * E * kInvPi;
      else
        gathered += map_radiance(gh, gsp, -wi, true);
    }
    if (gather_rays_ > 0) {
      L += beta * sp.base_color * gathered / float(gather_rays_);  // rho/pi * cos / (cos/pi)
    } else {
      // No gathering: indirect light read from the global map at x itself,
      // primary photons (direct light, already sampled above) left out.
      L += beta * diffuse_radiance_estimate(maps_.global, hit.p, facing(hit.ng, wo), sp.base_color, indirect_est_);
    }
    break;
  }
  return L;
}

}  // namespace lantern
