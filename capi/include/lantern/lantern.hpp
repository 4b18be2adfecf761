// Header-only C++ wrapper over lantern.h: RAII handles and exceptions on the
// host's side of the boundary (the library itself never throws across it).
#pragma once
#include <lantern/lantern.h>

#include <cstdint>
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

class Object {
 public:
  Object() = default;
  explicit Object(LTNObject h) : h_(h) {
    if (!h_) check();
  }
  Object(const Object& o) : h_(o.h_) {
    if (h_) ltnRetain(h_);
  }
  Object(Object&& o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  Object& operator=(Object o) {
    std::swap(h_, o.h_);
    return *this;
  }
  ~Object() {
    if (h_) ltnRelease(h_);
  }
  LTNObject get() const { return h_; }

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

 protected:
  Object& call(LTNError e) {
    check(e);
    return *this;
  }
  LTNObject h_ = nullptr;
};

class Device : public Object {
 public:
  Device() : Object(ltnNewDevice()) {}
};

class Scene : public Object {
 public:
  explicit Scene(const Device& d) : Object(ltnNewScene(d.get())) {}
  Scene& load_gltf(const std::string& path, const std::string& camera = "") {
    call(ltnSceneLoadGLTF(h_, path.c_str(), camera.c_str()));
    return *this;
  }
  int attach_material(const Object& m) { return attached(ltnSceneAttachMaterial(h_, m.get())); }
  int attach_mesh(const Object& m) { return attached(ltnSceneAttachMesh(h_, m.get())); }
  int attach_light(const Object& l) { return attached(ltnSceneAttachLight(h_, l.get())); }
  void set_camera(const Object& c) { call(ltnSceneSetCamera(h_, c.get())); }
  LTNSceneInfo info() const {
    LTNSceneInfo i;
    check(ltnGetSceneInfo(h_, &i));
    return i;
  }
  // The glTF extensions the loaded files use, with whether Lantern honours each.
  std::vector<LTNExtensionInfo> extensions() const {
    std::vector<LTNExtensionInfo> out;
    LTNExtensionInfo e;
    for (int k = 0; ltnGetSceneExtension(h_, k, &e); ++k) out.push_back(e);
    check();
    return out;
  }

 private:
  int attached(int index) {
    if (index < 0) check();
    return index;
  }
};

class Renderer : public Object {
 public:
  explicit Renderer(const Device& d) : Object(ltnNewRenderer(d.get())) {}
  // LTN_ERROR_NONE, or LTN_ERROR_CANCELLED when ltnCancel stopped it (an
  // outcome the host asked for, not thrown); any other error throws.
  LTNError render(const Scene& s) { return outcome(ltnRender(h_, s.get())); }
  void render_async(const Scene& s) { call(ltnRenderAsync(h_, s.get())); }
  void cancel() { call(ltnCancel(h_)); }
  LTNError wait() { return outcome(ltnWait(h_)); }
  LTNProgress progress() const {
    LTNProgress p;
    check(ltnGetProgress(h_, &p));
    return p;
  }
  LTNStatistics statistics() const {
    LTNStatistics s;
    check(ltnGetStatistics(h_, &s));
    return s;
  }
  std::vector<float> framebuffer(LTNRowOrder order = LTN_ROWS_TOP_DOWN) const {
    LTNStatistics s = statistics();
    std::vector<float> px(size_t(s.width) * s.height * 4);
    check(ltnReadFramebuffer(h_, px.data(), px.size() * sizeof(float), order));
    return px;
  }
  void write_image(const std::string& path) { call(ltnWriteImage(h_, path.c_str())); }

 private:
  LTNError outcome(LTNError e) {
    if (e != LTN_ERROR_CANCELLED) check(e);
    return e;
  }
};

inline Object new_material(const Device& d, const char* kind) { return Object(ltnNewMaterial(d.get(), kind)); }
inline Object new_light(const Device& d, const char* kind) { return Object(ltnNewLight(d.get(), kind)); }
inline Object new_camera(const Device& d, const char* kind) { return Object(ltnNewCamera(d.get(), kind)); }
inline Object new_mesh(const Device& d) { return Object(ltnNewMesh(d.get())); }

}  // namespace lantern_api
