#include "render/passes.h"

#include "scene/scene.h"
#include "shading/bsdf.h"
#include "shading/shading_point.h"

namespace lantern {

const char* pass_name(PassKind k) {
  switch (k) {
    case PassKind::Z: return "z";
    case PassKind::Normal: return "normal";
    case PassKind::Albedo: return "albedo";
  }
  return "";
}

int pass_channels(PassKind k) { return k == PassKind::Z ? 1 : 3; }

void first_hit_passes(const Scene& scene, const Ray& camera_ray, Vec3 forward, float out[kPassFloats]) {
  for (int i = 0; i < kPassFloats; ++i) out[i] = 0;
  SurfaceHit hit;
  if (!scene.intersect(camera_ray, hit)) {
    out[0] = 1e10f;
    return;
  }
  out[0] = dot(hit.p - camera_ray.o, forward);
  const Vec3 n = dot(hit.ns, camera_ray.d) > 0 ? -hit.ns : hit.ns;
  out[1] = n.x, out[2] = n.y, out[3] = n.z;
  if (hit.is_area_light) return;
  const Vec3 albedo = shading_point(scene, hit).base_color;
  out[4] = albedo.x, out[5] = albedo.y, out[6] = albedo.z;
}

}  // namespace lantern
