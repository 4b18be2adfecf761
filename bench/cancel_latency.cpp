// How fast a render stops after ltnCancel (target: within 50 ms).
//   cancel_latency SCENE.gltf [TRIALS]
// Starts an endless render, waits a varying moment, cancels and times
// ltnCancel -> ltnWait. Prints median and maximum over the trials.
#include <lantern/lantern.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: cancel_latency SCENE.gltf [TRIALS]\n");
    return 2;
  }
  int trials = argc > 2 ? std::atoi(argv[2]) : 20;
  lantern_api::Device device;
  lantern_api::Scene scene(device);
  scene.load_gltf(argv[1]);
  scene.commit();
  std::vector<double> ms;
  for (int i = 0; i < trials; ++i) {
    lantern_api::Renderer r(device);
    r.set("width", 640).set("height", 480).set("spp", 1 << 20).commit();
    r.render_async(scene);
    std::this_thread::sleep_for(std::chrono::milliseconds(50 + 37 * i % 300));
    auto t0 = std::chrono::steady_clock::now();
    r.cancel();
    r.wait();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ltnGetError(nullptr);
  }
  std::sort(ms.begin(), ms.end());
  std::printf("| cancel latency | %d trials | median %.2f ms | max %.2f ms | target 50 ms |\n", trials, ms[ms.size() / 2], ms.back());
  return 0;
}
