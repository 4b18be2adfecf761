// Soak: many renders in one process through the C API, resident memory
// after each (issue 6). Every render builds its own device, scene and
// renderer and releases them, as a host rendering frame after frame does;
// integrators and light samplers alternate so every preprocess runs.
//   soak SCENE.gltf [RENDERS] > soak.csv      (render, integrator, sampler, rss_mib)
#include <lantern/lantern.hpp>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "bench_main.h"

static double rss_mib() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return double(resident) * 4096.0 / (1 << 20);
}

namespace {

int soak(const std::string& path, int renders) {
  const char* integrators[] = {"path", "photon"};
  const char* samplers[] = {"photon-guided", "power", "bvh"};
  std::printf("render,integrator,sampler,rss_mib\n");
  for (int i = 0; i < renders; ++i) {
    const char* integrator = integrators[i % 2];
    const char* sampler = samplers[(i / 2) % 3];
    {
      // The C++ wrapper's handles: released at the end of the render, and
      // on an error too, since the soak is a leak check (under valgrind as well).
      lantern_api::Device d;
      lantern_api::Scene s(d);
      s.load_gltf(path);
      s.commit();
      lantern_api::Renderer r(d);
      r.set("integrator", integrator).set("light.sampler", sampler).set("width", 64).set("height", 48).set("spp", 2);
      r.set("photon.count", 50000).set("seed", i).commit();
      try {
        r.render(s);
      } catch (const lantern_api::Error& e) {
        throw std::runtime_error("render " + std::to_string(i) + " failed: " + e.what());
      }
    }
    std::printf("%d,%s,%s,%.2f\n", i, integrator, sampler, rss_mib());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Many renders in one process through the C API; resident memory after each (CSV on stdout)", "soak"};
  std::string path;
  int renders = 200;
  app.add_option("scene", path, "glTF scene")->required();
  app.add_option("renders", renders, "renders")->check(CLI::Range(1, 1000000));
  return lantern_bench::run(app, argc, argv, [&] { return soak(path, renders); });
}
