// One render: integrator preprocess, then progressive passes over image tiles
// in parallel (TBB), honouring a sample count, a time limit and cancel.
#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "integrator/integrator.h"
#include "render/border.h"
#include "render/film.h"
#include "render/memory_budget.h"
#include "render/settings.h"

namespace lantern {

class Scene;


struct ProgressInfo {
  Phase phase = Phase::Idle;
  double fraction = 0;     // of the whole render, 0..1
  double elapsed = 0;      // seconds since start
  double remaining = -1;   // estimated seconds left, -1 when unknown
  uint64_t samples = 0;    // pixel samples done
};

struct RenderStats {
  uint64_t samples = 0, rays = 0, invalid_samples = 0;
  uint64_t shading_points = 0, lights_on = 0;  // direct-light estimates and their summed |L_on|
  double preprocess_seconds = 0, render_seconds = 0;
  size_t film_bytes = 0, scene_bytes = 0;
  size_t peak_rss_bytes = 0;
  int spp_done = 0;  // complete passes over every pixel
  IntegratorStats integrator;
};

class RenderJob {
 public:
  RenderJob(std::shared_ptr<const Scene> scene, const RenderSettings& settings, const Warnings& warnings = Warnings{});
  // Blocks until done, cancelled or the limits are reached. Throws Error.
  void run();
  void cancel() { cancel_.store(true, std::memory_order_relaxed); }
  // A host's progress hook, set before run(). `fn` is called with progress()
  // on the thread that calls run() (never on a TBB worker, never twice at
  // once): at each phase change (preprocess, each step the integrator
  // reports: light ids, importons, photons, build; render; done or
  // cancelled) and after each completed pass over the image, so during the
  // render phase `samples` only grows, and spp passes' worth of samples give
  // at least one call each. Returning false cancels the render as cancel()
  // does: the passes completed stay a valid image (the answer to the last
  // call, done or cancelled, is ignored). It runs between passes,
  // so a slow hook delays the render; an exception it throws leaves run().
  void set_progress_callback(std::function<bool(const ProgressInfo&)> fn) { progress_fn_ = std::move(fn); }
  bool cancelled() const { return cancel_.load(std::memory_order_relaxed); }
  ProgressInfo progress() const;
  RenderStats stats() const;
  const Film& film() const { return film_; }
  const RenderSettings& settings() const { return settings_; }
  const Integrator& integrator() const { return *integrator_; }
  const Scene& scene() const { return *scene_; }

 private:
  bool out_of_time() const;
  double seconds_since(std::chrono::steady_clock::time_point t) const;
  void refresh(uint32_t set);
  void report_progress(bool last = false);
  void preprocess_and_render();

  std::shared_ptr<const Scene> scene_;
  RenderSettings settings_;
  std::unique_ptr<Integrator> integrator_;
  Warnings warnings_;
  std::unique_ptr<PreprocessContext> pre_;
  PixelRect area_;  // the pixels traced: the render border, or the whole frame
  Film film_;
  std::atomic<bool> cancel_{false};
  std::atomic<int> phase_{int(Phase::Idle)};
  std::atomic<uint64_t> samples_done_{0}, rays_{0}, invalid_{0}, shading_points_{0}, lights_on_{0};
  std::atomic<int> spp_done_{0};
  std::chrono::steady_clock::time_point start_, render_start_;
  std::atomic<double> preprocess_seconds_{0}, render_seconds_{0};
  std::function<bool(const ProgressInfo&)> progress_fn_;
  std::thread::id run_thread_;  // the only thread progress_fn_ is called on
};

size_t peak_rss_bytes();

}  // namespace lantern
