// Soak: many renders in one process through the C API, resident memory
// after each (issue 6). Every render builds its own device, scene and
// renderer and releases them, as a host rendering frame after frame does;
// integrators and light samplers alternate so every preprocess runs.
//   soak SCENE.gltf [RENDERS] > soak.csv      (render, integrator, sampler, rss_mib)
#include <lantern/lantern.h>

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

std::string last_error() {
  const char* m = nullptr;
  ltnGetError(&m);
  return m ? m : "unknown error";
}

int soak(const std::string& path, int renders) {
  const char* integrators[] = {"path", "photon"};
  const char* samplers[] = {"photon-guided", "power", "bvh"};
  std::printf("render,integrator,sampler,rss_mib\n");
  for (int i = 0; i < renders; ++i) {
    const char* integrator = integrators[i % 2];
    const char* sampler = samplers[(i / 2) % 3];
    LTNDevice d = ltnNewDevice();
    LTNScene s = ltnNewScene(d);
    LTNRenderer r = nullptr;
    std::string error;
    if (ltnSceneLoadGLTF(s, path.c_str(), nullptr) != LTN_ERROR_NONE || ltnCommit(s) != LTN_ERROR_NONE) {
      error = last_error();
    } else {
      r = ltnNewRenderer(d);
      ltnSetString(r, "integrator", integrator);
      ltnSetString(r, "light.sampler", sampler);
      ltnSetInt(r, "width", 64);
      ltnSetInt(r, "height", 48);
      ltnSetInt(r, "spp", 2);
      ltnSetInt(r, "photon.count", 50000);
      ltnSetInt(r, "seed", i);
      if (ltnCommit(r) != LTN_ERROR_NONE || ltnRender(r, s) != LTN_ERROR_NONE)
        error = "render " + std::to_string(i) + " failed: " + last_error();
    }
    // Released on failure too: the soak is a leak check, under valgrind as well.
    if (r) ltnRelease(r);
    ltnRelease(s);
    ltnRelease(d);
    if (!error.empty()) throw std::runtime_error(error);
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
