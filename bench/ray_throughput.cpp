// Lantern's ray throughput against raw Embree on the same scene.
//
//   ray_throughput SCENE.gltf [--width W --height H --spp N --threads T]
//
// 1. Lantern: a full `path` render through the C API; rays / render seconds
//    (all the work: sampling, shading, light sampling, film).
// 2. Raw Embree: the same kinds of rays (camera, diffuse bounces, shadow rays
//    to the lights) are first collected with a minimal path walk, then traced
//    again with nothing but rtcIntersect1 / rtcOccluded1 in a TBB loop: the
//    ceiling a renderer on Embree's single-ray API can reach.
// Prints a markdown table row; the target is Lantern >= 50% of raw Embree.
#include <embree3/rtcore.h>
#include <lantern/lantern.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "io/gltf_loader.h"
#include "sample/warp.h"
#include "scene/scene.h"

using namespace lantern;
using Clock = std::chrono::steady_clock;

struct StoredRay {
  Vec3 o, d;
  float tmax;
  bool shadow;
};

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: ray_throughput SCENE.gltf [--width W] [--height H] [--spp N] [--threads T]\n");
    return 2;
  }
  std::string path = argv[1];
  int width = 256, height = 192, spp = 64, threads = 0;
  for (int i = 2; i + 1 < argc; i += 2) {
    std::string a = argv[i];
    int v = std::atoi(argv[i + 1]);
    if (a == "--width") width = v;
    else if (a == "--height") height = v;
    else if (a == "--spp") spp = v;
    else if (a == "--threads") threads = v;
  }

  // --- 1. Lantern through the C API ------------------------------------------
  lantern_api::Device device;
  lantern_api::Scene scene(device);
  scene.load_gltf(path);
  scene.commit();
  lantern_api::Renderer renderer(device);
  renderer.set("integrator", "path").set("width", width).set("height", height).set("spp", spp).set("threads", threads).commit();
  renderer.render(scene);
  LTNStatistics st = renderer.statistics();
  double lantern_mrays = st.rays / st.render_seconds * 1e-6;

  // --- 2. raw Embree on the same geometry -------------------------------------
  RTCDevice rtc = rtcNewDevice("verbose=0");
  SceneDesc desc;
  load_gltf(path, GltfLoadOptions{}, Warnings{}, desc);
  Scene core(rtc, desc, Warnings{});
  Camera camera(core.camera_desc(), width, height);
  // Collect rays the way a diffuse path tracer makes them (4 bounces, one
  // shadow ray per bounce), with core's intersect for the walk itself.
  std::vector<StoredRay> rays;
  size_t target = size_t(st.rays);
  if (target > 20000000) target = 20000000;
  rays.reserve(target);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> U(0, 1);
  while (rays.size() < target) {
    Ray ray;
    camera.generate(U(rng) * width, U(rng) * height, ray.o, ray.d);
    for (int depth = 0; depth < 5 && rays.size() < target; ++depth) {
      rays.push_back({ray.o, ray.d, 1e30f, false});
      SurfaceHit hit;
      if (!core.intersect(ray, hit) || hit.is_area_light) break;
      if (!core.light_power().empty()) {
        float u = U(rng);
        const Light& l = core.lights()[core.light_power().sample(u)];
        LightSample ls;
        if (sample_light(core, l, hit.p, {U(rng), U(rng)}, ls) && rays.size() < target)
          rays.push_back({Scene::offset_origin(hit.p, hit.ng, ls.wi), ls.wi, ls.dist * (1 - 1e-4f), true});
      }
      Vec3 n = dot(hit.ng, ray.d) < 0 ? hit.ng : -hit.ng;
      Vec3 wi = Frame(n).to_world(cosine_hemisphere({U(rng), U(rng)}));
      ray.o = Scene::offset_origin(hit.p, hit.ng, wi);
      ray.d = wi;
    }
  }
  // Trace them again with nothing but Embree.
  RTCScene rs = rtcNewScene(rtc);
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
  auto t0 = Clock::now();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    uint64_t local = 0;
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const StoredRay& s = rays[i];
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
  double raw_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  double raw_mrays = rays.size() / raw_seconds * 1e-6;
  size_t shadow = 0;
  for (const StoredRay& s : rays) shadow += s.shadow;
  std::printf("| %s | %dx%d %d spp | %.2f | %.2f | %.0f%% | %.0f%% shadow rays in the raw set |\n", path.substr(path.find_last_of('/') + 1).c_str(),
              width, height, spp, lantern_mrays, raw_mrays, 100 * lantern_mrays / raw_mrays, 100.0 * shadow / rays.size());
  rtcReleaseScene(rs);
  return hits.load() == 0;  // something must have been hit, or the comparison means nothing
}
