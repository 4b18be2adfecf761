// The editable scene: what a host (glTF loader, C API buffers, Blender) fills
// in. Nothing here is fast; Scene::commit() validates it and flattens it into
// the arrays and Embree BVH the renderer reads (see scene/scene.h).
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "math/vec.h"

namespace lantern {

// The BSDFs of Blender's shader nodes, which Lantern matches one to one:
//   Diffuse: Lambert (Blender's Diffuse BSDF at roughness 0);
//   Glossy: GGX reflection tinted by base_color, no Fresnel (Glossy BSDF;
//     roughness 0 is a perfect mirror);
//   Glass: a smooth or GGX-rough dielectric tinted by base_color (Glass BSDF);
//   Principled: Blender 3.4's Principled BSDF (v1): a diffuse base with a
//     dielectric specular layer, metallic and transmission mixed in;
//   PrincipledV2: Blender 4.x's Principled BSDF (v2, Cycles 4.2): sheen over
//     coat over a base of metal, glass and a specular layer over diffuse,
//     with multiple-scattering GGX (shading/principled_v2.h).
// glTF materials are Principled; Lantern's own scenes name the others.
enum class MaterialKind : uint8_t { Diffuse = 0, Glossy = 1, Glass = 2, Principled = 3, PrincipledV2 = 4 };

// Principled v2's inputs that the v1 kind lacks, with Blender 4.x's names
// (snake_case) and defaults. Base Color, Metallic, Roughness, IOR,
// Transmission Weight, Emission, Alpha and the textures are MaterialDesc's
// own fields, read as the v1 kind reads them.
struct PrincipledV2Inputs {
  float specular_ior_level = 0.5f;  // [0, 1]: F0 of the IOR x 2 x this (0.5: the IOR's own, 0: no specular layer)
  Vec3 specular_tint{1, 1, 1};      // dielectric F0 tint; metals' tint at grazing angles (F82)
  float coat_weight = 0;            // [0, 1]
  float coat_roughness = 0.03f;     // [0, 1]
  float coat_ior = 1.5f;            // >= 1
  Vec3 coat_tint{1, 1, 1};          // colour at normal incidence of what passes the coat (absorption)
  float sheen_weight = 0;           // [0, 1]
  float sheen_roughness = 0.5f;     // [0, 1]
  Vec3 sheen_tint{1, 1, 1};
  float subsurface_weight = 0;      // [0, 1]: rendered as diffuse until random-walk subsurface exists
};

// Where a texture is read: glTF's KHR_texture_transform (uv' = T R S uv).
struct TextureTransform {
  Vec2 offset{0, 0}, scale{1, 1};
  float rotation = 0;  // radians, counter-clockwise in uv
  Vec2 apply(Vec2 uv) const {
    float c = std::cos(rotation), s = std::sin(rotation);
    Vec2 q{uv.x * scale.x, uv.y * scale.y};
    return {c * q.x + s * q.y + offset.x, -s * q.x + c * q.y + offset.y};
  }
  // How a uv difference transforms (the offset left out): texture footprints.
  Vec2 apply_vector(Vec2 d) const {
    float c = std::cos(rotation), s = std::sin(rotation);
    Vec2 q{d.x * scale.x, d.y * scale.y};
    return {c * q.x + s * q.y, -s * q.x + c * q.y};
  }
};

// A material's texture: which texture, read through which uv set (glTF's
// TEXCOORD_n, n = 0 or 1) and KHR_texture_transform.
struct TextureRef {
  int32_t texture = -1;  // index into SceneDesc::textures; -1: none
  uint8_t uv_set = 0;
  TextureTransform transform;
  bool valid() const { return texture >= 0; }
};

// glTF's alphaMode: opaque, a cutout at alpha_cutoff, or a see-through
// surface, rendered as stochastic transparency (a ray passes with
// probability 1 - alpha, so the average over rays is the blend).
enum class AlphaMode : uint8_t { Opaque = 0, Mask = 1, Blend = 2 };

struct MaterialDesc {
  std::string name;
  MaterialKind kind = MaterialKind::Diffuse;
  Vec3 base_color{0.8f, 0.8f, 0.8f};  // albedo, glossy reflectance or glass tint
  TextureRef base_color_texture;       // multiplies base_color; its alpha multiplies `alpha`
  TextureRef metallic_roughness_texture;  // glTF's: G multiplies roughness, B metallic (linear)
  TextureRef normal_texture;           // tangent-space normal map (linear, +Y up: glTF and Blender)
  float normal_scale = 1;              // scales the map's X and Y
  TextureRef emission_texture;         // multiplies emission (sRGB colour)
  TextureRef transmission_texture;     // R multiplies transmission (KHR_materials_transmission, linear)
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha = 1;                     // coverage, times the base colour texture's alpha
  float alpha_cutoff = 0.5f;           // Mask: covered where alpha >= alpha_cutoff
  float roughness = 0;                 // [0, 1]; alpha = roughness^2 (Glossy, Glass, Principled, PrincipledV2)
  float metallic = 0;                  // Principled, PrincipledV2: [0, 1]
  float specular = 0.5f;               // Principled: [0, 1], F0 = 0.08 x specular for dielectrics
  float transmission = 0;              // Principled: [0, 1]; PrincipledV2: Transmission Weight
  float transmission_roughness = 0;    // Principled: [0, 1]
  float ior = 1.5f;                    // Glass, Principled transmission, Principled v2
  Vec3 emission{0, 0, 0};              // emitted radiance (W/m^2/sr), both sides, as Cycles
  PrincipledV2Inputs v2;               // PrincipledV2
};

// How uv outside [0, 1] reads a texture (glTF sampler wrapS / wrapT).
enum class TextureWrap : uint8_t { Repeat = 0, Clamp = 1, Mirror = 2 };

// A texture's texels, already decoded to linear RGB floats, rows top to bottom.
struct TextureDesc {
  std::string name;
  int width = 0, height = 0;
  std::vector<float> rgb;    // width * height * 3
  std::vector<float> alpha;  // width * height, or empty: opaque
  TextureWrap wrap_u = TextureWrap::Repeat, wrap_v = TextureWrap::Repeat;
  bool nearest = false;      // glTF magFilter NEAREST: no bilinear filtering (and no MIP levels)
  bool mipmaps = true;       // minified lookups filter MIP levels (glTF minFilter NEAREST or LINEAR: no)
  // Texels still sRGB-encoded: decoded after filtering, as Cycles does for
  // 8-bit colour images (filtering encoded values keeps edges as dark as
  // Blender shows them).
  bool srgb = false;
};

struct MeshDesc {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;     // empty or one per position
  std::vector<Vec2> uvs;         // empty or one per position (TEXCOORD_0)
  std::vector<Vec2> uvs1;        // empty or one per position (TEXCOORD_1)
  std::vector<uint32_t> indices; // three per triangle
  std::vector<uint32_t> materials;  // empty (all use material 0 of the mesh) or one per triangle
  uint32_t material = 0;            // used when `materials` is empty
  Transform transform;              // object to world
};

enum class LightKind : uint8_t { Mesh = 0, Point = 1, Spot = 2, Rect = 3, Disk = 4, Sun = 5 };

struct LightDesc {
  std::string name;
  LightKind kind = LightKind::Point;
  Vec3 color{1, 1, 1};
  // point/spot: radiant intensity (W/sr); rect/disk: radiance (W/m^2/sr);
  // sun: irradiance (W/m^2) perpendicular to the light.
  float strength = 1.0f;
  Vec3 position{0, 0, 0};
  Vec3 direction{0, 0, -1};  // spot axis, area normal (emitting side), sun: the way light travels
  Vec3 up{0, 1, 0};          // orients rect/disk: size_y runs along it
  float radius = 0;          // point/spot sphere radius (0: a true point)
  float size_x = 1, size_y = 1;  // rect: edge lengths; disk/ellipse: diameters
  float spot_size = 0.785398f;   // full cone angle (Blender's spot_size)
  float spot_blend = 0.15f;      // Blender's spot_blend
  bool spot_axis_cosine = true;  // the cone mask times the cosine to the axis: Cycles 3.x; 4.0+ leaves it out
  float angle = 0.0f;            // sun: angular diameter (radians)
};

enum class SensorFit : uint8_t { Auto = 0, Horizontal = 1, Vertical = 2 };

struct CameraDesc {
  bool orthographic = false;
  Transform to_world;        // camera looks down its -Z, +Y up (glTF and Blender)
  float fov = 0.6911f;       // angle across the fitted side (radians)
  SensorFit fit = SensorFit::Auto;
  float ortho_size = 2.0f;   // orthographic: extent of the fitted side (Blender ortho_scale)
  float shift_x = 0, shift_y = 0;  // Blender's lens shift, in units of the fitted side
  float aspect = 0;          // width/height the camera was designed for (0: unknown)
  float near_clip = 0.0f;
};

struct SceneDesc {
  std::vector<MaterialDesc> materials;
  std::vector<TextureDesc> textures;
  std::vector<MeshDesc> meshes;
  std::vector<LightDesc> lights;
  CameraDesc camera;
  bool has_camera = false;
  Vec3 world_color{0, 0, 0};  // constant radiance of the background
  std::vector<std::string> gltf_extensions;  // what the glTF files loaded into it use (for `lantern info`)
};

}  // namespace lantern
