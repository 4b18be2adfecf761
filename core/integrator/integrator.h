// An integrator turns a camera ray into a radiance estimate. Each is a small
// class that composes the shared pieces (BSDFs, light sampling, later photon
// maps); the renderer owns tiles, threads and the film.
#pragma once
#include <atomic>
#include <memory>
#include <string>

#include "light/direct_light.h"
#include "math/vec.h"
#include "scene/camera.h"
#include "sample/sampler.h"
#include "util/phase.h"

namespace lantern {

class Scene;
class LightSampler;
struct Ray;
struct RenderSettings;
struct SurfaceHit;
struct ShadingPoint;

// What an integrator's preprocess may touch: the phase shown to the host,
// progress within it, the cancel flag and the warning sink.
struct PreprocessContext {
  PreprocessContext(std::atomic<int>& p, const std::atomic<bool>& c) : phase(p), cancel(c) {}
  std::atomic<int>& phase;
  const std::atomic<bool>& cancel;
  std::atomic<uint64_t> done{0}, total{0};
  void (*warn_fn)(void*, const std::string&) = nullptr;
  void* warn_user = nullptr;
  // Told of each phase change (the renderer's progress callback); called on
  // the thread that calls set_phase.
  void (*phase_fn)(void*) = nullptr;
  void* phase_user = nullptr;
  void set_phase(Phase p, uint64_t work) {
    done = 0;
    total = work;
    phase = int(p);
    if (phase_fn) phase_fn(phase_user);
  }
  void warn(const std::string& m) const {
    if (warn_fn) warn_fn(warn_user, m);
  }
};

// Numbers an integrator reports in the render statistics.
struct IntegratorStats {
  uint64_t importons = 0, photons_traced = 0, global_photons = 0, caustic_photons = 0;
  uint64_t photon_bytes = 0, importon_bytes = 0;
  float importance_scale = 0;
  double photon_trace_seconds = 0, photon_build_seconds = 0;
  // direct light (every integrator)
  const char* light_sampler = "";
  uint64_t light_id_photons = 0, light_id_bytes = 0;
  float light_query_radius = 0;
};

// The camera a render looks through: the settings' own, else the scene's.
const CameraDesc& render_camera(const Scene& scene, const RenderSettings& settings);

class Integrator {
 public:
  explicit Integrator(const RenderSettings& settings);
  virtual ~Integrator();
  // Builds the light sampler every integrator shades with (for the photon
  // samplers: traces the light-id photons first). The renderer calls it
  // before preprocess(); polls ctx.cancel.
  void prepare_lights(const Scene& scene, const RenderSettings& settings, PreprocessContext& ctx);
  // Sets up texture footprints for this render's camera, size and samples
  // (texture.filter); the renderer calls it first.
  void prepare_textures(const Scene& scene, const RenderSettings& settings);
  // Work before the first pixel (photon tracing); polls ctx.cancel.
  virtual void preprocess(const Scene&, const RenderSettings&, PreprocessContext&) {}
  // Samples per pixel to render on one preprocess result before refresh()
  // replaces it with an independent one (0: never). The renderer calls
  // refresh between passes, at every multiple of this, with set = 1, 2, ...
  // The image then averages the sets: noise a set freezes into the image
  // (a photon map's) falls with samples instead of staying. Asked once, after
  // the first pass: `rays_per_spp` is what one sample per pixel traced, so an
  // integrator can put a set's cost against the rendering it serves in rays,
  // which (unlike seconds) give the same schedule on any machine.
  virtual int refresh_interval(double /*rays_per_spp*/) const { return 0; }
  virtual void refresh(const Scene&, const RenderSettings&, PreprocessContext&, uint32_t /*set*/) {}
  virtual Vec3 radiance(const Scene& scene, const Ray& ray, Sampler& sampler, RayCounter& counter) const = 0;
  // Fills the integrator's own numbers; the base fills the direct-light ones.
  void statistics(IntegratorStats& out) const;
  const LightSampler& lights() const { return *lights_; }

 protected:
  virtual void own_statistics(IntegratorStats&) const {}
  // One camera path from `ray` (integrator/camera_path.h, which defines it):
  // `at_surface` is the integrator's own rule at each surface.
  template <class AtSurface>
  Vec3 trace_camera_path(const Scene& scene, const Ray& ray, Sampler& sampler, RayCounter& counter,
                         AtSurface&& at_surface) const;
  // Gives a camera path's hit its texture footprint (SurfaceHit::dpdx, dpdy):
  // the camera's pixel footprint at the point (pbrt-v4's approximation, for
  // every bounce), narrowed to max(1/8, 1/sqrt(spp)) pixels as pbrt-v4 does,
  // since the samples of a pixel antialias the rest. Textures then read the
  // MIP level that footprint covers: distant detail is averaged, not aliased
  // and not fetched texel by texel. Photons and importons keep point samples.
  void set_texture_footprint(const Scene& scene, SurfaceHit& hit) const;

 private:
  int max_depth_, rr_depth_;  // path.max_depth, path.rr_depth: the same for every integrator's paths
  std::unique_ptr<LightSampler> lights_;
  Camera footprint_camera_;
  float footprint_scale_ = 0;  // 0: no footprints (texture.filter off)
  IntegratorStats light_stats_;
};

std::unique_ptr<Integrator> make_integrator(const RenderSettings& settings);

}  // namespace lantern
