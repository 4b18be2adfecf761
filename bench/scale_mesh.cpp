// Scale: a grid of N triangles (default 10M) under a rect light, built from
// buffers through the C API; prints CSV: triangles, commit seconds (Lantern's
// validation + BVH), render seconds (64x48, 1 spp path), peak RSS MiB.
//   scale_mesh [TRIANGLES]
#include <lantern/lantern.hpp>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bench_main.h"

namespace {

double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

int measure(double wanted) {
  const int n = int(std::sqrt(wanted / 2));  // n x n quads, 2 triangles each
  std::vector<float> pos;
  std::vector<uint32_t> idx;
  pos.reserve(size_t(n + 1) * (n + 1) * 3);
  idx.reserve(size_t(n) * n * 6);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      float x = -2 + 4.0f * i / n, z = -2 + 4.0f * j / n;
      pos.insert(pos.end(), {x, 0.05f * std::sin(9 * x) * std::cos(7 * z), z});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
      idx.insert(idx.end(), {a, c, b, b, c, d});
    }
  LTNDevice dev = ltnNewDevice();
  LTNScene s = ltnNewScene(dev);
  LTNMaterial m = ltnNewMaterial(dev, "diffuse");
  ltnSetFloat3(m, "base_color", 0.7f, 0.7f, 0.7f);
  ltnCommit(m);
  ltnSceneAttachMaterial(s, m);
  LTNMesh mesh = ltnNewMesh(dev);
  ltnSetMeshBuffer(mesh, LTN_BUFFER_POSITION, pos.data(), pos.size() / 3);
  ltnSetMeshBuffer(mesh, LTN_BUFFER_INDEX, idx.data(), idx.size() / 3);
  ltnSetInt(mesh, "material", 0);
  lantern_api::check(ltnCommit(mesh));
  ltnSceneAttachMesh(s, mesh);
  LTNLight l = ltnNewLight(dev, "rect");
  ltnSetFloat3(l, "position", 0, 3, 0);
  ltnSetFloat3(l, "direction", 0, -1, 0);
  ltnSetFloat(l, "size_x", 1);
  ltnSetFloat(l, "size_y", 1);
  ltnSetFloat(l, "strength", 10);
  ltnCommit(l);
  ltnSceneAttachLight(s, l);
  pos = {};
  idx = {};
  auto t0 = std::chrono::steady_clock::now();
  lantern_api::check(ltnCommit(s));
  double commit = since(t0);
  LTNRenderer r = ltnNewRenderer(dev);
  ltnSetInt(r, "width", 64);
  ltnSetInt(r, "height", 48);
  ltnSetInt(r, "spp", 1);
  lantern_api::check(ltnCommit(r));
  t0 = std::chrono::steady_clock::now();
  lantern_api::check(ltnRender(r, s));
  double render = since(t0);
  LTNSceneInfo info;
  ltnGetSceneInfo(s, &info);
  std::printf("triangles,commit_s,render_s,peak_mib\n%llu,%.3f,%.3f,%.1f\n", (unsigned long long)info.triangles, commit,
              render, peak_mib());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"A grid of N triangles under a rect light, built from buffers through the C API (CSV on stdout)", "scale_mesh"};
  double wanted = 1e7;
  // At least one quad; at most what 32-bit vertex indices of the grid can address.
  app.add_option("triangles", wanted, "triangles wanted (rounded to a square grid of quads)")->check(CLI::Range(2.0, 8.0e9));
  return lantern_bench::run(app, argc, argv, [&] { return measure(wanted); });
}
