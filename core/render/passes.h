// First-hit passes for the compositor and the denoiser (Open Image Denoise
// takes albedo and normal): what each camera ray meets first, averaged over
// a pixel's samples as the image is. Rendered only when asked for
// (use_pass_z, use_pass_normal, use_pass_albedo): one more ray per sample.
#pragma once
#include "math/vec.h"

namespace lantern {

class Scene;
struct Ray;

enum class PassKind : int { Z = 0, Normal = 1, Albedo = 2 };
constexpr int kPassKinds = 3;
const char* pass_name(PassKind k);  // "z", "normal", "albedo"
int pass_channels(PassKind k);      // 1, 3, 3
// The z, normal and albedo values in one place, at offsets 0, 1 and 4.
constexpr int kPassFloats = 7;
constexpr int pass_offset(PassKind k) { return k == PassKind::Z ? 0 : k == PassKind::Normal ? 1 : 4; }

// The first hit of `ray`: z (its depth along the camera's view axis
// `forward`, as Blender's Z pass; 1e10 where it meets nothing), the world
// shading normal turned towards the camera, and the albedo (the material's
// base colour there, textures included; 0 on a lamp or nothing).
void first_hit_passes(const Scene& scene, const Ray& ray, Vec3 forward, float out[kPassFloats]);

}  // namespace lantern
