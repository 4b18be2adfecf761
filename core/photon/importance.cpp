#include "photon/importance.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "shading/shading_point.h"
#include "shading/bsdf.h"
#include "photon/chunked.h"
#include "photon/radiance_estimate.h"
#include "sample/sampler.h"
#include "sample/warp.h"
#include "scene/scene.h"

namespace lantern {

bool first_diffuse_hit(const Scene& scene, Vec3 o, Vec3 d, Sampler& sampler, SurfaceHit& hit, Vec3& weight, int max_depth,
                       float glossy_threshold) {
  Ray ray{o, d, 1e30f};
  for (int depth = 0; depth < max_depth; ++depth) {
    if (!scene.intersect(ray, hit) || hit.is_area_light) return false;
    ShadingPoint sp = shading_point(scene, hit);
    if (holds_photons(sp, glossy_threshold)) return true;
    if (!follow_specular(hit, sp, sampler, weight, ray)) return false;
  }
  return false;
}

namespace {

// Sampler streams: importons and test rays use their own "pixels" so they
// never share numbers with camera samples or photons.
constexpr uint32_t kImportonStream = 0xfffffff0u, kTestStream = 0xfffffff1u;

}  // namespace

ImportanceMap::ImportanceMap(const Scene& scene, const Camera& camera, int width, int height, const ImportanceSettings& s,
                             const std::atomic<bool>& cancel)
    : scene_(&scene), settings_(s) {
  // Importon paths in fixed chunks merged in order: deterministic at any thread count.
  struct Part {
    std::vector<Importon> importons;
  };
  std::vector<Part> parts;
  const float w0 = 1.0f / float(s.count);  // each path carries 1/M of the image's importance
  const bool traced = for_each_chunk(s.count, 4096, cancel, parts, [&](uint64_t begin, uint64_t end, Part& part) {
    std::vector<Importon>& out = part.importons;
    out.reserve(2 * (end - begin));
    for (uint64_t i = begin; i < end; ++i) {
      Sampler sampler(s.seed, kImportonStream, uint32_t(i >> 32), uint32_t(i));
      Vec2 px = sampler.next_2d();
      Ray ray;
      camera.generate(px.x * width, px.y * height, ray.o, ray.d);
      Vec3 w(w0);
      for (int depth = 0; depth < s.max_depth; ++depth) {
        SurfaceHit hit;
        if (!first_diffuse_hit(scene, ray.o, ray.d, sampler, hit, w, s.max_depth, s.glossy_threshold)) break;
        Vec3 n = facing(hit.ng, -ray.d);
        float weight = max_component(w);
        out.push_back(Importon{{hit.p.x, hit.p.y, hit.p.z}, {n.x, n.y, n.z}, weight});
        // Continue diffusely with Russian roulette by albedo: importance
        // reaches the surfaces that light what the camera sees.
        ShadingPoint sp = shading_point(scene, hit);
        float q = std::min(0.95f, max_component(sp.base_color));
        Vec2 u = sampler.next_2d();
        Vec2 ur = sampler.next_2d();
        if (ur.x >= q) break;
        w *= sp.base_color / q;
        Vec3 wi = Frame(facing(hit.ns, -ray.d)).to_world(cosine_hemisphere(u));
        ray = Ray{Scene::offset_origin(hit.p, hit.ng, wi), wi, 1e30f};
      }
    }
  });
  std::vector<Importon> all;
  if (!traced || !concat_parts(parts, &Part::importons, all, cancel)) return;  // cancelled: nobody reads the map
  near_ = NearGrid(all, s.max_radius);
  tree_ = KdTree<Importon>(std::move(all), &cancel);
  if (cancel.load()) return;
  // W at every second importon, once: photons near one then read it there,
  // and the radiance cache computes irradiance at the same sites. Importons
  // lie far closer together than W or irradiance change (one per pixel at
  // the first hit, more behind), and each site costs k-nearest searches: W
  // at every importon was a third of door-slit's preprocess, and a cache
  // site at every one (two estimates and a visibility ray per photon) up to
  // half of indirect-caustic's.
  constexpr size_t kImportonsPerSite = 2;
  std::vector<Site> sites((tree_.size() + kImportonsPerSite - 1) / kImportonsPerSite);
  tbb::parallel_for(size_t(0), sites.size(), [&](size_t i) {
    if (cancel.load(std::memory_order_relaxed)) return;
    const Importon& imp = tree_.items()[i * kImportonsPerSite];
    float r2 = 0;
    const Vec3 n(imp.normal[0], imp.normal[1], imp.normal[2]);
    float W = density(imp.position(), n, &r2);
    const bool clear = visible_without_rays(scene, imp.position(), n, std::sqrt(r2) / 2);
    sites[i] = {{imp.pos[0], imp.pos[1], imp.pos[2]}, {n.x, n.y, n.z}, W, r2 / 4, clear};
  });
  if (cancel.load()) return;
  for (const Site& site : sites) max_reach2_ = std::max(max_reach2_, site.reach2);
  sites_ = KdTree<Site>(std::move(sites), &cancel);
  if (cancel.load()) return;

  // f = 1 / min W over the first diffuse hits of a few hundred camera rays.
  float min_w = 1e30f;
  for (uint32_t i = 0; i < 256; ++i) {
    Sampler sampler(s.seed, kTestStream, 0, i);
    Vec2 px = sampler.next_2d();
    Ray ray;
    camera.generate(px.x * width, px.y * height, ray.o, ray.d);
    SurfaceHit hit;
    Vec3 w(1.0f);
    if (!first_diffuse_hit(scene, ray.o, ray.d, sampler, hit, w, s.max_depth, s.glossy_threshold)) continue;
    Vec3 n = facing(hit.ng, -ray.d);
    test_points_.push_back({hit.p, n});
    float W = site_density(hit.p, n);  // what probability() reads, so p = 1 at every test point
    if (W > 0) min_w = std::min(min_w, W);
  }
  scale_ = min_w < 1e30f ? 1.0f / min_w : 1.0f;
}

std::vector<SurfaceSite> ImportanceMap::sites() const {
  std::vector<SurfaceSite> out;
  out.reserve(sites_.size());
  for (const Site& site : sites_.items())
    out.push_back({site.position(), {site.normal[0], site.normal[1], site.normal[2]}});
  return out;
}

bool ImportanceMap::agrees(const float* normal, Vec3 n) const {
  return normal[0] * n.x + normal[1] * n.y + normal[2] * n.z > settings_.cos_agree;
}

float ImportanceMap::site_density(Vec3 x, Vec3 n) const {
  // A site is an importon and serves only within half its radius, which is
  // at most max_radius: with no importon that near, none serves x either.
  if (!near_.maybe_near(x)) return 0;
  int i = sites_.nearest_accepted(x, max_reach2_, [&](uint32_t j, float d2) {
    const Site& site = sites_.items()[j];
    return d2 <= site.reach2 && agrees(site.normal, n);
  });
  if (i < 0) return density(x, n);
  const Site& site = sites_.items()[uint32_t(i)];
  // A site the photon cannot see (it lies on the inside of a box whose
  // outside the camera looks at, 1 mm above the block the box stands on)
  // tells nothing of the photon's importance: the full estimate does.
  if (site.clear || sees(x, n, site.position(), Vec3(site.normal[0], site.normal[1], site.normal[2]))) return site.W;
  return density(x, n);
}

bool ImportanceMap::sees(Vec3 x, Vec3 n, Vec3 p, Vec3 p_n) const {
  return photon_visible(*scene_, x, n, p, p_n, p_n);
}

float ImportanceMap::density(Vec3 x, Vec3 n, float* disc_r2) const {
  constexpr int kMax = 256;
  Neighbour heap[kMax];
  int k = std::min(settings_.neighbours, kMax);
  float r2max = settings_.max_radius * settings_.max_radius;
  if (disc_r2) *disc_r2 = r2max;
  if (!near_.maybe_near(x)) return 0;  // what the search would find: no importon within max_radius
  int found = tree_.nearest(x, k, r2max, heap);
  if (found == 0) return 0;
  float sum = 0;
  // The nearest agreeing importons, for the visibility test below.
  constexpr int kSightTries = 4;
  Neighbour nearest[kSightTries];
  int agreeing = 0;
  for (int i = 0; i < found; ++i) {
    const Importon& imp = tree_.items()[heap[i].index];
    if (!agrees(imp.normal, n)) continue;
    sum += imp.weight;
    if (agreeing < kSightTries) {
      nearest[agreeing++] = heap[i];
      std::push_heap(nearest, nearest + agreeing);
    } else if (heap[i].dist2 < nearest[0].dist2) {
      replace_farthest(nearest, kSightTries, heap[i]);
    }
  }
  if (sum <= 0) return 0;
  // Importance counts only where x sees one of its nearest agreeing
  // importons: importons on the floor beyond a wall, or on the top of a
  // block under a closed box, lie near a photon that no camera path reaches.
  // (Up to kSightTries, nearest first: one hidden by a chair leg does not
  // make x unimportant.)
  std::sort_heap(nearest, nearest + agreeing);  // `nearest` is a max-heap: this sorts it nearest first
  bool seen = false;
  for (int i = 0; i < agreeing && !seen; ++i) {
    const Importon& imp = tree_.items()[nearest[i].index];
    seen = sees(x, n, imp.position(), Vec3(imp.normal[0], imp.normal[1], imp.normal[2]));
  }
  if (!seen) return 0;
  // The area is that of the disc holding the n nearest; with fewer found,
  // the search disc itself.
  float r2 = found == k ? heap[0].dist2 : r2max;
  if (disc_r2) *disc_r2 = r2;
  return sum / (kPi * std::max(r2, 1e-12f));
}

}  // namespace lantern
