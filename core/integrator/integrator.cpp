#include "integrator/integrator.h"

#include "integrator/path.h"
#include "light/light_sampler.h"
#include "photon/light_id_map.h"
#include "integrator/photon.h"
#include "shading/bsdf.h"
#include "integrator/settings.h"
#include "scene/camera.h"
#include "scene/scene.h"
#include "util/error.h"

namespace lantern {

std::unique_ptr<Integrator> make_integrator(const RenderSettings& s) {
  if (s.integrator == "path") return std::make_unique<PathIntegrator>(s);
  if (s.integrator == "photon") return std::make_unique<PhotonIntegrator>(s);
  throw Error(ErrorCode::InvalidArgument, "unknown integrator '" + s.integrator + "' (available: path, photon)");
}

Integrator::Integrator(const RenderSettings& s) : max_depth_(s.max_depth), rr_depth_(s.rr_depth) {}

Integrator::~Integrator() = default;

const CameraDesc& render_camera(const Scene& scene, const RenderSettings& s) { return s.camera ? *s.camera : scene.camera_desc(); }

void Integrator::prepare_lights(const Scene& scene, const RenderSettings& s, PreprocessContext& ctx) {
  std::unique_ptr<LightIdMap> ids;
  // With one light there is nothing to choose: the photon samplers are power
  // sampling then, and their photons would only cost time.
  if (s.light.uses_photons() && scene.lights().size() > 1) {
    // Keller-Wald 3: primary photons only, each with its light's id.
    ctx.set_phase(Phase::LightIds, uint64_t(s.light.photons));
    // Where the camera looks decides the automatic query radius.
    std::vector<Vec3> probes;
    Camera camera(render_camera(scene, s), s.width, s.height);
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 32; ++x) {
        Ray ray;
        camera.generate((x + 0.5f) * s.width / 32.0f, (y + 0.5f) * s.height / 24.0f, ray.o, ray.d);
        SurfaceHit hit;
        if (scene.intersect(ray, hit) && !hit.is_area_light) probes.push_back(hit.p);
      }
    ids = trace_light_ids(scene, s.light, s.seed, probes, ctx.cancel, ctx.done);
    if (ids) {  // null: cancelled (the sampler falls back to power, for a render that stops now)
      light_stats_.light_id_photons = ids->size();
      light_stats_.light_id_bytes = ids->bytes();
      light_stats_.light_query_radius = ids->radius();
      if (ids->size() == 0) ctx.warn("no light-id photon reached a diffuse surface: every shadow ray samples all lights by power");
    }
  }
  lights_ = std::make_unique<LightSampler>(scene, s.light, std::move(ids));
  light_stats_.light_sampler = strategy_name(lights_->strategy());
}

void Integrator::prepare_textures(const Scene& scene, const RenderSettings& s) {
  footprint_camera_ = Camera(render_camera(scene, s), s.width, s.height);
  footprint_scale_ = s.texture_filter ? std::max(0.125f, s.spp > 0 ? 1 / std::sqrt(float(s.spp)) : 0.0f) : 0.0f;
  if (footprint_scale_ > 0) scene.prepare_texture_filtering();
}

void Integrator::set_texture_footprint(const Scene& scene, SurfaceHit& hit) const {
  if (footprint_scale_ == 0 || hit.is_area_light) return;
  const Material& m = scene.material(hit.material);
  // Only filtered textures use it (normal maps are read at full resolution).
  if (!m.base_color_texture.valid() && !m.metallic_roughness_texture.valid() && !m.emission_texture.valid() &&
      !m.transmission_texture.valid())
    return;
  footprint_camera_.pixel_footprint(hit.p, hit.ng, hit.dpdx, hit.dpdy);
  hit.dpdx *= footprint_scale_;
  hit.dpdy *= footprint_scale_;
}

void Integrator::statistics(IntegratorStats& out) const {
  own_statistics(out);
  out.light_sampler = light_stats_.light_sampler;
  out.light_id_photons = light_stats_.light_id_photons;
  out.light_id_bytes = light_stats_.light_id_bytes;
  out.light_query_radius = light_stats_.light_query_radius;
}

}  // namespace lantern
