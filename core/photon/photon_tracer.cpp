#include "photon/photon_tracer.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <chrono>

#include "light/emission.h"
#include "photon/chunked.h"
#include "photon/importance.h"
#include "sample/sampler.h"
#include "sample/warp.h"
#include "scene/scene.h"
#include "shading/bsdf.h"
#include "shading/shading_point.h"

namespace lantern {

namespace {

constexpr uint32_t kPhotonStream = 0xfffffff8u;
constexpr uint32_t kPilotStream = 0xfffffff7u;

// Guided emission: the share of trajectories still chosen by power alone, so
// a light the pilot saw no importance from keeps a fair chance (and every
// light a non-zero one: the estimate stays unbiased).
constexpr double kPowerShare = 0.25;
// Pilot trajectories per guided trajectory, and the fewest worth a pilot.
constexpr uint64_t kPilotDivisor = 16, kMinPilot = 4096;

struct ChunkOutput {
  std::vector<Photon> global, caustic;
  std::vector<SurfaceSite> sites;
  uint64_t rejected = 0, discarded = 0, rays = 0;
};

// A photon leaves a light chosen by `lights`: the light, its first ray and
// power (before 1/(N pmf)).
bool emit(const Scene& scene, const Distribution1D& lights, Sampler& sampler, uint32_t& li, Ray& ray, Vec3& power) {
  float u = sampler.next_1d();
  li = lights.sample(u);
  EmissionSample e;
  Vec2 u_pos = sampler.next_2d(), u_dir = sampler.next_2d();
  if (!sample_emission(scene, scene.lights()[li], u_pos, u_dir, e)) return false;
  ray = Ray{e.origin + e.dir * (1e-5f * (1 + max_component(vmax(e.origin, -e.origin)))), e.dir, 1e30f};
  power = e.power;
  return true;
}

// One photon trajectory (Keller-Wald 2.1-2.3): scattered by the BSDF with
// Russian roulette at surfaces that hold photons, passed on by specular ones
// (and glossy ones below photon.glossy_threshold). `at_surface(hit, sp, wo,
// depth, caustic, phi)` sees each surface that holds photons before the photon
// scatters there; `caustic` is the last-event classification (L S+ D and
// L D S+ D are caustic).
// `rays` counts the rays it traces.
template <class AtSurface>
void walk(const Scene& scene, const PhotonSettings& s, Sampler& sampler, Ray ray, Vec3 phi, uint64_t& rays,
          AtSurface&& at_surface) {
  bool after_specular = false;
  for (int depth = 0; depth < s.max_depth; ++depth) {
    SurfaceHit hit;
    ++rays;
    if (!scene.intersect(ray, hit) || hit.is_area_light) return;
    ShadingPoint sp = shading_point(scene, hit);
    Vec3 wo = -ray.d;
    if (!holds_photons(sp, s.glossy_threshold)) {
      if (!follow_specular(hit, sp, sampler, phi, ray)) return;
      after_specular = true;
      continue;
    }
    at_surface(hit, sp, wo, depth, after_specular, phi);
    // Russian roulette by the sample's weight (the albedo, for Lambert)
    // keeps the photon's power constant.
    Vec2 u_dir = sampler.next_2d();
    float u_rr = sampler.next_1d();
    float u_lobe = sp.material->kind == MaterialKind::Diffuse ? 0 : sampler.next_1d();
    BsdfSample bs;
    if (!bsdf_sample(sp, wo, u_dir, u_lobe, bs)) return;
    float survive = std::min(1.0f, max_component(bs.weight));
    if (u_rr >= survive) return;
    phi *= bs.weight / survive;
    ray = Ray{Scene::offset_origin(hit.p, hit.ng, bs.wi), bs.wi, 1e30f};
    after_specular = false;
  }
}

// Beyond the paper: which lights to emit from. Importance-driven deposition
// (Keller-Wald 2.1) stores only the photons the camera needs, but a light
// whose photons all land out of view still gets its share of the tracing:
// in rooms-10x10, 99% of trajectories start in rooms the camera never sees.
// A pilot of power-chosen trajectories sums, per light, the deposition
// probabilities its photons meet; the trajectories proper then choose lights
// by that (mixed with kPowerShare by power). Photons carry Phi / (N pmf) of
// the guided choice, so estimates stay unbiased. Integer tallies keep the
// choice the same at any thread count.
Distribution1D guided_emission(const Scene& scene, const ImportanceMap& importance, const PhotonSettings& s,
                               const std::atomic<bool>& cancel, std::atomic<uint64_t>& done, std::atomic<uint64_t>& rays) {
  const Distribution1D& power = scene.light_power();
  const uint64_t pilot = pilot_trajectories(s, true, scene.lights().size());
  std::vector<std::atomic<uint64_t>> tally(scene.lights().size());
  struct Part {};
  std::vector<Part> parts;
  for_each_chunk(pilot, 4096, cancel, parts, [&](uint64_t begin, uint64_t end, Part&) {
    uint64_t chunk_rays = 0;
    for (uint64_t t = begin; t < end; ++t) {
      if (cancel.load(std::memory_order_relaxed)) return;
      const uint64_t i = s.set * pilot + t;
      Sampler sampler(s.seed, kPilotStream, uint32_t(i >> 32), uint32_t(i));
      uint32_t li;
      Ray ray;
      Vec3 phi;
      if (!emit(scene, power, sampler, li, ray, phi)) continue;
      uint64_t found = 0;  // in units of 2^-16
      walk(scene, s, sampler, ray, phi, chunk_rays, [&](const SurfaceHit& hit, const ShadingPoint& sp, Vec3 wo, int, bool, Vec3) {
        if (max_component(sp.base_color) > 0)
          found += uint64_t(65536.0f * importance.probability(hit.p, facing(hit.ng, wo)));
      });
      if (found) tally[li].fetch_add(found, std::memory_order_relaxed);
    }
    rays.fetch_add(chunk_rays, std::memory_order_relaxed);
    done.fetch_add(end - begin, std::memory_order_relaxed);
  });
  double total = 0;
  for (const std::atomic<uint64_t>& t : tally) total += double(t.load());
  if (total <= 0 || cancel.load()) return power;  // the pilot found no importance: power it is
  std::vector<double> weight(tally.size());
  for (size_t i = 0; i < tally.size(); ++i)
    weight[i] = (1 - kPowerShare) * double(tally[i].load()) / total + kPowerShare * power.pmf(uint32_t(i));
  return Distribution1D(weight);
}

}  // namespace

uint64_t pilot_trajectories(const PhotonSettings& s, bool has_importance, size_t lights) {
  if (!has_importance || lights < 2 || s.caustic_only || !s.guide_emission || s.count == 0) return 0;
  return std::max(kMinPilot, s.count / kPilotDivisor);
}

PhotonMaps trace_photons(const Scene& scene, const ImportanceMap* importance, const PhotonSettings& s,
                         const std::atomic<bool>& cancel, std::atomic<uint64_t>& done, const Distribution1D* emission) {
  PhotonMaps maps;
  auto t0 = std::chrono::steady_clock::now();
  if (scene.light_power().empty() || s.count == 0) return maps;
  std::atomic<uint64_t> pilot_rays{0};
  maps.emission = emission ? *emission
                  : pilot_trajectories(s, importance != nullptr, scene.lights().size()) > 0
                      ? guided_emission(scene, *importance, s, cancel, done, pilot_rays)
                      : scene.light_power();
  maps.rays = pilot_rays.load();
  const Distribution1D& lights = maps.emission;
  // Keller-Wald 2.4: the first qN trajectories fill both maps.
  const uint64_t both_maps = s.caustic_only ? 0 : uint64_t(double(s.q) * double(s.count) + 0.5);
  const float inv_n = 1.0f / float(s.count);
  const float inv_q = 1.0f / s.q;
  const uint64_t chunk = 4096;
  std::vector<ChunkOutput> parts;
  for_each_chunk(s.count, chunk, cancel, parts, [&](uint64_t begin, uint64_t end, ChunkOutput& out) {
    out.global.reserve(both_maps > begin ? chunk * 2 : 0);
    for (uint64_t t = begin; t < end; ++t) {
      const uint64_t i = s.set * s.count + t;
      Sampler sampler(s.seed, kPhotonStream, uint32_t(i >> 32), uint32_t(i));
      uint32_t li;
      Ray ray;
      Vec3 phi;
      if (!emit(scene, lights, sampler, li, ray, phi)) continue;
      phi *= inv_n / lights.pmf(li);
      const bool fills_global = t < both_maps;
      walk(scene, s, sampler, ray, phi, out.rays, [&](const SurfaceHit& hit, const ShadingPoint& sp, Vec3 wo, int depth, bool caustic, Vec3 phi) {
        // A black surface reflects nothing: a photon there would only cost memory.
        if (!(caustic || fills_global) || max_component(sp.base_color) <= 0) return;
        const Vec3 side = facing(hit.ng, wo);  // the photon belongs to this side of the surface
        float p = 1;
        if (importance) {
          p = importance->probability(hit.p, side);
          if (p < s.eps) {
            if (s.eps_discard) {
              ++out.discarded;
              p = 0;
            } else {
              p = s.eps;  // unbiased: stored photons carry 1/p
            }
          }
        }
        float xi = sampler.next_1d();
        if (p > 0 && xi < p) {
          Vec3 stored = phi * ((caustic ? 1.0f : inv_q) / p);
          uint16_t flags = uint16_t((caustic ? kPhotonCaustic : 0) | (depth == 0 ? kPhotonPrimary : 0));
          (caustic ? out.caustic : out.global).push_back(Photon::make(hit.p, stored, wo, side, flags, li));
          // With importance, the radiance cache sits at the importons instead (radiance_cache.h).
          if (!caustic && !importance && out.global.size() % 2 == 1) out.sites.push_back({hit.p, side});
        } else if (p > 0) {
          ++out.rejected;
        }
      });
    }
    done.fetch_add(end - begin, std::memory_order_relaxed);
  });
  // Cancelled: merging and building the maps of what was traced would
  // hold ltnCancel up for tens of milliseconds, for maps nobody reads.
  if (cancel.load()) return maps;
  for (const ChunkOutput& p : parts) {
    maps.rejected += p.rejected;
    maps.discarded += p.discarded;
    maps.rays += p.rays;
  }
  std::vector<Photon> global, caustic;
  if (!concat_parts(parts, &ChunkOutput::global, global, cancel) || !concat_parts(parts, &ChunkOutput::caustic, caustic, cancel) ||
      !concat_parts(parts, &ChunkOutput::sites, maps.cache_sites, cancel))
    return maps;
  maps.traced = s.count;
  auto t1 = std::chrono::steady_clock::now();
  maps.trace_seconds = std::chrono::duration<double>(t1 - t0).count();
  tbb::parallel_invoke([&] { maps.global = KdTree<Photon>(std::move(global), &cancel); },
                       [&] { maps.caustic = KdTree<Photon>(std::move(caustic), &cancel); });
  maps.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  return maps;
}

PrimaryPhotons trace_primary_photons(const Scene& scene, const Distribution1D& lights, uint64_t count, uint32_t seed,
                                     const std::atomic<bool>& cancel, std::atomic<uint64_t>& done) {
  PrimaryPhotons out;
  if (lights.empty() || count == 0) return out;
  const float inv_n = 1.0f / float(count);
  struct Part {
    std::vector<Photon> photons;
    std::vector<SurfaceSite> sites;
    uint64_t rays = 0;
  };
  std::vector<Part> parts;
  for_each_chunk(count, 4096, cancel, parts, [&](uint64_t begin, uint64_t end, Part& part) {
    part.photons.reserve(end - begin);
    for (uint64_t i = begin; i < end; ++i) {
      // The photon maps' stream: with its own seed, a light-id photon's
      // numbers are the maps' photons' of another seed.
      Sampler sampler(seed, kPhotonStream, uint32_t(i >> 32), uint32_t(i));
      uint32_t li;
      Ray ray;
      Vec3 phi;
      if (!emit(scene, lights, sampler, li, ray, phi)) continue;
      phi *= inv_n / lights.pmf(li);
      SurfaceHit hit;
      ++part.rays;
      if (!scene.intersect(ray, hit) || hit.is_area_light) continue;
      ShadingPoint sp = shading_point(scene, hit);
      if (!sp.material->is_delta() && max_component(sp.base_color) > 0) {
        const Vec3 side = facing(hit.ng, -ray.d);
        part.photons.push_back(Photon::make(hit.p, phi, -ray.d, side, kPhotonPrimary, li));
        part.sites.push_back({hit.p, side});  // a candidate site for the light-id sets
      }
    }
    done.fetch_add(end - begin, std::memory_order_relaxed);
  });
  if (cancel.load()) return out;
  for (const Part& p : parts) out.rays += p.rays;
  if (!concat_parts(parts, &Part::photons, out.photons, cancel)) return out;
  concat_parts(parts, &Part::sites, out.sites, cancel);
  return out;
}

}  // namespace lantern
