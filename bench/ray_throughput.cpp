// Lantern's ray throughput against raw Embree on the same scene and rays.
//
//   ray_throughput SCENE.gltf [--width W --height H --spp N --threads T]
//
// 1. Lantern: a full `path` render through the C API; rays / render seconds
//    (all the work: sampling, shading, light sampling, film). The statistics'
//    rays include the seen-emission edge probe's (4 a pixel, renderer.cpp),
//    traced before the render's clock starts; they are taken off here, so
//    the rays are those the render seconds traced.
// 2. Raw Embree: the exact rays of a Lantern render of the same image
//    (recorded through Scene::record_rays, one thread, up to 20M rays) traced
//    again with nothing but rtcIntersect1 / rtcOccluded1 in a TBB loop on the
//    same threads: the ceiling a renderer on Embree's single-ray API can reach.
// 3. Raw Embree packets, for reference: the same rays, shadow and other rays
//    apart, eight consecutive ones of a kind per rtcOccluded8 / rtcIntersect8.
//    About what traversal would cost a renderer that traced its paths eight
//    abreast, were its shading free (these consecutive rays stand in for
//    neighbouring paths' rays of one depth; their coherence may differ).
// Best of three runs each. Prints a markdown table row; the target is
// Lantern >= 50% of raw Embree.
#include <embree3/rtcore.h>
#include <lantern/lantern.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_main.h"
#include "io/gltf_loader.h"
#include "render/renderer.h"
#include "scene/scene.h"

using namespace lantern;
using Clock = std::chrono::steady_clock;

namespace {

int measure(const std::string& path, int width, int height, int spp, int threads) {
  // --- 1. Lantern through the C API ------------------------------------------
  lantern_api::Device device;
  lantern_api::Scene scene(device);
  scene.load_gltf(path);
  scene.commit();
  // Best of three for both sides: this machine's speed drifts between runs.
  uint64_t lantern_rays = 0;
  double lantern_mrays = 0;
  for (int run = 0; run < 3; ++run) {
    lantern_api::Renderer renderer(device);
    renderer.set("integrator", "path").set("width", width).set("height", height).set("spp", spp).set("threads", threads).commit();
    renderer.render(scene);
    lantern_rays = uint64_t(renderer.stat_int("rays"));
    const double probe_rays = 4.0 * width * height;  // camera.edge_paths is 8 by default: the probe runs
    lantern_mrays = std::max(lantern_mrays, (double(lantern_rays) - probe_rays) / renderer.stat_float("render_seconds") * 1e-6);
  }

  // --- 2. raw Embree on the same geometry -------------------------------------
  const lantern_bench::EmbreeDevice raw_device = lantern_bench::new_embree_device();
  RTCDevice rtc = raw_device.get();
  SceneDesc desc;
  load_gltf(path, GltfLoadOptions{}, Warnings{}, desc);
  Scene core(rtc, desc, Warnings{});
  // Record the rays of a Lantern render of the same image (one thread, so the
  // log needs no lock; the ray sequence is what any thread count traces).
  std::vector<RecordedRay> rays;
  rays.reserve(std::min<uint64_t>(lantern_rays, 20000000));
  {
    RenderSettings rs;
    rs.width = width;
    rs.height = height;
    rs.spp = std::max(1, int(std::min<uint64_t>(spp, 20000000ull * spp / std::max<uint64_t>(lantern_rays, 1))));
    rs.threads = 1;
    RenderJob job(std::shared_ptr<const Scene>(&core, [](const Scene*) {}), rs);
    core.record_rays(&rays);
    job.run();
    core.record_rays(nullptr);
  }
  // Trace them again with nothing but Embree.
  const std::unique_ptr<RTCSceneTy, void (*)(RTCScene)> raw_scene(rtcNewScene(rtc), rtcReleaseScene);
  RTCScene rs = raw_scene.get();
  RTCGeometry g = rtcNewGeometry(rtc, RTC_GEOMETRY_TYPE_TRIANGLE);
  std::vector<Vec3> P = core.positions();
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, P.data(), 0, sizeof(Vec3), P.size() - 1);
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, core.triangles().data(), 0, 12,
                             core.triangles().size() / 3);
  rtcCommitGeometry(g);
  rtcAttachGeometry(rs, g);
  rtcReleaseGeometry(g);
  rtcSetSceneBuildQuality(rs, RTC_BUILD_QUALITY_HIGH);
  rtcCommitScene(rs);
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  std::atomic<uint64_t> hits{0};
  double raw_seconds = 1e30;
  for (int run = 0; run < 3; ++run) {
  auto t0 = Clock::now();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    uint64_t local = 0;
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const RecordedRay& s = rays[i];
      if (s.shadow) {
        RTCRay q{s.o.x, s.o.y, s.o.z, 0, s.d.x, s.d.y, s.d.z, 0, s.tmax, 0xffffffffu, 0, 0};
        rtcOccluded1(rs, &ctx, &q);
        local += q.tfar < 0;
      } else {
        RTCRayHit q;
        q.ray = RTCRay{s.o.x, s.o.y, s.o.z, 0, s.d.x, s.d.y, s.d.z, 0, s.tmax, 0xffffffffu, 0, 0};
        q.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(rs, &ctx, &q);
        local += q.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
    }
    hits += local;
  });
  raw_seconds = std::min(raw_seconds, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  double raw_mrays = rays.size() / raw_seconds * 1e-6;

  // --- 3. raw Embree, eight rays a packet -------------------------------------
  std::vector<RecordedRay> by_kind[2];  // [0] closest hit, [1] shadow; each in recorded order
  for (const RecordedRay& s : rays) by_kind[s.shadow].push_back(s);
  double packet_seconds = 1e30;
  for (int run = 0; run < 3; ++run) {
    auto t0 = Clock::now();
    for (int kind = 0; kind < 2; ++kind) {
      const std::vector<RecordedRay>& list = by_kind[kind];
      tbb::parallel_for(tbb::blocked_range<size_t>(0, (list.size() + 7) / 8, 512), [&](const tbb::blocked_range<size_t>& r) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        uint64_t local = 0;
        for (size_t p = r.begin(); p != r.end(); ++p) {
          alignas(32) int valid[8];
          alignas(32) RTCRayHit8 q;
          for (int k = 0; k < 8; ++k) {
            const size_t i = std::min(8 * p + k, list.size() - 1);
            const RecordedRay& s = list[i];
            valid[k] = 8 * p + k < list.size() ? -1 : 0;
            q.ray.org_x[k] = s.o.x, q.ray.org_y[k] = s.o.y, q.ray.org_z[k] = s.o.z;
            q.ray.dir_x[k] = s.d.x, q.ray.dir_y[k] = s.d.y, q.ray.dir_z[k] = s.d.z;
            q.ray.tnear[k] = 0, q.ray.tfar[k] = s.tmax, q.ray.time[k] = 0;
            q.ray.mask[k] = 0xffffffffu, q.ray.id[k] = 0, q.ray.flags[k] = 0;
            q.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
          }
          if (kind == 1) {
            rtcOccluded8(valid, rs, &ctx, &q.ray);
            for (int k = 0; k < 8; ++k) local += valid[k] && q.ray.tfar[k] < 0;
          } else {
            rtcIntersect8(valid, rs, &ctx, &q);
            for (int k = 0; k < 8; ++k) local += valid[k] && q.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
          }
        }
        hits += local;
      });
    }
    packet_seconds = std::min(packet_seconds, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  double packet_mrays = rays.size() / packet_seconds * 1e-6;
  // Something must have been hit, or the comparison means nothing.
  if (hits.load() == 0) throw std::runtime_error("no ray hit anything in " + path + ": nothing to compare");
  const size_t shadow = by_kind[1].size();
  std::printf("| %s | %dx%d %d spp | %.2f | %.2f | %.0f%% | %.0f%% shadow rays (Lantern's own rays) | %.2f (%.0f%%) |\n",
              path.substr(path.find_last_of('/') + 1).c_str(), width, height, spp, lantern_mrays, raw_mrays,
              100 * lantern_mrays / raw_mrays, 100.0 * shadow / rays.size(), packet_mrays, 100 * lantern_mrays / packet_mrays);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Lantern's path-traced rays per second against raw Embree on the same scene and rays", "ray_throughput"};
  std::string path;
  int width = 256, height = 192, spp = 64, threads = 0;
  app.add_option("scene", path, "glTF scene")->required();
  app.add_option("--width", width, "image width")->check(CLI::Range(1, 16384));
  app.add_option("--height", height, "image height")->check(CLI::Range(1, 16384));
  app.add_option("--spp", spp, "samples per pixel")->check(CLI::Range(1, 1 << 20));
  app.add_option("--threads", threads, "threads, both sides (0 = all cores)")->check(CLI::NonNegativeNumber);
  return lantern_bench::run(app, argc, argv, [&] { return measure(path, width, height, spp, threads); });
}
