// The kd-tree's k-nearest and radius queries equal brute force, on random,
// clustered and duplicate-heavy points, in trees smaller and larger than the
// ranges it scans rather than descends (KdTree::kLeafSize).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "photon/kdtree.h"
#include "photon/photon.h"

using namespace lantern;

namespace {
struct P {
  Vec3 p;
  uint32_t id;
  Vec3 position() const { return p; }
};

std::vector<P> make_points(const std::string& kind, int n, std::mt19937& rng) {
  std::uniform_real_distribution<float> U(0, 1);
  std::normal_distribution<float> N(0, 0.01f);
  std::vector<P> pts;
  for (int i = 0; i < n; ++i) {
    Vec3 v;
    if (kind == "random") v = {U(rng), U(rng), U(rng)};
    else if (kind == "clustered") {
      int c = i % 5;
      v = {0.2f * c + N(rng), 0.5f + N(rng), 0.1f * c + N(rng)};
    } else {  // duplicates: 20 distinct positions, on a plane
      int c = int(U(rng) * 20);
      v = {0.05f * c, 0.0f, 0.5f};
    }
    pts.push_back({v, uint32_t(i)});
  }
  return pts;
}
}  // namespace

class KdTreeVsBruteForce : public ::testing::TestWithParam<const char*> {};

TEST_P(KdTreeVsBruteForce, NearestAndWithin) {
  std::mt19937 rng(99);
  const int leaf = int(KdTree<P>::kLeafSize);
  for (int n : {1, leaf - 1, leaf, leaf + 1, 3 * leaf + 2, 5000}) {
  std::vector<P> pts = make_points(GetParam(), n, rng);
  KdTree<P> tree(pts);
  std::uniform_real_distribution<float> U(-0.1f, 1.1f);
  for (int q = 0; q < 200; ++q) {
    Vec3 x{U(rng), U(rng), U(rng)};
    if (q % 3 == 0) x = pts[size_t(q) % pts.size()].p;  // queries on data points too
    for (int k : {1, 8, 50}) {
      for (float r : {0.05f, 0.3f, 10.0f}) {
        std::vector<float> brute;
        for (const P& p : pts) {
          float d2 = dot(p.p - x, p.p - x);
          if (d2 < r * r) brute.push_back(d2);
        }
        std::sort(brute.begin(), brute.end());
        if (brute.size() > size_t(k)) brute.resize(size_t(k));
        Neighbour heap[64];
        int found = tree.nearest(x, k, r * r, heap);
        ASSERT_EQ(size_t(found), brute.size()) << GetParam() << " n " << n << " k " << k << " r " << r;
        std::vector<float> got;
        for (int i = 0; i < found; ++i) got.push_back(heap[i].dist2);
        std::sort(got.begin(), got.end());
        for (size_t i = 0; i < got.size(); ++i) ASSERT_FLOAT_EQ(got[i], brute[i]);
      }
    }
    float r = 0.1f;
    size_t brute = 0, got = 0;
    for (const P& p : pts) brute += dot(p.p - x, p.p - x) <= r * r;
    tree.within(x, r * r, [&](uint32_t, float) { ++got; });
    ASSERT_EQ(got, brute);
  }
  }
}

INSTANTIATE_TEST_SUITE_P(Data, KdTreeVsBruteForce, ::testing::Values("random", "clustered", "duplicates"));

TEST(PhotonRecord, IsTwentyFourBytesAndRoundTrips) {
  EXPECT_EQ(sizeof(Photon), 24u);
  Vec3 power(0.3f, 1e-4f, 7.5f), dir = normalize(Vec3(0.3f, -0.8f, -0.2f));
  const Vec3 side = normalize(Vec3(-0.2f, 0.9f, 0.1f));
  Photon p = Photon::make({1, 2, 3}, power, dir, side, kPhotonCaustic | kPhotonPrimary, 4242);
  Vec3 q = p.power();
  EXPECT_NEAR(q.x, power.x, 7.5f / 256);  // shared exponent: error relative to the largest channel
  EXPECT_NEAR(q.z, power.z, 7.5f / 256);
  EXPECT_GT(dot(p.incoming(), dir), 0.995f);
  EXPECT_EQ(p.light, 4242u);
  EXPECT_EQ(p.flags(), kPhotonCaustic | kPhotonPrimary);
  EXPECT_GT(dot(p.normal(), side), std::cos(2.0f * 3.14159265f / 180)) << "the side's normal within 2 degrees";
  EXPECT_EQ(Photon::make({0, 0, 0}, Vec3(0.0f), dir, side, 0, 0).power().x, 0.0f);
  // Every direction round-trips within 2 degrees (7 bits an axis), and the
  // flags stay apart from the normal's bits.
  for (int i = 0; i < 1000; ++i) {
    float z = 1 - 2 * (i + 0.5f) / 1000, phi = 2.39996323f * float(i);
    Vec3 n(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
    Photon q = Photon::make({0, 0, 0}, Vec3(1.0f), n, n, uint16_t(i & 3), 0);
    ASSERT_GT(dot(q.normal(), n), std::cos(2.0f * 3.14159265f / 180)) << i;
    ASSERT_EQ(q.flags(), uint16_t(i & 3)) << i;
  }
}
