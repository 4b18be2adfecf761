#include "scene/scene.h"

#include <algorithm>
#include <cstring>
#include <initializer_list>
#include <map>
#include <limits>
#include <sstream>

#include "util/memory.h"
#include "scene/material_check.h"
#include "sample/warp.h"
#include "util/number_text.h"

namespace lantern {

namespace {

std::string mesh_label(const MeshDesc& m, size_t i) {
  return "mesh " + std::to_string(i) + (m.name.empty() ? "" : " ('" + m.name + "')");
}

bool finite(float v) { return std::isfinite(v); }

// Embree refuses (and Debian's build asserts on) rays whose origin or
// direction components exceed about 1.8e18; Lantern keeps every world-space
// coordinate and size well inside that, leaving room for o + t d.
constexpr float kMaxCoordinate = 1e12f;
bool within_world(Vec3 p) { return is_finite(p) && max_component(vmax(p, -p)) <= kMaxCoordinate; }
bool within_world(float v) { return finite(v) && std::abs(v) <= kMaxCoordinate; }

std::string far_away(const std::string& what, Vec3 p) {
  std::ostringstream s;
  s << what << " lies at (" << p.x << ", " << p.y << ", " << p.z << "): Lantern supports coordinates up to 1e12 from the origin";
  return s.str();
}

// A last guard before Embree: a ray it would refuse (NaN, or beyond its
// range) misses instead of aborting the host. Scene validation keeps such
// rays from being made; this costs a few compares per ray.
bool embree_accepts(Vec3 o, Vec3 d, float tmax) {
  constexpr float kEmbreeLarge = 1.8e18f;
  // Each comparison is false for NaN, and Inf is not below the bound: this
  // rejects non-finite values too. Without branches: every ray passes all six.
  auto small = [](float v) { return std::abs(v) < kEmbreeLarge; };
  return small(o.x) & small(o.y) & small(o.z) & small(d.x) & small(d.y) & small(d.z) & (tmax >= 0);
}

// A vertex attribute at barycentrics (u, w) of the triangle with vertices v.
Vec2 interpolate(const std::vector<Vec2>& attr, const uint32_t* v, float u, float w) {
  Vec2 a = attr[v[0]], b = attr[v[1]], c = attr[v[2]];
  float b0 = 1 - u - w;
  return {a.x * b0 + b.x * u + c.x * w, a.y * b0 + b.y * u + c.y * w};
}

// A uniform number in [0, 1) fixed by the ray and the triangle: the same ray
// decides the same way every time (deterministic renders), different rays
// independently. (A 32-bit finaliser, as in MurmurHash3.)
float hash_unit(std::initializer_list<uint32_t> words) {
  uint32_t h = 0x9e3779b9u;
  for (uint32_t w : words) {
    h ^= w + 0x7f4a7c15u + (h << 6) + (h >> 2);
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
  }
  return float(h >> 8) * (1.0f / 16777216.0f);
}

uint32_t bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

}  // namespace

// glTF alphaMode as an Embree filter on the triangles: a hit on a cut-out
// (MASK below alphaCutoff) is not a hit, and a BLEND surface stops a ray with
// probability alpha (stochastic transparency). Shadow rays, photons and
// camera rays all see the same coverage, so light and shadow agree.
struct AlphaCoverage {
  static void filter(const RTCFilterFunctionNArguments* args) {
    const Scene* s = static_cast<const Scene*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
      if (!args->valid[i]) continue;
      uint32_t prim = RTCHitN_primID(args->hit, args->N, i);
      const Material& m = s->materials_[s->tri_material_[prim]];
      if (m.alpha_mode == AlphaMode::Opaque) continue;
      float u = RTCHitN_u(args->hit, args->N, i), w = RTCHitN_v(args->hit, args->N, i);
      float alpha = m.alpha;
      if (const TextureRef& ref = m.base_color_texture; ref.valid())
        alpha *= s->textures_->alpha(uint32_t(ref.texture), s->texture_uv_at(ref, prim, u, w));
      float threshold = m.alpha_mode == AlphaMode::Mask
                            ? m.alpha_cutoff
                            : hash_unit({prim, bits(RTCRayN_org_x(args->ray, args->N, i)), bits(RTCRayN_org_y(args->ray, args->N, i)),
                                         bits(RTCRayN_org_z(args->ray, args->N, i)), bits(RTCRayN_dir_x(args->ray, args->N, i)),
                                         bits(RTCRayN_dir_y(args->ray, args->N, i)), bits(RTCRayN_dir_z(args->ray, args->N, i))});
      bool covered = m.alpha_mode == AlphaMode::Mask ? alpha >= threshold : threshold < alpha;
      if (!covered) args->valid[i] = 0;
    }
  }
};

// The box around a rect or disk light's four corners (a disk's square).
static void area_light_box(const Light& l, Vec3& lo, Vec3& hi) {
  lo = Vec3(1e30f);
  hi = Vec3(-1e30f);
  for (int i = 0; i < 4; ++i) {
    Vec3 c = l.position + l.axis_x * ((i & 1) ? 1.f : -1.f) + l.axis_y * ((i & 2) ? 1.f : -1.f);
    lo = vmin(lo, c);
    hi = vmax(hi, c);
  }
}

// Rect and disk lights are Embree user geometry: exact shapes that rays can
// hit (so mirrors and glass show them, and MIS can weigh BSDF samples).
struct AreaLightGeometry {
  static bool hit(const Light& l, Vec3 o, Vec3 d, float tmin, float tmax, float& t) {
    float denom = dot(d, l.normal);
    if (std::abs(denom) < 1e-12f) return false;
    t = dot(l.position - o, l.normal) / denom;
    if (!(t > tmin && t < tmax)) return false;
    Vec3 q = o + d * t - l.position;
    float a = dot(q, l.axis_x) / dot(l.axis_x, l.axis_x);
    float b = dot(q, l.axis_y) / dot(l.axis_y, l.axis_y);
    if (l.kind == LightKind::Rect) return std::abs(a) <= 1 && std::abs(b) <= 1;
    return a * a + b * b <= 1;
  }
  static void bounds(const RTCBoundsFunctionArguments* args) {
    const Scene* s = static_cast<const Scene*>(args->geometryUserPtr);
    Vec3 lo, hi;
    area_light_box(s->lights_[s->area_light_ids_[args->primID]], lo, hi);
    args->bounds_o->lower_x = lo.x - 1e-4f;
    args->bounds_o->lower_y = lo.y - 1e-4f;
    args->bounds_o->lower_z = lo.z - 1e-4f;
    args->bounds_o->upper_x = hi.x + 1e-4f;
    args->bounds_o->upper_y = hi.y + 1e-4f;
    args->bounds_o->upper_z = hi.z + 1e-4f;
  }
  static void intersect(const RTCIntersectFunctionNArguments* args) {
    const Scene* s = static_cast<const Scene*>(args->geometryUserPtr);
    const Light& l = s->lights_[s->area_light_ids_[args->primID]];
    RTCRayHitN* rh = args->rayhit;
    RTCRayN* ray = RTCRayHitN_RayN(rh, args->N);
    RTCHitN* h = RTCRayHitN_HitN(rh, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
      if (!args->valid[i]) continue;
      Vec3 o{RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i), RTCRayN_org_z(ray, args->N, i)};
      Vec3 d{RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i), RTCRayN_dir_z(ray, args->N, i)};
      float t;
      if (!hit(l, o, d, RTCRayN_tnear(ray, args->N, i), RTCRayN_tfar(ray, args->N, i), t)) continue;
      RTCRayN_tfar(ray, args->N, i) = t;
      RTCHitN_Ng_x(h, args->N, i) = l.normal.x;
      RTCHitN_Ng_y(h, args->N, i) = l.normal.y;
      RTCHitN_Ng_z(h, args->N, i) = l.normal.z;
      RTCHitN_u(h, args->N, i) = 0;
      RTCHitN_v(h, args->N, i) = 0;
      RTCHitN_primID(h, args->N, i) = args->primID;
      RTCHitN_geomID(h, args->N, i) = args->geomID;
      RTCHitN_instID(h, args->N, i, 0) = args->context->instID[0];
    }
  }
  static void occluded(const RTCOccludedFunctionNArguments* args) {
    const Scene* s = static_cast<const Scene*>(args->geometryUserPtr);
    const Light& l = s->lights_[s->area_light_ids_[args->primID]];
    RTCRayN* ray = args->ray;
    for (unsigned i = 0; i < args->N; ++i) {
      if (!args->valid[i]) continue;
      Vec3 o{RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i), RTCRayN_org_z(ray, args->N, i)};
      Vec3 d{RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i), RTCRayN_dir_z(ray, args->N, i)};
      float t;
      if (hit(l, o, d, RTCRayN_tnear(ray, args->N, i), RTCRayN_tfar(ray, args->N, i), t))
        RTCRayN_tfar(ray, args->N, i) = -std::numeric_limits<float>::infinity();
    }
  }
};

Scene::Scene(RTCDevice device, const SceneDesc& desc, const Warnings& warnings) : device_(device) {
  rtcRetainDevice(device_);
  try {
    double vertices = 0, triangles = 0;
    for (const MeshDesc& m : desc.meshes) {
      vertices += double(m.positions.size());
      triangles += double(m.indices.size() / 3);
    }
    check_scene_allocation(vertices * kSceneBytesPerVertex + triangles * kSceneBytesPerTriangle,
                           "a scene of " + std::to_string(size_t(triangles)) + " triangles", "the number of triangles");
    materials_.reserve(desc.materials.size());
    for (size_t i = 0; i < desc.materials.size(); ++i) {
      const MaterialDesc& m = desc.materials[i];
      std::string what = "material " + std::to_string(i) + (m.name.empty() ? "" : " ('" + m.name + "')");
      check_material_values(m, what, ErrorCode::InvalidScene);
      for (const TextureRef* tex : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture, &m.emission_texture,
                                   &m.transmission_texture}) {
        if (tex->texture >= int32_t(desc.textures.size()))
          throw Error(ErrorCode::InvalidScene, what + " names texture " + std::to_string(tex->texture) + " but the scene has " +
                                                   std::to_string(desc.textures.size()));
        if (tex->uv_set > 1)
          throw Error(ErrorCode::InvalidScene, what + " reads a texture through uv set " + std::to_string(tex->uv_set) +
                                                   "; Lantern keeps two (TEXCOORD_0 and TEXCOORD_1)");
      }
      if (max_component(m.base_color) > 1 && m.kind != MaterialKind::Glass)
        warnings.warn(what + " reflects more than it receives (base colour > 1)");
      Material c;
      c.kind = m.kind;
      c.base_color = m.base_color;
      c.base_color_texture = m.base_color_texture;
      c.metallic_roughness_texture = m.metallic_roughness_texture;
      c.normal_texture = m.normal_texture;
      c.emission_texture = m.emission_texture;
      c.transmission_texture = m.transmission_texture;
      c.normal_scale = m.normal_scale;
      c.alpha_mode = m.alpha_mode;
      c.alpha = m.alpha;
      c.alpha_cutoff = m.alpha_cutoff;
      c.roughness = m.roughness;
      c.metallic = m.metallic;
      c.specular = m.specular;
      c.transmission = m.transmission;
      c.transmission_roughness = m.transmission_roughness;
      c.ior = m.ior;
      c.emission = m.emission;
      c.v2 = m.v2;
      materials_.push_back(c);
    }
    // Subsurface scattering is not rendered yet: its share is diffuse (as
    // Lambert with the clamped base colour); one warning names them all.
    std::string subsurface;
    for (size_t i = 0; i < desc.materials.size(); ++i) {
      const MaterialDesc& m = desc.materials[i];
      if (m.kind == MaterialKind::PrincipledV2 && m.v2.subsurface_weight > 0)
        subsurface += (subsurface.empty() ? "" : ", ") + std::to_string(i) + (m.name.empty() ? "" : " ('" + m.name + "')");
    }
    if (!subsurface.empty())
      warnings.warn("material(s) " + subsurface + ": subsurface_weight is rendered as diffuse (Lantern has no random-walk subsurface scattering yet)");
    if (materials_.empty()) materials_.push_back(Material{});  // the default grey diffuse
    textures_ = std::make_unique<TextureSet>(desc.textures);
    flatten_meshes(desc, warnings);
    build_tangents();
    build_lights(desc, warnings);
    camera_desc_ = desc.camera;
    if (!within_world(camera_desc_.to_world.point(Vec3(0.0f))))
      throw Error(ErrorCode::InvalidScene, far_away("the camera", camera_desc_.to_world.point(Vec3(0.0f))));
    if (!within_world(camera_desc_.ortho_size))
      throw Error(ErrorCode::InvalidScene, "the camera's ortho_size is larger than 1e12, the largest size Lantern supports");
    world_color_ = desc.world_color;
    if (!is_finite(world_color_) || min_component(world_color_) < 0)
      throw Error(ErrorCode::InvalidScene, "the world colour is negative, NaN or infinite");
    build_bvh();
  } catch (...) {
    if (rtc_scene_) rtcReleaseScene(rtc_scene_);
    rtcReleaseDevice(device_);
    throw;
  }
}

Scene::~Scene() {
  if (rtc_scene_) rtcReleaseScene(rtc_scene_);
  rtcReleaseDevice(device_);
}

void Scene::flatten_meshes(const SceneDesc& desc, const Warnings& warnings) {
  Vec3 lo(1e30f), hi(-1e30f);
  stats_.meshes = desc.meshes.size();
  std::string skipped_in, bad_normals_in;  // the first mesh with each problem
  size_t meshes_skipping = 0, meshes_bad_normals = 0, total_bad_normals = 0;
  for (size_t mi = 0; mi < desc.meshes.size(); ++mi) {
    const MeshDesc& m = desc.meshes[mi];
    std::string what = mesh_label(m, mi);
    if (m.indices.size() % 3 != 0)
      throw Error(ErrorCode::InvalidScene, what + ": index count " + std::to_string(m.indices.size()) +
                                               " is not a multiple of 3");
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
      throw Error(ErrorCode::InvalidScene, what + ": " + std::to_string(m.normals.size()) + " normals for " +
                                               std::to_string(m.positions.size()) + " positions");
    if (!m.uvs.empty() && m.uvs.size() != m.positions.size())
      throw Error(ErrorCode::InvalidScene, what + ": " + std::to_string(m.uvs.size()) + " UVs for " +
                                               std::to_string(m.positions.size()) + " positions");
    if (!m.uvs1.empty() && m.uvs1.size() != m.positions.size())
      throw Error(ErrorCode::InvalidScene, what + ": " + std::to_string(m.uvs1.size()) + " second-set UVs for " +
                                               std::to_string(m.positions.size()) + " positions");
    size_t tri_count = m.indices.size() / 3;
    if (!m.materials.empty() && m.materials.size() != tri_count)
      throw Error(ErrorCode::InvalidScene, what + ": " + std::to_string(m.materials.size()) +
                                               " material ids for " + std::to_string(tri_count) + " triangles");
    for (size_t i = 0; i < m.positions.size(); ++i)
      if (!is_finite(m.positions[i]))
        throw Error(ErrorCode::InvalidScene, what + ": position " + std::to_string(i) + " is NaN or infinite");
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!finite(m.transform.m[c][r]))
          throw Error(ErrorCode::InvalidScene, what + ": the transform has a NaN or infinite entry");
    mesh_tri_begin_.push_back(tri_material_.size());
    uint32_t base = uint32_t(positions_.size());
    bool has_normals = !m.normals.empty();
    size_t bad_normals = 0;
    bool flip = m.transform.determinant() < 0;  // mirrored transforms flip the winding
    for (size_t i = 0; i < m.positions.size(); ++i) {
      Vec3 p = m.transform.point(m.positions[i]);
      if (!within_world(p)) throw Error(ErrorCode::InvalidScene, far_away(what + ": position " + std::to_string(i) + " after the transform", p));
      positions_.push_back(p);
      lo = vmin(lo, p);
      hi = vmax(hi, p);
      Vec3 n(0.0f);  // zero: shade with the geometric normal
      if (has_normals) {
        Vec3 w = is_finite(m.normals[i]) ? m.transform.normal(m.normals[i]) : Vec3(0.0f);
        if (is_finite(w) && length(w) > 0) n = normalize(w);
        else ++bad_normals;
      }
      normals_.push_back(n);
      uvs_.push_back(m.uvs.empty() ? Vec2{} : m.uvs[i]);
      uvs1_.push_back(m.uvs1.empty() ? uvs_.back() : m.uvs1[i]);
    }
    size_t skipped = 0;
    for (size_t t = 0; t < tri_count; ++t) {
      uint32_t idx[3] = {m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]};
      for (uint32_t k : idx)
        if (k >= m.positions.size())
          throw Error(ErrorCode::InvalidScene, what + ": triangle " + std::to_string(t) + " uses vertex " +
                                                   std::to_string(k) + " but the mesh has " +
                                                   std::to_string(m.positions.size()));
      uint32_t mat = m.materials.empty() ? m.material : m.materials[t];
      if (mat >= materials_.size())
        throw Error(ErrorCode::InvalidScene, what + ": triangle " + std::to_string(t) + " uses material " +
                                                 std::to_string(mat) + " but the scene has " +
                                                 std::to_string(materials_.size()));
      Vec3 a = positions_[base + idx[0]], b = positions_[base + idx[1]], c = positions_[base + idx[2]];
      float area = 0.5f * length(cross(b - a, c - a));
      if (!(area > 0)) {
        ++skipped;
        continue;
      }
      if (flip) std::swap(idx[1], idx[2]);
      for (uint32_t k : idx) triangles_.push_back(base + k);
      tri_material_.push_back(mat);
      tri_light_.push_back(-1);
    }
    // Counted over the scene and named once (a file of 98 spheres must not warn 98 times).
    if (skipped && skipped_in.empty()) skipped_in = what;
    if (bad_normals && bad_normals_in.empty()) bad_normals_in = what;
    meshes_skipping += skipped > 0;
    meshes_bad_normals += bad_normals > 0;
    total_bad_normals += bad_normals;
    stats_.skipped_triangles += skipped;
  }
  auto where = [](size_t meshes, const std::string& first) {
    return meshes > 1 ? " in " + std::to_string(meshes) + " meshes (the first: " + first + ")" : " in " + first;
  };
  if (stats_.skipped_triangles)
    warnings.warn("skipped " + std::to_string(stats_.skipped_triangles) + " zero-area triangle(s)" + where(meshes_skipping, skipped_in));
  if (total_bad_normals)
    warnings.warn(std::to_string(total_bad_normals) + " normal(s) are NaN, infinite or zero" + where(meshes_bad_normals, bad_normals_in) +
                  ": using the geometric normal there");
  mesh_tri_begin_.push_back(tri_material_.size());
  stats_.triangles = tri_material_.size();
  stats_.materials = materials_.size();
  if (positions_.empty()) lo = hi = Vec3(0.0f);
  stats_.bounds_min = lo;
  stats_.bounds_max = hi;
  bound_center_ = (lo + hi) * 0.5f;
  bound_radius_ = std::max(1e-3f, 0.5f * length(hi - lo));
  positions_.push_back(Vec3(0.0f));  // Embree reads 16 bytes at the last vertex
}

namespace {
// A triangle's dp/du and dp/dv in one uv set (false: degenerate uv).
bool uv_gradients(Vec3 a, Vec3 b, Vec3 c, Vec2 ta, Vec2 tb, Vec2 tc, Vec3& dpdu, Vec3& dpdv) {
  float du1 = tb.x - ta.x, dv1 = tb.y - ta.y, du2 = tc.x - ta.x, dv2 = tc.y - ta.y;
  float det = du1 * dv2 - dv1 * du2;
  if (!(std::abs(det) > 1e-20f)) return false;
  Vec3 e1 = b - a, e2 = c - a;
  float inv = 1 / det;
  dpdu = (e1 * dv2 - e2 * dv1) * inv;
  dpdv = (e2 * du1 - e1 * du2) * inv;
  return is_finite(dpdu) && is_finite(dpdv);
}
}  // namespace

// Per-vertex tangents for normal maps, built the way MikkTSpace (Blender's,
// and glTF's convention for files without TANGENT) builds them: each
// triangle's dp/du, made orthogonal to the vertex normal, summed over the
// triangles at a vertex weighted by their corner angle, then normalised.
// Interpolated across a triangle they shade curved meshes without facets.
// (MikkTSpace also splits vertices where uv mirroring flips the bitangent;
// glTF files already split vertices at uv seams, and the sign is taken per
// triangle at the hit.)
void Scene::build_tangents() {
  bool any = std::any_of(materials_.begin(), materials_.end(), [](const Material& m) { return m.normal_texture.valid(); });
  if (!any) return;
  tangents_.assign(positions_.size(), Vec3(0.0f));
  for (size_t t = 0; t < tri_material_.size(); ++t) {
    const Material& m = materials_[tri_material_[t]];
    if (!m.normal_texture.valid()) continue;
    const std::vector<Vec2>& uv = m.normal_texture.uv_set ? uvs1_ : uvs_;
    const uint32_t* v = &triangles_[3 * t];
    Vec3 p[3] = {positions_[v[0]], positions_[v[1]], positions_[v[2]]};
    Vec3 dpdu, dpdv;
    if (!uv_gradients(p[0], p[1], p[2], uv[v[0]], uv[v[1]], uv[v[2]], dpdu, dpdv)) continue;
    Vec3 ng = normalize(cross(p[1] - p[0], p[2] - p[0]));
    for (int k = 0; k < 3; ++k) {
      Vec3 n = length(normals_[v[k]]) > 0 ? normals_[v[k]] : ng;
      Vec3 tk = dpdu - n * dot(n, dpdu);
      float len = length(tk);
      if (!(len > 0)) continue;
      Vec3 e1 = normalize(p[(k + 1) % 3] - p[k]), e2 = normalize(p[(k + 2) % 3] - p[k]);
      float angle = std::acos(std::min(1.0f, std::max(-1.0f, dot(e1, e2))));
      tangents_[v[k]] += tk * (angle / len);
    }
  }
  for (Vec3& t : tangents_) t = length(t) > 0 ? normalize(t) : Vec3(0.0f);
}

void Scene::build_lights(const SceneDesc& desc, const Warnings& warnings) {
  // Mesh lights: one light per (mesh, emissive material), i.e. per emissive
  // glTF primitive, each with its own id (Keller-Wald 3 stores it on photons).
  for (size_t mi = 0; mi < desc.meshes.size(); ++mi) {
    size_t first = mesh_tri_begin_[mi], end = mesh_tri_begin_[mi + 1];
    std::map<uint32_t, std::vector<uint32_t>> by_material;
    for (size_t t = first; t < end; ++t)
      if (!is_black(materials_[tri_material_[t]].emission)) by_material[tri_material_[t]].push_back(uint32_t(t));
    for (auto& [mat, tris] : by_material) {
      Light l;
      l.kind = LightKind::Mesh;
      l.emission = materials_[mat].emission;
      l.material = mat;
      l.tri_begin = uint32_t(light_tri_geometry_.size());
      l.tri_count = uint32_t(tris.size());
      std::vector<double> areas;
      double total = 0;
      for (uint32_t t : tris) {
        Vec3 a = positions_[triangles_[3 * t]], b = positions_[triangles_[3 * t + 1]], c = positions_[triangles_[3 * t + 2]];
        double area = 0.5 * length(cross(b - a, c - a));
        areas.push_back(area);
        total += area;
        tri_light_[t] = int32_t(lights_.size());
        light_tri_geometry_.push_back({a, b - a, c - a, normalize(cross(b - a, c - a)), t, 0, 0});
      }
      const Distribution1D by_area(areas);
      for (uint32_t k = 0; k < l.tri_count; ++k) {
        light_tri_geometry_[l.tri_begin + k].cdf = by_area.cdf(k);
        light_tri_geometry_[l.tri_begin + k].pmf = by_area.pmf(k);
      }
      l.area = float(total);
      // Power only steers light selection: a texture counts by its mean.
      l.power = float(2 * kPi * total * luminance(l.emission * mean_texture_value(materials_[mat].emission_texture)));  // both sides
      // Bounds and emission cone for the light BVH: a flat lamp emits around
      // its normal on both sides; anything curved, in every direction.
      l.bounds_min = Vec3(1e30f);
      l.bounds_max = Vec3(-1e30f);
      l.cone_axis = light_tri_geometry_[l.tri_begin].n;
      bool flat = true;
      for (uint32_t k = l.tri_begin; k < l.tri_begin + l.tri_count; ++k) {
        const LightTriangle& g = light_tri_geometry_[k];
        for (Vec3 v : {g.a, g.a + g.e1, g.a + g.e2}) {
          l.bounds_min = vmin(l.bounds_min, v);
          l.bounds_max = vmax(l.bounds_max, v);
        }
        flat = flat && std::abs(dot(g.n, l.cone_axis)) > 0.9999f;
      }
      l.cos_theta_o = flat ? 1.0f : -1.0f;
      l.two_sided = true;
      lights_.push_back(l);
      ++stats_.lights_by_kind[int(LightKind::Mesh)];
    }
  }
  for (size_t i = 0; i < desc.lights.size(); ++i) {
    const LightDesc& d = desc.lights[i];
    std::string what = "light " + std::to_string(i) + (d.name.empty() ? "" : " ('" + d.name + "')");
    if (!is_finite(d.color) || !finite(d.strength) || !is_finite(d.position) || !is_finite(d.direction) ||
        !finite(d.radius) || !finite(d.size_x) || !finite(d.size_y) || !finite(d.angle) || !finite(d.spot_size) ||
        !finite(d.spot_blend))
      throw Error(ErrorCode::InvalidScene, what + " has a NaN or infinite parameter");
    if (d.strength < 0 || min_component(d.color) < 0)
      throw Error(ErrorCode::InvalidScene, what + " has a negative strength or colour");
    if (!within_world(d.position)) throw Error(ErrorCode::InvalidScene, far_away(what, d.position));
    if (!within_world(d.radius) || !within_world(d.size_x) || !within_world(d.size_y))
      throw Error(ErrorCode::InvalidScene, what + " is larger than 1e12, the largest size Lantern supports");
    if (d.kind == LightKind::Mesh)
      throw Error(ErrorCode::InvalidScene, what + ": mesh lights come from emissive materials, not light objects");
    if ((d.kind == LightKind::Rect || d.kind == LightKind::Disk) && !(d.size_x > 0 && d.size_y > 0))
      throw Error(ErrorCode::InvalidScene, what + " has size " + number_text(d.size_x) + " x " +
                                               number_text(d.size_y) + "; both must be > 0");
    if (d.radius < 0) throw Error(ErrorCode::InvalidScene, what + " has a negative radius");
    if (d.angle < 0 || d.angle >= kPi) throw Error(ErrorCode::InvalidScene, what + ": the sun angle must be in [0, pi)");
    if (d.kind != LightKind::Point && !(length(d.direction) > 0))
      throw Error(ErrorCode::InvalidScene, what + " has a zero direction");
    Light l = make_light(d, bound_radius_);
    if (d.kind == LightKind::Rect || d.kind == LightKind::Disk) area_light_ids_.push_back(uint32_t(lights_.size()));
    if (d.kind == LightKind::Sun) suns_.push_back(uint32_t(lights_.size()));
    lights_.push_back(l);
    ++stats_.lights_by_kind[int(d.kind)];
  }
  std::vector<double> power;
  for (const Light& l : lights_) {
    power.push_back(l.power);
    light_first_triangle_.push_back(l.kind == LightKind::Mesh ? l.tri_begin : 0);
  }
  light_power_ = Distribution1D(power);
  if (lights_.empty() && is_black(desc.world_color))
    warnings.warn("the scene has no lights and a black world: the image will be black");
  else if (!lights_.empty() && light_power_.empty())
    warnings.warn("every light in the scene has zero power");
}

void Scene::build_bvh() {
  rtc_scene_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(rtc_scene_, RTC_BUILD_QUALITY_HIGH);
  if (!tri_material_.empty()) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, positions_.data(), 0, sizeof(Vec3),
                               positions_.size() - 1);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, triangles_.data(), 0,
                               3 * sizeof(uint32_t), tri_material_.size());
    bool any_alpha = std::any_of(materials_.begin(), materials_.end(),
                                 [](const Material& m) { return m.alpha_mode != AlphaMode::Opaque; });
    if (any_alpha) {  // opaque scenes pay nothing for the filter
      rtcSetGeometryUserData(g, this);
      rtcSetGeometryIntersectFilterFunction(g, AlphaCoverage::filter);
      rtcSetGeometryOccludedFilterFunction(g, AlphaCoverage::filter);
    }
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(rtc_scene_, g, 0);
    rtcReleaseGeometry(g);
  }
  if (!area_light_ids_.empty()) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, unsigned(area_light_ids_.size()));
    rtcSetGeometryUserData(g, this);
    rtcSetGeometryBoundsFunction(g, AreaLightGeometry::bounds, this);
    rtcSetGeometryIntersectFunction(g, AreaLightGeometry::intersect);
    rtcSetGeometryOccludedFunction(g, AreaLightGeometry::occluded);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(rtc_scene_, g, 1);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(rtc_scene_);
  RTCError e = rtcGetDeviceError(device_);
  if (e != RTC_ERROR_NONE)
    throw Error(e == RTC_ERROR_OUT_OF_MEMORY ? ErrorCode::OutOfMemory : ErrorCode::Unknown,
                "Embree failed to build the scene (error " + std::to_string(int(e)) + ")");
  stats_.bytes = (positions_.capacity() * 2 + tangents_.capacity()) * sizeof(Vec3) + (uvs_.capacity() + uvs1_.capacity()) * sizeof(Vec2) +
                 triangles_.capacity() * 4 + tri_material_.capacity() * 4 + tri_light_.capacity() * 4 +
                 light_tri_geometry_.capacity() * sizeof(LightTriangle) + light_first_triangle_.capacity() * sizeof(uint32_t) +
                 lights_.capacity() * sizeof(Light);
  stats_.bytes += textures_->bytes();
}

bool Scene::intersect(const Ray& ray, SurfaceHit& hit) const {
  if (ray_log_) ray_log_->push_back({ray.o, ray.d, ray.tmax, false});
  if (!embree_accepts(ray.o, ray.d, ray.tmax)) return false;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = ray.o.x;
  rh.ray.org_y = ray.o.y;
  rh.ray.org_z = ray.o.z;
  rh.ray.dir_x = ray.d.x;
  rh.ray.dir_y = ray.d.y;
  rh.ray.dir_z = ray.d.z;
  rh.ray.tnear = 0;
  rh.ray.tfar = ray.tmax;
  rh.ray.mask = 0xffffffffu;
  rh.ray.time = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(rtc_scene_, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit.t = rh.ray.tfar;
  hit.p = ray.o + ray.d * hit.t;
  if (rh.hit.geomID == 1) {  // rect/disk light
    uint32_t li = area_light_ids_[rh.hit.primID];
    hit.ng = hit.ns = lights_[li].normal;
    hit.light = int32_t(li);
    hit.is_area_light = true;
    hit.material = 0;
    hit.uv = hit.uv1 = {};
    hit.dpdu = hit.dpdv = hit.tangent = hit.dpdx = hit.dpdy = Vec3(0.0f);
    return true;
  }
  uint32_t t = rh.hit.primID;
  const uint32_t* v = &triangles_[3 * t];
  Vec3 a = positions_[v[0]], b = positions_[v[1]], c = positions_[v[2]];
  hit.ng = normalize(cross(b - a, c - a));
  float u = rh.hit.u, w = rh.hit.v, bary0 = 1 - u - w;
  // Barycentric reconstruction is more accurate than o + t d far from the origin.
  hit.p = a * bary0 + b * u + c * w;
  Vec3 ns = normals_[v[0]] * bary0 + normals_[v[1]] * u + normals_[v[2]] * w;
  float len = length(ns);
  hit.ns = len > 1e-6f ? ns / len : hit.ng;
  if (dot(hit.ns, hit.ng) < 0) hit.ns = -hit.ns;
  hit.uv = interpolate(uvs_, v, u, w);
  hit.uv1 = interpolate(uvs1_, v, u, w);
  hit.material = tri_material_[t];
  hit.tri = t;
  hit.dpdx = hit.dpdy = Vec3(0.0f);
  // The tangent frame normal maps need, and only they (it is a tenth of a
  // hit's cost): the triangle's uv gradients in the map's uv set (the
  // bitangent's sign) and the interpolated vertex tangent.
  hit.dpdu = hit.dpdv = hit.tangent = Vec3(0.0f);
  const TextureRef& normal_map = materials_[hit.material].normal_texture;
  if (normal_map.valid()) {
    const std::vector<Vec2>& nuv = normal_map.uv_set ? uvs1_ : uvs_;
    if (!uv_gradients(a, b, c, nuv[v[0]], nuv[v[1]], nuv[v[2]], hit.dpdu, hit.dpdv)) hit.dpdu = hit.dpdv = Vec3(0.0f);
    if (!tangents_.empty()) hit.tangent = tangents_[v[0]] * bary0 + tangents_[v[1]] * u + tangents_[v[2]] * w;
  }
  hit.light = tri_light_[t];
  hit.is_area_light = false;
  return true;
}

bool Scene::occluded(Vec3 o, Vec3 d, float tmax) const {
  if (ray_log_) ray_log_->push_back({o, d, tmax, true});
  if (!embree_accepts(o, d, tmax)) return true;  // no light through a ray Embree cannot trace
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  r.org_x = o.x;
  r.org_y = o.y;
  r.org_z = o.z;
  r.dir_x = d.x;
  r.dir_y = d.y;
  r.dir_z = d.z;
  r.tnear = 0;
  r.tfar = tmax;
  r.mask = 0xffffffffu;
  r.time = 0;
  r.flags = 0;
  rtcOccluded1(rtc_scene_, &ctx, &r);
  return r.tfar < 0;
}

namespace {
struct PlaneQuery {
  const Scene* scene;
  Vec3 x, n;
  float radius, tol;
  bool other = false;  // found something off the plane
};
}  // namespace

bool Scene::plane_query(RTCPointQueryFunctionArguments* args) {
  PlaneQuery& q = *static_cast<PlaneQuery*>(args->userPtr);
  auto found_other = [&] {
    q.other = true;
    args->query->radius = 0;  // the answer is known: prune the rest of the traversal
    return true;
  };
  const Scene& s = *q.scene;
  // Embree offers whole leaves; a primitive beyond the radius is no
  // obstacle (conservative tests: what passes them is treated as near).
  auto box_beyond = [&](Vec3 lo, Vec3 hi) {
    const Vec3 off = vmax(vmax(lo - q.x, q.x - hi), Vec3(0.0f));
    return dot(off, off) > q.radius * q.radius;
  };
  if (args->geomID != 0) {  // a rect or disk light: its box
    Vec3 lo, hi;
    area_light_box(s.lights_[s.area_light_ids_[args->primID]], lo, hi);
    return box_beyond(lo, hi) ? false : found_other();
  }
  const uint32_t* t = &s.triangles_[3 * size_t(args->primID)];
  const Vec3 a = s.positions_[t[0]], b = s.positions_[t[1]], c = s.positions_[t[2]];
  if (std::abs(dot(a - q.x, q.n)) <= q.tol && std::abs(dot(b - q.x, q.n)) <= q.tol && std::abs(dot(c - q.x, q.n)) <= q.tol)
    return false;  // in the plane
  // A triangle is beyond the radius by its own plane or by its box.
  const Vec3 tn = cross(b - a, c - a);
  if (std::abs(dot(q.x - a, tn)) > q.radius * length(tn)) return false;
  return box_beyond(vmin(a, vmin(b, c)), vmax(a, vmax(b, c))) ? false : found_other();
}

bool Scene::only_plane_near(Vec3 x, Vec3 n, float radius, float tolerance) const {
  if (!is_finite(x) || !is_finite(n) || !(radius >= 0) || !(tolerance >= 0) || !rtc_scene_) return false;
  RTCPointQuery query;
  query.x = x.x;
  query.y = x.y;
  query.z = x.z;
  query.radius = radius;
  query.time = 0;
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  PlaneQuery q{this, x, n, radius, tolerance};
  rtcPointQuery(rtc_scene_, &query, &ctx, &Scene::plane_query, &q);
  return !q.other;
}

Vec3 Scene::sample_mesh_light(const Light& l, Vec2 u, Vec3& n, Vec3& Le) const {
  float ux = u.x;
  const LightTriangle* tris = &light_tri_geometry_[l.tri_begin];
  uint32_t k = invert_cdf(l.tri_count, [tris](uint32_t i) { return tris[i].cdf; },
                          [tris](uint32_t i) { return tris[i].pmf; }, ux);
  const LightTriangle& t = tris[k];
  Vec2 bc = uniform_triangle({ux, u.y});
  n = t.n;
  Le = l.emission;
  const Material& m = materials_[l.material];
  if (m.emission_texture.valid())
    Le *= textures_->rgb(uint32_t(m.emission_texture.texture), {texture_uv_at(m.emission_texture, t.tri, bc.x, bc.y), {}, {}});
  return t.a + t.e1 * bc.x + t.e2 * bc.y;
}

Vec3 Scene::emitted(const Light& l, const SurfaceHit& hit) const {
  if (l.kind != LightKind::Mesh) return l.emission;
  const Material& m = materials_[l.material];
  return m.emission_texture.valid() ? l.emission * texture_value(m.emission_texture, hit) : l.emission;
}

Vec3 Scene::texture_value(const TextureRef& ref, const SurfaceHit& hit, bool filtered) const {
  TextureFootprint at{ref.transform.apply(ref.uv_set ? hit.uv1 : hit.uv), {}, {}};
  if (filtered && (!is_black(hit.dpdx) || !is_black(hit.dpdy))) {
    // The footprint in uv: the barycentric change that best moves the point
    // by dpdx (least squares in the triangle's plane), through the ref's uv
    // set and transform (pbrt-v4's SurfaceInteraction::ComputeDifferentials).
    const uint32_t* v = &triangles_[3 * hit.tri];
    Vec3 e1 = positions_[v[1]] - positions_[v[0]], e2 = positions_[v[2]] - positions_[v[0]];
    float a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2), det = a * c - b * b;
    if (det > 0 && std::isfinite(det)) {
      const std::vector<Vec2>& uv = ref.uv_set ? uvs1_ : uvs_;
      Vec2 t1{uv[v[1]].x - uv[v[0]].x, uv[v[1]].y - uv[v[0]].y}, t2{uv[v[2]].x - uv[v[0]].x, uv[v[2]].y - uv[v[0]].y};
      auto duv = [&](Vec3 dp) {
        float r1 = dot(e1, dp), r2 = dot(e2, dp);
        float b1 = (c * r1 - b * r2) / det, b2 = (a * r2 - b * r1) / det;
        return ref.transform.apply_vector({t1.x * b1 + t2.x * b2, t1.y * b1 + t2.y * b2});
      };
      at.duvdx = duv(hit.dpdx);
      at.duvdy = duv(hit.dpdy);
    }
  }
  return textures_->rgb(uint32_t(ref.texture), at);
}

Vec2 Scene::texture_uv_at(const TextureRef& ref, uint32_t tri, float u, float w) const {
  return ref.transform.apply(interpolate(ref.uv_set ? uvs1_ : uvs_, &triangles_[3 * tri], u, w));
}

Vec3 Scene::mean_texture_value(const TextureRef& ref) const {
  return ref.valid() ? textures_->mean(uint32_t(ref.texture)) : Vec3(1.0f);
}

}  // namespace lantern
