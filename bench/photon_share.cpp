// Where do the stored photons go? Share of stored photons in the regions the
// camera sees or gathers from, standard photon map vs importance-driven
// deposition (Keller & Wald Figures 1, 2, 4). Target: >= 90% importance-driven.
//   photon_share SCENE.gltf [N] [EPS] [clamp|discard]
// The region is an independent oracle: the first diffuse hits of 200k camera
// rays (through specular surfaces) and the diffuse hits of one cosine gather
// ray from each. A photon counts as inside if an oracle point within 0.25 m
// lies on the same side of the surface (the photon arrived from it).
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <cstdio>
#include <string>

#include "bench_main.h"
#include "io/gltf_loader.h"
#include "shading/bsdf.h"
#include "photon/importance.h"
#include "photon/photon_tracer.h"
#include "sample/sampler.h"
#include "sample/warp.h"
#include "scene/camera.h"
#include "scene/scene.h"

using namespace lantern;

namespace {
struct OraclePoint {
  Vec3 p, n;
  Vec3 position() const { return p; }
};

double share_inside(const KdTree<Photon>& map, const KdTree<OraclePoint>& oracle, float r) {
  if (map.size() == 0) return 0;
  size_t inside = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, map.size()), size_t(0),
      [&](const tbb::blocked_range<size_t>& range, size_t acc) {
        for (size_t i = range.begin(); i != range.end(); ++i) {
          const Photon& ph = map.items()[i];
          Vec3 in = ph.incoming();
          bool hit = false;
          oracle.within(ph.position(), r * r, [&](uint32_t j, float) { hit = hit || dot(oracle.items()[j].n, in) > 0; });
          acc += hit;
        }
        return acc;
      },
      [](size_t a, size_t b) { return a + b; });
  return double(inside) / double(map.size());
}

int measure(const std::string& path, uint64_t n, float eps, bool discard) {
  const int width = 256, height = 192;
  const lantern_bench::EmbreeDevice device = lantern_bench::new_embree_device();
  RTCDevice dev = device.get();
  SceneDesc desc;
  load_gltf(path, GltfLoadOptions{}, Warnings{}, desc);
  Scene scene(dev, desc, Warnings{});
  Camera camera(scene.camera_desc(), width, height);

  std::vector<OraclePoint> pts;
  for (uint32_t i = 0; i < 200000; ++i) {
    Sampler s(12345, 0xabcdef01u, 0, i);
    Vec2 px = s.next_2d();
    Ray ray;
    camera.generate(px.x * width, px.y * height, ray.o, ray.d);
    SurfaceHit hit;
    Vec3 w(1.0f);
    if (!first_diffuse_hit(scene, ray.o, ray.d, s, hit, w, 16, 0.3f)) continue;
    Vec3 n0 = facing(hit.ng, -ray.d);
    pts.push_back({hit.p, n0});
    Vec3 wi = Frame(n0).to_world(cosine_hemisphere(s.next_2d()));
    SurfaceHit g;
    if (scene.intersect(Ray{Scene::offset_origin(hit.p, hit.ng, wi), wi, 1e30f}, g) && !g.is_area_light &&
        !scene.material(g.material).is_delta())
      pts.push_back({g.p, facing(g.ng, -wi)});
  }
  KdTree<OraclePoint> oracle(std::move(pts));

  std::atomic<bool> no{false};
  std::atomic<uint64_t> done{0};
  PhotonSettings ps;
  ps.count = n;
  ps.q = 0.25f;
  ps.seed = 1;
  ps.eps = eps;
  ps.eps_discard = discard;
  PhotonMaps standard = trace_photons(scene, nullptr, ps, no, done);
  ImportanceSettings is;
  is.count = uint64_t(width) * height;
  is.max_radius = 0.2f * scene.bounding_radius();
  is.seed = 1;
  ImportanceMap importance(scene, camera, width, height, is, no);
  PhotonMaps driven = trace_photons(scene, &importance, ps, no, done);
  PhotonSettings by_power = ps;  // the paper's light choice: by power, whatever the camera needs
  by_power.guide_emission = false;
  PhotonMaps driven_by_power = trace_photons(scene, &importance, by_power, no, done);
  // The paper's own density (every importon counts, whatever its normal):
  // importance leaks through thin walls (its Figure 4); ours filters by normal.
  ImportanceSettings leaky = is;
  leaky.cos_agree = -2;
  ImportanceMap importance_leaky(scene, camera, width, height, leaky, no);
  PhotonMaps driven_leaky = trace_photons(scene, &importance_leaky, ps, no, done);

  std::string name = path.substr(path.find_last_of('/') + 1);
  auto row = [&](const char* kind, const PhotonMaps& m) {
    size_t stored = m.global.size() + m.caustic.size();
    auto share = [&](const KdTree<Photon>& map) {
      if (!map.size()) return std::string("- (empty)");
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.1f%%", 100 * share_inside(map, oracle, 0.25f));
      return std::string(buf);
    };
    std::printf("| %s | %s | eps %g %s | %llu | %zu | %.1f MiB | %s | %s |\n", name.c_str(), kind, eps,
                discard ? "discard" : "clamp", (unsigned long long)n, stored, stored * sizeof(Photon) / 1048576.0,
                share(m.global).c_str(), share(m.caustic).c_str());
  };
  row("standard", standard);
  row("importance, lights guided (default)", driven);
  row("importance, lights by power (paper)", driven_by_power);
  row("importance, lights guided, no normal filter (paper's density)", driven_leaky);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Share of stored photons where the camera sees or gathers from", "photon_share"};
  std::string path, deposition = "clamp";
  uint64_t n = 1000000;
  float eps = 0.01f;  // the product default (photon.eps)
  app.add_option("scene", path, "glTF scene")->required();
  app.add_option("trajectories", n, "photon trajectories")->check(CLI::Range(uint64_t(1), uint64_t(1) << 34));
  app.add_option("eps", eps, "importance threshold (photon.eps)")->check(CLI::Range(0.0f, 1.0f));
  app.add_option("deposition", deposition, "clamp or discard")->check(CLI::IsMember({"clamp", "discard"}));
  return lantern_bench::run(app, argc, argv, [&] { return measure(path, n, eps, deposition == "discard"); });
}
