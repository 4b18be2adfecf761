// Normal-map tangents (Scene::build_tangents): per vertex, as MikkTSpace
// builds them, so a curved mesh shades without facets. On a cylinder whose u
// runs around it, the exact tangent is the circle's direction of increasing
// u; each triangle's own dp/du is a chord, off by half a segment's angle.
#include <embree3/rtcore.h>
#include <gtest/gtest.h>

#include <cmath>

#include "scene/scene.h"

using namespace lantern;

namespace {

float angle_between(Vec3 a, Vec3 b) {
  return std::acos(std::min(1.0f, std::max(-1.0f, dot(normalize(a), normalize(b)))));
}

TEST(Tangents, FollowACurvedMeshInsteadOfItsFacets) {
  const int segments = 8;  // 45 degrees each: a chord is 22.5 degrees off at the vertices
  SceneDesc d;
  MeshDesc m;
  for (int i = 0; i <= segments; ++i)
    for (int j = 0; j < 2; ++j) {
      float phi = 2 * kPi * i / segments;
      m.positions.push_back({std::cos(phi), std::sin(phi), float(j)});
      m.normals.push_back({std::cos(phi), std::sin(phi), 0});
      m.uvs.push_back({float(i) / segments, float(j)});
    }
  for (uint32_t i = 0; i < uint32_t(segments); ++i) {
    uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, e = 2 * i + 3;
    m.indices.insert(m.indices.end(), {a, c, e, a, e, b});  // outward-facing
  }
  TextureDesc flat;  // a flat normal map: (0.5, 0.5, 1)
  flat.width = flat.height = 1;
  flat.rgb = {0.5f, 0.5f, 1.0f};
  d.textures.push_back(flat);
  MaterialDesc mat;
  mat.kind = MaterialKind::Principled;
  mat.normal_texture.texture = 0;
  d.materials.push_back(mat);
  d.meshes.push_back(m);
  RTCDevice device = rtcNewDevice("verbose=0");
  {
    Scene scene(device, d, Warnings{});
    float worst_tangent = 0, worst_chord = 0, worst_jump = 0;
    for (int k = 0; k < 64; ++k) {
      float phi = 2 * kPi * (k + 0.37f) / 64;
      Vec3 radial(std::cos(phi), std::sin(phi), 0), exact(-std::sin(phi), std::cos(phi), 0);
      SurfaceHit hit;
      ASSERT_TRUE(scene.intersect(Ray{radial * 3 + Vec3(0, 0, 0.5f), -radial, 1e30f}, hit));
      ASSERT_GT(length(hit.tangent), 0.0f);
      worst_tangent = std::max(worst_tangent, angle_between(hit.tangent, exact));
      worst_chord = std::max(worst_chord, angle_between(hit.dpdu, exact));
      // Across an edge between two triangles the tangent must not jump.
      float edge = 2 * kPi * (k % segments) / segments;
      SurfaceHit l, r;
      for (auto [h, p] : {std::pair<SurfaceHit*, float>{&l, edge - 1e-3f}, {&r, edge + 1e-3f}}) {
        Vec3 dir(std::cos(p), std::sin(p), 0);
        ASSERT_TRUE(scene.intersect(Ray{dir * 3 + Vec3(0, 0, 0.5f), -dir, 1e30f}, *h));
      }
      worst_jump = std::max(worst_jump, angle_between(l.tangent, r.tangent));
    }
    std::printf("worst angle to the exact tangent: interpolated %.2f deg, triangle dp/du %.2f deg; worst jump across an edge %.3f deg\n",
                worst_tangent * 180 / kPi, worst_chord * 180 / kPi, worst_jump * 180 / kPi);
    // Interpolating unit vertex tangents 45 degrees apart is off by at most
    // 1 - cos(22.5 deg) in length, not in direction: a fraction of a degree
    // where the chord is up to 22.5 degrees off.
    EXPECT_LT(worst_tangent * 180 / kPi, 1.0f);
    EXPECT_GT(worst_chord * 180 / kPi, 15.0f);
    EXPECT_LT(worst_jump * 180 / kPi, 0.5f);
  }
  rtcReleaseDevice(device);
}

}  // namespace
