// The committed scene: flat, read-only arrays and one Embree BVH, built once by
// Scene::commit() from a SceneDesc. Everything the renderer touches per ray
// lives here (Cycles' "scene -> kernel arrays" split).
#pragma once
#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scene/light.h"
#include "scene/material.h"
#include "math/vec.h"
#include "sample/distribution.h"
#include "scene/camera.h"
#include "scene/scene_desc.h"
#include "scene/texture_set.h"
#include "util/error.h"

namespace lantern {

struct Ray {
  Vec3 o, d;  // d need not be unit length for Embree, but the integrators keep it unit
  float tmax = 1e30f;
};

// Everything the integrators need about a surface point.
struct SurfaceHit {
  Vec3 p;
  Vec3 ng;  // unit geometric normal, from the triangle's winding (outside of glass)
  Vec3 ns;  // unit shading normal, in ng's hemisphere
  Vec2 uv, uv1;  // TEXCOORD_0 and TEXCOORD_1 (uv where the mesh has no second set)
  Vec3 dpdu, dpdv;  // how the point moves with the normal map's uv set (zero where it does not vary)
  Vec3 tangent;     // normal maps' tangent, interpolated from the vertices (zero: none built; use dpdu)
  // The texture filter's footprint: how the point moves across one pixel in
  // x and y (zero: textures are point-sampled at full resolution). Camera
  // paths set it (Integrator::set_texture_footprint); photons leave it zero.
  Vec3 dpdx, dpdy;
  uint32_t tri = 0;  // the scene triangle hit
  float t = 0;
  uint32_t material = 0;
  int32_t light = -1;  // the light this point emits as (emissive meshes, rect/disk lights)
  bool is_area_light = false;  // a rect/disk light: emits, has no BSDF
};

// Per-thread tallies of what a render traced, which the renderer sums into
// its statistics.
struct RayCounter {
  uint64_t rays = 0;
  uint64_t shading_points = 0;  // where direct light was estimated
  uint64_t lights_on = 0;       // summed |L_on| over those points
};

struct SceneStats {
  size_t triangles = 0, skipped_triangles = 0, materials = 0, meshes = 0;
  size_t lights_by_kind[6] = {0, 0, 0, 0, 0, 0};
  Vec3 bounds_min, bounds_max;
  size_t bytes = 0;
};

// A traced ray as the throughput benchmark replays it through raw Embree.
struct RecordedRay {
  Vec3 o, d;
  float tmax;
  bool shadow;
};

class Scene {
 public:
  // Validates `desc` (throws Error naming what is wrong) and builds the BVH.
  Scene(RTCDevice device, const SceneDesc& desc, const Warnings& warnings);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  bool intersect(const Ray& ray, SurfaceHit& hit) const;
  bool occluded(Vec3 o, Vec3 d, float tmax) const;
  // True when every triangle and area light within `radius` of x lies in the
  // plane through x with normal n (within `tolerance` of it): a segment
  // raised off that plane by more than the tolerance near x meets nothing,
  // so it needs no ray. One BVH point query, where a photon estimate's
  // visibility tests take up to 64 rays.
  bool only_plane_near(Vec3 x, Vec3 n, float radius, float tolerance) const;
  // Moves a ray origin off the surface to the side `d` leaves towards.
  static Vec3 offset_origin(Vec3 p, Vec3 ng, Vec3 d) {
    // Scale-aware offset: float spacing grows with |p|, Embree's hit error with it.
    float scale = 1e-5f * (1.0f + max_component(vmax(p, -p)));
    return p + ng * (dot(d, ng) > 0 ? scale : -scale);
  }

  const Material& material(uint32_t i) const { return materials_[i]; }
  const std::vector<Light>& lights() const { return lights_; }
  // Asks the memory for what sampling light i will read, ahead of use: its
  // record and a mesh light's first triangle, both at once (the triangle's
  // index comes from a small array that stays in cache, not from the record).
  void prefetch_light(uint32_t i) const {
    __builtin_prefetch(&lights_[i]);
    __builtin_prefetch(light_tri_geometry_.data() + light_first_triangle_[i]);  // no triangles: null, harmless
  }
  const Distribution1D& light_power() const { return light_power_; }
  // Indices of the sun lights: escaped rays check these, not every light.
  const std::vector<uint32_t>& suns() const { return suns_; }
  const CameraDesc& camera_desc() const { return camera_desc_; }
  Vec3 world_color() const { return world_color_; }
  const SceneStats& stats() const { return stats_; }
  float bounding_radius() const { return bound_radius_; }
  Vec3 bounding_center() const { return bound_center_; }

  // Mesh lights: uniform point on the light's triangles (area-proportional),
  // its normal and the radiance it emits (emission texture applied).
  Vec3 sample_mesh_light(const Light& l, Vec2 u, Vec3& n, Vec3& Le) const;
  // Radiance a surface light emits at `hit` (a mesh light's texture applied);
  // surface_light_radiance adds which sides emit.
  Vec3 emitted(const Light& l, const SurfaceHit& hit) const;
  // A material texture's value at a hit, filtered over the hit's footprint
  // (`filtered` false: at full resolution whatever the footprint).
  Vec3 texture_value(const TextureRef& ref, const SurfaceHit& hit, bool filtered = true) const;
  // Builds the textures' coarser MIP levels if no render has yet (renders
  // that filter call it first; thread-safe).
  void prepare_texture_filtering() const { textures_->prepare_mip_levels(); }
  const std::vector<Vec3>& positions() const { return positions_; }
  // Benchmarks only: every ray traced from now on is appended to `log` (set
  // null to stop). Not thread-safe: record with one thread.
  void record_rays(std::vector<RecordedRay>* log) const { ray_log_ = log; }
  const std::vector<uint32_t>& triangles() const { return triangles_; }

 private:
  void flatten_meshes(const SceneDesc& desc, const Warnings& warnings);
  void build_lights(const SceneDesc& desc, const Warnings& warnings);
  void build_bvh();
  void build_tangents();
  static bool plane_query(RTCPointQueryFunctionArguments* args);  // only_plane_near's callback
  Vec3 mean_texture_value(const TextureRef& ref) const;  // (1,1,1) without a texture
  // Where a texture reads at barycentrics (u, w) of triangle `tri`: its own
  // uv set interpolated (only that one), then its transform.
  Vec2 texture_uv_at(const TextureRef& ref, uint32_t tri, float u, float w) const;

  RTCDevice device_;
  RTCScene rtc_scene_ = nullptr;

  std::vector<Vec3> positions_;  // world space (+1 padding element for Embree)
  std::vector<Vec3> normals_;    // world space, per vertex; empty entries are (0,0,0)
  std::vector<Vec2> uvs_, uvs1_;  // uvs1_ repeats uvs_ where a mesh has no second set
  std::vector<Vec3> tangents_;    // per vertex, only when some material has a normal map
  std::vector<uint32_t> triangles_;  // 3 per triangle
  std::vector<uint32_t> tri_material_;
  std::vector<int32_t> tri_light_;
  // A mesh light's triangle with its share of the light's area: choosing
  // the triangle reads the cache lines that sampling a point on it reads.
  // (A separate distribution per light cost three dependent cache misses
  // per sample of a far lamp: rooms-lights-10000, direct light, 18% of the
  // render time in one line.)
  struct LightTriangle {
    Vec3 a, e1, e2, n;  // corner, edges, unit normal: what sampling a point needs
    uint32_t tri;       // the scene triangle (its uvs, for emission textures)
    float cdf, pmf;     // within its light, by area (as Distribution1D keeps them)
  };
  std::vector<LightTriangle> light_tri_geometry_;  // mesh lights' triangles, grouped per light (Light::tri_begin)
  std::vector<uint32_t> light_first_triangle_;     // per light: its Light::tri_begin (0 if not a mesh), for prefetch_light
  std::vector<uint32_t> area_light_ids_;         // Embree user prim -> light index
  std::vector<size_t> mesh_tri_begin_;           // first kept triangle of each mesh (+ end)

  std::vector<Material> materials_;
  std::unique_ptr<TextureSet> textures_;
  std::vector<Light> lights_;
  std::vector<uint32_t> suns_;
  Distribution1D light_power_;
  CameraDesc camera_desc_;
  Vec3 world_color_;
  SceneStats stats_;
  mutable std::vector<RecordedRay>* ray_log_ = nullptr;
  float bound_radius_ = 1;
  Vec3 bound_center_;
  friend struct AreaLightGeometry;
  friend struct AlphaCoverage;
};

}  // namespace lantern
