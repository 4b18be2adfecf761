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
#include <cstring>
#include <thread>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: cancel_latency SCENE.gltf [TRIALS] [INTEGRATOR]\n");
    return 2;
  }
  int trials = argc > 2 ? std::atoi(argv[2]) : 20;
  const char* integrator = argc > 3 ? argv[3] : "path";
  lantern_api::Device device;
  lantern_api::Scene scene(device);
  scene.load_gltf(argv[1]);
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
  const char* name = std::strrchr(argv[1], '/') ? std::strrchr(argv[1], '/') + 1 : argv[1];
  std::printf("| cancel latency | %s, %s | %d trials | median %.2f ms | max %.2f ms (phase %d) | target 50 ms |\n", name,
              integrator, trials, ms[ms.size() / 2].first, ms.back().first, ms.back().second);
  return 0;
}
