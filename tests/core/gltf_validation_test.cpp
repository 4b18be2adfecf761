// glTF files that break a MUST rule of the glTF 2.0 specification (or of
// KHR_mesh_quantization) are refused with the JSON path of the value that is
// wrong, or loaded with a warning naming it when Lantern still draws what the
// author meant (docs/bad-inputs.md, "glTF files that break the
// specification"). Each file is generated here from one valid triangle with a
// single change; each of these was loaded silently before issue 37.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "../base64.h"
#include "io/gltf_loader.h"

using namespace lantern;

namespace {

using test::base64;

template <class T>
void append(std::string& bytes, std::initializer_list<T> values) {
  for (T v : values) bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// One triangle: positions (float VEC3, 36 bytes at 0), indices (uint16, 6
// bytes at 36, padded to 8), normals (float VEC3, 36 bytes at 44), uvs (float
// VEC2, 24 bytes at 80): 104 bytes, a camera and a node for it.
std::string bytes_of_triangle() {
  std::string b;
  append<float>(b, {0, 0, 0, 1, 0, 0, 0, 1, 0});
  append<uint16_t>(b, {0, 1, 2, 0});
  append<float>(b, {0, 0, 1, 0, 0, 1, 0, 0, 1});
  append<float>(b, {0, 0, 1, 0, 0, 1});
  return b;
}

const char* kTemplate = R"({"asset":{"version":"2.0"},EXT"scene":0,"scenes":[{"nodes":[0,1]}],
"nodes":[{"mesh":0},{"camera":0,"translation":[0.3,0.3,2]}],
"cameras":[{"type":"perspective","perspective":{"yfov":0.8,"znear":0.1}}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":2,"TEXCOORD_0":3},"indices":1}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
 {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"},
 {"bufferView":2,"componentType":5126,"count":3,"type":"VEC3"},
 {"bufferView":3,"componentType":5126,"count":3,"type":"VEC2"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6},
 {"buffer":0,"byteOffset":44,"byteLength":36},{"buffer":0,"byteOffset":80,"byteLength":24}],
"buffers":[{"byteLength":BYTES,"uri":"data:application/octet-stream;base64,URI"}]})";

std::string gltf_with(const std::string& bytes, const std::string& extensions = "") {
  std::string s = kTemplate;
  s.replace(s.find("EXT"), 3, extensions);
  s.replace(s.find("BYTES"), 5, std::to_string(bytes.size()));
  s.replace(s.find("URI"), 3, base64(bytes));
  return s;
}

// The valid triangle with `from` replaced by `to` (which must be there once).
std::string variant(const std::string& from, const std::string& to, const std::string& bytes = bytes_of_triangle(),
                    const std::string& extensions = "") {
  std::string s = gltf_with(bytes, extensions);
  size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(s.find(from, at + 1), std::string::npos) << from << " is there more than once";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

struct Result {
  bool ok = false;
  ErrorCode code = ErrorCode::None;
  std::string error;
  std::vector<std::string> warnings;
  SceneDesc scene;
  bool warned(const std::string& start) const {
    for (const auto& w : warnings)
      if (w.rfind(start, 0) == 0) return true;
    return false;
  }
};

Result load(const std::string& json) {
  Result r;
  Warnings w;
  w.sink = [](void* user, const char* m) { static_cast<Result*>(user)->warnings.push_back(m); };
  w.user = &r;
  try {
    load_gltf_memory(reinterpret_cast<const unsigned char*>(json.data()), json.size(), "", GltfLoadOptions(), w, r.scene);
    r.ok = true;
  } catch (const Error& e) {
    r.code = e.code();
    r.error = e.what();
  }
  return r;
}

// Refused, with a message that starts with `path` and holds `why`.
void expect_refused(const std::string& json, const std::string& path, const std::string& why,
                    ErrorCode code = ErrorCode::InvalidScene) {
  Result r = load(json);
  ASSERT_FALSE(r.ok) << "loaded silently; expected '" << path << ": ..." << why << "'";
  EXPECT_EQ(r.code, code) << r.error;
  EXPECT_EQ(r.error.rfind(path + ": ", 0), 0u) << "the message does not start with the JSON path " << path << ": " << r.error;
  EXPECT_NE(r.error.find(why), std::string::npos) << r.error;
}

// Loaded, with a warning that starts with `path` and holds `why`.
void expect_warned(const std::string& json, const std::string& path, const std::string& why) {
  Result r = load(json);
  ASSERT_TRUE(r.ok) << r.error;
  bool found = false;
  for (const auto& w : r.warnings) found = found || (w.rfind(path + ": ", 0) == 0 && w.find(why) != std::string::npos);
  std::string all;
  for (const auto& w : r.warnings) all += "\n  " + w;
  EXPECT_TRUE(found) << "no warning '" << path << ": ..." << why << "'; warnings:" << all;
}

}  // namespace

TEST(GltfValidation, TheTemplateIsValidAndLoadsWithoutWarnings) {
  Result r = load(gltf_with(bytes_of_triangle()));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  ASSERT_EQ(r.scene.meshes.size(), 1u);
  EXPECT_EQ(r.scene.meshes[0].positions.size(), 3u);
  EXPECT_EQ(r.scene.meshes[0].normals.size(), 3u);
  EXPECT_EQ(r.scene.meshes[0].uvs.size(), 3u);
}

// Item 1: the specification's table of types and component types per
// attribute semantic (3.7.2.1), without KHR_mesh_quantization.
TEST(GltfValidation, AttributeComponentTypesFollowTheSpecificationsTable) {
  // The issue's own file: unsigned-byte positions became a zero-area triangle.
  std::string b = bytes_of_triangle();
  std::string ubyte;
  append<uint8_t>(ubyte, {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0});  // three VEC3 of bytes, each padded to 4
  b.replace(0, 12, ubyte);
  expect_refused(variant(R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min")",
                         R"({"bufferView":0,"componentType":5121,"count":3,"type":"VEC3","min")", b),
                 "accessors[0].componentType",
                 "POSITION must be FLOAT (5126), got UNSIGNED_BYTE (5121) (the file does not use KHR_mesh_quantization)");
  // Short normals, even normalized, need the extension.
  expect_refused(variant(R"({"bufferView":2,"componentType":5126,"count":3,"type":"VEC3"})",
                         R"({"bufferView":2,"componentType":5122,"normalized":true,"count":3,"type":"VEC3"})"),
                 "accessors[2].componentType", "NORMAL must be FLOAT (5126), got normalized SHORT (5122)");
  // TEXCOORD_n of unsigned bytes must be normalized in core glTF.
  expect_refused(variant(R"({"bufferView":3,"componentType":5126,"count":3,"type":"VEC2"})",
                         R"({"bufferView":3,"componentType":5121,"count":3,"type":"VEC2"})"),
                 "accessors[3].normalized", "TEXCOORD_0 must be FLOAT (5126), normalized UNSIGNED_BYTE (5121) or normalized UNSIGNED_SHORT");
  // A float accessor may not be normalized at all.
  expect_refused(variant(R"({"bufferView":3,"componentType":5126,"count":3,"type":"VEC2"})",
                         R"({"bufferView":3,"componentType":5126,"normalized":true,"count":3,"type":"VEC2"})"),
                 "accessors[3].normalized", "true for component type FLOAT (5126)");
  // Types: NORMAL is VEC3.
  expect_refused(variant(R"("NORMAL":2,"TEXCOORD_0":3)", R"("NORMAL":3,"TEXCOORD_0":3)"), "accessors[3].type",
                 "NORMAL must be VEC3, got VEC2");
  // JOINTS_n and WEIGHTS_n: VEC4 (here the float uvs, VEC2, as weights).
  expect_refused(variant(R"("TEXCOORD_0":3})", R"("TEXCOORD_0":3,"WEIGHTS_0":3})"), "accessors[3].type",
                 "WEIGHTS_0 must be VEC4, got VEC2");
  // Indices: unsigned integers only.
  expect_refused(variant(R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"})",
                         R"({"bufferView":1,"componentType":5122,"count":3,"type":"SCALAR"})"),
                 "accessors[1].componentType", "indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, got SHORT (5122)");
  // A semantic name with a leading zero (TEXCOORD_01) is no glTF semantic.
  expect_warned(variant(R"("TEXCOORD_0":3})", R"("TEXCOORD_01":3})"), "meshes[0].primitives[0].attributes.TEXCOORD_01",
                "is no glTF attribute semantic");
}

// Item 1 with KHR_mesh_quantization: its extra types are allowed, and read
// as the extension's "Decoding Quantized Data" says (normalized:
// max(c / 127, -1), c / 255, max(c / 32767, -1), c / 65535; otherwise c).

namespace {

// A triangle in quantized storage: SHORT positions (stride 8), normalized
// BYTE normals (stride 4), normalized SHORT uvs, with `extensions` declared.
std::string quantized_triangle(const std::string& extensions) {
  std::string b;
  append<int16_t>(b, {0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0});
  append<uint16_t>(b, {0, 1, 2, 0});
  append<int8_t>(b, {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, -128, 0});
  append<int16_t>(b, {0, 0, 32767, 0, 0, -32768});
  std::string s = R"({"asset":{"version":"2.0"},EXT"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":2,"TEXCOORD_0":3},"indices":1}]}],
"accessors":[{"bufferView":0,"componentType":5122,"count":3,"type":"VEC3","min":[0,0,0],"max":[2,2,0]},
 {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"},
 {"bufferView":2,"componentType":5120,"normalized":true,"count":3,"type":"VEC3"},
 {"bufferView":3,"componentType":5122,"normalized":true,"count":3,"type":"VEC2"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":24,"byteStride":8},{"buffer":0,"byteOffset":24,"byteLength":6},
 {"buffer":0,"byteOffset":32,"byteLength":12,"byteStride":4},{"buffer":0,"byteOffset":44,"byteLength":12}],
"buffers":[{"byteLength":56,"uri":"data:application/octet-stream;base64,URI"}]})";
  s.replace(s.find("EXT"), 3, extensions);
  s.replace(s.find("URI"), 3, base64(b));
  return s;
}

}  // namespace

TEST(GltfValidation, MeshQuantizationIsHonouredAndDecodedAsItsSpecificationSays) {
  const std::string declared = R"("extensionsUsed":["KHR_mesh_quantization"],"extensionsRequired":["KHR_mesh_quantization"],)";
  Result r = load(quantized_triangle(declared));
  ASSERT_TRUE(r.ok) << r.error;
  std::string all;
  for (const auto& w : r.warnings) all += "\n  " + w;
  EXPECT_FALSE(r.warned("ignoring extension")) << all;
  ASSERT_EQ(r.scene.meshes.size(), 1u);
  const MeshDesc& m = r.scene.meshes[0];
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[1].x, 2.0f) << "unnormalized SHORT 2 is 2.0";
  EXPECT_EQ(m.positions[2].y, 2.0f);
  ASSERT_EQ(m.normals.size(), 3u);
  EXPECT_EQ(m.normals[0].z, 1.0f) << "normalized BYTE 127 is 1.0";
  EXPECT_EQ(m.normals[2].z, -1.0f) << "normalized BYTE -128 is max(-128 / 127, -1) = -1";
  ASSERT_EQ(m.uvs.size(), 3u);
  EXPECT_EQ(m.uvs[1].x, 1.0f) << "normalized SHORT 32767 is 1.0";
  EXPECT_EQ(m.uvs[2].y, -1.0f) << "normalized SHORT -32768 is -1.0";

  // Without the extension the same file breaks the core table.
  // (The first attribute in name order is NORMAL.)
  expect_refused(quantized_triangle(""), "accessors[2].componentType",
                 "NORMAL must be FLOAT (5126), got normalized BYTE (5120) (the file does not use KHR_mesh_quantization)");
  // With it, a type even the extension does not allow is still refused.
  std::string uint_normals = quantized_triangle(declared);
  uint_normals.replace(uint_normals.find(R"("componentType":5120,"normalized":true)"), 38, R"("componentType":5120)");
  expect_refused(uint_normals, "accessors[2].normalized", "NORMAL must be FLOAT (5126), normalized BYTE (5120) or normalized SHORT (5122) (with KHR_mesh_quantization), got BYTE (5120)");
  // The extension says files using it list it in extensionsRequired too.
  expect_warned(quantized_triangle(R"("extensionsUsed":["KHR_mesh_quantization"],)"), "extensionsUsed",
                "KHR_mesh_quantization is used but not listed in extensionsRequired");
}

// Item 2: every index into the document's arrays (the issue's second file:
// a top-level scene past the end of scenes rendered another scene).
TEST(GltfValidation, EveryIndexInTheDocumentIsChecked) {
  struct Case {
    const char* from;
    const char* to;
    const char* path;
    const char* why;
  };
  const Case cases[] = {
      {R"("scene":0)", R"("scene":1)", "scene", "names scene 1, which does not exist (the file has 1)"},
      {R"("scenes":[{"nodes":[0,1]}])", R"("scenes":[{"nodes":[0,5]}])", "scenes[0].nodes[1]", "names node 5, which does not exist"},
      {R"({"mesh":0})", R"({"mesh":0,"children":[7]})", "nodes[0].children[0]", "names node 7"},
      {R"({"mesh":0})", R"({"mesh":4})", "nodes[0].mesh", "names mesh 4, which does not exist"},
      {R"({"camera":0,)", R"({"camera":2,)", "nodes[1].camera", "names camera 2, which does not exist"},
      {R"({"mesh":0})", R"({"mesh":0,"skin":0})", "nodes[0].skin", "names skin 0, which does not exist (the file has 0)"},
      {R"({"mesh":0})", R"({"mesh":0,"extensions":{"KHR_lights_punctual":{"light":3}}})",
       "nodes[0].extensions.KHR_lights_punctual.light", "names light 3"},
      {R"("indices":1})", R"("indices":1,"material":2})", "meshes[0].primitives[0].material", "names material 2"},
      {R"("POSITION":0,)", R"("POSITION":9,)", "meshes[0].primitives[0].attributes.POSITION", "names accessor 9"},
      {R"({"bufferView":3,)", R"({"bufferView":6,)", "accessors[3].bufferView", "names bufferView 6"},
      {R"({"buffer":0,"byteOffset":80,)", R"({"buffer":1,"byteOffset":80,)", "bufferViews[3].buffer", "names buffer 1"},
      {R"("indices":1})", R"("indices":1,"targets":[{"POSITION":12}]})", "meshes[0].primitives[0].targets[0].POSITION",
       "names accessor 12"},
      {R"("asset":)", R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":3}}}],"asset":)",
       "materials[0].pbrMetallicRoughness.baseColorTexture.index", "names texture 3"},
      {R"("asset":)", R"("materials":[{"normalTexture":{"index":1}}],"textures":[{"source":0}],"asset":)",
       "materials[0].normalTexture.index", "names texture 1"},
      {R"("asset":)", R"("textures":[{"source":2}],"asset":)", "textures[0].source", "names image 2"},
      {R"("asset":)", R"("textures":[{"sampler":5}],"asset":)", "textures[0].sampler", "names sampler 5, which does not exist"},
      {R"("asset":)", R"("skins":[{"joints":[0,8]}],"asset":)", "skins[0].joints[1]", "names node 8"},
      {R"("asset":)", R"("skins":[{"joints":[0],"inverseBindMatrices":6}],"asset":)", "skins[0].inverseBindMatrices", "names accessor 6"},
      {R"("asset":)", R"("animations":[{"channels":[{"sampler":0,"target":{"node":9,"path":"translation"}}],"samplers":[{"input":0,"output":0}]}],"asset":)",
       "animations[0].channels[0].target.node", "names node 9"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.path);
    expect_refused(variant(c.from, c.to), c.path, c.why);
  }
  // Nodes form strict trees, and scenes list only their roots (3.5).
  expect_refused(variant(R"({"mesh":0})", R"({"mesh":0,"children":[1]})"), "scenes[0].nodes[1]",
                 "node 1 is a child of nodes[0], but a scene lists only root nodes");
  expect_refused(variant("\"scenes\":[{\"nodes\":[0,1]}],\n\"nodes\":[{\"mesh\":0},",
                         R"("scenes":[{"nodes":[1,2,3]}],"nodes":[{"mesh":0},{"children":[0]},{"children":[0]},)"),
                 "nodes[2].children[0]", "node 0 is already a child of nodes[1]");
}

// Item 2: byte ranges (offset + stride x count inside the view, the view
// inside its buffer), strides, sparse data and alignment.
TEST(GltfValidation, ByteRangesStridesAndAlignmentAreChecked) {
  expect_refused(variant(R"({"bufferView":2,"componentType":5126,"count":3,"type":"VEC3"})",
                         R"({"bufferView":2,"byteOffset":4,"componentType":5126,"count":3,"type":"VEC3"})"),
                 "accessors[2].count", "reads past the end of bufferViews[2]");
  expect_refused(variant(R"({"buffer":0,"byteOffset":80,"byteLength":24})", R"({"buffer":0,"byteOffset":88,"byteLength":24})"),
                 "bufferViews[3].byteLength", "lies past the end of buffers[0], which holds 104 bytes");
  expect_refused(variant(R"({"buffer":0,"byteOffset":44,"byteLength":36})", R"({"buffer":0,"byteOffset":44,"byteLength":36,"byteStride":8})"),
                 "bufferViews[2].byteStride", "byteStride 8, less than one element (12 bytes) of accessors[2]");
  // An index bufferView must not have a stride: Lantern would honour it, a GPU would not.
  expect_refused(variant(R"({"buffer":0,"byteOffset":36,"byteLength":6})", R"({"buffer":0,"byteOffset":36,"byteLength":12,"byteStride":4})"),
                 "bufferViews[1].byteStride", "defined on a bufferView of indices (accessors[1])");
  // Sparse: more values than elements; indices not increasing.
  const std::string sparse_from = R"({"bufferView":3,"componentType":5126,"count":3,"type":"VEC2"})";
  // Indices (uint16 0, 1 at byte 36 in the index view) and values (the uvs) reused as sparse data.
  expect_refused(variant(sparse_from, R"({"bufferView":3,"componentType":5126,"count":3,"type":"VEC2","sparse":{"count":4,
      "indices":{"bufferView":1,"componentType":5123},"values":{"bufferView":3}}})"),
                 "accessors[3].sparse.count", "4 sparse values for an accessor of count 3");
  std::string b = bytes_of_triangle();
  b.replace(36, 6, std::string("\x01\x00\x01\x00\x02\x00", 6));  // indices 1, 1, 2: the index view doubles as sparse indices
  expect_refused(variant(sparse_from, R"({"bufferView":3,"componentType":5126,"count":3,"type":"VEC2","sparse":{"count":2,
      "indices":{"bufferView":1,"componentType":5123},"values":{"bufferView":3}}})", b),
                 "accessors[3].sparse.indices", "sparse index 1 follows 1 (they must be strictly increasing)");
  // Alignment: normalized UNSIGNED_BYTE uvs are allowed, but 2-byte
  // elements break the 4-byte rule for vertex attributes. Still readable: a warning.
  expect_warned(variant(sparse_from, R"({"bufferView":3,"componentType":5121,"normalized":true,"count":3,"type":"VEC2"})"),
                "accessors[3]", "TEXCOORD_0 elements are not aligned to 4 bytes (byteOffset 0, stride 2)");
  // Two vertex attributes in one bufferView without byteStride: a warning.
  expect_warned(variant(R"({"bufferView":2,"componentType":5126,"count":3,"type":"VEC3"})",
                        R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})"),
                "bufferViews[0].byteStride", "not defined, though 2 vertex attribute accessors share this bufferView");
}

// The rest of the table and of the tree rules: COLOR_n, TANGENT and
// JOINTS_n by type and component type, the sparse index type, and a node
// that is its own ancestor (a cycle: it then has a parent, so a scene cannot
// list it as a root).
TEST(GltfValidation, ColourTangentJointsSparseIndicesAndNodeCycles) {
  expect_refused(variant(R"("TEXCOORD_0":3})", R"("TEXCOORD_0":3,"COLOR_0":1})"), "accessors[1].type",
                 "COLOR_0 must be VEC3 or VEC4, got SCALAR");
  expect_refused(variant(R"("TEXCOORD_0":3})", R"("TEXCOORD_0":3,"TANGENT":2})"), "accessors[2].type",
                 "TANGENT must be VEC4, got VEC3");
  expect_refused(variant(R"("TEXCOORD_0":3})", R"("TEXCOORD_0":3,"JOINTS_0":3})"), "accessors[3].type",
                 "JOINTS_0 must be VEC4, got VEC2");
  // Float joints: the normals' accessor read as two float VEC4 (32 of its 36 bytes) and named JOINTS_0.
  std::string joints = variant(R"({"bufferView":2,"componentType":5126,"count":3,"type":"VEC3"})",
                               R"({"bufferView":2,"componentType":5126,"count":2,"type":"VEC4"})");
  joints.replace(joints.find(R"("NORMAL":2,)"), 11, "");
  joints.replace(joints.find(R"("TEXCOORD_0":3})"), 15, R"("TEXCOORD_0":3,"JOINTS_0":2})");
  expect_refused(joints, "accessors[2].componentType", "JOINTS_0 must be UNSIGNED_BYTE (5121) or UNSIGNED_SHORT (5123), got FLOAT (5126)");
  const std::string sparse_from = R"({"bufferView":3,"componentType":5126,"count":3,"type":"VEC2"})";
  expect_refused(variant(sparse_from, R"({"bufferView":3,"componentType":5126,"count":3,"type":"VEC2","sparse":{"count":2,
      "indices":{"bufferView":1,"componentType":5122},"values":{"bufferView":3}}})"),
                 "accessors[3].sparse.indices.componentType", "sparse indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  // Sparse data is tightly packed: a stride on its values' bufferView is refused.
  std::string strided = variant(sparse_from, R"({"bufferView":3,"componentType":5126,"count":3,"type":"VEC2","sparse":{"count":2,
      "indices":{"bufferView":1,"componentType":5123},"values":{"bufferView":3}}})");
  strided.replace(strided.find(R"({"buffer":0,"byteOffset":80,"byteLength":24})"), 44,
                  R"({"buffer":0,"byteOffset":80,"byteLength":24,"byteStride":8})");
  expect_refused(strided, "bufferViews[3].byteStride", "defined on a bufferView of sparse values");
  expect_refused(variant(R"("nodes":[{"mesh":0},)", R"("nodes":[{"mesh":0,"children":[0]},)"), "scenes[0].nodes[0]",
                 "node 0 is a child of nodes[0], but a scene lists only root nodes");
}

// Item 2: extensionsRequired.
TEST(GltfValidation, RequiredExtensionsMustBeSupportedAndUsed) {
  expect_refused(variant(R"("asset":)", R"("extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"],"asset":)"),
                 "extensionsRequired[0]", "requires extension KHR_draco_mesh_compression, which Lantern does not support",
                 ErrorCode::UnsupportedFeature);
  expect_warned(variant(R"("asset":)", R"("extensionsRequired":["KHR_texture_transform"],"asset":)"), "extensionsRequired[0]",
                "KHR_texture_transform is required but not listed in extensionsUsed");
}

// Item 3: the loader's own checks under the same policy.
TEST(GltfValidation, TheLoadersOwnChecksFollowThePolicy) {
  // Attribute counts differ: which normal belongs to which vertex is unknown
  // (NORMAL had been dropped with a warning, and the mesh drawn flat).
  expect_refused(variant(R"({"bufferView":2,"componentType":5126,"count":3,"type":"VEC3"})",
                         R"({"bufferView":2,"componentType":5126,"count":2,"type":"VEC3"})"),
                 "meshes[0].primitives[0].attributes.NORMAL", "accessors[2] has count 2, but POSITION has 3");
  // The largest index of its type is reserved (primitive restart).
  std::string b = bytes_of_triangle();
  b.replace(40, 2, std::string("\xff\xff", 2));
  expect_refused(gltf_with(b), "accessors[1]", "index 2 is 65535, the largest value of its component type");
  // No POSITION: the specification asks for the primitive to be skipped.
  expect_warned(variant(R"("POSITION":0,"NORMAL":2,"TEXCOORD_0":3)", R"("NORMAL":2,"TEXCOORD_0":3)"),
                "meshes[0].primitives[0].attributes", "no POSITION: skipping the primitive");
  // Factors outside the schema's [0, 1] are clamped, and said to be.
  expect_warned(variant(R"("indices":1})", R"("indices":1,"material":0})").insert(1, R"("materials":[{"pbrMetallicRoughness":{"roughnessFactor":1.5}}],)"),
                "materials[0].pbrMetallicRoughness.roughnessFactor", "1.500000 is outside [0, 1]: clamped");
  // Camera errors start with their path.
  expect_refused(variant(R"("yfov":0.8)", R"("yfov":0)"), "cameras[0].perspective.yfov", "has yfov 0.000000");
}

// Breaches that leave the picture as meant are warnings with their path:
// POSITION without min and max; a TEXCOORD_1 without TEXCOORD_0. (The
// JOINTS_n for every WEIGHTS_n rule is in the same function, untested here:
// skins are ignored.)
TEST(GltfValidation, SetNumberingAndPositionBoundsAreWarnedAbout) {
  expect_warned(variant(R"("type":"VEC3","min":[0,0,0],"max":[1,1,0]})", R"("type":"VEC3"})"), "accessors[0]",
                "a POSITION accessor must have min and max");
  expect_warned(variant(R"("TEXCOORD_0":3)", R"("TEXCOORD_1":3)"), "meshes[0].primitives[0].attributes",
                "TEXCOORD_n sets must be numbered 0, 1, ... without gaps (found 1, the highest TEXCOORD_1)");
}

// Two indices tinygltf refuses itself, before Lantern's checks: the refusal
// still names the JSON path.
TEST(GltfValidation, RefusalsByTheParserNameTheirPath) {
  expect_refused(variant(R"("indices":1)", R"("indices":9)"), "meshes[0].primitives[0].indices",
                 "names accessor 9, which does not exist (the file has 4)");
  expect_refused(variant(R"("buffers":[)", R"("images":[{"bufferView":7,"mimeType":"image/png"}],"buffers":[)"),
                 "images[0].bufferView", "names bufferView 7, which does not exist (the file has 4)");
}

// Principled v2 from a glTF (issue 32): extras.lantern_bsdf "principled_v2"
// picks the kind, and KHR_materials_specular maps as Blender 4.x's importer
// maps it (Specular IOR Level = specularFactor / 2, Specular Tint =
// specularColorFactor), with no warning; the v1 kind still warns that it
// has no specular colour.
TEST(GltfValidation, PrincipledV2FromExtrasReadsKhrMaterialsSpecular) {
  const std::string material =
      R"("materials":[{"name":"v2","extras":{"lantern_bsdf":"principled_v2"},"extensions":{"KHR_materials_specular":)"
      R"({"specularFactor":0.6,"specularColorFactor":[1,0.5,0.25]}}}],"meshes":[{"primitives":[{"material":0,)";
  const std::string json = variant(R"("meshes":[{"primitives":[{)", material, bytes_of_triangle(),
                                   R"("extensionsUsed":["KHR_materials_specular"],)");
  Result r = load(json);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.scene.materials.size(), 1u);
  const MaterialDesc& m = r.scene.materials[0];
  EXPECT_EQ(m.kind, MaterialKind::PrincipledV2);
  EXPECT_FLOAT_EQ(m.v2.specular_ior_level, 0.3f);
  EXPECT_FLOAT_EQ(m.v2.specular_tint.y, 0.5f);
  EXPECT_FLOAT_EQ(m.v2.specular_tint.z, 0.25f);
  EXPECT_FALSE(r.warned("KHR_materials_specular")) << r.warnings.front();
  std::string v1 = json;
  v1.replace(v1.find("principled_v2"), 13, "principled");
  Result r1 = load(v1);
  ASSERT_TRUE(r1.ok) << r1.error;
  EXPECT_EQ(r1.scene.materials[0].kind, MaterialKind::Principled);
  EXPECT_TRUE(r1.warned("KHR_materials_specular: specularColorFactor is not supported"));
}
