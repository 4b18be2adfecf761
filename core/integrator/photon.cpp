// Integrator `photon`: two-pass photon mapping (Jensen) with Keller & Wald's
// importance-driven deposition and automatic caustics.
//   preprocess: importons -> importance map -> photons (deposition by
//               importance, caustic/global split, q) -> two kd-trees
//   per camera path: emission, specular and smooth glossy chains traced (MIS
//               with light sampling on glossy); at the first surface that
//               holds photons (diffuse, or glossy at least
//               photon.glossy_threshold rough) direct light by light
//               sampling, caustics from the caustic map, indirect light by
//               final gathering (BSDF-sampled) whose hits read the maps
//               directly (ALGORITHM.md section 4). Every estimate weighs
//               photons by the surface's BSDF.
#include "integrator/photon.h"

#include <cmath>

#include "integrator/camera_path.h"
#include "integrator/settings.h"
#include "light/direct_light.h"
#include "light/emission.h"
#include "light/light_sampler.h"
#include "sample/warp.h"
#include "scene/camera.h"
#include "scene/scene.h"
#include "shading/bsdf.h"
#include "shading/shading_point.h"

namespace lantern {

PhotonIntegrator::PhotonIntegrator(const RenderSettings& s)
    : Integrator(s),
      gather_rays_(s.photon.gather_rays),
      visualize_(s.photon.visualize),
      precompute_(s.photon.precompute),
      glossy_threshold_(s.photon.glossy_threshold),
      retrace_spp_(s.photon.retrace_spp),
      retrace_maps_(s.photon.retrace_maps) {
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
    is.glossy_threshold = p.glossy_threshold;
    Camera camera(render_camera(scene, s), s.width, s.height);
    importance_ = std::make_unique<ImportanceMap>(scene, camera, s.width, s.height, is, ctx.cancel);
    stats_.importons = importance_->size();
    stats_.importon_bytes = importance_->bytes();
    stats_.importance_scale = importance_->scale();
  }
  trace_maps(scene, s, ctx, 0);
  set_rays_ = maps_.rays;
  bool any_diffuse = false;
  for (uint32_t i = 0; i < scene.stats().materials && !any_diffuse; ++i)
    any_diffuse = scene.material(i).holds_photons(glossy_threshold_);
  if (!any_diffuse) ctx.warn("the scene has no diffuse surface: photon maps stay empty and only specular paths render");
}

PhotonSettings PhotonIntegrator::photon_settings(const RenderSettings& s, uint32_t set) const {
  const PhotonParams& p = s.photon;
  PhotonSettings ps;
  ps.count = uint64_t(p.count);
  ps.q = p.q;
  ps.eps = p.eps;
  ps.eps_discard = p.eps_discard;
  ps.guide_emission = p.guide_emission;
  ps.seed = s.seed;
  ps.set = set;
  ps.glossy_threshold = p.glossy_threshold;
  return ps;
}

// One set of photon maps and the radiance cache on them. Set k > 0 replaces
// the last (photon.retrace_spp); the importance map stays, since it only
// decides what is stored and each set is unbiased whatever it is.
void PhotonIntegrator::trace_maps(const Scene& scene, const RenderSettings& s, PreprocessContext& ctx, uint32_t set) {
  if (ctx.cancel.load()) return;
  PhotonSettings ps = photon_settings(s, set);
  maps_ = PhotonMaps{};  // no render runs now: free the last set before tracing the next
  cache_ = RadianceCache{};
  ctx.set_phase(Phase::Photons, ps.count + pilot_trajectories(ps, importance_ != nullptr, scene.lights().size()));
  maps_ = trace_photons(scene, importance_.get(), ps, ctx.cancel, ctx.done);
  stats_.photons_traced += maps_.traced;
  stats_.photon_trace_seconds += maps_.trace_seconds;
  stats_.photon_build_seconds += maps_.build_seconds;
  stats_.global_photons = maps_.global.size();
  stats_.caustic_photons = maps_.caustic.size();
  if (ctx.cancel.load()) return;
  // With importance the sites are the importance map's (every second
  // importon): no lean to the bright side (radiance_cache.h). Half the
  // importons as sites, at 16 spp, seeds 3 and 4, took the preprocess 25-35%
  // down on six scenes (indirect-caustic 1.25 -> 0.92 s, rooms-10x10 2.8 ->
  // 1.9 s) with RMSE within 1% and image means within 0.1%; a quarter saved
  // little more and door-slit's RMSE rose 2.6%.
  const std::vector<SurfaceSite> sites = importance_ ? importance_->sites() : std::move(maps_.cache_sites);
  maps_.cache_sites = {};
  ctx.set_phase(Phase::Build, sites.size());
  cache_ = RadianceCache(sites, maps_.global, maps_.caustic, global_est_, caustic_est_, ctx.cancel);
  stats_.photon_bytes = maps_.global.bytes() + maps_.caustic.bytes() + cache_.bytes();
}

// photon.retrace_maps = caustic: a new, independent caustic map; the global
// map and the radiance cache stay. A caustic seen directly (the bright spot
// under a glass ball) is read from the caustic map at the camera path's first
// diffuse hit, so the frozen noise and blur of one set of photons is what is
// left of its error once the pixels have converged: at 16 s on cornell-glass
// the caustic region's MSE stopped falling at 256 spp (bench/results). The
// cache keeps set 0's caustic term at gathering hits, where it is one of
// many gathered contributions and its error averages out. Caustic-only
// trajectories reuse set 0's light choice rather than run a pilot, and skip
// the global map's deposition tests: on cornell-glass a set costs well under
// the 0.25 s of the first.
void PhotonIntegrator::retrace_caustic_map(const Scene& scene, const RenderSettings& s, PreprocessContext& ctx, uint32_t set) {
  if (ctx.cancel.load()) return;
  PhotonSettings ps = photon_settings(s, set);
  ps.caustic_only = true;
  Distribution1D emission = std::move(maps_.emission);
  maps_.caustic = KdTree<Photon>{};
  ctx.set_phase(Phase::Photons, ps.count);
  PhotonMaps fresh = trace_photons(scene, importance_.get(), ps, ctx.cancel, ctx.done, &emission);
  maps_.caustic = std::move(fresh.caustic);
  maps_.emission = std::move(emission);
  stats_.photons_traced += fresh.traced;
  stats_.photon_trace_seconds += fresh.trace_seconds;
  stats_.photon_build_seconds += fresh.build_seconds;
  stats_.caustic_photons = maps_.caustic.size();
  stats_.photon_bytes = maps_.global.bytes() + maps_.caustic.bytes() + cache_.bytes();
}

// photon.retrace_spp = 0: a new set once the rendering since the last has
// traced kRetraceCost times the rays of the first set (a caustic-only set
// costs less than that). Counted in rays, not seconds, so the schedule, and
// with it the image, is the same on every machine at a given seed.
int PhotonIntegrator::refresh_interval(double rays_per_spp) const {
  constexpr double kRetraceCost = 6;
  if (retrace_maps_ == RetraceMaps::None || (retrace_maps_ == RetraceMaps::Caustic && maps_.caustic.size() == 0)) return 0;
  if (retrace_spp_ > 0) return retrace_spp_;
  if (!(rays_per_spp > 0) || set_rays_ == 0) return 0;
  return int(std::min(1e6, std::ceil(kRetraceCost * double(set_rays_) / rays_per_spp)));
}

void PhotonIntegrator::refresh(const Scene& scene, const RenderSettings& s, PreprocessContext& ctx, uint32_t set) {
  if (scene.lights().empty()) return;
  if (retrace_maps_ == RetraceMaps::All)
    trace_maps(scene, s, ctx, set);
  else
    retrace_caustic_map(scene, s, ctx, set);
}

Vec3 PhotonIntegrator::map_radiance(const ShadingPoint& sp, Vec3 p, Vec3 wo, bool include_global) const {
  Vec3 L = radiance_estimate(maps_.caustic, sp, p, wo, caustic_est_);
  if (include_global) L += radiance_estimate(maps_.global, sp, p, wo, global_est_);
  return L;
}

Vec3 PhotonIntegrator::radiance(const Scene& scene, const Ray& camera_ray, Sampler& sampler, RayCounter& counter) const {
  // The shared camera path (camera_path.h) traces emission, specular and
  // smooth glossy chains (those below photon.glossy_threshold, with light
  // sampling); its own rule is this: at the first surface that holds
  // photons, gather and stop.
  return trace_camera_path(scene, camera_ray, sampler, counter,
                           [&](const SurfaceHit& hit, const ShadingPoint& sp, const BsdfAt& bsdf, PathState& st) {
                             if (!holds_photons(sp, glossy_threshold_)) return false;
                             gather(scene, hit, sp, bsdf, sampler, counter, st);
                             return true;
                           });
}

void PhotonIntegrator::gather(const Scene& scene, const SurfaceHit& hit, const ShadingPoint& sp, const BsdfAt& bsdf,
                              Sampler& sampler, RayCounter& counter, PathState& st) const {
  const Vec3 wo = bsdf.wo();
  if (visualize_) {  // the paper's figures: the maps' estimate, no gathering
    st.L += st.beta * map_radiance(sp, hit.p, wo, true);
    return;
  }
  LightSet& set = st.set;
  // Direct light: the shadow rays and the gathering rays below are two
  // strategies for the same light, combined by MIS. Light sampling picks
  // points on an emitter by area and is noisy where only a sliver of it
  // matters (a ceiling beside the back of a lamp hung 1 cm below it, as in
  // rooms-10x10); gathering alone is noisy for small lights.
  st.L += st.beta * sample_direct_light(scene, lights(), hit, bsdf, sampler, counter, set, gather_rays_);
  st.L += st.beta * map_radiance(sp, hit.p, wo, false);  // caustics
  // Final gathering: rays sampled by the BSDF (cosine-distributed for
  // Lambert); their hits on photon-holding surfaces read both maps (global
  // + caustic there). Emission they find is MIS-weighted against the shadow
  // rays (in full through a delta lobe); light that reaches x through a
  // specular bounce is the caustic map's at x.
  if (gather_rays_ == 0) {
    // No gathering: indirect light read from the global map at x itself,
    // primary photons (direct light, already sampled above) left out.
    st.L += st.beta * radiance_estimate(maps_.global, sp, hit.p, wo, indirect_est_);
    return;
  }
  Vec3 gathered(0.0f);
  for (int g = 0; g < gather_rays_; ++g) {
    Vec2 u = sampler.next_2d();
    float uc = bsdf_chooses_lobe(sp) ? sampler.next_1d() : 0;
    BsdfSample bs;
    if (!bsdf.sample(u, uc, bs)) continue;
    Ray gr{Scene::offset_origin(hit.p, hit.ng, bs.wi), bs.wi, 1e30f};
    SurfaceHit gh;
    ++counter.rays;
    if (!scene.intersect(gr, gh)) {
      gathered += bs.weight * escaped_radiance(scene, bs.wi, &lights(), bs.delta ? nullptr : &set, float(gather_rays_) * bs.pdf);
      continue;
    }
    set_texture_footprint(scene, gh);
    gathered += emission_found(scene, lights(), gh, bs.wi, bs.weight, bs.delta ? nullptr : &set, hit.p, bs.pdf, gather_rays_);
    if (gh.is_area_light) continue;
    ShadingPoint gsp = shading_point(scene, gh);
    if (!holds_photons(gsp, glossy_threshold_)) continue;
    // Christensen's precomputed irradiance where a site agrees, the maps
    // otherwise. At the far end of a gathering ray the BSDF's shape hardly
    // matters: any surface there reflects reflectance x E / pi (exact for
    // Lambert; a glossy lobe is taken to see light from all around evenly,
    // a small bias for a large saving).
    Vec3 E;
    if (precompute_ && cache_.lookup(gh.p, facing(gh.ng, -bs.wi), E, &scene)) {
      // The reflectance by one BSDF sample there (no ray), the base colour for Lambert.
      const bool lambert = gsp.material->kind == MaterialKind::Diffuse;
      Vec2 ur = lambert ? Vec2{0, 0} : sampler.next_2d();
      float uc = lambert ? 0 : sampler.next_1d();
      gathered += bs.weight * reflectance_sample(gsp, -bs.wi, ur, uc) * E * kInvPi;
    } else {
      gathered += bs.weight * map_radiance(gsp, gh.p, -bs.wi, true);
    }
  }
  st.L += st.beta * gathered / float(gather_rays_);
}

}  // namespace lantern
