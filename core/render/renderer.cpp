#include "render/renderer.h"

#include <sys/resource.h>
#include <unistd.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "render/seen_emission.h"
#include "scene/scene.h"

namespace lantern {

size_t peak_rss_bytes() {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return size_t(ru.ru_maxrss) * 1024;
}

RenderJob::RenderJob(std::shared_ptr<const Scene> scene, const RenderSettings& settings, const Warnings& warnings)
    : scene_(std::move(scene)), settings_(settings), integrator_(make_integrator(settings)), warnings_(warnings),
      area_(border_pixels(settings)),
      film_(settings.width, settings.height, area_, settings.use_border && settings.use_crop_to_border,
            settings.film_exposure, {settings.use_pass_z, settings.use_pass_normal, settings.use_pass_albedo}) {
  // render_settings checked the border and that the film fits the memory budget
  pre_ = std::make_unique<PreprocessContext>(phase_, cancel_);
  pre_->warn_fn = [](void* user, const std::string& m) { static_cast<Warnings*>(user)->warn(m); };
  pre_->warn_user = &warnings_;
  pre_->phase_fn = [](void* job) { static_cast<RenderJob*>(job)->report_progress(); };
  pre_->phase_user = this;
}

// On run()'s thread only: a phase set elsewhere (none is today) is not
// reported rather than reported from a worker, concurrently with itself.
// The last call (done or cancelled) cannot stop anything: its answer is
// ignored, so a finished render never reads as cancelled.
void RenderJob::report_progress(bool last) {
  if (progress_fn_ && std::this_thread::get_id() == run_thread_ && !progress_fn_(progress()) && !last) cancel();
}

double RenderJob::seconds_since(std::chrono::steady_clock::time_point t) const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The time limit covers the whole render, preprocess (photon tracing) included:
// an equal-time comparison must charge an integrator for all its work.
bool RenderJob::out_of_time() const {
  return settings_.time_limit > 0 && seconds_since(start_) >= settings_.time_limit;
}

// All of the job runs in one arena of `threads` workers: the preprocess
// (photons, importons, caches) is as parallel as the passes, and a host that
// asked for one thread gets one thread in every phase.
void RenderJob::run() {
  int threads = settings_.threads > 0 ? settings_.threads : tbb::task_arena::automatic;
  tbb::task_arena arena(threads);  // one slot kept for this thread: execute() runs here
  run_thread_ = std::this_thread::get_id();
  arena.execute([&] { preprocess_and_render(); });
}

void RenderJob::preprocess_and_render() {
  start_ = render_start_ = std::chrono::steady_clock::now();
  phase_ = int(Phase::Preprocess);
  report_progress();
  integrator_->prepare_textures(*scene_, settings_);
  integrator_->prepare_lights(*scene_, settings_, *pre_);
  if (!cancelled()) integrator_->preprocess(*scene_, settings_, *pre_);
  Camera camera(render_camera(*scene_, settings_), settings_.width, settings_.height);
  const PixelFilter filter(settings_.filter_type, settings_.filter_width);  // its table, once per render
  const bool passes = film_.has_passes();
  const Vec3 forward = normalize(render_camera(*scene_, settings_).to_world.vector(Vec3(0, 0, -1)));  // the z pass's axis
  // The pixels where the seen emission varies get camera.edge_paths paths per
  // sample. Found over the whole frame even with a render border: how many
  // paths each gets depends on how many there are in the frame, and a
  // border's pixels must be the full render's.
  std::vector<uint8_t> edges;
  RayCounter edge_rays;  // counted once rendering ends: the first pass's rays set the refresh interval
  int edge_paths = 1;
  if (settings_.edge_paths > 1 && !cancelled()) {
    edges = seen_emission_edges(*scene_, camera, settings_.width, settings_.height, cancel_, edge_rays);
    edge_paths = paths_per_edge_pixel(edges, settings_.edge_paths);
  }
  preprocess_seconds_ = seconds_since(start_);
  render_start_ = std::chrono::steady_clock::now();
  phase_ = int(Phase::Render);
  report_progress();
  // Only the render border is traced (the whole frame without one). Pixels
  // keep the frame's coordinates, and the sampler is keyed by them, so a
  // border's pixels are those of the full render with the same seed.
  const int tile = 16;
  const int tiles_x = (area_.width() + tile - 1) / tile, tiles_y = (area_.height() + tile - 1) / tile;
  int done = 0;
  // Progressive passes: 1, 1, 2, 4, ... up to 16 samples per pixel each, so a
  // host sees the whole image early and a time limit stops close to on time.
  // The first pass always completes (unless cancelled), so a time limit spent
  // by the preprocess still leaves a whole image rather than a black one.
  // Passes end where the integrator refreshes its preprocess (a new set of
  // photon maps), so which samples see which set depends on spp alone.
  int every = 0;  // refresh interval in samples per pixel, known after the first pass
  for (int pass = 0; !cancelled() && (pass == 0 || !out_of_time()) && (settings_.spp == 0 || done < settings_.spp); ++pass) {
    // (With a render border the first pass traced only the border's rays, so
    // an automatic interval follows the border's cost: its photon maps are
    // then those of the full render only when photon.retrace_spp is set.)
    if (pass == 1) every = integrator_->refresh_interval(double(rays_.load()));
    if (every > 0 && done > 0 && done % every == 0) {
      refresh(uint32_t(done / every));
      if (cancelled() || out_of_time()) break;
    }
    int n = std::min(16, pass == 0 ? 1 : std::max(1, done));
    if (settings_.spp > 0) n = std::min(n, settings_.spp - done);
    if (every > 0) n = std::min(n, every - done % every);
    int first = done;
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y, 1), [&](const tbb::blocked_range<int>& r) {
      for (int t = r.begin(); t != r.end(); ++t) {
        if (cancelled() || (pass > 0 && out_of_time())) return;
        int x0 = area_.x0 + (t % tiles_x) * tile, y0 = area_.y0 + (t / tiles_x) * tile;
        int x1 = std::min(x0 + tile, area_.x1), y1 = std::min(y0 + tile, area_.y1);
        RayCounter counter;
        SeedCache seeds;  // per task: a pixel's samples share their dimensions' seeds
        uint64_t invalid = 0, samples = 0;
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) {
            if (cancelled()) break;
            Vec3 sum(0.0f);
            double pass_sums[kPassFloats] = {};
            // Sample s is the mean of `sub` paths, sample indices s * sub ...:
            // one (0,2)-sequence over the pixel, stratified across samples.
            const int sub = !edges.empty() && edges[size_t(y) * settings_.width + x] ? edge_paths : 1;
            for (int s = first; s < first + n; ++s) {
              Vec3 sample(0.0f);
              for (int j = 0; j < sub; ++j) {
                Sampler sampler(settings_.seed, uint32_t(x), uint32_t(y), uint32_t(s) * uint32_t(sub) + uint32_t(j),
                                &seeds);
                const Vec2 offset = filter.offset(sampler.next_2d());  // from the pixel centre
                Ray ray;
                camera.generate(x + 0.5f + offset.x, y + 0.5f + offset.y, ray.o, ray.d);
                if (passes && j == 0) {  // a sample's passes: its first path's ray
                  float v[kPassFloats];
                  first_hit_passes(*scene_, ray, forward, v);
                  ++counter.rays;
                  for (int c = 0; c < kPassFloats; ++c) pass_sums[c] += v[c];
                }
                Vec3 L = integrator_->radiance(*scene_, ray, sampler, counter);
                if (!is_finite(L) || min_component(L) < 0) {
                  ++invalid;  // counted and reported; never allowed to poison a pixel
                  L = Vec3(0.0f);
                }
                sample += L;
              }
              sum += sample / float(sub);
            }
            film_.add(x, y, sum, uint32_t(n));
            if (passes) film_.add_passes(x, y, pass_sums);
            samples += n;
          }
        rays_.fetch_add(counter.rays, std::memory_order_relaxed);
        shading_points_.fetch_add(counter.shading_points, std::memory_order_relaxed);
        lights_on_.fetch_add(counter.lights_on, std::memory_order_relaxed);
        invalid_.fetch_add(invalid, std::memory_order_relaxed);
        samples_done_.fetch_add(samples, std::memory_order_relaxed);
      }
    });
    if (!cancelled() && (pass == 0 || !out_of_time())) {
      done += n;
      spp_done_ = done;
      report_progress();  // a pass is complete: the host may look, or stop here
    } else if (!cancelled() && settings_.time_limit > 0) {
      break;
    }
  }
  rays_.fetch_add(edge_rays.rays, std::memory_order_relaxed);
  render_seconds_ = seconds_since(render_start_);
  phase_ = int(cancelled() ? Phase::Cancelled : Phase::Done);
  report_progress(true);
}

// Between passes: the host keeps seeing the render phase (its progress is
// samples and time), and the work counts as render time.
void RenderJob::refresh(uint32_t set) {
  std::atomic<int> phase{int(Phase::Render)};
  PreprocessContext ctx(phase, cancel_);
  ctx.warn_fn = pre_->warn_fn;
  ctx.warn_user = pre_->warn_user;
  integrator_->refresh(*scene_, settings_, ctx, set);
}

ProgressInfo RenderJob::progress() const {
  ProgressInfo p;
  p.phase = Phase(phase_.load());
  p.samples = samples_done_.load();
  if (p.phase == Phase::Idle) return p;
  p.elapsed = seconds_since(start_);
  double pixels = area_.area();
  double f_spp = settings_.spp > 0 ? p.samples / (pixels * settings_.spp) : 0;
  if (p.phase == Phase::Importons || p.phase == Phase::Photons || p.phase == Phase::Build || p.phase == Phase::LightIds) {
    uint64_t total = pre_->total.load();
    p.fraction = total ? double(pre_->done.load()) / double(total) : 0;  // of the current phase
    return p;
  }
  double f_time = 0;
  if (p.phase == Phase::Render && settings_.time_limit > 0) f_time = seconds_since(start_) / settings_.time_limit;
  p.fraction = std::min(1.0, std::max(f_spp, f_time));
  if (p.phase == Phase::Done) p.fraction = 1;
  if (p.phase == Phase::Render && p.fraction > 0) {
    double t = seconds_since(render_start_);
    p.remaining = t / p.fraction - t;
  }
  return p;
}

RenderStats RenderJob::stats() const {
  RenderStats s;
  s.samples = samples_done_.load();
  s.rays = rays_.load();
  s.shading_points = shading_points_.load();
  s.lights_on = lights_on_.load();
  s.invalid_samples = invalid_.load();
  s.preprocess_seconds = preprocess_seconds_.load();
  s.render_seconds = Phase(phase_.load()) == Phase::Render ? seconds_since(render_start_) : render_seconds_.load();
  s.film_bytes = film_.bytes();
  s.scene_bytes = scene_->stats().bytes;
  s.peak_rss_bytes = peak_rss_bytes();
  s.spp_done = spp_done_.load();
  integrator_->statistics(s.integrator);
  return s;
}

}  // namespace lantern
