// Header-only C++ wrapper over lantern.h: RAII handles of one class per kind
// (a light is not accepted where a scene is wanted), exceptions on the
// host's side of the boundary (the library itself never throws across it),
// and a wrapper for every C call (tests/api/wrapper_coverage_test.py checks).
#pragma once
#include <lantern/lantern.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace lantern_api {

class Error : public std::runtime_error {
 public:
  Error(LTNError code, const std::string& message) : std::runtime_error(message), code_(code) {}
  LTNError code() const { return code_; }

 private:
  LTNError code_;
};

// Throws the thread's pending error, if any.
inline void check(LTNError e = LTN_ERROR_NONE) {
  const char* message = nullptr;
  LTNError pending = ltnGetError(&message);
  if (pending != LTN_ERROR_NONE) throw Error(pending, message ? message : "");
  if (e != LTN_ERROR_NONE) throw Error(e, std::string("Lantern call failed: ") + ltnGetErrorName(e));
}

inline int version() { return ltnGetVersion(); }
inline const char* error_name(LTNError code) { return ltnGetErrorName(code); }
// Whether ltnWriteImage has a format for `path`; throws naming the extension if not.
inline void check_image_path(const std::string& path) { check(ltnCheckImagePath(path.c_str())); }

// Every entry of a table the C API enumerates (index from 0 until `get` returns 0).
template <class Info, class Get>
std::vector<Info> enumerate(Get get) {
  std::vector<Info> out;
  Info info;
  for (int i = 0; get(i, &info); ++i) out.push_back(info);
  check();
  return out;
}
// Tables of parameters and statistics.
inline std::vector<LTNParameterInfo> parameter_info(const char* kind = "renderer") {
  return enumerate<LTNParameterInfo>([kind](int i, LTNParameterInfo* p) { return ltnGetObjectParameterInfo(kind, i, p); });
}
inline std::vector<LTNParameterInfo> renderer_parameter_info() { return enumerate<LTNParameterInfo>(ltnGetParameterInfo); }
inline std::vector<LTNStatisticInfo> statistic_info() { return enumerate<LTNStatisticInfo>(ltnGetStatisticInfo); }

// Any handle: a reference (retained on copy, released on destruction), its
// named parameters and its commit.
class Object {
 public:
  Object() = default;
  explicit Object(LTNObject h) : h_(h) {
    if (!h_) check();
  }
  Object(const Object& o) : h_(o.h_) { ltnRetain(h_); }
  Object(Object&& o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  Object& operator=(Object o) {
    std::swap(h_, o.h_);
    return *this;
  }
  ~Object() { ltnRelease(h_); }
  LTNObject handle() const { return h_; }
  explicit operator bool() const { return h_ != nullptr; }

  // Every integer type (int, unsigned, size_t, long long, ...): one overload,
  // so none is ambiguous; bool is a boolean, not an integer.
  template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
  Object& set(const char* name, T v) {
    if constexpr (std::is_unsigned_v<T> && sizeof(T) >= sizeof(int64_t))
      if (v > T(INT64_MAX)) throw Error(LTN_ERROR_INVALID_ARGUMENT, std::string("parameter '") + name + "' is beyond int64_t");
    return call(ltnSetInt(h_, name, int64_t(v)));
  }
  Object& set(const char* name, double v) { return call(ltnSetFloat(h_, name, v)); }
  Object& set(const char* name, float v) { return call(ltnSetFloat(h_, name, v)); }
  Object& set(const char* name, bool v) { return call(ltnSetBool(h_, name, v ? 1 : 0)); }
  Object& set(const char* name, const char* v) { return call(ltnSetString(h_, name, v)); }
  Object& set(const char* name, const std::string& v) { return call(ltnSetString(h_, name, v.c_str())); }
  Object& set(const char* name, float x, float y, float z) { return call(ltnSetFloat3(h_, name, x, y, z)); }
  Object& set(const char* name, const std::vector<float>& v) { return call(ltnSetFloatArray(h_, name, v.data(), v.size())); }
  Object& commit() { return call(ltnCommit(h_)); }

  // Read-back: what was set, else the default.
  int64_t get_int(const char* name) const {
    int64_t v = 0;
    check(ltnGetInt(h_, name, &v));
    return v;
  }
  double get_float(const char* name) const {
    double v = 0;
    check(ltnGetFloat(h_, name, &v));
    return v;
  }
  bool get_bool(const char* name) const {
    int v = 0;
    check(ltnGetBool(h_, name, &v));
    return v != 0;
  }
  std::vector<float> get_floats(const char* name) const {
    std::vector<float> v(16);
    size_t n = 0;
    check(ltnGetFloatArray(h_, name, v.data(), v.size(), &n));
    v.resize(n);
    return v;
  }
  std::string get_string(const char* name) const {
    const char* v = nullptr;
    check(ltnGetString(h_, name, &v));
    return v;
  }

 protected:
  Object& call(LTNError e) {
    check(e);
    return *this;
  }
  LTNObject h_ = nullptr;
};

// A handle of one kind: get() gives the C type the kind's calls take, and
// set() and commit() return the kind, so calls chain (m.set(...).set_image(...)).
template <class H, class Self>
class Typed : public Object {
 public:
  Typed() = default;
  explicit Typed(H h) : Object(h) {}
  H get() const { return static_cast<H>(h_); }
  template <class... A>
  Self& set(A&&... a) {
    Object::set(std::forward<A>(a)...);
    return static_cast<Self&>(*this);
  }
  Self& commit() {
    Object::commit();
    return static_cast<Self&>(*this);
  }
};

// The process's callback for errors that name no device (ltnSetErrorFunction).
inline void set_error_function(LTNErrorFunction fn, void* user) { ltnSetErrorFunction(fn, user); }

class Device : public Typed<LTNDevice, Device> {
 public:
  Device() : Typed(ltnNewDevice()) {}
  // Plain C callbacks: `user` must outlive the device.
  void set_error_function(LTNErrorFunction fn, void* user) {
    ltnSetDeviceErrorFunction(get(), fn, user);
    check();
  }
  void set_log_function(LTNLogFunction fn, void* user) {
    ltnSetDeviceLogFunction(get(), fn, user);
    check();
  }
};

class Material : public Typed<LTNMaterial, Material> {
 public:
  Material(const Device& d, const char* kind) : Typed(ltnNewMaterial(d.get(), kind)) {}
  // An image from memory for a texture slot ("base_color_texture", ...).
  Material& set_image(const char* slot, const float* pixels, int width, int height, int channels,
                      LTNColorSpace space = LTN_COLORSPACE_SRGB, LTNRowOrder order = LTN_ROWS_TOP_DOWN) {
    check(ltnSetMaterialImage(get(), slot, pixels, width, height, channels, order, space));
    return *this;
  }
};

class Mesh : public Typed<LTNMesh, Mesh> {
 public:
  explicit Mesh(const Device& d) : Typed(ltnNewMesh(d.get())) {}
  // `count` elements of the buffer's format (lantern.h: LTNBufferType).
  Mesh& set_buffer(LTNBufferType type, const void* data, size_t count) {
    check(ltnSetMeshBuffer(get(), type, data, count));
    return *this;
  }
  Mesh& positions(const std::vector<float>& xyz) { return set_buffer(LTN_BUFFER_POSITION, xyz.data(), xyz.size() / 3); }
  Mesh& normals(const std::vector<float>& xyz) { return set_buffer(LTN_BUFFER_NORMAL, xyz.data(), xyz.size() / 3); }
  Mesh& uvs(const std::vector<float>& uv, int set = 0) { return set_buffer(set ? LTN_BUFFER_UV1 : LTN_BUFFER_UV, uv.data(), uv.size() / 2); }
  Mesh& indices(const std::vector<uint32_t>& tri) { return set_buffer(LTN_BUFFER_INDEX, tri.data(), tri.size() / 3); }
  Mesh& materials(const std::vector<uint32_t>& per_triangle) {
    return set_buffer(LTN_BUFFER_MATERIAL, per_triangle.data(), per_triangle.size());
  }
};

class Light : public Typed<LTNLight, Light> {
 public:
  Light(const Device& d, const char* kind) : Typed(ltnNewLight(d.get(), kind)) {}
};

class Camera : public Typed<LTNCamera, Camera> {
 public:
  Camera(const Device& d, const char* kind) : Typed(ltnNewCamera(d.get(), kind)) {}
};

class Scene : public Typed<LTNScene, Scene> {
 public:
  explicit Scene(const Device& d) : Typed(ltnNewScene(d.get())) {}
  Scene& load_gltf(const std::string& path, const std::string& camera = "") {
    call(ltnSceneLoadGLTF(get(), path.c_str(), camera.c_str()));
    return *this;
  }
  Scene& load_gltf(const std::string& path, const std::string& camera, const float transform[16]) {
    call(ltnSceneLoadGLTFTransformed(get(), path.c_str(), camera.c_str(), transform));
    return *this;
  }
  int attach(const Material& m) { return attached(ltnSceneAttachMaterial(get(), m.get())); }
  int attach(const Mesh& m) { return attached(ltnSceneAttachMesh(get(), m.get())); }
  int attach(const Light& l) { return attached(ltnSceneAttachLight(get(), l.get())); }
  void set_camera(const Camera& c) { call(ltnSceneSetCamera(get(), c.get())); }
  LTNSceneInfo info() const {
    LTNSceneInfo i;
    check(ltnGetSceneInfo(get(), &i));
    return i;
  }
  LTNLightInfo light_info(uint32_t light_id) const {
    LTNLightInfo i;
    check(ltnGetLightInfo(get(), light_id, &i));
    return i;
  }
  // The glTF extensions the loaded files use, with whether Lantern honours each.
  std::vector<LTNExtensionInfo> extensions() const {
    return enumerate<LTNExtensionInfo>([this](int i, LTNExtensionInfo* e) { return ltnGetSceneExtension(get(), i, e); });
  }

 private:
  int attached(int index) {
    if (index < 0) check();
    return index;
  }
};

class Renderer : public Typed<LTNRenderer, Renderer> {
 public:
  explicit Renderer(const Device& d) : Typed(ltnNewRenderer(d.get())) {}
  // LTN_ERROR_NONE, or LTN_ERROR_CANCELLED when ltnCancel stopped it (an
  // outcome the host asked for, not thrown); any other error throws.
  LTNError render(const Scene& s) { return outcome(ltnRender(get(), s.get())); }
  void render_async(const Scene& s) { call(ltnRenderAsync(get(), s.get())); }
  void cancel() { call(ltnCancel(get())); }
  LTNError wait() { return outcome(ltnWait(get())); }
  // A camera of its own instead of the scene's; none: back to the scene's.
  void set_camera(const Camera& c) { call(ltnRendererSetCamera(get(), c.get())); }
  void use_scene_camera() { call(ltnRendererSetCamera(get(), nullptr)); }
  // Called on the rendering thread at each phase and pass; return false to
  // cancel. The function lives as long as this wrapper (or a copy) does.
  void on_progress(std::function<bool(const LTNProgress&)> fn) {
    progress_ = fn ? std::make_shared<std::function<bool(const LTNProgress&)>>(std::move(fn)) : nullptr;
    call(ltnSetRendererProgressFunction(get(), progress_ ? &Renderer::trampoline : nullptr, progress_.get()));
  }
  LTNProgress progress() const {
    LTNProgress p;
    check(ltnGetProgress(get(), &p));
    return p;
  }
  int64_t stat_int(const char* name) const {
    int64_t v = 0;
    check(ltnGetStatisticInt(get(), name, &v));
    return v;
  }
  double stat_float(const char* name) const {
    double v = 0;
    check(ltnGetStatisticFloat(get(), name, &v));
    return v;
  }
  std::string stat_string(const char* name) const {
    const char* v = nullptr;
    check(ltnGetStatisticString(get(), name, &v));
    return v;
  }
  std::vector<float> framebuffer(LTNRowOrder order = LTN_ROWS_TOP_DOWN) const {
    std::vector<float> px(size_t(stat_int("width")) * size_t(stat_int("height")) * 4);
    check(ltnReadFramebuffer(get(), px.data(), px.size() * sizeof(float), order));
    return px;
  }
  // A pass ("combined", or a kept first-hit pass: "z", "normal", "albedo"),
  // `channels` floats a pixel (4, 1, 3, 3).
  std::vector<float> pass(const char* name, int channels, LTNRowOrder order = LTN_ROWS_TOP_DOWN) const {
    std::vector<float> px(size_t(stat_int("width")) * size_t(stat_int("height")) * size_t(channels));
    check(ltnReadPass(get(), name, px.data(), px.size() * sizeof(float), order));
    return px;
  }
  void write_image(const std::string& path) { call(ltnWriteImage(get(), path.c_str())); }
  // Stored photon positions (x, y, z each) of the last photon render.
  std::vector<float> photons(LTNPhotonMap map) const {
    size_t n = 0;
    check(ltnReadPhotons(get(), map, nullptr, 0, &n));
    std::vector<float> xyz(3 * n);
    check(ltnReadPhotons(get(), map, xyz.data(), n, &n));
    return xyz;
  }
  void write_photon_top_view(const std::string& path, int width) { call(ltnWritePhotonTopView(get(), path.c_str(), width)); }
  // The light ids the light-id photons found around p on a surface facing n.
  std::vector<uint32_t> query_lights(const float p[3], const float n[3]) const {
    std::vector<uint32_t> ids(64);
    size_t count = 0;
    check(ltnQueryLights(get(), p, n, ids.data(), ids.size(), &count));
    ids.resize(count);
    return ids;
  }

 private:
  static int trampoline(void* user, const LTNProgress* p) {
    try {
      return (*static_cast<std::function<bool(const LTNProgress&)>*>(user))(*p) ? 1 : 0;
    } catch (...) {
      return 0;  // nothing may cross into the library: an exception cancels
    }
  }
  LTNError outcome(LTNError e) {
    if (e != LTN_ERROR_CANCELLED) check(e);
    return e;
  }
  std::shared_ptr<std::function<bool(const LTNProgress&)>> progress_;
};

// The old free-function spellings, kept for hosts written against 0.1.
inline Material new_material(const Device& d, const char* kind) { return Material(d, kind); }
inline Light new_light(const Device& d, const char* kind) { return Light(d, kind); }
inline Camera new_camera(const Device& d, const char* kind) { return Camera(d, kind); }
inline Mesh new_mesh(const Device& d) { return Mesh(d); }

}  // namespace lantern_api
