#include "io/gltf_validate.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "io/gltf_loader.h"
#include "util/error.h"

namespace lantern {

namespace {

using tinygltf::Accessor;
using tinygltf::Model;

constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;             // 5120
constexpr int kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;   // 5121
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;           // 5122
constexpr int kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT; // 5123
constexpr int kUInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;     // 5125
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;           // 5126

std::string component_name(int c) {
  switch (c) {
    case kByte: return "BYTE (5120)";
    case kUByte: return "UNSIGNED_BYTE (5121)";
    case kShort: return "SHORT (5122)";
    case kUShort: return "UNSIGNED_SHORT (5123)";
    case kUInt: return "UNSIGNED_INT (5125)";
    case kFloat: return "FLOAT (5126)";
  }
  return std::to_string(c);
}

std::string type_name(int t) {
  switch (t) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
  }
  return std::to_string(t);
}

// One allowed (component type, normalized) pair of a semantic.
struct Encoding {
  int component;
  bool normalized;
};

// The specification's table, "3.7.2.1 Overview" of meshes (types and
// component types per attribute semantic), and KHR_mesh_quantization's
// "Extending Mesh Attributes" table of the extra ones it allows.
struct SemanticRule {
  const char* name;  // POSITION, or TEXCOORD for TEXCOORD_n
  std::vector<int> types;
  std::vector<Encoding> core;
  std::vector<Encoding> quantized;  // extra, with KHR_mesh_quantization
};

const std::vector<SemanticRule>& semantic_rules() {
  static const std::vector<SemanticRule> rules = {
      {"POSITION", {TINYGLTF_TYPE_VEC3}, {{kFloat, false}},
       {{kByte, false}, {kByte, true}, {kUByte, false}, {kUByte, true}, {kShort, false}, {kShort, true}, {kUShort, false}, {kUShort, true}}},
      {"NORMAL", {TINYGLTF_TYPE_VEC3}, {{kFloat, false}}, {{kByte, true}, {kShort, true}}},
      {"TANGENT", {TINYGLTF_TYPE_VEC4}, {{kFloat, false}}, {{kByte, true}, {kShort, true}}},
      {"TEXCOORD", {TINYGLTF_TYPE_VEC2}, {{kFloat, false}, {kUByte, true}, {kUShort, true}},
       {{kByte, false}, {kByte, true}, {kUByte, false}, {kShort, false}, {kShort, true}, {kUShort, false}}},
      {"COLOR", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, {{kFloat, false}, {kUByte, true}, {kUShort, true}}, {}},
      {"JOINTS", {TINYGLTF_TYPE_VEC4}, {{kUByte, false}, {kUShort, false}}, {}},
      {"WEIGHTS", {TINYGLTF_TYPE_VEC4}, {{kFloat, false}, {kUByte, true}, {kUShort, true}}, {}},
  };
  return rules;
}

std::string encodings_text(const std::vector<Encoding>& list) {
  std::string s;
  for (size_t i = 0; i < list.size(); ++i) {
    if (i) s += i + 1 == list.size() ? " or " : ", ";
    s += (list[i].normalized ? "normalized " : "") + component_name(list[i].component);
  }
  return s;
}

// The rule of an attribute name: POSITION, NORMAL, TANGENT, or a set
// TEXCOORD_n, COLOR_n, JOINTS_n, WEIGHTS_n with n written without leading
// zeros (the specification, 3.7.2.1). Null for any other name.
const SemanticRule* rule_of(const std::string& attribute) {
  for (const SemanticRule& r : semantic_rules()) {
    std::string n = r.name;
    if (attribute == n && (n == "POSITION" || n == "NORMAL" || n == "TANGENT")) return &r;
    if (n == "POSITION" || n == "NORMAL" || n == "TANGENT") continue;
    if (attribute.size() <= n.size() + 1 || attribute.compare(0, n.size() + 1, n + "_") != 0) continue;
    std::string digits = attribute.substr(n.size() + 1);
    if (digits.find_first_not_of("0123456789") != std::string::npos || (digits.size() > 1 && digits[0] == '0')) return nullptr;
    return &r;
  }
  return nullptr;
}

// Bytes of one element, with the padding the specification (3.6.2.4,
// "Data Alignment") puts at the end of each matrix column of 1- or 2-byte
// components.
size_t element_size(const Accessor& a) {
  int c = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
  int n = tinygltf::GetNumComponentsInType(uint32_t(a.type));
  if (c <= 0 || n <= 0) return 0;
  int rows = a.type == TINYGLTF_TYPE_MAT2 ? 2 : a.type == TINYGLTF_TYPE_MAT3 ? 3 : a.type == TINYGLTF_TYPE_MAT4 ? 4 : 0;
  if (rows) return size_t((rows * c + 3) / 4 * 4) * rows;
  return size_t(c) * n;
}

// Whether offset + (count - 1) x stride + elem <= length, without overflow.
bool fits(size_t offset, size_t count, size_t stride, size_t elem, size_t length) {
  if (count == 0) return offset <= length;
  return offset <= length && elem <= length - offset && (stride == 0 || count - 1 <= (length - offset - elem) / stride);
}

class Validator {
 public:
  Validator(const Model& m, const GltfWarn& warn) : m_(m), warn_(warn) {}

  void run() {
    extensions();
    for (size_t i = 0; i < m_.bufferViews.size(); ++i) buffer_view(i);
    for (size_t i = 0; i < m_.accessors.size(); ++i) accessor(i);
    scenes();
    for (size_t i = 0; i < m_.nodes.size(); ++i) node(i);
    for (size_t i = 0; i < m_.meshes.size(); ++i) mesh(i);
    for (size_t i = 0; i < m_.materials.size(); ++i) material(i);
    for (size_t i = 0; i < m_.textures.size(); ++i) texture(i);
    for (size_t i = 0; i < m_.images.size(); ++i)
      index("images[" + std::to_string(i) + "].bufferView", m_.images[i].bufferView, m_.bufferViews.size(), "bufferView");
    for (size_t i = 0; i < m_.skins.size(); ++i) skin(i);
    for (size_t i = 0; i < m_.animations.size(); ++i) animation(i);
    vertex_views();
  }

 private:
  [[noreturn]] static void fail(const std::string& path, const std::string& what) {
    throw Error(ErrorCode::InvalidScene, path + ": " + what);
  }
  void warn(const std::string& path, const std::string& what) { warn_(path + ": " + what); }

  // An index into one of the document's arrays; -1 is how tinygltf says
  // "absent", which the caller decides about.
  void index(const std::string& path, int i, size_t size, const char* kind, bool required = false) {
    if (i == -1 && !required) return;
    if (i < 0 || size_t(i) >= size)
      fail(path, std::string("names ") + kind + " " + std::to_string(i) + ", which does not exist (the file has " +
                     std::to_string(size) + ")");
  }

  // "All glTF extensions required to load and/or render an asset MUST be
  // listed in extensionsRequired ... All values in extensionsRequired MUST
  // also exist in extensionsUsed" (the specification, 3.12).
  void extensions() {
    for (size_t i = 0; i < m_.extensionsRequired.size(); ++i) {
      const std::string& e = m_.extensionsRequired[i];
      const std::string path = "extensionsRequired[" + std::to_string(i) + "]";
      if (!gltf_extension_supported(e))
        throw Error(ErrorCode::UnsupportedFeature,
                    path + ": the file requires extension " + e + ", which Lantern does not support");
      if (std::find(m_.extensionsUsed.begin(), m_.extensionsUsed.end(), e) == m_.extensionsUsed.end())
        warn(path, e + " is required but not listed in extensionsUsed (the specification requires both)");
    }
    quantized_ = std::find(m_.extensionsUsed.begin(), m_.extensionsUsed.end(), "KHR_mesh_quantization") != m_.extensionsUsed.end();
    // KHR_mesh_quantization: "files that use the extension must specify it
    // in extensionsRequired" (its Overview).
    if (quantized_ && std::find(m_.extensionsRequired.begin(), m_.extensionsRequired.end(), "KHR_mesh_quantization") ==
                          m_.extensionsRequired.end())
      warn("extensionsUsed", "KHR_mesh_quantization is used but not listed in extensionsRequired, as that extension requires");
  }

  void buffer_view(size_t i) {
    const tinygltf::BufferView& v = m_.bufferViews[i];
    const std::string path = "bufferViews[" + std::to_string(i) + "]";
    index(path + ".buffer", v.buffer, m_.buffers.size(), "buffer", true);
    const size_t size = m_.buffers[size_t(v.buffer)].data.size();
    if (!fits(v.byteOffset, 1, 0, v.byteLength, size))
      fail(path + ".byteLength", "byteOffset " + std::to_string(v.byteOffset) + " + byteLength " + std::to_string(v.byteLength) +
                                     " lies past the end of buffers[" + std::to_string(v.buffer) + "], which holds " +
                                     std::to_string(size) + " bytes (truncated or short .bin?)");
  }

  void accessor(size_t i) {
    const Accessor& a = m_.accessors[i];
    const std::string path = "accessors[" + std::to_string(i) + "]";
    const int csize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (csize <= 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_INT || a.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE)
      fail(path + ".componentType", "unsupported component type " + std::to_string(a.componentType) +
                                        " (glTF allows 5120, 5121, 5122, 5123, 5125 and 5126)");
    if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) <= 0) fail(path + ".type", "unknown accessor type");
    // "normalized MUST NOT be set to true for accessors with FLOAT or
    // UNSIGNED_INT component type" (accessor.normalized).
    if (a.normalized && (a.componentType == kFloat || a.componentType == kUInt))
      fail(path + ".normalized", "true for component type " + component_name(a.componentType) + ", which has no normalized form");
    const size_t elem = element_size(a);
    if (a.bufferView != -1) {
      index(path + ".bufferView", a.bufferView, m_.bufferViews.size(), "bufferView");
      const tinygltf::BufferView& v = m_.bufferViews[size_t(a.bufferView)];
      const size_t stride = v.byteStride ? v.byteStride : elem;
      if (v.byteStride && v.byteStride < elem)
        fail("bufferViews[" + std::to_string(a.bufferView) + "].byteStride",
             "byteStride " + std::to_string(v.byteStride) + ", less than one element (" + std::to_string(elem) + " bytes) of " + path);
      if (!fits(a.byteOffset, a.count, stride, elem, v.byteLength))
        fail(path + ".count", "count " + std::to_string(a.count) + " from byteOffset " + std::to_string(a.byteOffset) +
                                  " reads past the end of bufferViews[" + std::to_string(a.bufferView) + "] (" +
                                  std::to_string(v.byteLength) + " bytes; truncated or short .bin?)");
      // The specification, 3.6.2.4: both offsets and the stride are
      // multiples of the component size. Lantern reads unaligned data
      // byte by byte, so the picture is the author's: a warning.
      if (a.byteOffset % size_t(csize) || (v.byteOffset + a.byteOffset) % size_t(csize))
        warn(path + ".byteOffset", "not a multiple of its component size (" + std::to_string(csize) + " bytes) in its bufferView or buffer");
      if (v.byteStride % size_t(csize))
        warn("bufferViews[" + std::to_string(a.bufferView) + "].byteStride",
             "not a multiple of the component size of " + path + " (" + std::to_string(csize) + " bytes)");
    }
    if (a.sparse.isSparse) sparse(path + ".sparse", a, elem);
  }

  void sparse(const std::string& path, const Accessor& a, size_t elem) {
    const auto& s = a.sparse;
    if (s.count < 1 || size_t(s.count) > a.count)
      fail(path + ".count", std::to_string(s.count) + " sparse values for an accessor of count " + std::to_string(a.count) +
                                " (it must lie in [1, count])");
    const int ic = s.indices.componentType;
    if (ic != kUByte && ic != kUShort && ic != kUInt)
      fail(path + ".indices.componentType", "sparse indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, got " +
                                                component_name(ic));
    for (auto [what, view, offset, size] :
         {std::make_tuple("indices", s.indices.bufferView, s.indices.byteOffset, size_t(tinygltf::GetComponentSizeInBytes(uint32_t(ic)))),
          std::make_tuple("values", s.values.bufferView, s.values.byteOffset, elem)}) {
      const std::string p = path + "." + what;
      index(p + ".bufferView", view, m_.bufferViews.size(), "bufferView", true);
      const tinygltf::BufferView& v = m_.bufferViews[size_t(view)];
      // Sparse data is tightly packed (the specification, 3.6.2.3): a
      // stride would be read one way here and another elsewhere.
      if (v.byteStride)
        fail("bufferViews[" + std::to_string(view) + "].byteStride", "defined on a bufferView of sparse " + std::string(what) +
                                                                          " (" + p + "), which must not have one");
      if (offset < 0 || !fits(size_t(offset), size_t(s.count), size, size, v.byteLength))
        fail(p + ".byteOffset", std::to_string(s.count) + " sparse " + what + " from byteOffset " + std::to_string(offset) +
                                    " read past the end of bufferViews[" + std::to_string(view) + "]");
    }
  }

  void scenes() {
    if (m_.defaultScene != -1) index("scene", m_.defaultScene, m_.scenes.size(), "scene");
    std::vector<int> parent(m_.nodes.size(), -1);
    for (size_t i = 0; i < m_.nodes.size(); ++i)
      for (size_t c = 0; c < m_.nodes[i].children.size(); ++c) {
        const int child = m_.nodes[i].children[c];
        const std::string path = "nodes[" + std::to_string(i) + "].children[" + std::to_string(c) + "]";
        index(path, child, m_.nodes.size(), "node", true);
        // "no node may be a direct descendant of more than one node" (3.5):
        // the node would be drawn once per parent.
        if (parent[size_t(child)] != -1)
          fail(path, "node " + std::to_string(child) + " is already a child of nodes[" + std::to_string(parent[size_t(child)]) +
                         "] (glTF nodes form strict trees)");
        parent[size_t(child)] = int(i);
      }
    for (size_t s = 0; s < m_.scenes.size(); ++s)
      for (size_t n = 0; n < m_.scenes[s].nodes.size(); ++n) {
        const int node = m_.scenes[s].nodes[n];
        const std::string path = "scenes[" + std::to_string(s) + "].nodes[" + std::to_string(n) + "]";
        index(path, node, m_.nodes.size(), "node", true);
        if (parent[size_t(node)] != -1)
          fail(path, "node " + std::to_string(node) + " is a child of nodes[" + std::to_string(parent[size_t(node)]) +
                         "], but a scene lists only root nodes");
      }
  }

  void node(size_t i) {
    const tinygltf::Node& n = m_.nodes[i];
    const std::string path = "nodes[" + std::to_string(i) + "]";
    index(path + ".mesh", n.mesh, m_.meshes.size(), "mesh");
    index(path + ".camera", n.camera, m_.cameras.size(), "camera");
    index(path + ".skin", n.skin, m_.skins.size(), "skin");
    auto ext = n.extensions.find("KHR_lights_punctual");
    if (ext != n.extensions.end() && ext->second.Has("light")) {
      const tinygltf::Value& l = ext->second.Get("light");
      index(path + ".extensions.KHR_lights_punctual.light", l.IsInt() || l.IsNumber() ? l.GetNumberAsInt() : -2, m_.lights.size(),
            "light", true);
    }
  }

  void mesh(size_t i) {
    const tinygltf::Mesh& mesh = m_.meshes[i];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string path = "meshes[" + std::to_string(i) + "].primitives[" + std::to_string(p) + "]";
      index(path + ".material", prim.material, m_.materials.size(), "material");
      // Counts are compared with POSITION's, the attribute the others belong to.
      auto pos = prim.attributes.find("POSITION");
      long count = pos != prim.attributes.end() && pos->second >= 0 && size_t(pos->second) < m_.accessors.size()
                       ? long(m_.accessors[size_t(pos->second)].count)
                       : -1;
      std::string first = "POSITION";
      for (const auto& [name, a] : prim.attributes) {
        const std::string ap = path + ".attributes." + name;
        index(ap, a, m_.accessors.size(), "accessor", true);
        attribute(ap, name, size_t(a));
        // "All attribute accessors for a given primitive MUST have the same
        // count" (3.7.2.1): which value belongs to which vertex is unknown.
        const Accessor& acc = m_.accessors[size_t(a)];
        if (count < 0) {
          count = long(acc.count);
          first = name;
        } else if (long(acc.count) != count) {
          fail(ap, "accessors[" + std::to_string(a) + "] has count " + std::to_string(acc.count) + ", but " + first + " has " +
                       std::to_string(count) + " (all attributes of a primitive have one count)");
        }
      }
      sets_and_bounds(path, prim);
      if (prim.indices != -1) {
        index(path + ".indices", prim.indices, m_.accessors.size(), "accessor");
        indices(path + ".indices", size_t(prim.indices));
      }
      for (size_t t = 0; t < prim.targets.size(); ++t)
        for (const auto& [name, a] : prim.targets[t])
          index(path + ".targets[" + std::to_string(t) + "]." + name, a, m_.accessors.size(), "accessor", true);
    }
  }

  // Rules whose breach leaves the picture as meant, so warnings (Lantern
  // computes its own bounds, reads each TEXCOORD_n by its name, ignores
  // skins): "POSITION accessor MUST have min and max"; indexed semantics
  // "MUST start with 0 and be consecutive"; a JOINTS_n for every WEIGHTS_n
  // (3.7.2.1).
  void sets_and_bounds(const std::string& path, const tinygltf::Primitive& prim) {
    auto pos = prim.attributes.find("POSITION");
    if (pos != prim.attributes.end()) {
      const Accessor& a = m_.accessors[size_t(pos->second)];
      if (a.minValues.size() != 3 || a.maxValues.size() != 3)
        warn("accessors[" + std::to_string(pos->second) + "]", "a POSITION accessor must have min and max of 3 values each (Lantern computes the bounds itself)");
    }
    for (const char* set : {"TEXCOORD", "COLOR", "JOINTS", "WEIGHTS"}) {
      int highest = -1, present = 0;
      for (const auto& [name, a] : prim.attributes) {
        const std::string prefix = std::string(set) + "_";
        if (name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = name.substr(prefix.size());
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        highest = std::max(highest, std::atoi(digits.c_str()));
        ++present;
      }
      if (present != highest + 1)
        warn(path + ".attributes", std::string(set) + "_n sets must be numbered 0, 1, ... without gaps (found " + std::to_string(present) +
                                       ", the highest " + set + "_" + std::to_string(highest) + ")");
    }
    for (const auto& [name, a] : prim.attributes)
      if (name.rfind("WEIGHTS_", 0) == 0 && !prim.attributes.count("JOINTS_" + name.substr(8)))
        warn(path + ".attributes." + name, "has no JOINTS_" + name.substr(8) + " (skins are ignored anyway)");
  }

  // An attribute's accessor against the table of its semantic.
  void attribute(const std::string& path, const std::string& name, size_t ai) {
    const Accessor& a = m_.accessors[ai];
    const std::string apath = "accessors[" + std::to_string(ai) + "]";
    const SemanticRule* rule = rule_of(name);
    if (!rule) {
      // "Application-specific attribute semantics MUST start with an
      // underscore ... MUST NOT use unsigned int component type" (3.7.2.1).
      if (name.empty() || name[0] != '_')
        warn(path, "'" + name + "' is no glTF attribute semantic (application-specific ones start with '_'): ignoring it");
      else if (a.componentType == kUInt)
        warn(apath + ".componentType", "application-specific attribute " + name + " must not be UNSIGNED_INT: ignoring it");
      return;
    }
    if (std::find(rule->types.begin(), rule->types.end(), a.type) == rule->types.end()) {
      std::string allowed;
      for (size_t t = 0; t < rule->types.size(); ++t) allowed += (t ? " or " : "") + type_name(rule->types[t]);
      fail(apath + ".type", name + " must be " + allowed + ", got " + type_name(a.type) + " (has " +
                                std::to_string(tinygltf::GetNumComponentsInType(uint32_t(a.type))) + " components, expected " +
                                std::to_string(tinygltf::GetNumComponentsInType(uint32_t(rule->types[0]))) + ")");
    }
    auto allowed = [&](const std::vector<Encoding>& list) {
      return std::any_of(list.begin(), list.end(),
                         [&](const Encoding& e) { return e.component == a.componentType && e.normalized == a.normalized; });
    };
    if (!allowed(rule->core) && !(quantized_ && allowed(rule->quantized))) {
      std::string got = std::string(a.normalized ? "normalized " : "") + component_name(a.componentType);
      std::string why;
      if (quantized_) {
        std::vector<Encoding> all = rule->core;
        all.insert(all.end(), rule->quantized.begin(), rule->quantized.end());
        why = name + " must be " + encodings_text(all) + " (with KHR_mesh_quantization), got " + got;
      } else {
        why = name + " must be " + encodings_text(rule->core) + ", got " + got;
        if (allowed(rule->quantized)) why += " (the file does not use KHR_mesh_quantization)";
      }
      // The phrase the loader's own check used, which hosts may look for.
      if (a.componentType == kUInt) why += ": unsupported component type 5125";
      // Named by the property to mend: normalized where only it is wrong.
      bool type_ok = false;
      for (const auto* list : {&rule->core, &rule->quantized})
        if (list == &rule->core || quantized_)
          for (const Encoding& e : *list) type_ok = type_ok || e.component == a.componentType;
      fail(apath + (type_ok ? ".normalized" : ".componentType"), why);
    }
    // "each element of a vertex attribute MUST be aligned to 4-byte
    // boundaries inside a bufferView" (3.6.2.4). Read byte by byte, the data
    // is still what the author meant: a warning.
    if (a.bufferView >= 0) {
      const tinygltf::BufferView& v = m_.bufferViews[size_t(a.bufferView)];
      const size_t stride = v.byteStride ? v.byteStride : element_size(a);
      if (a.byteOffset % 4 || stride % 4)
        warn(apath, name + " elements are not aligned to 4 bytes (byteOffset " + std::to_string(a.byteOffset) + ", stride " +
                        std::to_string(stride) + "), as vertex attributes must be");
      vertex_view_users_[a.bufferView].insert(ai);
    }
  }

  // primitive.indices: "The accessor MUST have SCALAR type and an unsigned
  // integer component type"; its bufferView, holding no vertex attributes,
  // "MUST NOT define byteStride" (3.6.2.2, 3.7.2.1).
  void indices(const std::string& path, size_t ai) {
    const Accessor& a = m_.accessors[ai];
    const std::string apath = "accessors[" + std::to_string(ai) + "]";
    if (a.type != TINYGLTF_TYPE_SCALAR) fail(apath + ".type", "indices must be SCALAR, got " + type_name(a.type) + " (" + path + ")");
    if (a.componentType != kUByte && a.componentType != kUShort && a.componentType != kUInt)
      fail(apath + ".componentType", "indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, got " +
                                         component_name(a.componentType) + " (" + path + ")");
    if (a.bufferView >= 0 && m_.bufferViews[size_t(a.bufferView)].byteStride)
      fail("bufferViews[" + std::to_string(a.bufferView) + "].byteStride",
           "defined on a bufferView of indices (" + apath + "), which must not have one");
  }

  // "When two or more vertex attribute accessors use the same bufferView,
  // its byteStride MUST be defined" (3.6.2.4). Without it each accessor is
  // read tightly packed from its own offset, as its author wrote it.
  void vertex_views() {
    for (const auto& [view, users] : vertex_view_users_)
      if (users.size() > 1 && m_.bufferViews[size_t(view)].byteStride == 0)
        warn("bufferViews[" + std::to_string(view) + "].byteStride",
             "not defined, though " + std::to_string(users.size()) + " vertex attribute accessors share this bufferView");
  }

  template <class Info>
  void texture_info(const std::string& path, const Info& info) {
    index(path + ".index", info.index, m_.textures.size(), "texture");
  }

  void material(size_t i) {
    const tinygltf::Material& g = m_.materials[i];
    const std::string path = "materials[" + std::to_string(i) + "]";
    texture_info(path + ".pbrMetallicRoughness.baseColorTexture", g.pbrMetallicRoughness.baseColorTexture);
    texture_info(path + ".pbrMetallicRoughness.metallicRoughnessTexture", g.pbrMetallicRoughness.metallicRoughnessTexture);
    texture_info(path + ".normalTexture", g.normalTexture);
    texture_info(path + ".occlusionTexture", g.occlusionTexture);
    texture_info(path + ".emissiveTexture", g.emissiveTexture);
    auto tx = g.extensions.find("KHR_materials_transmission");
    if (tx != g.extensions.end() && tx->second.Has("transmissionTexture")) {
      const tinygltf::Value& t = tx->second.Get("transmissionTexture");
      const tinygltf::Value& ix = t.Get("index");
      index(path + ".extensions.KHR_materials_transmission.transmissionTexture.index",
            ix.IsInt() || ix.IsNumber() ? ix.GetNumberAsInt() : -2, m_.textures.size(), "texture", true);
    }
  }

  void texture(size_t i) {
    const std::string path = "textures[" + std::to_string(i) + "]";
    index(path + ".sampler", m_.textures[i].sampler, m_.samplers.size(), "sampler");
    index(path + ".source", m_.textures[i].source, m_.images.size(), "image");
  }

  void skin(size_t i) {
    const tinygltf::Skin& s = m_.skins[i];
    const std::string path = "skins[" + std::to_string(i) + "]";
    index(path + ".inverseBindMatrices", s.inverseBindMatrices, m_.accessors.size(), "accessor");
    index(path + ".skeleton", s.skeleton, m_.nodes.size(), "node");
    for (size_t j = 0; j < s.joints.size(); ++j)
      index(path + ".joints[" + std::to_string(j) + "]", s.joints[j], m_.nodes.size(), "node", true);
  }

  void animation(size_t i) {
    const tinygltf::Animation& an = m_.animations[i];
    const std::string path = "animations[" + std::to_string(i) + "]";
    for (size_t c = 0; c < an.channels.size(); ++c) {
      const std::string p = path + ".channels[" + std::to_string(c) + "]";
      index(p + ".sampler", an.channels[c].sampler, an.samplers.size(), "animation sampler", true);
      index(p + ".target.node", an.channels[c].target_node, m_.nodes.size(), "node");
    }
    for (size_t s = 0; s < an.samplers.size(); ++s) {
      const std::string p = path + ".samplers[" + std::to_string(s) + "]";
      index(p + ".input", an.samplers[s].input, m_.accessors.size(), "accessor", true);
      index(p + ".output", an.samplers[s].output, m_.accessors.size(), "accessor", true);
    }
  }

  const Model& m_;
  const GltfWarn& warn_;
  bool quantized_ = false;
  std::map<int, std::set<size_t>> vertex_view_users_;  // bufferView -> the vertex attribute accessors in it
};

}  // namespace

void validate_gltf(const tinygltf::Model& model, const GltfWarn& warn) { Validator(model, warn).run(); }

std::string gltf_refusal_path(const unsigned char* data, size_t size) {
  // A .glb's JSON is its first chunk: length at byte 12, type 'JSON' at 16, text from 20.
  const char* text = reinterpret_cast<const char*>(data);
  size_t length = size;
  if (size >= 20 && std::memcmp(data, "glTF", 4) == 0) {
    uint32_t chunk = 0;
    std::memcpy(&chunk, data + 12, 4);
    text += 20;
    length = std::min<size_t>(chunk, size - 20);
  }
  const nlohmann::json doc = nlohmann::json::parse(text, text + length, nullptr, false);
  if (!doc.is_object()) return "";
  auto count = [&](const char* array) { return doc.contains(array) && doc[array].is_array() ? doc[array].size() : size_t(0); };
  auto past_end = [&](const nlohmann::json& v, size_t n) { return v.is_number_integer() && (v.get<int64_t>() < 0 || size_t(v.get<int64_t>()) >= n); };
  auto why = [&](const std::string& path, const char* kind, const nlohmann::json& v, size_t n) {
    return path + ": names " + kind + " " + std::to_string(v.get<int64_t>()) + ", which does not exist (the file has " + std::to_string(n) + ")";
  };
  if (doc.contains("meshes") && doc["meshes"].is_array())
    for (size_t m = 0; m < doc["meshes"].size(); ++m) {
      const nlohmann::json& mesh = doc["meshes"][m];
      if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
      for (size_t p = 0; p < mesh["primitives"].size(); ++p) {
        const nlohmann::json& prim = mesh["primitives"][p];
        if (prim.is_object() && prim.contains("indices") && past_end(prim["indices"], count("accessors")))
          return why("meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "].indices", "accessor", prim["indices"], count("accessors"));
      }
    }
  if (doc.contains("images") && doc["images"].is_array())
    for (size_t i = 0; i < doc["images"].size(); ++i) {
      const nlohmann::json& image = doc["images"][i];
      if (image.is_object() && image.contains("bufferView") && past_end(image["bufferView"], count("bufferViews")))
        return why("images[" + std::to_string(i) + "].bufferView", "bufferView", image["bufferView"], count("bufferViews"));
    }
  return "";
}

}  // namespace lantern
