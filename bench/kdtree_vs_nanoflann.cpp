// Lantern's photon kd-tree against nanoflann (libnanoflann-dev, used here
// only) on the same photons: build time and k = 50 query time.
//   kdtree_vs_nanoflann [SCENE.gltf]
// Photons come from a real photon pass on the scene (cornell-glass by
// default), the first 1M and 10M stored. Queries: 200k at photon positions
// jittered by 1 cm, with a 0.2 m radius bound, on one thread for both (the
// build is timed on one thread for both too, and for Lantern also on all cores).
#include <nanoflann.hpp>
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <string>

#include "bench_main.h"
#include "io/gltf_loader.h"
#include "photon/kdtree.h"
#include "photon/photon_tracer.h"
#include "scene/scene.h"

using namespace lantern;
using Clock = std::chrono::steady_clock;

struct Cloud {
  const std::vector<Photon>* pts;
  size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(size_t i, size_t d) const { return (*pts)[i].pos[d]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};
using Nano = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud, 3, uint32_t>;

static double secs(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

namespace {

int measure(const std::string& path) {
  const lantern_bench::EmbreeDevice device = lantern_bench::new_embree_device();
  RTCDevice dev = device.get();
  SceneDesc desc;
  load_gltf(path, GltfLoadOptions{}, Warnings{}, desc);
  Scene scene(dev, desc, Warnings{});
  std::atomic<bool> no{false};
  std::atomic<uint64_t> done{0};
  PhotonSettings ps;
  ps.count = 13000000;  // ~0.8 stored per trajectory: enough for 10M
  ps.q = 1;
  ps.seed = 1;
  auto t = Clock::now();
  PhotonMaps maps = trace_photons(scene, nullptr, ps, no, done);
  std::vector<Photon> all = maps.global.items();
  all.insert(all.end(), maps.caustic.items().begin(), maps.caustic.items().end());
  std::fprintf(stderr, "traced %zu photons in %.2f s\n", all.size(), secs(t));
  std::printf("| photons | Lantern build 1 thread s | Lantern build all cores s | nanoflann build s | Lantern k=50 query us | nanoflann k=50 query us | query ratio (nanoflann/Lantern) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (size_t n : {size_t(1000000), size_t(10000000)}) {
    if (all.size() < n) {
      std::printf("| %zu | (only %zu photons traced) |\n", n, all.size());
      continue;
    }
    std::vector<Photon> pts(all.begin(), all.begin() + long(n));
    tbb::task_arena one(1);
    KdTree<Photon> mine;
    t = Clock::now();
    one.execute([&] { mine = KdTree<Photon>(pts); });
    double build1 = secs(t);
    t = Clock::now();
    KdTree<Photon> mine_par(pts);
    double build_all = secs(t);
    Cloud cloud{&pts};
    t = Clock::now();
    Nano nano(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    nano.buildIndex();
    double build_nano = secs(t);

    std::mt19937 rng(5);
    std::normal_distribution<float> J(0, 0.01f);
    std::uniform_int_distribution<size_t> pick(0, n - 1);
    const int queries = 200000, k = 50;
    std::vector<Vec3> qs(queries);
    for (Vec3& q : qs) {
      Vec3 p = pts[pick(rng)].position();
      q = {p.x + J(rng), p.y + J(rng), p.z + J(rng)};
    }
    double checksum_a = 0, checksum_b = 0;
    Neighbour heap[k];
    t = Clock::now();
    for (const Vec3& q : qs) {
      int f = mine.nearest(q, k, 0.04f, heap);
      for (int i = 0; i < f; ++i) checksum_a += heap[i].dist2;
    }
    double q_mine = secs(t) / queries * 1e6;
    uint32_t idx[k];
    float d2[k];
    t = Clock::now();
    for (const Vec3& q : qs) {
      float qp[3] = {q.x, q.y, q.z};
      nanoflann::KNNResultSet<float, uint32_t> rs(k);
      rs.init(idx, d2);
      nano.findNeighbors(rs, qp, nanoflann::SearchParams());
      for (size_t i = 0; i < rs.size(); ++i)
        if (d2[i] < 0.04f) checksum_b += d2[i];
    }
    double q_nano = secs(t) / queries * 1e6;
    std::printf("| %zu | %.3f | %.3f | %.3f | %.2f | %.2f | %.2f |\n", n, build1, build_all, build_nano, q_mine, q_nano,
                q_nano / q_mine);
    // Both must find the same neighbours (within the 0.2 m bound).
    if (std::abs(checksum_a - checksum_b) > 1e-3 * std::max(1.0, checksum_b))
      std::fprintf(stderr, "warning: result checksums differ (%.6f vs %.6f)\n", checksum_a, checksum_b);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Lantern's photon kd-tree against nanoflann on the same photons", "kdtree_vs_nanoflann"};
  std::string path = std::string(LANTERN_SCENES_DIR) + "/cornell-glass.gltf";
  app.add_option("scene", path, "glTF scene whose photons are indexed")->capture_default_str();
  return lantern_bench::run(app, argc, argv, [&] { return measure(path); });
}
