// Soak: many renders in one process through the C API, resident memory
// after each (issue 6). Every render builds its own device, scene and
// renderer and releases them, as a host rendering frame after frame does;
// integrators and light samplers alternate so every preprocess runs.
//   soak SCENE.gltf [RENDERS] > soak.csv      (render, integrator, sampler, rss_mib)
#include <lantern/lantern.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

static double rss_mib() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return double(resident) * 4096.0 / (1 << 20);
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: soak SCENE.gltf [RENDERS]\n");
    return 2;
  }
  const int renders = argc > 2 ? std::atoi(argv[2]) : 200;
  const char* integrators[] = {"path", "photon"};
  const char* samplers[] = {"photon-guided", "power", "bvh"};
  std::printf("render,integrator,sampler,rss_mib\n");
  for (int i = 0; i < renders; ++i) {
    LTNDevice d = ltnNewDevice();
    LTNScene s = ltnNewScene(d);
    if (ltnSceneLoadGLTF(s, argv[1], nullptr) != LTN_ERROR_NONE || ltnCommit(s) != LTN_ERROR_NONE) {
      const char* m = nullptr;
      ltnGetError(&m);
      std::fprintf(stderr, "soak: %s\n", m ? m : "cannot load the scene");
      return 1;
    }
    LTNRenderer r = ltnNewRenderer(d);
    const char* integrator = integrators[i % 2];
    const char* sampler = samplers[(i / 2) % 3];
    ltnSetString(r, "integrator", integrator);
    ltnSetString(r, "light.sampler", sampler);
    ltnSetInt(r, "width", 64);
    ltnSetInt(r, "height", 48);
    ltnSetInt(r, "spp", 2);
    ltnSetInt(r, "photon.count", 50000);
    ltnSetInt(r, "seed", i);
    if (ltnCommit(r) != LTN_ERROR_NONE || ltnRender(r, s) != LTN_ERROR_NONE) {
      const char* m = nullptr;
      ltnGetError(&m);
      std::fprintf(stderr, "soak: render %d failed: %s\n", i, m ? m : "?");
      return 1;
    }
    ltnRelease(r);
    ltnRelease(s);
    ltnRelease(d);
    std::printf("%d,%s,%s,%.2f\n", i, integrator, sampler, rss_mib());
    std::fflush(stdout);
  }
  return 0;
}
