#include "photon/disc_coverage.h"

#include <array>
#include <cmath>
#include <cstring>

#include "photon/visibility.h"
#include "sample/sampler.h"
#include "scene/scene.h"

namespace lantern {

namespace {

constexpr int kProbes = 32;
// Surfaces a probe may pass before it finds x's (probe_covered).
constexpr int kMaxHitsPerProbe = 4;

struct Probe {
  float radius, angle, weight;  // on the unit disc; the cone filter's weight 1 - d/r there
};

// A sunflower (Vogel) spiral: kProbes points spread evenly by area over the
// unit disc, each carrying the cone filter's weight, so that the covered
// share weighs the disc as the estimate weighs its photons.
std::array<Probe, kProbes> make_probes() {
  std::array<Probe, kProbes> p{};
  const float golden = 2.39996323f;  // pi (3 - sqrt 5)
  for (int i = 0; i < kProbes; ++i) {
    float d = std::sqrt((i + 0.5f) / kProbes);
    p[i] = Probe{d, golden * i, 1 - d};
  }
  return p;
}

const std::array<Probe, kProbes> kPattern = make_probes();
const float kTotalWeight = [] {
  float w = 0;
  for (const Probe& p : kPattern) w += p.weight;
  return w;
}();

// The pattern turned by an angle drawn from x's position: at a fixed angle
// the probes share of a right-angled corner's quadrant depends on how the
// walls happen to lie, the same error at every corner of a room; turned at
// random it averages out over the many estimates a pixel gathers.
float pattern_angle(Vec3 x) {
  uint32_t b[3];
  std::memcpy(b, &x, sizeof b);
  uint32_t h = hash_combine(hash_combine(hash_u32(b[0]), b[1]), b[2]);
  return float(h) * (6.28318531f / 4294967296.0f);
}

// Whether a probe straight down through the slab at q finds x's surface,
// a surface that faces n within kCoverSameSurface and is visible from x.
// From a point in the open that is the first surface the probe meets:
// what lies under anything else within the slab is a pocket, whose photons
// do not count there either (radiance_estimate.cpp). From a point inside a
// pocket the probe passes lamps and surfaces at other angles (the ceiling
// above a lamp hung 1 cm below it holds photons), but not a surface like
// x's that x cannot see: under a box standing 1 mm above a block, the block
// top it hides holds next to no photons.
bool probe_covered(const Scene& scene, Vec3 x, Vec3 n, Vec3 q, float h, bool x_in_pocket) {
  Ray down{q + n * h, -n, 2 * h};
  for (int i = 0; i < (x_in_pocket ? kMaxHitsPerProbe : 1); ++i) {
    SurfaceHit hit;
    if (!scene.intersect(down, hit)) return false;
    const Vec3 side = facing(hit.ng, n);  // the side a photon from above lands on
    const bool lamp = hit.light >= 0;  // an emissive mesh, or a rect or disk light
    if (!lamp && dot(side, n) >= kCoverSameSurface) return photon_visible(scene, x, n, hit.p, side, side);
    const Vec3 o = Scene::offset_origin(hit.p, hit.ng, -n);
    down.tmax -= dot(o - down.o, -n);
    if (!(down.tmax > 0)) return false;
    down.o = o;
  }
  return false;
}

}  // namespace

float disc_coverage(const Scene& scene, Vec3 x, Vec3 n, float r, float slab, bool x_in_pocket) {
  const Frame f(n);
  const float turn = pattern_angle(x);
  float covered = 0;
  for (const Probe& p : kPattern) {
    const float a = p.angle + turn;
    const Vec3 q = x + (f.s * std::cos(a) + f.t * std::sin(a)) * (p.radius * r);
    if (probe_covered(scene, x, n, q, slab, x_in_pocket)) covered += p.weight;
  }
  return covered / kTotalWeight;
}

}  // namespace lantern
