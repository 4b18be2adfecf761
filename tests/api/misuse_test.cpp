// Wrong use of the C API and bad scene data get an error code and a message
// naming the problem; nothing crashes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "test_scenes.h"

using namespace test;

namespace {

struct Log {
  std::vector<std::string> lines;
  static void fn(void* user, const char* message) { static_cast<Log*>(user)->lines.push_back(message); }
  bool contains(const std::string& s) const {
    for (const auto& l : lines)
      if (l.find(s) != std::string::npos) return true;
    return false;
  }
};

std::string write_file(const std::string& name, const std::string& content) {
  std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << content;
  return path;
}

// Loads a glTF file into a fresh scene; returns the error and its message.
LTNError load(const std::string& path, std::string& message) {
  LTNDevice d = ltnNewDevice();
  LTNScene s = ltnNewScene(d);
  LTNError e = ltnSceneLoadGLTF(s, path.c_str(), nullptr);
  if (e == LTN_ERROR_NONE) e = ltnCommit(s);
  message = take_error();
  ltnRelease(s);
  ltnRelease(d);
  return e;
}

const char* kTriangle = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
 {"bufferView":1,"componentType":5125,"count":3,"type":"SCALAR"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":12}],
"buffers":[{"byteLength":BYTES,"uri":"data:application/octet-stream;base64,URI"}]})";

std::string triangle_gltf(const float pos[9], const uint32_t idx[3], size_t truncate_to = 48) {
  std::string bytes(reinterpret_cast<const char*>(pos), 36);
  bytes.append(reinterpret_cast<const char*>(idx), 12);
  bytes.resize(truncate_to);
  std::string enc = base64(bytes);
  std::string s = kTriangle;
  s.replace(s.find("BYTES"), 5, std::to_string(bytes.size()));
  s.replace(s.find("URI"), 3, enc);
  return s;
}

// One triangle whose material's base colour is a texture from the image at `uri`.
std::string textured_triangle_gltf(const std::string& uri) {
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint32_t idx[3] = {0, 1, 2};
  std::string gltf = triangle_gltf(pos, idx);
  gltf.replace(gltf.find("\"attributes\":{\"POSITION\":0}"), 27, "\"attributes\":{\"POSITION\":0},\"material\":0");
  gltf.insert(gltf.rfind('}'), ",\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}],"
                               "\"textures\":[{\"source\":0}],\"images\":[{\"uri\":\"" + uri + "\"}]");
  return gltf;
}

}  // namespace

TEST(Misuse, NullAndWrongKindHandles) {
  take_error();
  EXPECT_EQ(ltnCommit(nullptr), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("NULL"), std::string::npos);
  LTNDevice d = ltnNewDevice();
  LTNScene s = ltnNewScene(d);
  LTNMaterial m = ltnNewMaterial(d, "diffuse");
  EXPECT_EQ(ltnSceneAttachMesh(s, reinterpret_cast<LTNMesh>(m)), -1);  // a C host can get here with a cast
  LTNError code;
  EXPECT_NE(take_error(&code).find("expected a mesh"), std::string::npos);
  EXPECT_EQ(code, LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(ltnNewMaterial(d, "velvet"), nullptr);
  EXPECT_NE(take_error().find("velvet"), std::string::npos);
  EXPECT_EQ(ltnNewLight(nullptr, "point"), nullptr);
  take_error();
  ltnRetain(nullptr);  // both as free(NULL), as the header says
  ltnRelease(nullptr);
  EXPECT_EQ(take_error(&code), "");
  EXPECT_EQ(code, LTN_ERROR_NONE);
  EXPECT_EQ(ltnGetParameterInfo(0, nullptr), 0);
  EXPECT_NE(take_error(&code).find("info is NULL"), std::string::npos);
  EXPECT_EQ(code, LTN_ERROR_INVALID_ARGUMENT);
  ltnRelease(m);
  ltnRelease(s);
  ltnRelease(d);
}

TEST(Misuse, ReleaseTwiceAndUseAfterReleaseAreReported) {
  LTNDevice d = ltnNewDevice();
  LTNRenderer r = ltnNewRenderer(d);
  ltnRelease(r);
  take_error();
  ltnRelease(r);  // second release: detected, not a crash
  LTNError code;
  EXPECT_NE(take_error(&code).find("released twice"), std::string::npos);
  EXPECT_EQ(code, LTN_ERROR_INVALID_OPERATION);
  EXPECT_EQ(ltnSetInt(r, "spp", 4), LTN_ERROR_INVALID_OPERATION);
  take_error();
  ltnRelease(d);
}

// A released handle never names a newer object, though the newer one may
// reuse the freed one's memory (handles were addresses: a stale handle then
// set, committed and released the newer object). 100 rounds of release and
// new, each checked.
TEST(Misuse, StaleHandlesNeverNameANewerObject) {
  LTNDevice d = ltnNewDevice();
  int confused = 0;
  for (int i = 0; i < 100; ++i) {
    LTNMaterial old_one = ltnNewMaterial(d, "diffuse");
    ltnRelease(old_one);
    LTNMaterial new_one = ltnNewMaterial(d, "diffuse");
    if (old_one == new_one) ++confused;
    if (ltnSetFloat3(old_one, "base_color", 1, 0, 0) != LTN_ERROR_INVALID_OPERATION) ++confused;
    take_error();
    ltnRelease(old_one);  // must not release new_one
    take_error();
    if (ltnCommit(new_one) != LTN_ERROR_NONE) ++confused;
    take_error();
    ltnRelease(new_one);
  }
  EXPECT_EQ(confused, 0);
  EXPECT_EQ(take_error(), "");
  ltnRelease(d);
}

// Every code has its header name; a value the header does not define is
// named as such, not a crash (C lets any int through).
TEST(Misuse, ErrorNamesAreTheHeadersSpelling) {
  EXPECT_STREQ(ltnGetErrorName(LTN_ERROR_NONE), "LTN_ERROR_NONE");
  EXPECT_STREQ(ltnGetErrorName(LTN_ERROR_INVALID_ARGUMENT), "LTN_ERROR_INVALID_ARGUMENT");
  EXPECT_STREQ(ltnGetErrorName(LTN_ERROR_CANCELLED), "LTN_ERROR_CANCELLED");
  EXPECT_STREQ(ltnGetErrorName(LTN_ERROR_UNKNOWN_PARAMETER), "LTN_ERROR_UNKNOWN_PARAMETER");
  LTNError strange;
  const int value = 77;
  std::memcpy(&strange, &value, sizeof value);
  EXPECT_STREQ(ltnGetErrorName(strange), "LTN_ERROR_UNKNOWN_CODE");
  for (int c = 0; c <= 9; ++c) {
    LTNError e;
    std::memcpy(&e, &c, sizeof c);
    EXPECT_STRNE(ltnGetErrorName(e), "LTN_ERROR_UNKNOWN_CODE") << c;
  }
  EXPECT_EQ(take_error(), "");
}

TEST(Misuse, ParametersAreCheckedByNameTypeAndRange) {
  LTNDevice d = ltnNewDevice();
  LTNRenderer r = ltnNewRenderer(d);
  EXPECT_EQ(ltnSetInt(r, "sppp", 4), LTN_ERROR_UNKNOWN_PARAMETER);
  EXPECT_NE(take_error().find("'sppp'"), std::string::npos);
  EXPECT_EQ(ltnSetString(r, "spp", "many"), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  EXPECT_EQ(ltnSetInt(r, "width", 0), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("width"), std::string::npos);
  EXPECT_EQ(ltnSetInt(r, "width", 2000000), LTN_ERROR_INVALID_ARGUMENT);  // beyond the range (what is within it but too big: MemoryBudget)
  take_error();
  EXPECT_EQ(ltnSetFloat(r, "time_limit", -1), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  EXPECT_EQ(ltnSetFloat(r, "time_limit", NAN), LTN_ERROR_INVALID_ARGUMENT);
  take_error();
  EXPECT_EQ(ltnSetString(r, "integrator", "magic"), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("magic"), std::string::npos);
  EXPECT_EQ(ltnSetInt(r, "spp", 0), LTN_ERROR_NONE);
  EXPECT_EQ(ltnCommit(r), LTN_ERROR_INVALID_ARGUMENT) << "spp 0 needs a time limit";
  EXPECT_NE(take_error().find("time_limit"), std::string::npos);
  LTNMaterial glass = ltnNewMaterial(d, "glass");
  // Scene objects' values are checked at the set too, as the renderer's.
  EXPECT_EQ(ltnSetFloat(glass, "ior", -1), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("'ior'"), std::string::npos);
  LTNLight l = ltnNewLight(d, "rect");
  EXPECT_EQ(ltnSetFloat(l, "size_x", 0), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("light parameter 'size_x' = 0 is outside (0, "), std::string::npos);
  ltnSetFloat3(l, "direction", 0, 0, 0);  // valid alone; with the others, at the commit
  EXPECT_EQ(ltnCommit(l), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("direction must not be zero"), std::string::npos);
  ltnRelease(l);
  ltnRelease(glass);
  ltnRelease(r);
  ltnRelease(d);
}

// Numbers in messages as a person writes them: a huge value in a few
// characters, whole numbers whole (a value and its bound that print alike
// told nothing), a float in its own digits.
TEST(Misuse, NumbersInMessagesReadAsWritten) {
  LTNDevice d = ltnNewDevice();
  LTNRenderer r = ltnNewRenderer(d);
  EXPECT_EQ(ltnSetInt(r, "width", 1048577), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("'width' = 1048577 is outside [1, 1048576]"), std::string::npos);
  EXPECT_EQ(ltnSetFloat(r, "time_limit", -0.1f), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("= -0.1 is outside"), std::string::npos);
  LTNLight l = ltnNewLight(d, "point");
  EXPECT_EQ(ltnSetFloat(l, "strength", 1e300), LTN_ERROR_INVALID_ARGUMENT);
  std::string huge = take_error();
  EXPECT_NE(huge.find("= 1e+300 is beyond"), std::string::npos) << huge;
  EXPECT_LT(huge.size(), 100u) << huge;
  LTNMaterial m = ltnNewMaterial(d, "principled");
  EXPECT_EQ(ltnSetFloat(m, "roughness", 1.25f), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("'roughness' = 1.25 is outside [0, 1]"), std::string::npos);
  ltnRelease(m);
  ltnRelease(l);
  ltnRelease(r);
  ltnRelease(d);
}

TEST(Misuse, FirstErrorPerThreadIsKeptAndCallbackSeesAll) {
  LTNDevice d = ltnNewDevice();
  struct Seen {
    int count = 0;
    static void fn(void* u, LTNError, const char*) { ++static_cast<Seen*>(u)->count; }
  } seen;
  ltnSetDeviceErrorFunction(d, Seen::fn, &seen);
  LTNRenderer r = ltnNewRenderer(d);
  take_error();
  ltnSetInt(r, "first_bad", 1);
  ltnSetInt(r, "second_bad", 1);
  std::string m = take_error();
  EXPECT_NE(m.find("first_bad"), std::string::npos);
  EXPECT_EQ(ltnGetError(nullptr), LTN_ERROR_NONE) << "reading clears it";
  EXPECT_EQ(seen.count, 2);
  ltnRelease(r);
  ltnRelease(d);
}

// Errors of calls that name no live device reach the process's callback
// (and only those: a device's errors go to the device's).
TEST(Misuse, ErrorsThatNameNoDeviceReachTheProcessCallback) {
  struct Seen {
    std::vector<std::pair<LTNError, std::string>> errors;
    static void fn(void* u, LTNError code, const char* m) { static_cast<Seen*>(u)->errors.emplace_back(code, m); }
  } process, device_seen;
  ltnSetErrorFunction(Seen::fn, &process);
  LTNDevice d = ltnNewDevice();
  ltnSetDeviceErrorFunction(d, Seen::fn, &device_seen);
  LTNMaterial m = ltnNewMaterial(d, "diffuse");
  ltnRelease(m);
  ltnCommit(m);                          // a released handle
  ltnCommit(nullptr);                    // NULL
  ltnCheckImagePath("frame.xyz");        // needs no device
  ltnGetParameterInfo(0, nullptr);
  ltnSetFloat(ltnNewRenderer(nullptr), "spp", 1);  // no device to make it on
  LTNMaterial live_m = ltnNewMaterial(d, "diffuse");
  ltnSetInt(live_m, "no_such_parameter", 1);  // names the device's object: not the process's
  ltnSetErrorFunction(nullptr, nullptr);
  ltnCommit(nullptr);                    // after the callback is removed: not seen
  take_error();
  ASSERT_EQ(process.errors.size(), 6u);
  EXPECT_NE(process.errors[0].second.find("released"), std::string::npos) << process.errors[0].second;
  EXPECT_NE(process.errors[2].second.find("xyz"), std::string::npos) << process.errors[2].second;
  for (const auto& e : process.errors) EXPECT_NE(e.first, LTN_ERROR_NONE);
  ASSERT_EQ(device_seen.errors.size(), 1u);
  EXPECT_NE(device_seen.errors[0].second.find("no_such_parameter"), std::string::npos);
  ltnRelease(live_m);
  ltnRelease(d);
}

// A host checks the output's name before an hour's render, not after it;
// the check and the writer must agree, so both are asked the same paths.
TEST(Misuse, ImagePathsAreCheckedByTheWritersOwnRule) {
  EXPECT_EQ(ltnCheckImagePath(nullptr), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("path is NULL"), std::string::npos);
  for (const char* ok : {"a.exr", "a.png", "A.PNG", "dir.v2/frame.exr"}) {
    EXPECT_EQ(ltnCheckImagePath(ok), LTN_ERROR_NONE) << ok;
    EXPECT_EQ(take_error(), "") << ok;
  }
  LTNDevice d = ltnNewDevice();
  LTNScene s = ltnNewScene(d);
  LTNRenderer r = ltnNewRenderer(d);
  ltnSetInt(r, "width", 4);
  ltnSetInt(r, "height", 4);
  ltnSetInt(r, "spp", 1);
  ASSERT_EQ(ltnCommit(r), LTN_ERROR_NONE);
  ASSERT_EQ(ltnCommit(s), LTN_ERROR_NONE);
  ASSERT_EQ(ltnRender(r, s), LTN_ERROR_NONE);
  const std::string dir = ::testing::TempDir();
  const struct {
    std::string path, message;
  } bad[] = {{dir + "/render.xyz", "no image format for extension '.xyz'"},
             {dir + "/render", "has no extension"},
             // The directory's dot is not the file's extension.
             {dir + "/renders.v2/frame", "has no extension"}};
  for (const auto& b : bad) {
    EXPECT_EQ(ltnCheckImagePath(b.path.c_str()), LTN_ERROR_INVALID_ARGUMENT) << b.path;
    const std::string checked = take_error();
    EXPECT_NE(checked.find(b.message), std::string::npos) << checked;
    EXPECT_EQ(ltnWriteImage(r, b.path.c_str()), LTN_ERROR_INVALID_ARGUMENT) << b.path << ": the same code as the check";
    const std::string written = take_error();
    EXPECT_NE(written.find(b.message), std::string::npos) << written;
  }
  // Every format the header names is written.
  for (const char* ext : {"exr", "hdr", "tif", "tiff", "png", "jpg", "bmp", "tga"}) {
    const std::string path = dir + "/formats." + ext;
    EXPECT_EQ(ltnWriteImage(r, path.c_str()), LTN_ERROR_NONE) << path << ": " << take_error();
    std::ifstream written(path, std::ios::binary | std::ios::ate);
    EXPECT_GT(written.tellg(), 0) << path;
  }
  EXPECT_EQ(ltnWriteImage(r, "/nonexistent-directory/frame.exr"), LTN_ERROR_IO);
  take_error();
  ltnRelease(r);
  ltnRelease(s);
  ltnRelease(d);
}

TEST(Misuse, RenderBeforeCommitAndSmallFramebuffer) {
  LTNDevice d = ltnNewDevice();
  LTNScene s = ltnNewScene(d);
  LTNRenderer r = ltnNewRenderer(d);
  EXPECT_EQ(ltnRender(r, s), LTN_ERROR_INVALID_OPERATION);
  EXPECT_NE(take_error().find("the renderer was never committed: call ltnCommit on it first"), std::string::npos);
  ltnSetInt(r, "width", 8);
  ltnSetInt(r, "height", 8);
  ltnSetInt(r, "spp", 1);
  ltnCommit(r);
  EXPECT_EQ(ltnRender(r, s), LTN_ERROR_INVALID_OPERATION);
  EXPECT_NE(take_error().find("the scene was never committed"), std::string::npos);
  float px[4];
  EXPECT_EQ(ltnReadFramebuffer(r, px, sizeof px, LTN_ROWS_TOP_DOWN), LTN_ERROR_INVALID_OPERATION);
  take_error();
  Log log;
  ltnSetDeviceLogFunction(d, Log::fn, &log);
  ASSERT_EQ(ltnCommit(s), LTN_ERROR_NONE);  // an empty scene is valid: black, with warnings
  EXPECT_TRUE(log.contains("no lights"));
  EXPECT_TRUE(log.contains("no camera"));
  ASSERT_EQ(ltnRender(r, s), LTN_ERROR_NONE);
  EXPECT_EQ(ltnReadFramebuffer(r, px, sizeof px, LTN_ROWS_TOP_DOWN), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("too small"), std::string::npos);
  std::vector<float> img(8 * 8 * 4);
  ASSERT_EQ(ltnReadFramebuffer(r, img.data(), img.size() * 4, LTN_ROWS_BOTTOM_UP), LTN_ERROR_NONE);
  for (size_t i = 0; i < img.size(); i += 4) EXPECT_EQ(img[i], 0.0f);
  ltnRelease(r);
  ltnRelease(s);
  ltnRelease(d);
}

TEST(BadScene, NaNPositionsIndexOutOfRangeAndZeroAreaTriangles) {
  Device d;
  Log log;
  ltnSetDeviceLogFunction(d.get(), Log::fn, &log);
  float pos[9] = {0, 0, 0, 1, 0, 0, 0, NAN, 0};
  uint32_t idx[3] = {0, 1, 2};
  {
    LTNScene s = ltnNewScene(d.get());
    LTNMesh m = ltnNewMesh(d.get());
    ltnSetMeshBuffer(m, LTN_BUFFER_POSITION, pos, 3);
    ltnSetMeshBuffer(m, LTN_BUFFER_INDEX, idx, 1);
    ltnCommit(m);
    ltnSceneAttachMesh(s, m);
    EXPECT_EQ(ltnCommit(s), LTN_ERROR_INVALID_SCENE);
    EXPECT_NE(take_error().find("position 2 is NaN"), std::string::npos);
    ltnRelease(m);
    ltnRelease(s);
  }
  {
    pos[7] = 1;
    uint32_t bad[3] = {0, 1, 7};
    LTNScene s = ltnNewScene(d.get());
    LTNMesh m = ltnNewMesh(d.get());
    ltnSetMeshBuffer(m, LTN_BUFFER_POSITION, pos, 3);
    ltnSetMeshBuffer(m, LTN_BUFFER_INDEX, bad, 1);
    ltnCommit(m);
    ltnSceneAttachMesh(s, m);
    EXPECT_EQ(ltnCommit(s), LTN_ERROR_INVALID_SCENE);
    EXPECT_NE(take_error().find("uses vertex 7"), std::string::npos);
    ltnRelease(m);
    ltnRelease(s);
  }
  {
    float flat[9] = {0, 0, 0, 1, 0, 0, 2, 0, 0};
    LTNScene s = ltnNewScene(d.get());
    LTNMesh m = ltnNewMesh(d.get());
    ltnSetMeshBuffer(m, LTN_BUFFER_POSITION, flat, 3);
    ltnSetMeshBuffer(m, LTN_BUFFER_INDEX, idx, 1);
    ltnCommit(m);
    ltnSceneAttachMesh(s, m);
    EXPECT_EQ(ltnCommit(s), LTN_ERROR_NONE);
    EXPECT_TRUE(log.contains("zero-area"));
    LTNSceneInfo info;
    ltnGetSceneInfo(s, &info);
    EXPECT_EQ(info.skipped_triangles, 1u);
    ltnRelease(m);
    ltnRelease(s);
  }
  {
    float normals[9] = {NAN, 0, 1, 0, 0, 0, 0, 0, 1};  // NaN, zero, fine
    LTNScene s = ltnNewScene(d.get());
    LTNMesh m = ltnNewMesh(d.get());
    ltnSetMeshBuffer(m, LTN_BUFFER_POSITION, pos, 3);
    ltnSetMeshBuffer(m, LTN_BUFFER_NORMAL, normals, 3);
    ltnSetMeshBuffer(m, LTN_BUFFER_INDEX, idx, 1);
    ltnCommit(m);
    ltnSceneAttachMesh(s, m);
    EXPECT_EQ(ltnCommit(s), LTN_ERROR_NONE);
    EXPECT_TRUE(log.contains("2 normal(s) are NaN, infinite or zero in mesh 0"));
    EXPECT_TRUE(log.contains("using the geometric normal there"));
    ltnRelease(m);
    ltnRelease(s);
  }
  {
    LTNMesh m = ltnNewMesh(d.get());
    EXPECT_EQ(ltnCommit(m), LTN_ERROR_INVALID_ARGUMENT) << "a mesh without positions";
    EXPECT_NE(take_error().find("POSITION"), std::string::npos);
    ltnRelease(m);
  }
}

TEST(BadGLTF, EveryBrokenFileGetsAClearError) {
  std::string msg;
  EXPECT_EQ(load(::testing::TempDir() + "/does-not-exist.gltf", msg), LTN_ERROR_IO);
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;

  EXPECT_EQ(load(write_file("broken.gltf", "{\"asset\": {\"version\": \"2.0\""), msg), LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("cannot load glTF"), std::string::npos) << msg;

  float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  uint32_t idx[3] = {0, 1, 2};
  EXPECT_EQ(load(write_file("ok.gltf", triangle_gltf(pos, idx)), msg), LTN_ERROR_NONE) << msg;

  uint32_t out_of_range[3] = {0, 1, 9};
  EXPECT_EQ(load(write_file("index.gltf", triangle_gltf(pos, out_of_range)), msg), LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("uses vertex 9"), std::string::npos) << msg;

  float nan_pos[9] = {0, 0, 0, 1, 0, 0, 0, INFINITY, 0};
  EXPECT_EQ(load(write_file("inf.gltf", triangle_gltf(nan_pos, idx)), msg), LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("NaN or infinite"), std::string::npos) << msg;

  // the buffer declares 48 bytes but carries 40: tinygltf or our range check must refuse it
  std::string shortbuf = triangle_gltf(pos, idx, 40);
  shortbuf.replace(shortbuf.find("\"byteLength\":40"), 15, "\"byteLength\":48");
  EXPECT_EQ(load(write_file("short.gltf", shortbuf), msg), LTN_ERROR_INVALID_SCENE);
  EXPECT_FALSE(msg.empty());

  // a bufferView longer than its buffer
  std::string longview = triangle_gltf(pos, idx);
  longview.replace(longview.find("\"byteOffset\":36,\"byteLength\":12"), 31, "\"byteOffset\":36,\"byteLength\":99");
  EXPECT_EQ(load(write_file("view.gltf", longview), msg), LTN_ERROR_INVALID_SCENE);
  EXPECT_FALSE(msg.empty());

  std::string nocam = triangle_gltf(pos, idx);
  LTNDevice d = ltnNewDevice();
  LTNScene s = ltnNewScene(d);
  EXPECT_EQ(ltnSceneLoadGLTF(s, write_file("cam.gltf", nocam).c_str(), "Nope"), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("no camera named 'Nope'"), std::string::npos);
  ltnRelease(s);
  ltnRelease(d);
}

// A directory where a file belongs: the scene itself, a buffer's URI, an
// image's URI. tinygltf's reader took a directory's failed stream size for
// its length and allocated it, so each of these ended as "out of memory".
TEST(BadGLTF, DirectoriesAndDevicesAreNotFiles) {
  const std::string dir = ::testing::TempDir() + "/a-directory";
  std::filesystem::create_directories(dir);
  std::string msg;
  EXPECT_EQ(load(dir, msg), LTN_ERROR_IO);
  EXPECT_NE(msg.find("is a directory, not a glTF file"), std::string::npos) << msg;
  EXPECT_EQ(load("/dev/zero", msg), LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("'/dev/zero' is not a regular file"), std::string::npos) << msg;

  float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  uint32_t idx[3] = {0, 1, 2};
  const std::string ok = triangle_gltf(pos, idx);
  const size_t uri = ok.find("\"uri\":\"data:");
  ASSERT_NE(uri, std::string::npos);
  std::string buffer_dir = ok;
  buffer_dir.replace(uri, ok.find('"', uri + 7) - uri + 1, "\"uri\":\"a-directory\"");
  EXPECT_EQ(load(write_file("buffer-dir.gltf", buffer_dir), msg), LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("a-directory' is a directory, not a file"), std::string::npos) << msg;

}

// An image is not needed to load: a texture whose image is a directory, or
// a file that is no image, is dropped with a warning that says why (the
// file that is no image had failed the whole scene).
TEST(BadGLTF, ImagesThatCannotBeReadOrDecodedDropTheirTextures) {
  std::filesystem::create_directories(::testing::TempDir() + "/a-directory");
  write_file("not-an-image.png", "hello, I am text");
  const std::pair<const char*, const char*> cases[] = {{"a-directory", "is a directory, not a file"},
                                                       {"not-an-image.png", "('not-an-image.png'): not decoded"}};
  for (const auto& [uri, why] : cases) {
    Device dev;
    Log log;
    ltnSetDeviceLogFunction(dev.get(), Log::fn, &log);
    LTNScene s = ltnNewScene(dev.get());
    const std::string path = write_file("image-" + std::string(uri) + ".gltf", textured_triangle_gltf(uri));
    EXPECT_EQ(ltnSceneLoadGLTF(s, path.c_str(), nullptr), LTN_ERROR_NONE) << uri << ": " << take_error();
    EXPECT_TRUE(log.contains(why)) << uri;
    EXPECT_TRUE(log.contains("texture 0 has no decodable image")) << uri;
    ltnRelease(s);
  }
}

// A camera glTF forbids is refused with the value that is wrong.
TEST(BadGLTF, CameraErrorsNameTheValue) {
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint32_t idx[3] = {0, 1, 2};
  const std::pair<const char*, const char*> cases[] = {
      {R"({"type":"perspective","perspective":{"yfov":0,"znear":0.1}})", "has yfov 0.000000: a perspective camera's field of view must lie in (0, pi)"},
      {R"({"type":"perspective","perspective":{"yfov":3.5,"znear":0.1}})", "has yfov 3.500000"},
      {R"({"type":"orthographic","orthographic":{"xmag":1,"ymag":0,"znear":0.1,"zfar":10}})", "has ymag 0.000000: an orthographic camera's half height must be positive"}};
  for (const auto& [camera, why] : cases) {
    std::string gltf = triangle_gltf(pos, idx);
    auto swap = [&](const std::string& from, const std::string& to) { gltf.replace(gltf.find(from), from.size(), to); };
    swap(R"("nodes":[{"mesh":0}])", R"("nodes":[{"mesh":0},{"camera":0}])");
    swap(R"("scenes":[{"nodes":[0]}])", R"("scenes":[{"nodes":[0,1]}])");
    gltf.insert(gltf.rfind('}'), ",\"cameras\":[" + std::string(camera) + "]");
    std::string msg;
    EXPECT_EQ(load(write_file("camera.gltf", gltf), msg), LTN_ERROR_INVALID_SCENE) << camera;
    EXPECT_NE(msg.find(why), std::string::npos) << msg;
  }
}

TEST(MemoryBudget, RendersThatWouldNotFitAreRefusedBeforeAllocating) {
  LTNDevice d = ltnNewDevice();
  LTNRenderer r = ltnNewRenderer(d);
  // 100000 x 100000 pixels: ~400 GB of film.
  ASSERT_EQ(ltnSetInt(r, "width", 100000), LTN_ERROR_NONE);
  ASSERT_EQ(ltnSetInt(r, "height", 100000), LTN_ERROR_NONE);
  EXPECT_EQ(ltnCommit(r), LTN_ERROR_OUT_OF_MEMORY);
  std::string e = take_error();
  EXPECT_NE(e.find("lower width and height"), std::string::npos) << e;
  ltnSetInt(r, "width", 64);
  ltnSetInt(r, "height", 48);
  EXPECT_EQ(ltnCommit(r), LTN_ERROR_NONE) << take_error();
  // Photon counts beyond memory.
  ltnSetString(r, "integrator", "photon");
  ltnSetInt(r, "photon.count", 10000000000LL);
  EXPECT_EQ(ltnCommit(r), LTN_ERROR_OUT_OF_MEMORY);
  e = take_error();
  EXPECT_NE(e.find("lower photon.count"), std::string::npos) << e;
  // An explicit budget: what fits by default is refused under 1 MB, and the error says so.
  ltnSetInt(r, "photon.count", 100000);
  EXPECT_EQ(ltnCommit(r), LTN_ERROR_NONE) << take_error();
  ltnSetFloat(r, "memory_limit", 1e6);
  EXPECT_EQ(ltnCommit(r), LTN_ERROR_OUT_OF_MEMORY);
  e = take_error();
  EXPECT_NE(e.find("raise memory_limit"), std::string::npos) << e;
  ltnSetFloat(r, "memory_limit", -1);
  EXPECT_EQ(take_error().empty(), false) << "a negative budget is refused";
  ltnRelease(r);
  ltnRelease(d);
}

TEST(BadParameters, NaNOrInfAnywhereAndNonPositiveIORAreRefusedByName) {
  LTNDevice d = ltnNewDevice();
  LTNMaterial m = ltnNewMaterial(d, "diffuse");
  EXPECT_EQ(ltnSetFloat3(m, "base_color", NAN, 0.5f, 0.5f), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("'base_color' is NaN or infinite"), std::string::npos);
  EXPECT_EQ(ltnSetFloat(m, "emission_strength", INFINITY), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("emission_strength"), std::string::npos);
  LTNMaterial g = ltnNewMaterial(d, "glass");
  EXPECT_EQ(ltnSetFloat(g, "ior", 0.0), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("'ior' = 0 is outside (0, "), std::string::npos);
  LTNLight l = ltnNewLight(d, "point");
  EXPECT_EQ(ltnSetFloat(l, "strength", NAN), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("strength"), std::string::npos);
  EXPECT_EQ(ltnSetFloat3(l, "position", 0, INFINITY, 0), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("position"), std::string::npos);
  LTNCamera c = ltnNewCamera(d, "perspective");
  EXPECT_EQ(ltnSetFloat(c, "fov", NAN), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("fov"), std::string::npos);
  const float singular[16] = {0};
  EXPECT_EQ(ltnSetFloatArray(c, "transform", singular, 16), LTN_ERROR_NONE);
  EXPECT_EQ(ltnCommit(c), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("singular"), std::string::npos);
  LTNRenderer r = ltnNewRenderer(d);
  EXPECT_EQ(ltnSetFloat(r, "photon.q", NAN), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("photon.q"), std::string::npos);
  for (LTNObject o : {LTNObject(m), LTNObject(g), LTNObject(l), LTNObject(c), LTNObject(r)}) ltnRelease(o);
  ltnRelease(d);
}

// What fuzzing found (tests/fuzz; the inputs themselves are replayed by
// fuzz_*_corpus): each is now a clear error instead of a crash.
TEST(FuzzFindings, EachCrashIsNowAClearError) {
  LTNDevice d = ltnNewDevice();
  // Coordinates beyond 1e12: Embree asserted on the camera rays.
  float far_pos[9] = {0, 0, 0, 1e30f, 0, 0, 0, 1, 0};
  uint32_t idx[3] = {0, 1, 2};
  {
    LTNScene s = ltnNewScene(d);
    LTNMesh m = ltnNewMesh(d);
    ltnSetMeshBuffer(m, LTN_BUFFER_POSITION, far_pos, 3);
    ltnSetMeshBuffer(m, LTN_BUFFER_INDEX, idx, 1);
    ltnCommit(m);
    ltnSceneAttachMesh(s, m);
    EXPECT_EQ(ltnCommit(s), LTN_ERROR_INVALID_SCENE);
    EXPECT_NE(take_error().find("coordinates up to 1e12"), std::string::npos);
    ltnRelease(m);
    ltnRelease(s);
  }
  {
    LTNScene s = ltnNewScene(d);
    LTNLight l = ltnNewLight(d, "point");
    ltnSetFloat3(l, "position", 0, -1e30f, 0);
    ltnCommit(l);
    ltnSceneAttachLight(s, l);
    EXPECT_EQ(ltnCommit(s), LTN_ERROR_INVALID_SCENE);
    EXPECT_NE(take_error().find("coordinates up to 1e12"), std::string::npos);
    ltnRelease(l);
    ltnRelease(s);
  }
  // Doubles beyond float range: converting them was undefined.
  LTNMaterial g = ltnNewMaterial(d, "glass");
  EXPECT_EQ(ltnSetFloat(g, "ior", 1e300), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("beyond the float range"), std::string::npos);
  LTNMesh m = ltnNewMesh(d);
  EXPECT_EQ(ltnSetInt(m, "material", int64_t(1) << 40), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("'material' = 1099511627776 is outside [0, 4294967295]"), std::string::npos);
  ltnSetMeshBuffer(m, LTN_BUFFER_POSITION, far_pos, 3);
  ltnSetMeshBuffer(m, LTN_BUFFER_INDEX, idx, 1);
  EXPECT_EQ(ltnCommit(m), LTN_ERROR_NONE) << "the refused index left the mesh's own";
  // Enum arguments outside their values, as a C host may pass them.
  LTNScene s = ltnNewScene(d);
  ltnCommit(s);
  LTNRenderer r = ltnNewRenderer(d);
  ltnSetInt(r, "width", 4);
  ltnSetInt(r, "height", 4);
  ltnSetInt(r, "spp", 1);
  ltnCommit(r);
  ASSERT_EQ(ltnRender(r, s), LTN_ERROR_NONE) << take_error();
  float px[64];
  int two = 2;
  LTNRowOrder bad_order;
  std::memcpy(&bad_order, &two, sizeof two);
  EXPECT_EQ(ltnReadFramebuffer(r, px, sizeof px, bad_order), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("unknown row order 2"), std::string::npos);
  LTNBufferType bad_buffer;
  std::memcpy(&bad_buffer, &two, sizeof two);
  int nine = 9;
  std::memcpy(&bad_buffer, &nine, sizeof nine);
  EXPECT_EQ(ltnSetMeshBuffer(m, bad_buffer, px, 1), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("unknown buffer type 9"), std::string::npos);
  for (LTNObject o : {LTNObject(g), LTNObject(m), LTNObject(s), LTNObject(r)}) ltnRelease(o);
  ltnRelease(d);

  // glTF: a node naming a camera that does not exist (was std::out_of_range).
  float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::string cam = triangle_gltf(pos, idx);
  cam.replace(cam.find("\"nodes\":[{\"mesh\":0}]"), 20, "\"nodes\":[{\"mesh\":0,\"camera\":3}]");
  std::string msg;
  EXPECT_EQ(load(write_file("camera-index.gltf", cam), msg), LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("names camera 3, which does not exist"), std::string::npos) << msg;
}

// An image whose header declares far more pixels than its bytes could hold
// (fuzz_gltf: a 10 kB .glb asked stb_image for 371 MB of TGA pixels, and the
// scene for 3 GB, in 19 s): it is not decoded, with a warning naming it.
TEST(FuzzFindings, ImagesDeclaringMorePixelsThanTheirBytesHoldAreNotDecoded) {
  // An RLE greyscale TGA of 8192 x 8192 (stb_image reads TGA whatever the
  // mime type says), one run of 128 pixels, then nothing: stb would read
  // zeros past the end and fill all 64 MiB.
  const unsigned char tga[] = {0, 0, 11, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x00, 0x20, 0x00, 0x20, 8, 0, 0xff, 0x80};
  std::string gltf =
      textured_triangle_gltf("data:image/png;base64," + base64(std::string(reinterpret_cast<const char*>(tga), sizeof tga)));
  Device dev;
  Log log;
  ltnSetDeviceLogFunction(dev.get(), Log::fn, &log);
  LTNScene s = ltnNewScene(dev.get());
  ASSERT_EQ(ltnSceneLoadGLTF(s, write_file("image-bomb.gltf", gltf).c_str(), nullptr), LTN_ERROR_NONE) << take_error();
  ASSERT_EQ(ltnCommit(s), LTN_ERROR_NONE) << take_error();
  EXPECT_TRUE(log.contains("image 0 (8192 x 8192) declares 67108864 bytes of pixels in only 20 bytes")) << log.lines.size();
  EXPECT_TRUE(log.contains("texture 0 has no decodable image"));
  LTNSceneInfo info;
  ASSERT_EQ(ltnGetSceneInfo(s, &info), LTN_ERROR_NONE);
  EXPECT_LT(info.bytes, uint64_t(1) << 20) << "the texture was decoded after all";
  ltnRelease(s);
}

// Accessors whose type, stride or size does not fit their data.
TEST(BadGLTF, WrongAccessorTypesStridesAndCounts) {
  float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  uint32_t idx[3] = {0, 1, 2};
  std::string msg;
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string s = triangle_gltf(pos, idx);
    size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_EQ(load(write_file("vec2.gltf", variant("\"count\":3,\"type\":\"VEC3\"", "\"count\":3,\"type\":\"VEC2\"")), msg),
            LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("has 2 components, expected 3"), std::string::npos) << msg;
  EXPECT_EQ(load(write_file("ctype.gltf", variant("\"componentType\":5126", "\"componentType\":5125")), msg),
            LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("unsupported component type 5125"), std::string::npos) << msg;
  EXPECT_EQ(load(write_file("stride.gltf", variant("\"byteOffset\":0,\"byteLength\":36", "\"byteOffset\":0,\"byteLength\":36,\"byteStride\":4")),
                 msg),
            LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("byteStride 4, less than one element (12 bytes)"), std::string::npos) << msg;
  EXPECT_EQ(load(write_file("count.gltf", variant("\"count\":3,\"type\":\"VEC3\"", "\"count\":4,\"type\":\"VEC3\"")), msg),
            LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("reads past the end"), std::string::npos) << msg;
  // a count that would overflow offset + count * stride
  EXPECT_EQ(load(write_file("overflow.gltf", variant("\"count\":3,\"type\":\"VEC3\"", "\"count\":1537228672809129301,\"type\":\"VEC3\"")),
                 msg),
            LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("reads past the end"), std::string::npos) << msg;
  // a huge count without data is refused before allocating
  std::string nodata = variant("{\"bufferView\":0,\"componentType\":5126,\"count\":3", "{\"componentType\":5126,\"count\":100000000000");
  EXPECT_EQ(load(write_file("nodata.gltf", nodata), msg), LTN_ERROR_OUT_OF_MEMORY);
  EXPECT_NE(msg.find("without a bufferView"), std::string::npos) << msg;
  // a texture naming a sampler that does not exist
  std::string sampler = variant("\"asset\"", "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}],"
                                              "\"textures\":[{\"sampler\":5}],\"asset\"");
  EXPECT_EQ(load(write_file("sampler.gltf", sampler), msg), LTN_ERROR_INVALID_SCENE);
  EXPECT_NE(msg.find("names sampler 5, which does not exist"), std::string::npos) << msg;
}

// Scene sizes count against memory: buffers and scenes that could not fit
// are refused before they are allocated.
TEST(MemoryBudget, SceneSizesAreRefusedBeforeAllocating) {
  LTNDevice d = ltnNewDevice();
  // The scene counts against a renderer's memory_limit when the render starts:
  // a 100 kB limit fits a 4 x 4 image but not a sphere of 8,000 triangles.
  {
    Device dev;
    Scene s(dev);
    int mat = diffuse(dev, s, 0.5f);
    s.attach(mesh(dev, sphere(0, 0, 0, 1), mat));
    Light l = new_light(dev, "point");
    l.set("position", 0.0f, 3.0f, 0.0f);
    l.commit();
    s.attach(l);
    s.commit();
    Renderer r = renderer(dev, 4, 4, 1);
    r.set("light.sampler", "power");
    r.set("memory_limit", 100000.0);
    r.commit();
    EXPECT_EQ(ltnRender(r.get(), s.get()), LTN_ERROR_OUT_OF_MEMORY);
    EXPECT_NE(take_error().find("the scene"), std::string::npos);
    r.set("memory_limit", 0.0);
    r.commit();
    EXPECT_EQ(ltnRender(r.get(), s.get()), LTN_ERROR_NONE);
  }
  // 2^32 positions (48 GiB) from a 12-byte array: refused by size alone, the
  // array is never read (on machines where 48 GiB is over the budget).
  if (0.75 * double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE)) < 48.0 * (1ull << 30)) {
    LTNMesh m = ltnNewMesh(d);
    float p[3] = {0, 0, 0};
    EXPECT_EQ(ltnSetMeshBuffer(m, LTN_BUFFER_POSITION, p, size_t(1) << 32), LTN_ERROR_OUT_OF_MEMORY);
    EXPECT_NE(take_error().find("lower the buffer's size"), std::string::npos);
    ltnRelease(m);
  }
  ltnRelease(d);
}

// Principled v2 (issue 32): its kind name, Blender's default roughness, its
// own parameters refused by name outside their ranges, and subsurface
// weight, rendered as diffuse for now, said once per scene, naming every
// material that asks for it.
TEST(BadMaterials, PrincipledV2RangesAndTheSubsurfaceWarning) {
  Device dev;
  Log log;
  ltnSetDeviceLogFunction(dev.get(), Log::fn, &log);
  LTNMaterial raw = ltnNewMaterial(dev.get(), "principled_v2");
  ASSERT_NE(raw, nullptr) << take_error();
  double roughness = -1;
  EXPECT_EQ(ltnGetFloat(raw, "roughness", &roughness), LTN_ERROR_NONE);
  EXPECT_EQ(roughness, 0.5);
  for (const char* name : {"specular_ior_level", "coat_weight", "coat_roughness", "sheen_weight", "sheen_roughness", "subsurface_weight"}) {
    EXPECT_EQ(ltnSetFloat(raw, name, 1.5), LTN_ERROR_INVALID_ARGUMENT) << name;
    EXPECT_NE(take_error().find(name), std::string::npos) << name;
  }
  EXPECT_EQ(ltnSetFloat(raw, "coat_ior", 0.9f), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("coat_ior"), std::string::npos);
  for (const char* name : {"specular_tint", "coat_tint", "sheen_tint"}) {
    EXPECT_EQ(ltnSetFloat3(raw, name, 1, -0.5f, 1), LTN_ERROR_INVALID_ARGUMENT) << name;
    EXPECT_NE(take_error().find(name), std::string::npos) << name;
  }
  EXPECT_EQ(ltnCommit(raw), LTN_ERROR_NONE) << "the material keeps its good values: " << take_error();
  ltnRelease(raw);
  Scene s(dev);
  Material skin = new_material(dev, "principled_v2");
  skin.set("subsurface_weight", 1.0f).set("base_color", 0.8f, 0.5f, 0.4f).commit();
  Material wax = new_material(dev, "principled_v2");
  wax.set("subsurface_weight", 0.3f).commit();
  Material plain = new_material(dev, "principled_v2");
  plain.set("coat_weight", 1.0f).set("sheen_weight", 0.5f).commit();
  int a = s.attach(skin), b = s.attach(wax), c = s.attach(plain);
  s.attach(mesh(dev, sphere(0, 0, -3, 1), a));
  s.attach(mesh(dev, sphere(2.5f, 0, -3, 1), b));
  s.attach(mesh(dev, sphere(-2.5f, 0, -3, 1), c));
  Light l = new_light(dev, "point");
  l.set("position", 0.0f, 2.0f, 0.0f).set("strength", 20.0f).commit();
  s.attach(l);
  s.commit();
  int warned = 0;
  for (const std::string& line : log.lines)
    if (line.find("subsurface_weight is rendered as diffuse") != std::string::npos) {
      ++warned;
      EXPECT_NE(line.find(std::to_string(a)), std::string::npos) << line;
      EXPECT_NE(line.find(std::to_string(b)), std::string::npos) << line;
    }
  EXPECT_EQ(warned, 1);
  Renderer r = renderer(dev, 16, 16, 4);
  r.commit();
  r.render(s);
  double sum = 0;
  for (float v : r.framebuffer()) {
    ASSERT_TRUE(std::isfinite(v));
    sum += v;
  }
  EXPECT_GT(sum, 0);
}

// Materials (issue 7): roughness and friends outside [0, 1] are refused by
// name; a missing texture file warns and renders magenta instead of failing.
TEST(BadMaterials, RangesAndMissingTextures) {
  Device dev;
  Log log;
  ltnSetDeviceLogFunction(dev.get(), Log::fn, &log);
  for (const char* name : {"roughness", "metallic", "specular", "transmission", "transmission_roughness"}) {
    LTNMaterial m = ltnNewMaterial(dev.get(), "principled");
    EXPECT_EQ(ltnSetFloat(m, name, 1.5), LTN_ERROR_INVALID_ARGUMENT) << name;
    EXPECT_NE(take_error().find(name), std::string::npos) << name;
    EXPECT_EQ(ltnCommit(m), LTN_ERROR_NONE) << name << ": the material keeps its value";
    ltnRelease(m);
  }
  Scene s(dev);
  Material m = new_material(dev, "principled");
  m.set("base_color_texture", "/nonexistent/lantern-texture.png").set("specular", 0.0f).commit();
  EXPECT_TRUE(log.contains("using magenta instead"));
  int mat = s.attach(m);
  s.attach(mesh(dev, sphere(0, 0, -3, 1), mat));
  Light l = new_light(dev, "point");
  l.set("position", 0.0f, 2.0f, 0.0f).set("strength", 20.0f).commit();
  s.attach(l);
  s.commit();
  Renderer r = renderer(dev, 16, 16, 4);
  r.commit();
  r.render(s);
  double sum[3] = {0, 0, 0};
  std::vector<float> px = r.framebuffer();
  for (size_t i = 0; i < px.size(); i += 4)
    for (int c = 0; c < 3; ++c) sum[c] += px[i + c];
  EXPECT_GT(sum[0], 0);
  EXPECT_LT(sum[1], 0.01 * sum[0]) << "magenta has no green";
  EXPECT_NEAR(sum[2], sum[0], 1e-3 * sum[0]);
}
