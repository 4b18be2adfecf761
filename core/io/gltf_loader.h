// glTF 2.0 -> SceneDesc (tinygltf). Materials are Blender's Principled BSDF
// (metallic, roughness, KHR_materials_transmission / _ior / _specular), or
// the Diffuse, Glossy or Glass BSDF Lantern's own scenes name in
// extras.lantern_bsdf; baseColorFactor x texture. emissiveFactor x
// KHR_materials_emissive_strength -> emitted radiance. KHR_lights_punctual: I cd -> I/683 W/sr, E lux ->
// E/683 W/m^2 (what Blender's importer does).
#pragma once
#include <string>

#include "scene/scene_desc.h"
#include "util/error.h"

namespace lantern {

struct GltfLoadOptions {
  std::string camera;  // node or camera name; empty: the first camera
  Transform transform;  // places the whole file: applied after its node transforms
};

// Appends the file's content to `scene`. Throws Error naming what is wrong.
void load_gltf(const std::string& path, const GltfLoadOptions& options, const Warnings& warnings, SceneDesc& scene);

// The same from bytes in memory (.gltf JSON or .glb); relative URIs resolve
// against base_dir. The fuzz target's entry point.
void load_gltf_memory(const unsigned char* data, size_t size, const std::string& base_dir, const GltfLoadOptions& options,
                      const Warnings& warnings, SceneDesc& scene);

// Whether Lantern honours a glTF extension (the others are named in a warning).
bool gltf_extension_supported(const std::string& name);

// A camera that frames the scene's bounds, for files without one.
CameraDesc default_camera(const SceneDesc& scene);

}  // namespace lantern
