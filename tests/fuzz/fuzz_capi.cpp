// libFuzzer target: the C API driven by the fuzz input (issue 6). The input is
// read as a little program: each byte picks a call (new material, mesh, light
// or camera with parameters of any name, type and value, NaN included; mesh
// buffers with out-of-range indices; renderer parameters; render, async
// render and cancel; read-backs with any sizes; early releases). Every call
// must return an error code or succeed; a crash, a sanitizer report, a hang
// or a leak is a bug. Values are drawn from tables of edge cases, with a cap
// on sizes that would only make the run slow (huge ones are tested by
// MemoryBudget and the scale benchmark).
#include <lantern/lantern.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

class Input {
 public:
  Input(const uint8_t* data, size_t size) : p_(data), end_(data + size) {}
  bool empty() const { return p_ == end_; }
  uint8_t byte() { return p_ == end_ ? 0 : *p_++; }
  template <class T, size_t N>
  const T& pick(const T (&table)[N]) { return table[byte() % N]; }
  float real() {
    static const float kEdge[] = {0.0f, 1.0f, -1.0f, 0.5f, 2.0f, 0.25f, 10.0f, 1e-30f, 1e30f, -1e30f, 3.14159f,
                                  std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                  -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::denorm_min()};
    uint8_t b = byte();
    if (b < 0xc0) return kEdge[b % (sizeof(kEdge) / sizeof(kEdge[0]))];
    float f;
    uint32_t bits = uint32_t(byte()) | uint32_t(byte()) << 8 | uint32_t(byte()) << 16 | uint32_t(byte()) << 24;
    std::memcpy(&f, &bits, 4);
    return f;
  }
  int64_t integer() {
    static const int64_t kEdge[] = {0, 1, 2, 3, 4, 8, 16, -1, int64_t(1) << 40, std::numeric_limits<int64_t>::max(),
                                    std::numeric_limits<int64_t>::min()};
    return pick(kEdge);
  }

 private:
  const uint8_t* p_;
  const uint8_t* end_;
};

// Sets one parameter of `object`: a name from `names` (or a wrong one) with a
// value of a type the input picks, right or wrong.
void set_parameter(LTNObject object, const char* name, Input& in) {
  switch (in.byte() % 6) {
    case 0: ltnSetInt(object, name, in.integer()); break;
    case 1: ltnSetFloat(object, name, in.real()); break;
    case 2: ltnSetFloat3(object, name, in.real(), in.real(), in.real()); break;
    case 3: {
      float m[16];
      size_t n = in.byte() % 17;
      for (size_t i = 0; i < n; ++i) m[i] = in.real();
      ltnSetFloatArray(object, name, m, n);
      break;
    }
    case 4: {
      static const char* kStrings[] = {"", "auto", "horizontal", "vertical", "path", "photon", "clamp", "discard",
                                       "uniform", "power", "bvh", "photon-guided", "/nonexistent.png", "x"};
      ltnSetString(object, name, in.pick(kStrings));
      break;
    }
    default: ltnSetBool(object, name, in.byte() & 1); break;
  }
}

template <size_t N>
void set_parameters(LTNObject object, const char* const (&names)[N], Input& in) {
  for (int k = in.byte() % 4; k > 0; --k) set_parameter(object, in.pick(names), in);
}

void new_mesh(LTNDevice device, LTNScene scene, std::vector<LTNObject>& objects, Input& in) {
  LTNMesh mesh = ltnNewMesh(device);
  size_t vertices = in.byte() % 9;
  std::vector<float> f(vertices * 3);
  for (float& x : f) x = in.real();
  ltnSetMeshBuffer(mesh, LTN_BUFFER_POSITION, f.data(), vertices);
  size_t triangles = in.byte() % 5;
  std::vector<uint32_t> idx(triangles * 3);
  for (uint32_t& i : idx) i = in.byte() % (vertices + 2);  // some out of range
  ltnSetMeshBuffer(mesh, LTN_BUFFER_INDEX, idx.data(), triangles);
  uint8_t extras = in.byte();
  if (extras & 1) {  // normals, sometimes one short
    size_t n = vertices - ((extras & 8) && vertices ? 1 : 0);
    std::vector<float> nf(n * 3);
    for (float& x : nf) x = in.real();
    ltnSetMeshBuffer(mesh, LTN_BUFFER_NORMAL, nf.data(), n);
  }
  if (extras & 2) {
    std::vector<float> uv(vertices * 2);
    for (float& x : uv) x = in.real();
    ltnSetMeshBuffer(mesh, LTN_BUFFER_UV, uv.data(), vertices);
  }
  if (extras & 4) {
    std::vector<uint32_t> mat(triangles);
    for (uint32_t& m : mat) m = in.byte() % 4;
    ltnSetMeshBuffer(mesh, LTN_BUFFER_MATERIAL, mat.data(), triangles);
  }
  if (extras & 16) ltnSetMeshBuffer(mesh, LTNBufferType(in.byte()), f.data(), 0);  // unknown buffer types
  static const char* const kNames[] = {"transform", "material", "nope"};
  set_parameters(mesh, kNames, in);
  ltnCommit(mesh);
  ltnSceneAttachMesh(scene, mesh);
  objects.push_back(mesh);
}

// Renderer parameters from the real table, with values kept small enough to
// run in milliseconds (out-of-range ones are still tried: -1, 2^40, ...).
void set_renderer_parameter(LTNRenderer renderer, Input& in) {
  LTNParameterInfo info;
  int count = 0;
  while (ltnGetParameterInfo(count, &info)) ++count;
  int index = in.byte() % (count + 1);
  if (index == count || !ltnGetParameterInfo(index, &info)) {
    set_parameter(renderer, "no.such.parameter", in);
    return;
  }
  if (std::strcmp(info.name, "time_limit") == 0) {
    static const float kTimes[] = {-1.0f, 0.0f, 0.01f, std::numeric_limits<float>::quiet_NaN(), 1e30f};
    ltnSetFloat(renderer, info.name, in.pick(kTimes));
  } else if (std::strcmp(info.name, "memory_limit") == 0) {
    static const float kBytes[] = {0.0f, 1.0f, 1e6f, 1e9f, -1.0f};
    ltnSetFloat(renderer, info.name, in.pick(kBytes));
  } else if (info.type == LTN_TYPE_FLOAT && (in.byte() & 1)) {
    float v = in.real();
    // Radii and counts given as floats: large finite values only slow the run.
    if (std::isfinite(v) && std::fabs(v) > 16.0f) v = std::copysign(16.0f, v);
    ltnSetFloat(renderer, info.name, v);
  } else {
    set_parameter(renderer, info.name, in);
  }
}

// Every input renders at least once, so these set the cost of an execution.
// A few hundred photons exercise every phase (importons, both maps, light
// ids, the kd-trees) as well as thousands do, at about half the time per
// input under ASan; the input can still raise them (set_renderer_parameter).
void apply_fast_defaults(LTNRenderer renderer) {
  ltnSetInt(renderer, "width", 8);
  ltnSetInt(renderer, "height", 6);
  ltnSetInt(renderer, "spp", 1);
  ltnSetInt(renderer, "threads", 1);
  ltnSetInt(renderer, "photon.count", 256);
  ltnSetInt(renderer, "light.photons", 256);
  ltnSetInt(renderer, "photon.importons", 16);
}

void read_back(LTNRenderer renderer, LTNScene scene, Input& in) {
  switch (in.byte() % 5) {
    case 0: {
      size_t floats = in.byte() % 4 == 0 ? 8 * 6 * 4 : in.byte();
      std::vector<float> rgba(floats);
      ltnReadFramebuffer(renderer, rgba.data(), floats * sizeof(float), LTNRowOrder(in.byte() % 3));
      static const char* const kPasses[] = {"combined", "z", "normal", "albedo", "mist"};
      ltnReadPass(renderer, kPasses[in.byte() % 5], rgba.data(), floats * sizeof(float), LTNRowOrder(in.byte() % 3));
      break;
    }
    case 1: {
      LTNStatisticInfo info;
      LTNProgress p;
      int64_t i;
      double f;
      const char* text;
      if (ltnGetStatisticInfo(in.byte() % 32, &info)) {
        ltnGetStatisticInt(renderer, info.name, &i);
        ltnGetStatisticFloat(renderer, info.name, &f);
        ltnGetStatisticString(renderer, info.name, &text);
      }
      ltnGetProgress(renderer, &p);
      break;
    }
    case 2: {
      float p[3] = {in.real(), in.real(), in.real()}, n[3] = {in.real(), in.real(), in.real()};
      uint32_t ids[64];
      size_t count = 0;
      ltnQueryLights(renderer, p, n, ids, in.byte() % 65, &count);
      break;
    }
    case 3: {
      size_t capacity = in.byte();
      std::vector<float> xyz(capacity * 3);
      size_t count = 0;
      ltnReadPhotons(renderer, LTNPhotonMap(in.byte() % 3), xyz.data(), capacity, &count);
      break;
    }
    default: {
      LTNLightInfo li;
      LTNSceneInfo si;
      ltnGetLightInfo(scene, in.byte(), &li);
      ltnGetSceneInfo(scene, &si);
      break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static LTNDevice device = [] {
    LTNDevice d = ltnNewDevice();
    ltnSetDeviceErrorFunction(d, [](void*, LTNError, const char*) {}, nullptr);
    return d;
  }();
  static const char* const kMaterialKinds[] = {"diffuse", "mirror", "glossy", "glass", "principled", "bogus", ""};
  static const char* const kMaterialParams[] = {"base_color", "ior", "emission", "emission_strength",
                                                "base_color_texture", "roughness", "metallic", "specular",
                                                "transmission", "transmission_roughness", "nope"};
  static const char* const kLightKinds[] = {"point", "spot", "rect", "disk", "sun", "area"};
  static const char* const kLightParams[] = {"color", "strength", "position", "direction", "up", "radius",
                                             "size_x", "size_y", "spot_size", "spot_blend", "angle", "nope"};
  static const char* const kCameraKinds[] = {"perspective", "orthographic", "fisheye"};
  static const char* const kCameraParams[] = {"transform", "fov", "sensor_fit", "ortho_size",
                                              "shift_x", "shift_y", "near_clip", "nope"};
  static const char* const kSceneParams[] = {"world_color", "nope"};

  Input in(data, size);
  LTNScene scene = ltnNewScene(device);
  LTNRenderer renderer = ltnNewRenderer(device);
  apply_fast_defaults(renderer);
  std::vector<LTNObject> objects;  // released at the end, or early by op 9
  for (int ops = 0; !in.empty() && ops < 64; ++ops) {
    switch (in.byte() % 13) {
      case 0: {
        LTNMaterial m = ltnNewMaterial(device, in.pick(kMaterialKinds));
        set_parameters(m, kMaterialParams, in);
        ltnCommit(m);
        ltnSceneAttachMaterial(scene, m);
        objects.push_back(m);
        break;
      }
      case 1: new_mesh(device, scene, objects, in); break;
      case 2: {
        LTNLight l = ltnNewLight(device, in.pick(kLightKinds));
        set_parameters(l, kLightParams, in);
        ltnCommit(l);
        ltnSceneAttachLight(scene, l);
        objects.push_back(l);
        break;
      }
      case 3: {
        LTNCamera c = ltnNewCamera(device, in.pick(kCameraKinds));
        set_parameters(c, kCameraParams, in);
        ltnCommit(c);
        ltnSceneSetCamera(scene, c);
        objects.push_back(c);
        break;
      }
      case 4:
        set_parameters(scene, kSceneParams, in);
        ltnCommit(scene);
        break;
      case 5: set_renderer_parameter(renderer, in); break;
      case 6:
        ltnCommit(renderer);
        ltnRender(renderer, scene);
        break;
      case 7:
        ltnCommit(renderer);
        if (ltnRenderAsync(renderer, scene) == LTN_ERROR_NONE) {
          if (in.byte() & 1) ltnCancel(renderer);
          ltnWait(renderer);
        }
        break;
      case 8: read_back(renderer, scene, in); break;
      case 10:  // live objects: edit an attached object, commit it or not, then the scene
        if (!objects.empty()) {
          LTNObject o = objects[in.byte() % objects.size()];
          ltnSetFloat(o, in.pick(kLightParams), in.real());
          double v;
          const char* text;
          ltnGetFloat(o, in.pick(kMaterialParams), &v);
          ltnGetString(o, in.pick(kCameraParams), &text);
          if (in.byte() & 1) ltnCommit(o);
          ltnCommit(scene);
        }
        break;
      case 11: {  // an image from memory, of any size the bytes say
        LTNMaterial m = ltnNewMaterial(device, "diffuse");
        const int w = in.byte() % 5, h = in.byte() % 5, channels = in.byte() % 6;
        std::vector<float> px(size_t(w) * size_t(h) * 4 + 1);
        for (float& x : px) x = in.real();
        ltnSetMaterialImage(m, in.byte() & 1 ? "base_color_texture" : "normal_texture", px.data(), w, h, channels,
                            LTNRowOrder(in.byte() % 3), LTNColorSpace(in.byte() % 3));
        ltnCommit(m);
        ltnSceneAttachMaterial(scene, m);
        objects.push_back(m);
        break;
      }
      case 12: {  // a camera on the renderer, or back to the scene's
        LTNCamera c = in.byte() & 1 ? ltnNewCamera(device, "perspective") : nullptr;
        if (c) ltnCommit(c);
        ltnRendererSetCamera(renderer, c);
        if (c) objects.push_back(c);
        break;
      }
      default:
        if (!objects.empty()) {  // release early: the scene must keep what it holds alive
          size_t i = in.byte() % objects.size();
          ltnRelease(objects[i]);
          objects.erase(objects.begin() + long(i));
        }
        break;
    }
  }
  ltnCommit(scene);
  ltnCommit(renderer);
  ltnRender(renderer, scene);
  for (LTNObject o : objects) ltnRelease(o);
  ltnRelease(renderer);
  ltnRelease(scene);
  return 0;
}
