// The shading context of a surface hit, and the one step every kind of
// path (camera paths, importons, photons) takes through a specular surface.
#pragma once
#include "math/vec.h"

namespace lantern {

class Scene;
class Sampler;
struct Ray;
struct SurfaceHit;
struct ShadingPoint;

// The shading context of a hit: material, textured base colour, normals.
ShadingPoint shading_point(const Scene& scene, const SurfaceHit& hit);

// Follows a specular (delta) bounce at `hit`: picks the lobe, multiplies
// `weight` by it and moves `ray` on. False when the path is absorbed (or its
// weight became black). Camera paths, importons and photons all pass through
// mirrors and glass this way.
bool follow_specular(const SurfaceHit& hit, const ShadingPoint& sp, Sampler& sampler, Vec3& weight, Ray& ray);

}  // namespace lantern
