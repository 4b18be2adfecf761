// Photon tracing (Keller-Wald 2.1-2.4): the classic random walk from the
// lights, with what is stored decided by importance and by path type.
#pragma once
#include <atomic>
#include <cstdint>

#include "photon/kdtree.h"
#include "photon/photon_params.h"
#include "photon/photon.h"
#include "photon/surface_site.h"
#include "sample/distribution.h"

namespace lantern {

class Scene;
class ImportanceMap;

struct PhotonSettings {
  uint64_t count = 0;        // N trajectories
  float q = PhotonParams{}.q;  // the first q N trajectories also fill the global map
  float eps = PhotonParams{}.eps;  // smallest deposition probability
  bool eps_discard = PhotonParams{}.eps_discard;  // drop photons with p < eps (biased) instead of clamping p
  uint32_t seed = 0;
  // Which set of maps this is, for a render that retraces them
  // (photon.retrace_spp): set k's trajectories continue the sequence at k N
  // (its pilot's at k times the pilot), so the sets are independent and
  // together sample like one set of (k+1) N.
  uint32_t set = 0;
  int max_depth = 32;
  float glossy_threshold = PhotonParams{}.glossy_threshold;  // where photons are stored
  // photon.guide_emission: with an importance map, choose lights by the
  // importance a pilot of their photons met rather than by power alone.
  bool guide_emission = PhotonParams{}.guide_emission;
  // A caustic map alone (photon.retrace_maps = caustic): no trajectory fills
  // the global map, and `emission`, if given, replaces the pilot.
  bool caustic_only = false;
};

struct PhotonMaps {
  KdTree<Photon> global, caustic;
  uint64_t traced = 0, rejected = 0, discarded = 0;  // rejected: xi >= p; discarded: p < eps in discard mode
  uint64_t rays = 0;  // traced for these maps, pilot included: what a set costs, whatever the machine
  // Every 2nd global photon (none with an importance map, whose importons
  // are the cache's sites): position, normal.
  std::vector<SurfaceSite> cache_sites;
  double trace_seconds = 0, build_seconds = 0;
  Distribution1D emission;  // how trajectories chose their light (for a later caustic-only set)
};

// Pilot trajectories trace_photons traces before the N proper to choose
// lights by importance (0 without importance, with guide_emission off, or
// with a single light: there is nothing to choose).
uint64_t pilot_trajectories(const PhotonSettings& s, bool has_importance, size_t lights);

// `importance` may be null: the standard photon map (p = 1 everywhere).
// `done` counts finished trajectories, pilot ones included, for progress.
// `emission` (optional): the light choice to use instead of a new pilot's.
PhotonMaps trace_photons(const Scene& scene, const ImportanceMap* importance, const PhotonSettings& s,
                         const std::atomic<bool>& cancel, std::atomic<uint64_t>& done,
                         const Distribution1D* emission = nullptr);

// Keller-Wald 3's light-id photons: each trajectory's first surface hit
// (any non-delta one that reflects), with its light's id, no importance, no
// caustic map, no tree (the light-id map builds its own); each hit is also
// a candidate site for the light-id sets. Lights are chosen by `lights`.
struct PrimaryPhotons {
  std::vector<Photon> photons;
  std::vector<SurfaceSite> sites;
  uint64_t rays = 0;
};
PrimaryPhotons trace_primary_photons(const Scene& scene, const Distribution1D& lights, uint64_t count, uint32_t seed,
                                     const std::atomic<bool>& cancel, std::atomic<uint64_t>& done);

}  // namespace lantern
