#include "io/gltf_loader.h"

#include <stb_image.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <tuple>

#include "io/gltf_validate.h"
#include "io/image_io.h"
#include "util/memory.h"

namespace lantern {

namespace {

using tinygltf::Accessor;
using tinygltf::Model;

// Honoured extensions (the rest are named in one warning each).
// KHR_mesh_quantization widens the component types attributes may use
// (io/gltf_validate.cpp); read_floats decodes them all.
const std::set<std::string> kSupportedExtensions = {"KHR_materials_transmission", "KHR_materials_ior",
                                                    "KHR_materials_emissive_strength", "KHR_lights_punctual",
                                                    "KHR_materials_specular", "KHR_texture_transform",
                                                    "KHR_mesh_quantization"};

// stb_image (which tinygltf decodes with) allocates whatever size an image's
// header declares, and several of the formats it accepts fill that size from
// a few bytes (RLE, or a JPEG read past its end): a 10 kB .glb that
// tests/fuzz made asked for 3 GB and 19 s. So the header is read first, and
// an image is not decoded if it would exceed the memory budget, or if its
// pixels would outnumber its bytes by more than 4096 to 1 beyond 16 MiB
// (deflate, PNG's compression, stops near 1032 to 1). It is then left
// undecoded, with a warning, like any image stb cannot read.
bool load_image_checked(tinygltf::Image* image, int index, std::string* err, std::string* warn, const unsigned char* bytes,
                        int size) {
  int w = 0, h = 0, components = 0;
  if (stbi_info_from_memory(bytes, size, &w, &h, &components)) {
    double pixel_bytes = double(w) * h * components * (stbi_is_16_bit_from_memory(bytes, size) ? 2 : 1);
    std::string what = "image " + std::to_string(index) + " (" + std::to_string(w) + " x " + std::to_string(h) + ")";
    try {
      // 8-bit texels become float RGB and alpha, in the description and the scene.
      check_scene_allocation(double(w) * h * 16 * 2 + pixel_bytes, what, "the image's resolution");
      if (pixel_bytes > 16.0 * (1 << 20) && pixel_bytes > 4096.0 * size)
        throw Error(ErrorCode::InvalidScene, what + " declares " + std::to_string(int64_t(pixel_bytes)) +
                                                 " bytes of pixels in only " + std::to_string(size) +
                                                 " bytes, more than a PNG or JPEG can hold");
    } catch (const Error& e) {
      if (warn) *warn += std::string(e.what()) + ": not decoded\n";
      image->image.clear();
      return true;  // an undecoded image: its textures are ignored, with a warning
    }
  }
  return tinygltf::LoadImageData(image, index, err, warn, 0, 0, bytes, size, nullptr);
}

class Loader {
 public:
  Loader(const Model& model, const GltfLoadOptions& options, const Warnings& warnings, SceneDesc& scene)
      : m_(model), options_(options), warnings_(warnings), scene_(scene) {}

  void load() {
    // The specification's rules first (indices, byte ranges, accessor
    // types, extensionsRequired), so that what follows may rely on them.
    validate_gltf(m_, [this](const std::string& w) { warn_once(w); });
    for (const std::string& e : m_.extensionsUsed) {
      if (!kSupportedExtensions.count(e)) warn_once("ignoring extension " + e);
      if (std::find(scene_.gltf_extensions.begin(), scene_.gltf_extensions.end(), e) == scene_.gltf_extensions.end())
        scene_.gltf_extensions.push_back(e);
    }
    if (!m_.animations.empty()) warn_once("ignoring animations: rendering the rest pose");
    if (!m_.skins.empty()) warn_once("ignoring skins: meshes are rendered unskinned");
    material_base_ = uint32_t(scene_.materials.size());
    for (size_t i = 0; i < m_.materials.size(); ++i) scene_.materials.push_back(material(m_.materials[i], i));
    std::vector<int> roots;
    if (!m_.scenes.empty()) {
      int s = m_.defaultScene >= 0 ? m_.defaultScene : 0;  // validate_gltf refused one past the end
      roots = m_.scenes[s].nodes;
    } else {
      std::vector<bool> is_child(m_.nodes.size(), false);
      for (const auto& n : m_.nodes)
        for (int c : n.children)
          if (c >= 0 && size_t(c) < m_.nodes.size()) is_child[c] = true;
      for (size_t i = 0; i < m_.nodes.size(); ++i)
        if (!is_child[i]) roots.push_back(int(i));
    }
    std::vector<bool> visiting(m_.nodes.size(), false);
    for (int r : roots) visit(r, options_.transform, visiting, 0);
    if (!options_.camera.empty() && !camera_found_)
      throw Error(ErrorCode::InvalidArgument, "no camera named '" + options_.camera + "' in the file" +
                                                  (camera_names_.empty() ? " (it has none)" : " (it has: " + camera_names_ + ")"));
  }

 private:
  void warn_once(const std::string& message) {
    if (warned_.insert(message).second) warnings_.warn(message);
  }

  static Transform node_transform(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
      float v[16];
      for (int i = 0; i < 16; ++i) v[i] = float(n.matrix[i]);
      return Transform::from_column_major(v);
    }
    Transform t, r, s;
    if (n.translation.size() == 3)
      for (int i = 0; i < 3; ++i) t.m[3][i] = float(n.translation[i]);
    if (n.rotation.size() == 4) {
      float x = float(n.rotation[0]), y = float(n.rotation[1]), z = float(n.rotation[2]), w = float(n.rotation[3]);
      // rotation matrix of the unit quaternion (x, y, z, w), column-major
      r.m[0][0] = 1 - 2 * (y * y + z * z);
      r.m[0][1] = 2 * (x * y + z * w);
      r.m[0][2] = 2 * (x * z - y * w);
      r.m[1][0] = 2 * (x * y - z * w);
      r.m[1][1] = 1 - 2 * (x * x + z * z);
      r.m[1][2] = 2 * (y * z + x * w);
      r.m[2][0] = 2 * (x * z + y * w);
      r.m[2][1] = 2 * (y * z - x * w);
      r.m[2][2] = 1 - 2 * (x * x + y * y);
    }
    if (n.scale.size() == 3)
      for (int i = 0; i < 3; ++i) s.m[i][i] = float(n.scale[i]);
    return t * r * s;
  }

  void visit(int index, const Transform& parent, std::vector<bool>& visiting, int depth) {
    if (index < 0 || size_t(index) >= m_.nodes.size())
      throw Error(ErrorCode::InvalidScene, "nodes: node index " + std::to_string(index) + " is out of range");
    if (visiting[index] || depth > 10000)
      throw Error(ErrorCode::InvalidScene, "nodes[" + std::to_string(index) + "]: part of a cycle in the node hierarchy (glTF nodes form strict trees)");
    visiting[index] = true;
    const tinygltf::Node& n = m_.nodes[index];
    Transform world = parent * node_transform(n);
    if (n.mesh >= 0) {
      if (size_t(n.mesh) >= m_.meshes.size())
        throw Error(ErrorCode::InvalidScene, "nodes[" + std::to_string(index) + "].mesh: names mesh " + std::to_string(n.mesh) + ", which does not exist");
      const tinygltf::Mesh& mesh = m_.meshes[n.mesh];
      for (size_t p = 0; p < mesh.primitives.size(); ++p) primitive(n.mesh, p, world);
    }
    if (n.camera >= 0) camera(n, world);
    auto ext = n.extensions.find("KHR_lights_punctual");
    if (ext != n.extensions.end() && ext->second.Has("light")) light(ext->second.Get("light").GetNumberAsInt(), world);
    for (int c : n.children) visit(c, world, visiting, depth + 1);
    visiting[index] = false;
  }

  // --- accessors ------------------------------------------------------------
  // Reads an accessor as `comps` floats per element, applying byteStride,
  // normalisation and sparse substitution, with every byte range checked.
  std::vector<float> read_floats(int index, int comps, const char* what) {
    const Accessor& a = accessor(index, what);
    int n = tinygltf::GetNumComponentsInType(a.type);
    if (n != comps)
      throw Error(ErrorCode::InvalidScene, "accessors[" + std::to_string(index) + "].type: " + what + " accessor has " +
                                               std::to_string(n) + " components, expected " + std::to_string(comps));
    if (a.bufferView < 0)  // no data: zeros (plus sparse values), sized by `count` alone
      check_scene_allocation(double(a.count) * comps * 4, std::string(what) + " accessor " + std::to_string(index) + " of count " +
                                 std::to_string(a.count) + " without a bufferView", "its count");
    std::vector<float> out;
    auto convert = [&](const unsigned char* src, int ctype, float* dst) {
      for (int c = 0; c < comps; ++c) {
        switch (ctype) {
          case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float v;
            std::memcpy(&v, src + 4 * c, 4);
            dst[c] = v;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: dst[c] = src[c] / (a.normalized ? 255.0f : 1.0f); break;
          case TINYGLTF_COMPONENT_TYPE_BYTE: dst[c] = a.normalized ? std::max(int8_t(src[c]) / 127.0f, -1.0f) : float(int8_t(src[c])); break;
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, src + 2 * c, 2);
            dst[c] = v / (a.normalized ? 65535.0f : 1.0f);
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t v;
            std::memcpy(&v, src + 2 * c, 2);
            dst[c] = a.normalized ? std::max(v / 32767.0f, -1.0f) : float(v);
            break;
          }
          default:
            throw Error(ErrorCode::InvalidScene, "accessors[" + std::to_string(index) + "].componentType: " + what + " accessor has unsupported component type " + std::to_string(ctype));
        }
      }
    };
    int csize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (csize <= 0) throw Error(ErrorCode::InvalidScene, "accessors[" + std::to_string(index) + "].componentType: " + what + " accessor has an invalid component type");
    if (a.bufferView >= 0) {
      size_t stride;
      const unsigned char* base = view_data(a.bufferView, a.byteOffset, a.count, size_t(csize) * comps, what, index, stride);
      out.resize(a.count * size_t(comps));  // only now: the file holds that many elements
      for (size_t i = 0; i < a.count; ++i) convert(base + i * stride, a.componentType, &out[i * comps]);
    } else {
      out.assign(a.count * size_t(comps), 0.0f);
    }
    if (a.sparse.isSparse) {
      const auto& sp = a.sparse;
      std::vector<uint32_t> idx = read_uint_view(sp.indices.bufferView, sp.indices.byteOffset, sp.indices.componentType, size_t(sp.count), what, index);
      size_t stride;
      const unsigned char* vals = view_data(sp.values.bufferView, sp.values.byteOffset, size_t(sp.count), size_t(csize) * comps, what, index, stride);
      stride = size_t(csize) * comps;  // sparse values are tightly packed
      for (size_t i = 0; i < idx.size(); ++i) {
        if (idx[i] >= a.count)
          throw Error(ErrorCode::InvalidScene, "accessors[" + std::to_string(index) + "].sparse.indices: sparse index " + std::to_string(idx[i]) +
                                                   " is out of range (count " + std::to_string(a.count) + ")");
        // "The indices MUST form a strictly increasing sequence" (3.6.2.3):
        // a repeated index would leave which value wins to the reader.
        if (i > 0 && idx[i] <= idx[i - 1])
          throw Error(ErrorCode::InvalidScene, "accessors[" + std::to_string(index) + "].sparse.indices: sparse index " +
                                                   std::to_string(idx[i]) + " follows " + std::to_string(idx[i - 1]) +
                                                   " (they must be strictly increasing)");
        convert(vals + i * stride, a.componentType, &out[size_t(idx[i]) * comps]);
      }
    }
    return out;
  }

  std::vector<uint32_t> read_indices(int index) {
    const Accessor& a = accessor(index, "index");
    if (a.type != TINYGLTF_TYPE_SCALAR) throw Error(ErrorCode::InvalidScene, "accessors[" + std::to_string(index) + "].type: index accessor is not SCALAR");
    if (a.sparse.isSparse) {
      std::vector<float> f = read_floats(index, 1, "index");
      return std::vector<uint32_t>(f.begin(), f.end());
    }
    if (a.bufferView < 0) {
      check_scene_allocation(double(a.count) * 4, "index accessor " + std::to_string(index) + " of count " + std::to_string(a.count) +
                                                      " without a bufferView", "its count");
      return std::vector<uint32_t>(a.count, 0);
    }
    std::vector<uint32_t> out = read_uint_view(a.bufferView, a.byteOffset, a.componentType, a.count, "index", index);
    // "indices accessor MUST NOT contain the maximum possible value for the
    // component type used" (3.7.2.1): graphics APIs read it as a primitive
    // restart, so whether the author meant a vertex or a cut is unknown.
    const uint32_t restart = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 0xffu
                             : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 0xffffu
                                                                                         : 0xffffffffu;
    for (size_t i = 0; i < out.size(); ++i)
      if (out[i] == restart)
        throw Error(ErrorCode::InvalidScene, "accessors[" + std::to_string(index) + "]: index " + std::to_string(i) + " is " +
                                                 std::to_string(restart) + ", the largest value of its component type, which "
                                                 "glTF reserves (primitive restart)");
    return out;
  }

  std::vector<uint32_t> read_uint_view(int view, size_t offset, int ctype, size_t count, const char* what, int index) {
    int csize = tinygltf::GetComponentSizeInBytes(uint32_t(ctype));
    if (ctype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ctype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        ctype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      throw Error(ErrorCode::InvalidScene, "accessors[" + std::to_string(index) + "]: " + what + " indices must be unsigned byte, short or int");
    size_t stride;
    const unsigned char* base = view_data(view, offset, count, size_t(csize), what, index, stride);
    std::vector<uint32_t> out(count);
    for (size_t i = 0; i < count; ++i) {
      const unsigned char* s = base + i * stride;
      if (csize == 1) out[i] = s[0];
      else if (csize == 2) {
        uint16_t v;
        std::memcpy(&v, s, 2);
        out[i] = v;
      } else std::memcpy(&out[i], s, 4);
    }
    return out;
  }

  const Accessor& accessor(int index, const char* what) {
    if (index < 0 || size_t(index) >= m_.accessors.size())
      throw Error(ErrorCode::InvalidScene, "accessors: " + std::string(what) + " accessor " + std::to_string(index) + " does not exist");
    return m_.accessors[index];
  }

  const unsigned char* view_data(int view, size_t offset, size_t count, size_t elem, const char* what, int index, size_t& stride) {
    if (view < 0 || size_t(view) >= m_.bufferViews.size())
      throw Error(ErrorCode::InvalidScene, "accessors[" + std::to_string(index) + "].bufferView: " + what + " accessor names bufferView " + std::to_string(view) + ", which does not exist");
    const tinygltf::BufferView& bv = m_.bufferViews[view];
    if (bv.buffer < 0 || size_t(bv.buffer) >= m_.buffers.size())
      throw Error(ErrorCode::InvalidScene, "bufferViews[" + std::to_string(view) + "].buffer: names a buffer that does not exist");
    const unsigned char* bytes = view_bytes(view);
    if (bv.byteStride && bv.byteStride < elem)
      throw Error(ErrorCode::InvalidScene, "bufferViews[" + std::to_string(view) + "].byteStride: byteStride " + std::to_string(bv.byteStride) +
                                               ", less than one element (" + std::to_string(elem) + " bytes) of " + what + " accessor " +
                                               std::to_string(index));
    stride = bv.byteStride ? bv.byteStride : elem;
    // Overflow-safe form of offset + (count - 1) * stride + elem <= byteLength.
    bool fits = count == 0 || (offset <= bv.byteLength && elem <= bv.byteLength - offset &&
                               count - 1 <= (bv.byteLength - offset - elem) / stride);
    if (!fits)
      throw Error(ErrorCode::InvalidScene, "accessors[" + std::to_string(index) + "].count: " + what + " accessor reads past the end of bufferView " +
                                               std::to_string(view) + " (truncated or short .bin?)");
    return bytes + offset;
  }

  // A bufferView's bytes, once it is known to lie inside its buffer.
  const unsigned char* view_bytes(int view) {
    if (view < 0 || size_t(view) >= m_.bufferViews.size())
      throw Error(ErrorCode::InvalidScene, "bufferViews: bufferView " + std::to_string(view) + " does not exist");
    const tinygltf::BufferView& bv = m_.bufferViews[view];
    if (bv.buffer < 0 || size_t(bv.buffer) >= m_.buffers.size())
      throw Error(ErrorCode::InvalidScene, "bufferViews[" + std::to_string(view) + "].buffer: names a buffer that does not exist");
    const std::vector<unsigned char>& data = m_.buffers[bv.buffer].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
      throw Error(ErrorCode::InvalidScene, "bufferViews[" + std::to_string(view) + "].byteLength: the view lies past the end of buffer " +
                                               std::to_string(bv.buffer) + " (truncated or short .bin?)");
    return data.data() + bv.byteOffset;
  }

  // --- scene content --------------------------------------------------------
  void primitive(int mesh_index, size_t p, const Transform& world) {
    const tinygltf::Mesh& mesh = m_.meshes[size_t(mesh_index)];
    const tinygltf::Primitive& prim = mesh.primitives[p];
    const std::string path = "meshes[" + std::to_string(mesh_index) + "].primitives[" + std::to_string(p) + "]";
    int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      warn_once("skipping points and lines primitives (Lantern renders triangles)");
      return;
    }
    auto pos = prim.attributes.find("POSITION");
    // "When positions are not specified, client implementations SHOULD skip
    // primitive's rendering" (the specification, 3.7.2.1).
    if (pos == prim.attributes.end()) {
      warn_once(path + ".attributes: no POSITION: skipping the primitive, as the specification asks");
      return;
    }
    MeshDesc d;
    d.name = mesh.name.empty() ? "mesh" : mesh.name;
    d.transform = world;
    std::vector<float> P = read_floats(pos->second, 3, "POSITION");
    for (size_t i = 0; i + 2 < P.size(); i += 3) d.positions.push_back({P[i], P[i + 1], P[i + 2]});
    auto nrm = prim.attributes.find("NORMAL");
    if (nrm != prim.attributes.end()) {
      std::vector<float> N = read_floats(nrm->second, 3, "NORMAL");
      if (N.size() == P.size())
        for (size_t i = 0; i + 2 < N.size(); i += 3) d.normals.push_back({N[i], N[i + 1], N[i + 2]});
      else warn_once("ignoring NORMAL accessors whose count differs from POSITION");
    }
    for (auto [name, uvs] : {std::pair<const char*, std::vector<Vec2>*>{"TEXCOORD_0", &d.uvs}, {"TEXCOORD_1", &d.uvs1}}) {
      auto uv = prim.attributes.find(name);
      if (uv == prim.attributes.end()) continue;
      std::vector<float> T = read_floats(uv->second, 2, name);
      if (T.size() / 2 == d.positions.size())
        for (size_t i = 0; i + 1 < T.size(); i += 2) uvs->push_back({T[i], T[i + 1]});
      else warn_once(std::string("ignoring ") + name + " accessors whose count differs from POSITION");
    }
    for (const auto& [name, accessor_index] : prim.attributes) {
      (void)accessor_index;
      if (name.rfind("TEXCOORD_", 0) == 0 && name != "TEXCOORD_0" && name != "TEXCOORD_1")
        warn_once("ignoring " + name + " (Lantern keeps TEXCOORD_0 and TEXCOORD_1)");
      else if (name.rfind("COLOR_", 0) == 0) warn_once("ignoring vertex colours (" + name + ")");
      else if (name == "TANGENT") warn_once("ignoring TANGENT: normal maps use tangents generated from the uv layout, as Blender's importer does");
    }
    std::vector<uint32_t> idx;
    if (prim.indices >= 0) idx = read_indices(prim.indices);
    else
      for (uint32_t i = 0; i < d.positions.size(); ++i) idx.push_back(i);
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (idx.size() % 3) warn_once("ignoring trailing indices that do not form a whole triangle");
      idx.resize(idx.size() / 3 * 3);
      d.indices = std::move(idx);
    } else {
      for (size_t i = 2; i < idx.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
          bool odd = i % 2;
          d.indices.insert(d.indices.end(), {idx[i - 2], odd ? idx[i] : idx[i - 1], odd ? idx[i - 1] : idx[i]});
        } else {
          d.indices.insert(d.indices.end(), {idx[0], idx[i - 1], idx[i]});
        }
      }
    }
    if (prim.material >= 0) {
      if (size_t(prim.material) >= m_.materials.size())
        throw Error(ErrorCode::InvalidScene, path + ".material: names material " + std::to_string(prim.material) + ", which does not exist");
      d.material = material_base_ + uint32_t(prim.material);
    } else {
      d.material = default_material();
    }
    scene_.meshes.push_back(std::move(d));
  }

  uint32_t default_material() {
    if (default_material_ < 0) {
      // glTF's default material (the specification, "Default Material"):
      // base colour 1, metallic 1, roughness 1.
      MaterialDesc m;
      m.name = "glTF default";
      m.kind = MaterialKind::Principled;
      m.base_color = Vec3(1.0f);
      m.metallic = 1;
      m.roughness = 1;
      default_material_ = int(scene_.materials.size());
      scene_.materials.push_back(m);
    }
    return uint32_t(default_material_);
  }

  static double ext_number(const tinygltf::ExtensionMap& ext, const char* name, const char* key, double fallback) {
    auto it = ext.find(name);
    if (it == ext.end() || !it->second.Has(key)) return fallback;
    const tinygltf::Value& v = it->second.Get(key);
    return v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : fallback;
  }

  // glTF's metallic-roughness material is Blender's Principled BSDF (what
  // Blender's importer builds): roughnessFactor, metallicFactor,
  // KHR_materials_transmission, KHR_materials_ior and KHR_materials_specular
  // (F0 = ((ior - 1) / (ior + 1))^2 x specularFactor; Principled Specular =
  // F0 / 0.08, so the glTF default F0 = 0.04 is Specular 0.5). Lantern's own
  // scenes name Blender's other BSDFs in extras.lantern_bsdf ("diffuse",
  // "glossy", "glass"), which the Cycles references rebuild the same way,
  // and "principled_v2" for Blender 4.x's Principled (the references run
  // Blender 3.4, which has no v2 to rebuild it with).
  MaterialDesc material(const tinygltf::Material& g, size_t index) {
    MaterialDesc m;
    m.name = g.name;
    const auto& pbr = g.pbrMetallicRoughness;
    // The schema bounds these factors to [0, 1]; one outside is clamped
    // below, which is said, not done silently.
    const std::string path = "materials[" + std::to_string(index) + "].pbrMetallicRoughness.";
    auto bounded = [&](const std::string& name, double v) {
      if (!(v >= 0 && v <= 1)) warn_once(path + name + ": " + std::to_string(v) + " is outside [0, 1]: clamped");
    };
    bounded("roughnessFactor", pbr.roughnessFactor);
    bounded("metallicFactor", pbr.metallicFactor);
    if (pbr.baseColorFactor.size() >= 3) m.base_color = {float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]), float(pbr.baseColorFactor[2])};
    auto unit = [](double v) { return float(std::isfinite(v) ? std::min(1.0, std::max(0.0, v)) : 0.0); };
    if (g.alphaMode == "MASK" || g.alphaMode == "BLEND") {
      m.alpha_mode = g.alphaMode == "MASK" ? AlphaMode::Mask : AlphaMode::Blend;
      m.alpha = pbr.baseColorFactor.size() == 4 ? unit(pbr.baseColorFactor[3]) : 1.0f;
      m.alpha_cutoff = unit(g.alphaCutoff);
    } else if (g.alphaMode != "OPAQUE" && !g.alphaMode.empty()) {
      warn_once("material '" + g.name + "': unknown alphaMode '" + g.alphaMode + "': rendering it opaque");
    }
    m.kind = MaterialKind::Principled;
    m.roughness = unit(pbr.roughnessFactor);
    m.metallic = unit(pbr.metallicFactor);
    m.transmission = unit(ext_number(g.extensions, "KHR_materials_transmission", "transmissionFactor", 0.0));
    m.ior = float(ext_number(g.extensions, "KHR_materials_ior", "ior", 1.5));
    float f0 = (m.ior - 1) / (m.ior + 1);
    f0 *= f0 * float(ext_number(g.extensions, "KHR_materials_specular", "specularFactor", 1.0));
    m.specular = unit(f0 / 0.08f);
    if (g.extras.Has("lantern_bsdf")) {
      std::string bsdf = g.extras.Get("lantern_bsdf").IsString() ? g.extras.Get("lantern_bsdf").Get<std::string>() : "";
      if (bsdf == "diffuse") m.kind = MaterialKind::Diffuse;
      else if (bsdf == "glossy") m.kind = MaterialKind::Glossy;
      else if (bsdf == "glass") m.kind = MaterialKind::Glass;
      else if (bsdf == "principled_v2") m.kind = MaterialKind::PrincipledV2;
      else if (bsdf != "principled") warn_once("material '" + g.name + "': unknown extras.lantern_bsdf '" + bsdf + "': using Principled");
    }
    if (m.kind == MaterialKind::PrincipledV2) {
      // Blender 4.x's glTF importer: Specular IOR Level = specularFactor / 2,
      // Specular Tint = specularColorFactor.
      m.v2.specular_ior_level = unit(0.5 * ext_number(g.extensions, "KHR_materials_specular", "specularFactor", 1.0));
      auto spec = g.extensions.find("KHR_materials_specular");
      if (spec != g.extensions.end() && spec->second.Has("specularColorFactor")) {
        const tinygltf::Value& c = spec->second.Get("specularColorFactor");
        if (c.IsArray() && c.ArrayLen() == 3)
          for (int i = 0; i < 3; ++i) {
            double v = c.Get(i).GetNumberAsDouble();
            m.v2.specular_tint[i] = float(std::isfinite(v) ? std::max(0.0, v) : 1.0);
          }
      }
    } else if (g.extensions.count("KHR_materials_specular") && g.extensions.at("KHR_materials_specular").Has("specularColorFactor")) {
      warn_once("KHR_materials_specular: specularColorFactor is not supported (Principled has no specular colour): using white");
    }
    if (pbr.baseColorTexture.index >= 0) m.base_color_texture = texture(pbr.baseColorTexture, true);
    if (pbr.metallicRoughnessTexture.index >= 0) m.metallic_roughness_texture = texture(pbr.metallicRoughnessTexture, false);
    if (g.normalTexture.index >= 0) {
      m.normal_texture = texture(g.normalTexture, false);
      m.normal_scale = float(g.normalTexture.scale);
    }
    if (g.emissiveTexture.index >= 0) m.emission_texture = texture(g.emissiveTexture, true);
    auto tx = g.extensions.find("KHR_materials_transmission");
    if (tx != g.extensions.end() && tx->second.Has("transmissionTexture")) {
      const tinygltf::Value& t = tx->second.Get("transmissionTexture");
      tinygltf::TextureInfo info;
      info.index = t.Has("index") ? t.Get("index").GetNumberAsInt() : -1;
      info.texCoord = t.Has("texCoord") ? t.Get("texCoord").GetNumberAsInt() : 0;
      if (t.Has("extensions") && t.Get("extensions").Has("KHR_texture_transform"))
        info.extensions["KHR_texture_transform"] = t.Get("extensions").Get("KHR_texture_transform");
      if (info.index >= 0) m.transmission_texture = texture(info, false);
    }
    if (g.emissiveFactor.size() == 3) {
      float s = float(ext_number(g.extensions, "KHR_materials_emissive_strength", "emissiveStrength", 1.0));
      m.emission = Vec3(float(g.emissiveFactor[0]), float(g.emissiveFactor[1]), float(g.emissiveFactor[2])) * s;
    }
    if (g.occlusionTexture.index >= 0) warn_once("occlusionTexture is ignored (a path tracer computes occlusion)");
    return m;
  }

  // A material's texture reference: its image (sRGB colour or linear data)
  // with its sampler, the uv set it reads (TEXCOORD_0 or _1) and
  // KHR_texture_transform (whose texCoord overrides the uv set).
  template <class Info>
  TextureRef texture(const Info& info, bool srgb) {
    TextureRef ref;
    TextureTransform& transform = ref.transform;
    auto ext = info.extensions.find("KHR_texture_transform");
    int texcoord = info.texCoord;
    if (ext != info.extensions.end()) {
      const tinygltf::Value& v = ext->second;
      auto number = [&](const tinygltf::Value& x, double fallback) { return x.IsNumber() || x.IsInt() ? x.GetNumberAsDouble() : fallback; };
      if (v.Has("offset") && v.Get("offset").ArrayLen() == 2)
        transform.offset = {float(number(v.Get("offset").Get(0), 0)), float(number(v.Get("offset").Get(1), 0))};
      if (v.Has("scale") && v.Get("scale").ArrayLen() == 2)
        transform.scale = {float(number(v.Get("scale").Get(0), 1)), float(number(v.Get("scale").Get(1), 1))};
      if (v.Has("rotation")) transform.rotation = float(number(v.Get("rotation"), 0));
      if (v.Has("texCoord")) texcoord = v.Get("texCoord").GetNumberAsInt();
      if (!std::isfinite(transform.offset.x + transform.offset.y + transform.scale.x + transform.scale.y + transform.rotation))
        throw Error(ErrorCode::InvalidScene, "KHR_texture_transform of texture " + std::to_string(info.index) + " is not finite");
    }
    if (texcoord < 0 || texcoord > 1) {
      warn_once("textures on TEXCOORD_" + std::to_string(texcoord) + " are read with TEXCOORD_0 (Lantern keeps TEXCOORD_0 and TEXCOORD_1)");
      texcoord = 0;
    }
    ref.uv_set = uint8_t(texcoord);
    ref.texture = texture(info.index, srgb);
    return ref;
  }

  int32_t texture(int tex, bool srgb) {
    if (tex < 0 || size_t(tex) >= m_.textures.size())
      throw Error(ErrorCode::InvalidScene, "texture " + std::to_string(tex) + " does not exist");
    int src = m_.textures[tex].source, sampler = m_.textures[tex].sampler;
    if (sampler >= 0 && size_t(sampler) >= m_.samplers.size())
      throw Error(ErrorCode::InvalidScene, "texture " + std::to_string(tex) + " names sampler " + std::to_string(sampler) + ", which does not exist");
    auto key = std::make_tuple(src, sampler, srgb);
    auto cached = texture_of_image_.find(key);
    if (cached != texture_of_image_.end()) return cached->second;
    const tinygltf::Image* image = src >= 0 && size_t(src) < m_.images.size() ? &decoded(src) : nullptr;
    if (!image || image->image.empty()) {
      warn_once("texture " + std::to_string(tex) + " has no decodable image: ignoring it");
      return -1;
    }
    const tinygltf::Image& im = *image;
    TextureDesc t = texture_from_srgb8(im.name.empty() ? im.uri : im.name, im.width, im.height, im.component, im.bits, im.image, srgb);
    if (sampler >= 0) {
      const tinygltf::Sampler& s = m_.samplers[sampler];
      t.wrap_u = wrap_mode(s.wrapS);
      t.wrap_v = wrap_mode(s.wrapT);
      t.nearest = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
      // A minification filter without MIPMAP asks for full resolution
      // however small the texture appears (undefined: Lantern filters).
      t.mipmaps = s.minFilter != TINYGLTF_TEXTURE_FILTER_NEAREST && s.minFilter != TINYGLTF_TEXTURE_FILTER_LINEAR;
    }
    int32_t id = int32_t(scene_.textures.size());
    scene_.textures.push_back(std::move(t));
    texture_of_image_[key] = id;
    return id;
  }

  static TextureWrap wrap_mode(int gl) {
    if (gl == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return TextureWrap::Clamp;
    if (gl == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return TextureWrap::Mirror;
    return TextureWrap::Repeat;
  }

  // Images in bufferViews are decoded here, from a checked byte range (see
  // decode_image_from_uri); images from URIs were decoded while parsing.
  const tinygltf::Image& decoded(int src) {
    const tinygltf::Image& im = m_.images[src];
    if (im.bufferView < 0 || !im.image.empty()) return im;
    auto it = decoded_.find(src);
    if (it != decoded_.end()) return it->second;
    tinygltf::Image copy = im;
    const tinygltf::BufferView* bv = size_t(im.bufferView) < m_.bufferViews.size() ? &m_.bufferViews[im.bufferView] : nullptr;
    std::string err, warn;
    try {
      const unsigned char* bytes = view_bytes(im.bufferView);
      if (bv->byteLength > size_t(INT32_MAX)) throw Error(ErrorCode::InvalidScene, "image larger than 2 GiB");
      if (!load_image_checked(&copy, src, &err, &warn, bytes, int(bv->byteLength))) copy.image.clear();
      if (!warn.empty()) warn_once("glTF: " + warn.substr(0, warn.find_last_not_of('\n') + 1));
    } catch (const Error& e) {
      warn_once("image " + std::to_string(src) + ": " + e.what());
      copy.image.clear();
    }
    return decoded_.emplace(src, std::move(copy)).first->second;
  }

  void camera(const tinygltf::Node& n, const Transform& world) {
    if (size_t(n.camera) >= m_.cameras.size())
      throw Error(ErrorCode::InvalidScene, "nodes: node '" + n.name + "' names camera " + std::to_string(n.camera) + ", which does not exist");
    const tinygltf::Camera& c = m_.cameras[size_t(n.camera)];
    std::string names = n.name + (c.name.empty() ? "" : " / " + c.name);
    camera_names_ += (camera_names_.empty() ? "" : ", ") + names;
    bool wanted = options_.camera.empty() ? !scene_.has_camera : (options_.camera == n.name || options_.camera == c.name);
    if (!wanted || camera_found_) return;
    CameraDesc d;
    d.to_world = world;
    if (c.type == "orthographic") {
      d.orthographic = true;
      d.fit = SensorFit::Vertical;
      d.ortho_size = float(2 * c.orthographic.ymag);
      if (c.orthographic.ymag > 0) d.aspect = float(c.orthographic.xmag / c.orthographic.ymag);
      d.near_clip = float(c.orthographic.znear);
    } else {
      d.fov = float(c.perspective.yfov);
      d.fit = SensorFit::Vertical;
      d.aspect = float(c.perspective.aspectRatio);
      d.near_clip = float(c.perspective.znear);
    }
    // The value is named, so the file can be mended (glTF: yfov in radians, xmag and ymag non-zero).
    const std::string path = "cameras[" + std::to_string(n.camera) + "]";
    if (!(d.fov > 0 && d.fov < kPi))
      throw Error(ErrorCode::InvalidScene, path + ".perspective.yfov: camera '" + names + "' has yfov " + std::to_string(c.perspective.yfov) +
                                               ": a perspective camera's field of view must lie in (0, pi) radians");
    if (!(d.ortho_size > 0))
      throw Error(ErrorCode::InvalidScene, path + ".orthographic.ymag: camera '" + names + "' has ymag " + std::to_string(c.orthographic.ymag) +
                                               ": an orthographic camera's half height must be positive");
    scene_.camera = d;
    scene_.has_camera = true;
    camera_found_ = !options_.camera.empty();
  }

  void light(int index, const Transform& world) {
    if (index < 0 || size_t(index) >= m_.lights.size())
      throw Error(ErrorCode::InvalidScene, "KHR_lights_punctual light " + std::to_string(index) + " does not exist");
    const tinygltf::Light& g = m_.lights[index];
    LightDesc l;
    l.name = g.name;
    if (g.color.size() == 3) l.color = {float(g.color[0]), float(g.color[1]), float(g.color[2])};
    l.strength = float(g.intensity / 683.0);  // candela -> W/sr, lux -> W/m^2
    l.position = world.point({0, 0, 0});
    Vec3 dir = world.vector({0, 0, -1});
    l.direction = length(dir) > 0 ? normalize(dir) : Vec3(0, 0, -1);
    if (g.range > 0) warn_once("ignoring KHR_lights_punctual range (lights fall off physically)");
    if (g.type == "point") {
      l.kind = LightKind::Point;
    } else if (g.type == "spot") {
      l.kind = LightKind::Spot;
      double outer = g.spot.outerConeAngle, inner = g.spot.innerConeAngle;
      l.spot_size = float(2 * outer);
      l.spot_blend = outer > 0 ? float(1 - inner / outer) : 0.0f;
    } else if (g.type == "directional") {
      l.kind = LightKind::Sun;
      l.angle = 0.526f * kPi / 180;  // Blender's default sun angle, as its importer leaves it
    } else {
      warn_once("ignoring light of unknown type '" + g.type + "'");
      return;
    }
    scene_.lights.push_back(l);
  }

  const Model& m_;
  const GltfLoadOptions& options_;
  const Warnings& warnings_;
  SceneDesc& scene_;
  std::set<std::string> warned_;
  std::map<std::tuple<int, int, bool>, int32_t> texture_of_image_;  // (image, sampler, sRGB) -> texture
  std::map<int, tinygltf::Image> decoded_;
  uint32_t material_base_ = 0;
  int default_material_ = -1;
  bool camera_found_ = false;
  std::string camera_names_;
};

// tinygltf 2.7 (Debian 12) hands an image in a bufferView to the decoder
// without checking that the view lies inside its buffer (a heap overread
// found by tests/fuzz). Such images are left undecoded here and decoded by
// Loader::decoded from a checked range; images from URIs (files, data URIs)
// come with tinygltf's own correctly sized bytes.
bool decode_image_from_uri(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int width,
                           int height, const unsigned char* bytes, int size, void* user) {
  (void)width, (void)height, (void)user, (void)err;  // tinygltf passes 0, 0 and our null
  if (image->bufferView >= 0) return true;
  // One that does not decode is dropped with a warning, as a missing file
  // and an image in a bufferView are: its textures are ignored and the scene
  // still loads (a text file named .png had made the whole scene fail).
  std::string why;
  if (load_image_checked(image, index, &why, warn, bytes, size)) return true;
  if (warn) {
    const bool file = image->uri.compare(0, 5, "data:") != 0;
    *warn += why.substr(0, why.find_last_not_of('\n') + 1) + (file ? " ('" + image->uri + "')" : "") + ": not decoded\n";
  }
  image->image.clear();
  return true;
}

// tinygltf's file reader, for regular files only. Its own one opens a
// directory (or a device), takes the stream's failed size for the file's and
// allocates that: a buffer or image URI naming a directory, or a directory
// given as the scene, ended as "out of memory".
bool read_regular_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  std::string why;
  if (ec) why = "cannot open '" + path + "': " + ec.message();
  else if (std::filesystem::is_directory(st)) why = "'" + path + "' is a directory, not a file";
  else if (!std::filesystem::is_regular_file(st)) why = "'" + path + "' is not a regular file";
  if (why.empty()) return tinygltf::ReadWholeFile(out, err, path, user);
  if (err) *err += why + "\n";
  return false;
}

// A parser whose file reads and image decoding are Lantern's.
void set_callbacks(tinygltf::TinyGLTF& ctx) {
  ctx.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &read_regular_file, &tinygltf::WriteWholeFile, nullptr});
  ctx.SetImageLoader(decode_image_from_uri, nullptr);
}

bool is_binary_gltf(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char magic[4] = {0, 0, 0, 0};
  f.read(magic, 4);
  return std::memcmp(magic, "glTF", 4) == 0;
}

}  // namespace

namespace {

// What both entry points do once tinygltf has parsed (or refused) the file.
// `bytes`: the file's, read again only when tinygltf refused it, to name the
// JSON path of the refusals it reports without one.
void load_parsed(bool ok, const std::string& name, const Model& model, std::string err, const std::string& warn,
                 const GltfLoadOptions& options, const Warnings& warnings, SceneDesc& scene,
                 const std::function<std::vector<unsigned char>()>& bytes) {
  if (!ok) {
    const std::vector<unsigned char> b = bytes();
    const std::string path = gltf_refusal_path(b.data(), b.size());
    if (!path.empty()) throw Error(ErrorCode::InvalidScene, path);
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw Error(ErrorCode::InvalidScene, "cannot load glTF '" + name + "': " + (err.empty() ? "unknown error" : err));
  }
  if (!warn.empty()) warnings.warn("glTF: " + warn);
  Loader(model, options, warnings, scene).load();
  if (!scene.has_camera) {
    scene.camera = default_camera(scene);
    scene.has_camera = true;
    warnings.warn("the file has no camera: using a default camera that frames the scene");
  }
}

}  // namespace

void load_gltf(const std::string& path, const GltfLoadOptions& options, const Warnings& warnings, SceneDesc& scene) {
  {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(ErrorCode::Io, "cannot open '" + path + "': " + std::strerror(errno));
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw Error(ErrorCode::Io, "'" + path + "' is a directory, not a glTF file");
  }
  tinygltf::TinyGLTF ctx;
  set_callbacks(ctx);
  Model model;
  std::string err, warn;
  bool ok = is_binary_gltf(path) ? ctx.LoadBinaryFromFile(&model, &err, &warn, path)
                                 : ctx.LoadASCIIFromFile(&model, &err, &warn, path);
  load_parsed(ok, path, model, err, warn, options, warnings, scene, [&] {
    // Through the same reader: a device or FIFO given as the scene (/dev/zero)
    // is never read, where a plain stream would read it until memory ran out.
    std::vector<unsigned char> bytes;
    if (!read_regular_file(&bytes, nullptr, path, nullptr)) bytes.clear();
    return bytes;
  });
}

void load_gltf_memory(const unsigned char* data, size_t size, const std::string& base_dir, const GltfLoadOptions& options,
                      const Warnings& warnings, SceneDesc& scene) {
  tinygltf::TinyGLTF ctx;
  set_callbacks(ctx);
  Model model;
  std::string err, warn;
  bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  bool ok = binary ? ctx.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(std::min<size_t>(size, UINT32_MAX)), base_dir)
                   : ctx.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(data),
                                             unsigned(std::min<size_t>(size, UINT32_MAX)), base_dir);
  load_parsed(ok, "<memory>", model, err, warn, options, warnings, scene,
              [&] { return std::vector<unsigned char>(data, data + size); });
}

bool gltf_extension_supported(const std::string& name) { return kSupportedExtensions.count(name) > 0; }

CameraDesc default_camera(const SceneDesc& scene) {
  Vec3 lo(1e30f), hi(-1e30f);
  for (const MeshDesc& m : scene.meshes)
    for (Vec3 p : m.positions) {
      Vec3 w = m.transform.point(p);
      lo = vmin(lo, w);
      hi = vmax(hi, w);
    }
  if (lo.x > hi.x) lo = hi = Vec3(0.0f);
  Vec3 center = (lo + hi) * 0.5f;
  float radius = std::max(1e-3f, 0.5f * length(hi - lo));
  CameraDesc c;
  c.fov = 0.6911f;  // 39.6 degrees, Blender's default 50 mm lens on a 36 mm sensor
  c.fit = SensorFit::Auto;
  float dist = radius / std::sin(0.5f * c.fov) * 1.1f;
  // Looking down -Z from the +Z side, slightly above, as a front view.
  Vec3 eye = center + normalize(Vec3(0.0f, 0.35f, 1.0f)) * dist;
  Vec3 f = normalize(center - eye), up(0, 1, 0);
  Vec3 r = normalize(cross(f, up)), u = cross(r, f);
  float m[16] = {r.x, r.y, r.z, 0, u.x, u.y, u.z, 0, -f.x, -f.y, -f.z, 0, eye.x, eye.y, eye.z, 1};
  c.to_world = Transform::from_column_major(m);
  c.near_clip = 0;
  return c;
}

}  // namespace lantern
