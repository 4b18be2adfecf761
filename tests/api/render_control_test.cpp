// Asynchronous rendering: progress by phase, cancel, time limits. Latencies
// are measured and printed; the asserts leave room for a loaded CI machine
// (the 50 ms cancel target is measured in bench/, not asserted here).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

#include "test_scenes.h"

using namespace test;
using Clock = std::chrono::steady_clock;

namespace {
Scene cornell(const Device& d) {
  Scene s(d);
  s.load_gltf(scenes_dir() + "/cornell-glass.gltf");
  s.commit();
  return s;
}
}  // namespace

TEST(RenderControl, ProgressThenCancelLeavesAValidImage) {
  Device d;
  Scene s = cornell(d);
  Renderer r(d);
  r.set("width", 128).set("height", 96).set("spp", 1 << 20).commit();
  r.render_async(s);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  LTNProgress p = r.progress();
  // A slow (sanitizer) build may still be preparing, and on a loaded machine
  // the first tile may not have finished: samples count whole tiles. Wait up
  // to 10 s for both, so the asserts below test the counters, not the clock.
  for (int i = 0; i < 200 && (p.phase != LTN_PHASE_RENDER || p.samples == 0); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    p = r.progress();
  }
  EXPECT_EQ(p.phase, LTN_PHASE_RENDER);
  EXPECT_GT(p.samples, 0u);
  EXPECT_EQ(ltnRenderAsync(r.get(), s.get()), LTN_ERROR_INVALID_OPERATION) << "one render at a time";
  ltnGetError(nullptr);
  auto t0 = Clock::now();
  r.cancel();
  EXPECT_EQ(r.wait(), LTN_ERROR_CANCELLED);
  EXPECT_EQ(take_error(), "") << "a cancel is returned, not left as this thread's error";
  double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  std::printf("cancel took %.1f ms\n", ms);
  EXPECT_LT(ms, 500);
  ltnGetError(nullptr);
  EXPECT_EQ(r.progress().phase, LTN_PHASE_CANCELLED);
  std::vector<float> img = r.framebuffer();
  double sum = 0;
  for (float v : img) {
    ASSERT_TRUE(std::isfinite(v));
    sum += v;
  }
  EXPECT_GT(sum, 0);
}

TEST(RenderControl, TimeLimitStopsTheRender) {
  Device d;
  Scene s = cornell(d);
  Renderer r(d);
  // The default integrator (photon), with few enough photons that even a
  // sanitizer build's preprocess fits well inside the limit.
  r.set("width", 64).set("height", 48).set("spp", 0).set("time_limit", 0.5).set("photon.count", 50000).commit();
  auto t0 = Clock::now();
  r.render(s);
  double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  double total = r.stat_float("preprocess_seconds") + r.stat_float("render_seconds");  // the limit covers both
  const int64_t spp_done = r.stat_int("spp_done");
  std::printf("time limit 0.5 s: rendered %.3f s, %d spp\n", total, int(spp_done));
  EXPECT_GE(total, 0.5);
  EXPECT_LT(seconds, 2.0);
  EXPECT_GT(spp_done, 0);
  EXPECT_EQ(r.progress().phase, LTN_PHASE_DONE);
  EXPECT_EQ(r.progress().fraction, 1.0);
}

TEST(RenderControl, StatisticsCountWhatHappened) {
  Device d;
  Scene s = cornell(d);
  Renderer r = renderer(d, 32, 24, 4);
  r.render(s);
  EXPECT_EQ(r.stat_int("samples"), 32 * 24 * 4);
  EXPECT_EQ(r.stat_int("spp_done"), 4);
  EXPECT_GE(r.stat_int("rays"), r.stat_int("samples")) << "at least one camera ray per sample";
  EXPECT_GT(r.stat_int("peak_memory_bytes"), 0);
  EXPECT_EQ(r.stat_int("invalid_samples"), 0);
  LTNSceneInfo info = s.info();
  EXPECT_EQ(info.lights_mesh, 1u);
  EXPECT_GT(info.triangles, 4000u);
}

// Two renders of different scenes at once in one process give the same images
// as one after the other (nothing global is shared but read-only tables).
TEST(RenderControl, ConcurrentRendersMatchSequentialOnes) {
  Device d;
  Scene box(d), glass(d);
  box.load_gltf(scenes_dir() + "/cornell-box.gltf");
  box.commit();
  glass.load_gltf(scenes_dir() + "/cornell-glass.gltf");
  glass.commit();
  auto make = [&](const char* integrator) {
    Renderer r(d);
    r.set("integrator", integrator).set("width", 40).set("height", 30).set("spp", 4).set("seed", 7);
    r.set("photon.count", 20000).commit();
    return r;
  };
  Renderer a = make("path"), b = make("photon");
  a.render(box);
  b.render(glass);
  std::vector<float> a_alone = a.framebuffer(), b_alone = b.framebuffer();
  Renderer a2 = make("path"), b2 = make("photon");
  a2.render_async(box);
  b2.render_async(glass);
  EXPECT_EQ(a2.wait(), LTN_ERROR_NONE);
  EXPECT_EQ(b2.wait(), LTN_ERROR_NONE);
  EXPECT_EQ(a2.framebuffer(), a_alone);
  EXPECT_EQ(b2.framebuffer(), b_alone);
}

// Cancel works in every phase, not only while rendering pixels: each case
// makes one preprocess phase long, waits until the render is in it, cancels,
// and expects a prompt stop with a readable, finite image.
TEST(RenderControl, CancelInEveryPreprocessPhaseStopsPromptly) {
  Device d;
  Scene s(d);
  s.load_gltf(scenes_dir() + "/occluded-lights.gltf");
  s.commit();
  struct Case {
    LTNPhase phase;
    const char* integrator;
    int64_t light_photons, importons, photons;
  };
  const Case cases[] = {{LTN_PHASE_LIGHT_IDS, "path", 50000000, 0, 0},
                        {LTN_PHASE_IMPORTONS, "photon", 1000, 50000000, 1000},
                        {LTN_PHASE_PHOTONS, "photon", 1000, 1000, 50000000},
                        {LTN_PHASE_BUILD, "photon", 1000, 1000, 3000000}};
  for (const Case& c : cases) {
    Renderer r(d);
    r.set("integrator", c.integrator).set("width", 32).set("height", 24).set("spp", 4);
    r.set("light.photons", c.light_photons);
    // 50M importons would need about 20 GiB if they all landed; the render is
    // cancelled long before, so the plan's limit is lifted for this check.
    if (c.importons) r.set("photon.importons", c.importons).set("photon.count", c.photons).set("memory_limit", 1e14);
    r.commit();
    r.render_async(s);
    LTNProgress p = r.progress();
    for (int i = 0; i < 120000 && p.phase != c.phase && p.phase != LTN_PHASE_DONE; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      p = r.progress();
    }
    ASSERT_EQ(p.phase, c.phase) << "never saw phase " << c.phase;
    auto t0 = Clock::now();
    r.cancel();
    EXPECT_EQ(r.wait(), LTN_ERROR_CANCELLED);
    ltnGetError(nullptr);
    double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    std::printf("phase %d: cancel took %.1f ms\n", int(c.phase), ms);
    EXPECT_LT(ms, 1000) << "phase " << c.phase;
    EXPECT_EQ(r.progress().phase, LTN_PHASE_CANCELLED);
    for (float v : r.framebuffer()) ASSERT_TRUE(std::isfinite(v));
  }
}

// Eight threads call ltnRender on one renderer at once, round after round.
// The accepted renders must never overlap in time and every other call must
// be refused as a renderer that is already rendering: the check was a load
// and a later store, and about one run in twelve let two renders through.
TEST(RenderControl, ThreadsRacingToRenderGetOneRenderAtATime) {
  Device d;
  Scene s = cornell(d);
  Renderer r(d);
  // Every integer type a host may hold a count in (these overloads were ambiguous).
  r.set("integrator", "path").set("width", 64u).set("height", size_t(48)).set("spp", uint32_t(4)).set("seed", 7LL).commit();
  constexpr int kThreads = 8, kRounds = 40;
  struct Call {
    Clock::time_point start, end;
    LTNError result;
  };
  int accepted = 0, overlaps = 0, other_errors = 0;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<Call> calls(kThreads);
    std::atomic<int> ready{0};
    std::atomic<bool> go{false};
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] {
        ready.fetch_add(1);
        while (!go.load()) std::this_thread::yield();
        calls[t].start = Clock::now();
        calls[t].result = ltnRender(r.get(), s.get());
        calls[t].end = Clock::now();
        const char* message = "";
        ltnGetError(&message);  // and clears this thread's slot
        if (calls[t].result == LTN_ERROR_INVALID_OPERATION && !std::strstr(message, "already rendering"))
          calls[t].result = LTN_ERROR_UNKNOWN;
      });
    while (ready.load() < kThreads) std::this_thread::yield();
    go = true;
    for (std::thread& t : threads) t.join();
    for (int a = 0; a < kThreads; ++a) {
      if (calls[a].result == LTN_ERROR_NONE) ++accepted;
      else if (calls[a].result != LTN_ERROR_INVALID_OPERATION) ++other_errors;
      for (int b = a + 1; b < kThreads; ++b)
        if (calls[a].result == LTN_ERROR_NONE && calls[b].result == LTN_ERROR_NONE && calls[a].start < calls[b].end &&
            calls[b].start < calls[a].end)
          ++overlaps;
    }
  }
  std::printf("%d rounds of %d threads: %d renders accepted, %d overlapping pairs\n", kRounds, kThreads, accepted, overlaps);
  EXPECT_EQ(overlaps, 0) << "two renders ran at once on one renderer";
  EXPECT_EQ(other_errors, 0) << "a refused call gave another code or message than 'already rendering'";
  EXPECT_GE(accepted, kRounds);
  std::vector<float> px = r.framebuffer();
  for (float v : px) ASSERT_TRUE(std::isfinite(v));
}

// A blocking render stopped by ltnCancel from another thread returns
// LTN_ERROR_CANCELLED and leaves no error behind: the C++ wrapper's next
// call on that thread does not throw "the render was cancelled".
TEST(RenderControl, CancelIsAnOutcomeNotAPendingError) {
  Device d;
  Scene s = cornell(d);
  Renderer r(d);
  r.set("width", 64).set("height", 48).set("spp", 1 << 20).commit();
  LTNError outcome = LTN_ERROR_NONE;
  std::string pending = "unset";
  std::thread renderer_thread([&] {
    outcome = r.render(s);
    pending = take_error();
    try {
      r.stat_int("samples");  // throws if anything were pending
    } catch (const std::exception& e) {
      pending = e.what();
    }
  });
  for (int i = 0; i < 200 && r.progress().phase != LTN_PHASE_RENDER; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  r.cancel();
  renderer_thread.join();
  EXPECT_EQ(outcome, LTN_ERROR_CANCELLED);
  EXPECT_EQ(pending, "");
}

// From ltnRenderAsync's return the render has begun, for the host: its
// progress never reads IDLE (the worker thread may not have started yet).
TEST(RenderControl, ProgressIsNeverIdleOnceRenderAsyncReturned) {
  Device d;
  Scene s = cornell(d);
  Renderer r(d);
  r.set("width", 32).set("height", 24).set("spp", 1 << 20).commit();
  int idle = 0;
  for (int round = 0; round < 20; ++round) {
    r.render_async(s);
    if (r.progress().phase == LTN_PHASE_IDLE) ++idle;
    r.cancel();
    EXPECT_EQ(r.wait(), LTN_ERROR_CANCELLED);
  }
  EXPECT_EQ(idle, 0);
}
