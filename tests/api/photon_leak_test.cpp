// Photon maps that never leak light through a wall (issue 39). Each scene
// is made as a Blender user makes one: single-sided closed meshes, walls of
// zero thickness, a box standing 1 mm above the block under it. The photon
// integrator must agree with the path tracer, which traces every ray and so
// cannot leak: image means within 1%, and no block of pixels brighter than
// the path tracer's by more than the two renders' noise allows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "test_scenes.h"

using namespace test;

namespace {

constexpr int kWidth = 96, kHeight = 72, kBlock = 8;
constexpr int kSeeds = 4;

// Luminance per block of kBlock x kBlock pixels, mean over kSeeds renders,
// with the sample variance of that mean (from the spread between seeds).
struct BlockImage {
  std::vector<double> mean, var;
  double image_mean = 0, image_mean_var = 0;
};

BlockImage render_blocks(const Device& d, const Scene& s, const char* integrator, int spp) {
  const int bw = kWidth / kBlock, bh = kHeight / kBlock;
  std::vector<std::vector<double>> runs;
  std::vector<double> means;
  for (int seed = 0; seed < kSeeds; ++seed) {
    Renderer r(d);
    r.set("integrator", integrator).set("width", kWidth).set("height", kHeight).set("spp", spp);
    r.set("seed", int64_t(11 + seed)).set("photon.count", 300000).commit();
    r.render(s);
    std::vector<float> fb = r.framebuffer();
    std::vector<double> blocks(size_t(bw * bh), 0.0);
    double sum = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const float* p = &fb[4 * size_t(y * kWidth + x)];
        const double lum = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        blocks[size_t((y / kBlock) * bw + x / kBlock)] += lum / (kBlock * kBlock);
        sum += lum;
      }
    runs.push_back(blocks);
    means.push_back(sum / (kWidth * kHeight));
  }
  BlockImage out;
  out.mean.assign(runs[0].size(), 0.0);
  out.var.assign(runs[0].size(), 0.0);
  for (size_t b = 0; b < out.mean.size(); ++b) {
    for (const auto& run : runs) out.mean[b] += run[b] / kSeeds;
    for (const auto& run : runs) out.var[b] += (run[b] - out.mean[b]) * (run[b] - out.mean[b]) / (kSeeds - 1) / kSeeds;
  }
  for (double m : means) out.image_mean += m / kSeeds;
  for (double m : means) out.image_mean_var += (m - out.image_mean) * (m - out.image_mean) / (kSeeds - 1) / kSeeds;
  return out;
}

// The per-block noise of a renderer, pooled over the blocks: Monte Carlo
// variance grows with brightness, so var(block) = kappa x mean(block), kappa
// fitted over all blocks (with four seeds a block's own spread is itself too
// noisy to bound by).
std::vector<double> pooled_variance(const BlockImage& im) {
  double var = 0, mean = 0;
  for (size_t b = 0; b < im.mean.size(); ++b) {
    var += im.var[b];
    mean += im.mean[b];
  }
  const double kappa = mean > 0 ? var / mean : 0;
  std::vector<double> out(im.mean.size());
  for (size_t b = 0; b < out.size(); ++b) out[b] = kappa * im.mean[b];
  return out;
}

// Photon against path: the means within 1% (beyond the means' own noise,
// 4 sigma), and every block at most 5 sigma of the two renders' noise
// brighter than the path tracer's, plus 3% of the path block for the blur
// a photon map's estimate has at shadow and surface edges. A leak brings
// light from a lamp 100 times brighter than the room's: it exceeds either
// bound by far.
void expect_no_leak(const Device& d, const Scene& s, int path_spp, int photon_spp) {
  const BlockImage path = render_blocks(d, s, "path", path_spp);
  const BlockImage photon = render_blocks(d, s, "photon", photon_spp);
  const double mean_tol = 0.01 * path.image_mean + 4 * std::sqrt(path.image_mean_var + photon.image_mean_var);
  EXPECT_NEAR(photon.image_mean, path.image_mean, mean_tol) << "image means: photon against path";
  const std::vector<double> vpath = pooled_variance(path), vphoton = pooled_variance(photon);
  int worst = -1;
  double worst_excess = 0;
  for (size_t b = 0; b < path.mean.size(); ++b) {
    const double bound = 5 * std::sqrt(vpath[b] + vphoton[b]) + 0.03 * path.mean[b] + 1e-7;
    const double excess = (photon.mean[b] - path.mean[b]) / bound;
    if (excess > worst_excess) {
      worst_excess = excess;
      worst = int(b);
    }
  }
  const int bw = kWidth / kBlock;
  std::printf("image mean: photon %.5f, path %.5f (tolerance %.5f); brightest block against its bound: %.2f\n", photon.image_mean,
              path.image_mean, mean_tol, worst_excess);
  EXPECT_LE(worst_excess, 1.0) << "block (" << (worst % bw) * kBlock << ", " << (worst / bw) * kBlock
                               << ") is brighter than the path tracer's by " << worst_excess << " times the bound: photon "
                               << (worst >= 0 ? photon.mean[size_t(worst)] : 0) << ", path "
                               << (worst >= 0 ? path.mean[size_t(worst)] : 0);
}

void attach(const Device& d, Scene& s, const Geometry& g, int material) { s.attach(mesh(d, g, material)); }

Geometry quad(float x0, float y0, float z0, float x1, float y1, float z1, float x2, float y2, float z2, float x3, float y3,
              float z3) {
  Geometry g;
  const float c[12] = {x0, y0, z0, x1, y1, z1, x2, y2, z2, x3, y3, z3};
  g.quad(c);
  return g;
}

// A closed room from (0, 0, 0) to (sx, sy, sz): floor, ceiling and four
// walls, each one quad facing in.
void room(const Device& d, Scene& s, float sx, float sy, float sz, int material) {
  attach(d, s, quad(0, 0, 0, 0, 0, sz, sx, 0, sz, sx, 0, 0), material);
  attach(d, s, quad(0, sy, 0, sx, sy, 0, sx, sy, sz, 0, sy, sz), material);
  attach(d, s, quad(0, 0, 0, sx, 0, 0, sx, sy, 0, 0, sy, 0), material);
  attach(d, s, quad(0, 0, sz, 0, sy, sz, sx, sy, sz, sx, 0, sz), material);
  attach(d, s, quad(0, 0, 0, 0, sy, 0, 0, sy, sz, 0, 0, sz), material);
  attach(d, s, quad(sx, 0, 0, sx, 0, sz, sx, sy, sz, sx, sy, 0), material);
}

void point_lamp(const Device& d, Scene& s, float x, float y, float z, float strength) {
  Light l = new_light(d, "point");
  l.set("position", x, y, z).set("strength", strength).commit();
  s.attach(l);
}

// What the three scenes share: a closed room of white walls, lamps, and the
// check from a camera.
struct LeakScene {
  Device d;
  Scene s{d};
  int white;
  LeakScene(float sx, float sy, float sz) : white(diffuse(d, s, 0.7f)) { room(d, s, sx, sy, sz, white); }
  void add(const Geometry& g) { attach(d, s, g, white); }
  void lamp(float x, float y, float z, float strength) { point_lamp(d, s, x, y, z, strength); }
  void check(const float eye[3], const float at[3], float fov, int path_spp, int photon_spp) {
    s.set_camera(look_at(d, eye, at, fov));
    s.commit();
    expect_no_leak(d, s, path_spp, photon_spp);
  }
};

}  // namespace

// A closed box (a Blender cube: one single-sided quad per face) on the floor
// of a room lit by a ceiling lamp, with a lamp 100 times brighter inside it.
// No light leaves the box; before photons kept their side, the photons on its
// inside faces lit its outside.
TEST(PhotonLeak, LampInsideAClosedBox) {
  LeakScene t(6, 3, 6);
  t.add(box(2.6f, 0, 2.6f, 3.4f, 0.8f, 3.4f));
  t.lamp(3, 0.4f, 3, 100.0f);
  t.lamp(1.5f, 2.6f, 4.5f, 1.0f);
  const float eye[3] = {1.2f, 1.6f, 5.6f}, at[3] = {3.0f, 0.4f, 3.0f};
  t.check(eye, at, 0.9f, 256, 32);
}

// Two rooms that share one wall of zero thickness; the floor and the ceiling
// are single quads that run through both, as in a quick Blender layout. A
// lamp lights one room; the camera stands in the other, where the path
// tracer's image is black: every photon the estimate counts there leaked.
TEST(PhotonLeak, TwoRoomsShareAZeroThicknessWall) {
  LeakScene t(8, 2.5f, 4);
  t.add(quad(4, 0, 0, 4, 0, 4, 4, 2.5f, 4, 4, 2.5f, 0));  // the shared wall
  t.lamp(6.5f, 1.2f, 2, 30.0f);
  const float eye[3] = {0.4f, 1.4f, 2.0f}, at[3] = {4.0f, 0.4f, 2.0f};
  t.check(eye, at, 1.2f, 64, 16);
}

// A shelf block with a closed box standing 1 mm above it, a lamp 100 times
// the room's inside the box. The gap let the photons on the box's inside
// floor be seen from the block's top beside it (a bright line along the
// box's foot) before visibility tests stopped raising their segments by a
// tenth of the estimate's radius.
TEST(PhotonLeak, BoxOneMillimetreAboveABlock) {
  LeakScene t(6, 3, 6);
  t.add(box(2.5f, 0, 2.5f, 3.5f, 0.7f, 3.5f));
  t.add(box(2.7f, 0.701f, 2.7f, 3.3f, 1.301f, 3.3f));
  t.lamp(3, 1.0f, 3, 100.0f);
  t.lamp(1.5f, 2.6f, 4.5f, 1.0f);
  const float eye[3] = {1.6f, 1.5f, 4.6f}, at[3] = {3.0f, 0.8f, 3.0f};
  t.check(eye, at, 0.8f, 256, 32);
}
