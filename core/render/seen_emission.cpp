#include "render/seen_emission.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "light/direct_light.h"
#include "light/emission.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace lantern {

Vec3 seen_emission(const Scene& scene, const Ray& ray, RayCounter& counter) {
  SurfaceHit hit;
  ++counter.rays;
  if (!scene.intersect(ray, hit)) return escaped_radiance(scene, ray.d, nullptr, nullptr, 0);
  if (hit.light < 0) return Vec3(0.0f);
  return surface_light_radiance(scene, scene.lights()[hit.light], hit, ray.d);
}

namespace {
// Two seen luminances differ when apart by more than 1% of the larger (and
// a floor, so that rounding on a dark surface does not count).
bool differ(float a, float b) { return std::abs(a - b) > 0.01f * std::max(a, b) + 1e-4f; }
}  // namespace

std::vector<uint8_t> seen_emission_edges(const Scene& scene, const Camera& camera, int width, int height,
                                         const std::atomic<bool>& cancel, RayCounter& counter) {
  const size_t n = size_t(width) * size_t(height);
  std::vector<float> mean(n);
  std::vector<uint8_t> edge(n, 0);
  std::atomic<uint64_t> rays{0};
  tbb::parallel_for(0, height, [&](int y) {
    if (cancel.load(std::memory_order_relaxed)) return;
    RayCounter c;
    for (int x = 0; x < width; ++x) {
      float lo = 1e30f, hi = -1e30f, sum = 0;
      for (int k = 0; k < 4; ++k) {  // the centres of the pixel's 2x2 strata
        Ray r;
        camera.generate(x + 0.25f + 0.5f * float(k & 1), y + 0.25f + 0.5f * float(k >> 1), r.o, r.d);
        float v = luminance(seen_emission(scene, r, c));
        v = std::isfinite(v) ? v : 0.0f;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        sum += v;
      }
      mean[size_t(y) * width + x] = sum / 4;
      edge[size_t(y) * width + x] = differ(lo, hi);
    }
    rays.fetch_add(c.rays, std::memory_order_relaxed);
  });
  counter.rays += rays.load();
  if (cancel.load()) return {};
  std::vector<uint8_t> out(edge);
  tbb::parallel_for(0, height, [&](int y) {  // rows apart: a 4K frame has 8M pixels
    for (int x = 0; x < width; ++x) {
      const float m = mean[size_t(y) * width + x];
      for (int dy = -1; dy <= 1 && !out[size_t(y) * width + x]; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          if (edge[size_t(ny) * width + nx] || differ(m, mean[size_t(ny) * width + nx])) {
            out[size_t(y) * width + x] = 1;
            break;
          }
        }
    }
  });
  return out;
}

int paths_per_edge_pixel(const std::vector<uint8_t>& edges, int most) {
  size_t count = 0;
  for (uint8_t e : edges) count += e;
  if (count == 0 || most <= 1) return 1;
  const double afford = 1 + kEdgeShare * double(edges.size()) / double(count);
  return int(std::max(2.0, std::min(double(most), std::floor(afford))));
}

}  // namespace lantern
