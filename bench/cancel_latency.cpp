// How fast a render stops after ltnCancel (target: within 50 ms).
//   cancel_latency SCENE.gltf [TRIALS] [INTEGRATOR]
// Starts an endless render, waits a varying moment (50 to 350 ms: early
// trials land in the preprocess phases, light-id photons or photon maps),
// cancels and times ltnCancel -> ltnWait. Prints median and maximum over the
// trials, and the phase the slowest cancel came in.
#include <lantern/lantern.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "bench_main.h"

namespace {

int measure(const std::string& path, int trials, const std::string& integrator) {
  lantern_api::Device device;
  lantern_api::Scene scene(device);
  scene.load_gltf(path);
  scene.commit();
  std::vector<std::pair<double, int>> ms;  // latency, phase at the cancel
  for (int i = 0; i < trials; ++i) {
    lantern_api::Renderer r(device);
    r.set("integrator", integrator).set("width", 640).set("height", 480).set("spp", 1 << 20).commit();
    r.render_async(scene);
    std::this_thread::sleep_for(std::chrono::milliseconds(50 + 37 * i % 300));
    int phase = int(r.progress().phase);
    auto t0 = std::chrono::steady_clock::now();
    r.cancel();
    r.wait();
    ms.push_back({std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(), phase});
    ltnGetError(nullptr);
  }
  std::sort(ms.begin(), ms.end());
  const std::string name = path.substr(path.find_last_of('/') + 1);
  std::printf("| cancel latency | %s, %s | %d trials | median %.2f ms | max %.2f ms (phase %d) | target 50 ms |\n", name.c_str(),
              integrator.c_str(), trials, ms[ms.size() / 2].first, ms.back().first, ms.back().second);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"How fast a render stops after ltnCancel (target: within 50 ms)", "cancel_latency"};
  std::string path, integrator = "path";
  int trials = 20;
  app.add_option("scene", path, "glTF scene")->required();
  app.add_option("trials", trials, "cancels to time")->check(CLI::Range(1, 100000));
  app.add_option("integrator", integrator, "path or photon");
  return lantern_bench::run(app, argc, argv, [&] { return measure(path, trials, integrator); });
}
