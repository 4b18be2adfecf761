// Geometry for the API tests, built from buffers through the public C API
// (lantern.hpp) only: what any host does.
#pragma once
#include <lantern/lantern.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "../base64.h"

namespace test {

using namespace lantern_api;

struct Geometry {
  std::vector<float> positions, normals;
  std::vector<uint32_t> indices;
  void quad(const float c[12]) {
    uint32_t b = uint32_t(positions.size() / 3);
    positions.insert(positions.end(), c, c + 12);
    indices.insert(indices.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
  }
};

// Axis-aligned box from lo to hi, faces pointing outward.
inline Geometry box(float x0, float y0, float z0, float x1, float y1, float z1) {
  Geometry g;
  const float f[6][12] = {{x0, y0, z0, x0, y0, z1, x0, y1, z1, x0, y1, z0}, {x1, y0, z0, x1, y1, z0, x1, y1, z1, x1, y0, z1},
                          {x0, y0, z0, x1, y0, z0, x1, y0, z1, x0, y0, z1}, {x0, y1, z0, x0, y1, z1, x1, y1, z1, x1, y1, z0},
                          {x0, y0, z0, x0, y1, z0, x1, y1, z0, x1, y0, z0}, {x0, y0, z1, x1, y0, z1, x1, y1, z1, x0, y1, z1}};
  for (const auto& q : f) g.quad(q);
  return g;
}

// Sphere without shading normals: flat triangles, exactly closed.
inline Geometry sphere(float cx, float cy, float cz, float r, int rings = 32, int segments = 64) {
  Geometry g;
  for (int i = 0; i <= rings; ++i) {
    float th = float(M_PI) * i / rings;
    for (int j = 0; j <= segments; ++j) {
      float ph = 2 * float(M_PI) * j / segments;
      g.positions.insert(g.positions.end(), {cx + r * std::sin(th) * std::cos(ph), cy + r * std::cos(th), cz - r * std::sin(th) * std::sin(ph)});
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      uint32_t a = uint32_t(i * (segments + 1) + j), b = a + uint32_t(segments + 1);
      if (i != 0) g.indices.insert(g.indices.end(), {a, b, a + 1});
      if (i != rings - 1) g.indices.insert(g.indices.end(), {a + 1, b, b + 1});
    }
  return g;
}

inline Mesh mesh(const Device& d, const Geometry& g, int material) {
  Mesh m = new_mesh(d);
  check(ltnSetMeshBuffer(m.get(), LTN_BUFFER_POSITION, g.positions.data(), g.positions.size() / 3));
  check(ltnSetMeshBuffer(m.get(), LTN_BUFFER_INDEX, g.indices.data(), g.indices.size() / 3));
  m.set("material", material);
  m.commit();
  return m;
}

inline int diffuse(const Device& d, Scene& s, float albedo, float emission = 0) {
  Material m = new_material(d, "diffuse");
  m.set("base_color", albedo, albedo, albedo).set("emission", emission, emission, emission).commit();
  return s.attach(m);
}

// Camera at `eye` looking at `target` (+Y up unless looking along it).
inline Camera look_at(const Device& d, const float eye[3], const float target[3], float fov, float up_z = 0) {
  float f[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
  float fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (float& v : f) v /= fl;
  float up[3] = {0, up_z == 0 ? 1.0f : 0.0f, up_z};
  float r[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]};
  float rl = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  for (float& v : r) v /= rl;
  float u[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
  std::vector<float> m = {r[0], r[1], r[2], 0, u[0], u[1], u[2], 0, -f[0], -f[1], -f[2], 0, eye[0], eye[1], eye[2], 1};
  Camera c = new_camera(d, "perspective");
  c.set("transform", m).set("fov", fov).commit();
  return c;
}

inline Renderer renderer(const Device& d, int w, int h, int spp, int max_depth = 32, uint32_t seed = 0) {
  Renderer r(d);
  r.set("integrator", "path");  // the analytic checks are of the unbiased path tracer
  r.set("width", w).set("height", h).set("spp", spp).set("path.max_depth", max_depth).set("seed", int64_t(seed));
  r.commit();
  return r;
}

struct ImageStats {
  double mean[3] = {0, 0, 0};
  double min = 1e30, max = -1e30;
};
inline ImageStats stats(const std::vector<float>& rgba) {
  ImageStats s;
  size_t n = rgba.size() / 4;
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      s.mean[c] += rgba[4 * i + c] / double(n);
      s.min = std::min(s.min, double(rgba[4 * i + c]));
      s.max = std::max(s.max, double(rgba[4 * i + c]));
    }
  return s;
}

inline std::string scenes_dir() { return LANTERN_SCENES_DIR; }

// The calling thread's first error message since the last call (and clears
// it); its code into *code when asked.
inline std::string take_error(LTNError* code = nullptr) {
  const char* m = nullptr;
  LTNError e = ltnGetError(&m);
  if (code) *code = e;
  return m ? m : "";
}

}  // namespace test
