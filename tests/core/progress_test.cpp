// RenderJob::set_progress_callback: called on run()'s thread, at each phase
// change and after each pass, never twice at once; false cancels.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cornell_fixture.h"
#include "io/gltf_loader.h"
#include "render/params.h"
#include "render/renderer.h"
#include "render/settings.h"
#include "scene/scene.h"

using namespace lantern;

namespace {

struct ProgressFixture : CornellFixture {
  RenderSettings settings(const std::string& integrator, int spp) {
    ParamSet p(&renderer_param_specs());
    p.set_string("integrator", integrator);
    p.set_number("width", ParamType::Int, 48);
    p.set_number("height", ParamType::Int, 36);
    p.set_number("spp", ParamType::Int, spp);
    p.set_number("threads", ParamType::Int, 2);
    p.set_number("photon.count", ParamType::Int, 20000);
    return render_settings(p);
  }
};

}  // namespace

TEST_F(ProgressFixture, CalledOnRunsThreadAtPhasesAndPasses) {
  for (const std::string integrator : {"path", "photon"}) {
    SCOPED_TRACE(integrator);
    RenderJob job(scene, settings(integrator, 4));
    std::vector<ProgressInfo> calls;
    std::atomic<int> inside{0};
    bool overlapped = false, other_thread = false;
    const std::thread::id me = std::this_thread::get_id();
    job.set_progress_callback([&](const ProgressInfo& p) {
      overlapped |= inside.fetch_add(1) != 0;
      other_thread |= std::this_thread::get_id() != me;
      calls.push_back(p);
      std::this_thread::yield();  // a second caller, were there one, would overlap here
      inside.fetch_sub(1);
      return true;
    });
    job.run();
    EXPECT_FALSE(overlapped);
    EXPECT_FALSE(other_thread);
    ASSERT_GE(calls.size(), 3u);
    EXPECT_EQ(calls.front().phase, Phase::Preprocess);
    EXPECT_EQ(calls.back().phase, Phase::Done);
    EXPECT_EQ(calls.back().samples, uint64_t(48 * 36 * 4));
    int render_calls = 0;
    bool photons = false;
    for (size_t i = 0; i < calls.size(); ++i) {
      render_calls += calls[i].phase == Phase::Render;
      photons |= calls[i].phase == Phase::Photons;
      if (i > 0) {
        EXPECT_GE(calls[i].samples, calls[i - 1].samples) << "call " << i;
      }
      if (i > 0 && calls[i - 1].phase != calls[i].phase) {
        EXPECT_NE(calls[i].phase, Phase::Preprocess) << "back to preprocess at call " << i;
      }
    }
    // 4 spp: the phase change, then passes of 1, 1 and 2 samples; at least
    // one call per pass.
    EXPECT_GE(render_calls, 4);
    EXPECT_EQ(photons, integrator == "photon") << "the integrator's own phases are reported";
    EXPECT_FALSE(job.cancelled());
  }
}

TEST_F(ProgressFixture, ReturningFalseStopsWithAValidImage) {
  RenderJob job(scene, settings("path", 64));
  int calls_after_stop = 0;
  bool stopped = false;
  Phase last = Phase::Idle;
  job.set_progress_callback([&](const ProgressInfo& p) {
    if (stopped) ++calls_after_stop;
    last = p.phase;
    if (p.phase == Phase::Render && p.samples > 0) stopped = true;  // after the first pass
    return !stopped;
  });
  job.run();
  EXPECT_TRUE(job.cancelled());
  EXPECT_EQ(last, Phase::Cancelled);
  EXPECT_EQ(calls_after_stop, 1) << "only the final, cancelled call follows";
  const RenderStats st = job.stats();
  EXPECT_EQ(st.spp_done, 1);
  EXPECT_EQ(st.samples, uint64_t(48 * 36));  // one pass, then no pixel more
  std::vector<float> rgba(size_t(48) * 36 * 4);
  job.film().read_rgba(rgba.data(), false);
  double sum = 0;
  for (size_t i = 0; i < rgba.size(); ++i) {
    ASSERT_TRUE(std::isfinite(rgba[i]));
    if (i % 4 == 3) ASSERT_EQ(rgba[i], 1.0f);
    else sum += rgba[i];
  }
  EXPECT_GT(sum, 0.0);
}

// Returning false at the end changes nothing: a finished render stays done.
TEST_F(ProgressFixture, TheLastAnswerIsIgnored) {
  RenderJob job(scene, settings("path", 1));
  job.set_progress_callback([](const ProgressInfo& p) { return p.phase != Phase::Done; });
  job.run();
  EXPECT_FALSE(job.cancelled());
  EXPECT_EQ(job.progress().phase, Phase::Done);
}
