#include "photon/photon_tracer.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <chrono>

#include "integrator/integrator.h"
#include "material/bsdf.h"
#include "photon/importance.h"
#include "sample/sampler.h"
#include "sample/warp.h"
#include "scene/scene.h"

namespace lantern {

namespace {

constexpr uint32_t kPhotonStream = 0xfffffff8u;

struct ChunkOutput {
  std::vector<Photon> global, caustic;
  std::vector<std::pair<Vec3, Vec3>> sites;
  uint64_t rejected = 0, discarded = 0;
};

}  // namespace

PhotonMaps trace_photons(const Scene& scene, const ImportanceMap* importance, const PhotonSettings& s,
                         const std::atomic<bool>& cancel, std::atomic<uint64_t>& done) {
  PhotonMaps maps;
  auto t0 = std::chrono::steady_clock::now();
  const Distribution1D& power = scene.light_power();
  if (power.empty() || s.count == 0) return maps;
  const uint64_t both_maps = uint64_t(double(s.q) * double(s.count) + 0.5);  // Keller-Wald 2.4: first qN fill both maps
  const float inv_n = 1.0f / float(s.count);
  const float inv_q = 1.0f / s.q;
  const uint64_t chunk = 4096;
  const uint64_t chunks = (s.count + chunk - 1) / chunk;
  std::vector<ChunkOutput> parts(chunks);

  tbb::parallel_for(uint64_t(0), chunks, [&](uint64_t c) {
    if (cancel.load(std::memory_order_relaxed)) return;
    ChunkOutput& out = parts[c];
    out.global.reserve(s.primary_only ? chunk : both_maps > c * chunk ? chunk * 2 : 0);
    const uint64_t end = std::min(s.count, (c + 1) * chunk);
    for (uint64_t t = c * chunk; t < end; ++t) {
      Sampler sampler(s.seed, kPhotonStream, uint32_t(t >> 32), uint32_t(t));
      // Power-proportional light choice, then a position and direction on it.
      float u = sampler.next_1d();
      uint32_t li = power.sample(u);
      EmissionSample e;
      Vec2 u_pos = sampler.next_2d(), u_dir = sampler.next_2d();
      if (!sample_emission(scene, scene.lights()[li], u_pos, u_dir, e)) continue;
      Vec3 phi = e.power * (inv_n / power.pmf(li));
      const bool fills_global = t < both_maps;
      Ray ray{e.origin + e.dir * (1e-5f * (1 + max_component(vmax(e.origin, -e.origin)))), e.dir, 1e30f};
      bool after_specular = false;
      for (int depth = 0; depth < s.max_depth; ++depth) {
        SurfaceHit hit;
        if (!scene.intersect(ray, hit) || hit.is_area_light) break;
        ShadingPoint sp = shading_point(scene, hit);
        Vec3 wo = -ray.d;
        if (s.primary_only) {
          if (!sp.material->is_delta() && max_component(sp.base_color) > 0) {
            out.global.push_back(Photon::make(hit.p, phi, wo, kPhotonPrimary, li));
            out.sites.push_back({hit.p, facing(hit.ng, wo)});  // a candidate site for the light-id sets
          }
          break;
        }
        if (holds_photons(sp, s.glossy_threshold)) {
          // Keller-Wald 2.3: classify by the last scattering event. L S+ D and
          // L D S+ D (indirect caustics) are caustic photons; the rest global.
          const bool caustic = after_specular;
          // A black surface reflects nothing: a photon there would only cost memory.
          if ((caustic || fills_global) && max_component(sp.base_color) > 0) {
            float p = 1;
            if (importance) {
              p = importance->probability(hit.p, facing(hit.ng, wo));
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
              (caustic ? out.caustic : out.global).push_back(Photon::make(hit.p, stored, wo, flags, li));
              if (!caustic && out.global.size() % 2 == 1) out.sites.push_back({hit.p, facing(hit.ng, wo)});
            } else if (p > 0) {
              ++out.rejected;
            }
          }
          // Scatter by the BSDF; Russian roulette by the sample's weight (the
          // albedo, for Lambert) keeps the photon's power constant.
          Vec2 u_dir2 = sampler.next_2d();
          float u_rr = sampler.next_1d();
          float u_lobe = sp.material->kind == MaterialKind::Diffuse ? 0 : sampler.next_1d();
          BsdfSample bs;
          if (!bsdf_sample(sp, wo, u_dir2, u_lobe, bs)) break;
          float survive = std::min(1.0f, max_component(bs.weight));
          if (u_rr >= survive) break;
          phi *= bs.weight / survive;
          ray = Ray{Scene::offset_origin(hit.p, hit.ng, bs.wi), bs.wi, 1e30f};
          after_specular = false;
        } else {
          // Specular, or glossy below photon.glossy_threshold: passed on, and
          // what it lights next is a caustic (L S+ D with S glossy too).
          if (!follow_specular(hit, sp, sampler, phi, ray)) break;
          after_specular = true;
        }
      }
    }
    done.fetch_add(end - c * chunk, std::memory_order_relaxed);
  });
  // Cancelled: merging and building the maps of what was traced would
  // hold ltnCancel up for tens of milliseconds, for maps nobody reads.
  if (cancel.load()) return maps;

  std::vector<Photon> global, caustic;
  size_t ng = 0, nc = 0;
  for (const ChunkOutput& p : parts) {
    ng += p.global.size();
    nc += p.caustic.size();
    maps.rejected += p.rejected;
    maps.discarded += p.discarded;
  }
  global.reserve(ng);
  caustic.reserve(nc);
  for (ChunkOutput& p : parts) {
    global.insert(global.end(), p.global.begin(), p.global.end());
    caustic.insert(caustic.end(), p.caustic.begin(), p.caustic.end());
    maps.cache_sites.insert(maps.cache_sites.end(), p.sites.begin(), p.sites.end());
    p = ChunkOutput{};
  }
  maps.traced = s.count;
  auto t1 = std::chrono::steady_clock::now();
  maps.trace_seconds = std::chrono::duration<double>(t1 - t0).count();
  if (s.primary_only) {
    maps.primary = std::move(global);
    return maps;
  }
  tbb::parallel_invoke([&] { maps.global = KdTree<Photon>(std::move(global), &cancel); },
                       [&] { maps.caustic = KdTree<Photon>(std::move(caustic), &cancel); });
  maps.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  return maps;
}

}  // namespace lantern
