// The C boundary: liblantern.so's only entry points. Each one validates its
// handles against the registry of live objects, turns every C++ exception
// into an error code (the first per thread is kept for ltnGetError), and
// reports it to the device's error callback.
#include <embree3/rtcore.h>

#include <atomic>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <string>
#include <thread>
#include <unordered_set>
#include <vector>

#include "io/gltf_loader.h"
#include "io/image_io.h"
#include "integrator/photon.h"
#include "light/light_sampler.h"
#include "photon/photon.h"
#include "photon/top_view.h"
#include "lantern/lantern.h"
#include "render/memory_budget.h"
#include "render/params.h"
#include "render/renderer.h"
#include "render/settings.h"
#include "scene/material_check.h"
#include "scene/scene.h"
#include "scene/scene_desc.h"

using namespace lantern;

namespace {

// ---- per-thread first error ------------------------------------------------
struct ThreadError {
  LTNError code = LTN_ERROR_NONE;
  std::string message;
  std::string returned;  // keeps the message alive after ltnGetError
};
thread_local ThreadError t_error;

enum class Kind { Device, Scene, Mesh, Material, Light, Camera, Renderer };
const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Device: return "device";
    case Kind::Scene: return "scene";
    case Kind::Mesh: return "mesh";
    case Kind::Material: return "material";
    case Kind::Light: return "light";
    case Kind::Camera: return "camera";
    case Kind::Renderer: return "renderer";
  }
  return "object";
}

struct DeviceImpl;

}  // namespace

// ---- objects ------------------------------------------------------------------
struct LTNObjectImpl {
  explicit LTNObjectImpl(Kind k, DeviceImpl* d);
  virtual ~LTNObjectImpl();
  Kind kind;
  std::atomic<int> refs{1};
  DeviceImpl* device;  // retained by every object but the device itself
};

namespace {

// An enum argument as the int a C host passed: C lets any int through, and
// reading an out-of-range value as the C++ enum type is undefined.
template <class E>
int enum_value(const E& e) {
  static_assert(sizeof(E) == sizeof(int), "LTN enums are int-sized");
  int v;
  std::memcpy(&v, &e, sizeof v);
  return v;
}


std::mutex g_registry_mutex;
std::unordered_set<const LTNObjectImpl*>& registry() {
  static std::unordered_set<const LTNObjectImpl*> live;
  return live;
}

struct DeviceImpl : LTNObjectImpl {
  DeviceImpl() : LTNObjectImpl(Kind::Device, nullptr) {
    device = this;
    rtc = rtcNewDevice("verbose=0");
    if (!rtc) throw Error(ErrorCode::Unknown, "Embree could not create a device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    warnings.sink = &DeviceImpl::log_trampoline;
    warnings.user = this;
  }
  ~DeviceImpl() override {
    if (rtc) rtcReleaseDevice(rtc);
  }
  static void log_trampoline(void* user, const char* message) {
    auto* d = static_cast<DeviceImpl*>(user);
    std::lock_guard<std::mutex> lock(d->callback_mutex);
    if (d->log_fn) d->log_fn(d->log_user, message);
  }
  RTCDevice rtc = nullptr;
  Warnings warnings;
  std::mutex callback_mutex;
  LTNErrorFunction error_fn = nullptr;
  void* error_user = nullptr;
  LTNLogFunction log_fn = nullptr;
  void* log_user = nullptr;
};

void retain_device(DeviceImpl* d) {
  if (d) d->refs.fetch_add(1);
}
void release_object(LTNObjectImpl* o);

// Records an error: first per thread kept; the device callback sees all.
LTNError record(DeviceImpl* device, LTNError code, const std::string& message) {
  if (t_error.code == LTN_ERROR_NONE) {
    t_error.code = code;
    t_error.message = message;
  }
  if (device) {
    std::lock_guard<std::mutex> lock(device->callback_mutex);
    if (device->error_fn) device->error_fn(device->error_user, code, message.c_str());
  }
  return code;
}

LTNError to_code(ErrorCode c) { return LTNError(int(c)); }

// Looks a handle up among the live objects (throws when NULL, released or of another kind).
// Throws for NULL and for handles that are not (or no longer) live objects;
// `noun` names the handle in the message. Call with g_registry_mutex held.
void require_live(LTNObject o, const std::string& noun) {
  if (!o) throw Error(ErrorCode::InvalidArgument, "NULL " + noun);
  if (!registry().count(o)) throw Error(ErrorCode::InvalidOperation, "the " + noun + " is not a live object (released already?)");
}

template <typename T>
T* check(LTNObject o, Kind kind) {
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  require_live(o, std::string(kind_name(kind)) + " handle");
  if (o->kind != kind)
    throw Error(ErrorCode::InvalidArgument, std::string("expected a ") + kind_name(kind) + " handle, got a " + kind_name(o->kind));
  return static_cast<T*>(o);
}

DeviceImpl* device_of(LTNObject o) {
  if (!o) return nullptr;
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  return registry().count(o) ? o->device : nullptr;
}

// Runs `body`, converting any exception into an error code.
template <typename F>
LTNError guard(LTNObject context, F&& body) {
  try {
    body();
    return LTN_ERROR_NONE;
  } catch (const Error& e) {
    return record(device_of(context), to_code(e.code()), e.what());
  } catch (const std::bad_alloc&) {
    return record(device_of(context), LTN_ERROR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return record(device_of(context), LTN_ERROR_UNKNOWN, e.what());
  } catch (...) {
    return record(device_of(context), LTN_ERROR_UNKNOWN, "unknown error");
  }
}

std::string str(const char* s, const char* what) {
  if (!s) throw Error(ErrorCode::InvalidArgument, std::string(what) + " is NULL");
  return s;
}

// ---- named parameters of scene objects -------------------------------------
enum class PType { Int, Float, Float3, Matrix, String, Bool };
struct PSpec {
  const char* name;
  PType type;
};
struct PValue {
  PType type;
  std::vector<double> v;
  std::string s;
};

// Parameters given since the last commit, checked against the kind's table.
struct ParamStore {
  const std::vector<PSpec>* specs = nullptr;
  std::map<std::string, PValue> values;

  const PSpec& find(const std::string& name, const char* kind) const {
    for (const PSpec& p : *specs)
      if (name == p.name) return p;
    std::string known;
    for (const PSpec& p : *specs) known += std::string(known.empty() ? "" : ", ") + p.name;
    throw Error(ErrorCode::UnknownParameter, std::string("unknown ") + kind + " parameter '" + name + "' (known: " + known + ")");
  }
  void set(const std::string& name, const char* kind, PValue v) {
    const PSpec& p = find(name, kind);
    bool ok = p.type == v.type || (p.type == PType::Float && v.type == PType::Int) ||
              (p.type == PType::Bool && v.type == PType::Int);
    if (!ok) throw Error(ErrorCode::InvalidArgument, std::string(kind) + " parameter '" + name + "' has another type");
    for (double x : v.v) {
      if (!std::isfinite(x)) throw Error(ErrorCode::InvalidArgument, std::string(kind) + " parameter '" + name + "' is NaN or infinite");
      if (std::abs(x) > double(std::numeric_limits<float>::max()))
        throw Error(ErrorCode::InvalidArgument, std::string(kind) + " parameter '" + name + "' = " + std::to_string(x) +
                                                    " is beyond the float range");
    }
    v.type = p.type;
    values[name] = std::move(v);
  }
  const PValue* get(const char* name) const {
    auto it = values.find(name);
    return it == values.end() ? nullptr : &it->second;
  }
  float f(const char* name, float fallback) const {
    const PValue* v = get(name);
    return v ? float(v->v[0]) : fallback;
  }
  Vec3 f3(const char* name, Vec3 fallback) const {
    const PValue* v = get(name);
    return v ? Vec3(float(v->v[0]), float(v->v[1]), float(v->v[2])) : fallback;
  }
};

const std::vector<PSpec> kMaterialParams = {{"base_color", PType::Float3}, {"base_color_texture", PType::String},
                                            {"normal_texture", PType::String}, {"normal_strength", PType::Float},
                                            {"emission_texture", PType::String}, {"alpha", PType::Float},
                                            {"alpha_mode", PType::String}, {"alpha_cutoff", PType::Float},
                                            {"ior", PType::Float}, {"emission", PType::Float3},
                                            {"emission_strength", PType::Float}, {"roughness", PType::Float},
                                            {"metallic", PType::Float}, {"specular", PType::Float},
                                            {"transmission", PType::Float}, {"transmission_roughness", PType::Float}};
const std::vector<PSpec> kMeshParams = {{"transform", PType::Matrix}, {"material", PType::Int}};
const std::vector<PSpec> kLightParams = {{"color", PType::Float3}, {"strength", PType::Float}, {"position", PType::Float3},
                                         {"direction", PType::Float3}, {"up", PType::Float3}, {"radius", PType::Float},
                                         {"size_x", PType::Float}, {"size_y", PType::Float}, {"spot_size", PType::Float},
                                         {"spot_blend", PType::Float}, {"angle", PType::Float}};
const std::vector<PSpec> kCameraParams = {{"transform", PType::Matrix}, {"fov", PType::Float}, {"sensor_fit", PType::String},
                                          {"ortho_size", PType::Float}, {"shift_x", PType::Float}, {"shift_y", PType::Float},
                                          {"near_clip", PType::Float}, {"aspect", PType::Float}};
const std::vector<PSpec> kSceneParams = {{"world_color", PType::Float3}};

Transform matrix_of(const PValue& v) {
  float m[16];
  for (int i = 0; i < 16; ++i) m[i] = float(v.v[i]);
  return Transform::from_column_major(m);
}

// An object configured by a ParamStore; `apply` turns committed values into its description.
struct ConfigurableImpl : LTNObjectImpl {
  ConfigurableImpl(Kind k, DeviceImpl* d, const std::vector<PSpec>* specs) : LTNObjectImpl(k, d) { params.specs = specs; }
  virtual void apply() = 0;
  ParamStore params;
  bool committed = false;
};

struct MaterialImpl : ConfigurableImpl {
  MaterialImpl(DeviceImpl* d, MaterialKind k) : ConfigurableImpl(Kind::Material, d, &kMaterialParams) { desc.kind = k; }
  void apply() override {
    MaterialDesc m = desc;
    m.base_color = params.f3("base_color", m.base_color);
    m.ior = params.f("ior", m.ior);
    m.emission = params.f3("emission", Vec3(0.0f)) * params.f("emission_strength", 1.0f);
    m.roughness = params.f("roughness", m.roughness);
    m.metallic = params.f("metallic", m.metallic);
    m.specular = params.f("specular", m.specular);
    m.transmission = params.f("transmission", m.transmission);
    m.transmission_roughness = params.f("transmission_roughness", m.transmission_roughness);
    m.normal_scale = params.f("normal_strength", m.normal_scale);
    m.alpha = params.f("alpha", m.alpha);
    m.alpha_cutoff = params.f("alpha_cutoff", m.alpha_cutoff);
    if (const PValue* a = params.get("alpha_mode")) {
      if (a->s == "opaque") m.alpha_mode = AlphaMode::Opaque;
      else if (a->s == "mask") m.alpha_mode = AlphaMode::Mask;
      else if (a->s == "blend") m.alpha_mode = AlphaMode::Blend;
      else throw Error(ErrorCode::InvalidArgument, "material alpha_mode must be opaque, mask or blend (got '" + a->s + "')");
    }
    check_material_values(m, "material", ErrorCode::InvalidArgument);
    // Image textures by path, each read once here. Colour images are
    // sRGB-decoded, normal maps are data.
    for (auto [slot, color] : {std::pair<const char*, bool>{"base_color_texture", true}, {"emission_texture", true},
                               {"normal_texture", false}}) {
      const PValue* t = params.get(slot);
      if (!t) continue;
      textures.erase(slot);
      if (t->s.empty()) continue;
      try {
        textures[slot] = std::make_shared<TextureDesc>(texture_from_file(t->s, color));
      } catch (const Error& e) {
        if (e.code() == ErrorCode::OutOfMemory) throw;
        // A missing or broken image must not stop the render: magenta shows
        // where a colour is missing; a missing normal map leaves the surface flat.
        device->warnings.warn(std::string(e.what()) + (color ? ": using magenta instead" : ": ignoring the normal map"));
        if (!color) continue;
        TextureDesc magenta;
        magenta.name = t->s + " (missing)";
        magenta.width = magenta.height = 1;
        magenta.rgb = {1.0f, 0.0f, 1.0f};
        textures[slot] = std::make_shared<TextureDesc>(std::move(magenta));
      }
    }
    desc = m;
  }
  MaterialDesc desc;
  std::map<std::string, std::shared_ptr<const TextureDesc>> textures;  // slot name -> image
};

struct MeshImpl : ConfigurableImpl {
  explicit MeshImpl(DeviceImpl* d) : ConfigurableImpl(Kind::Mesh, d, &kMeshParams) {}
  void apply() override {
    if (const PValue* t = params.get("transform")) desc.transform = matrix_of(*t);
    if (const PValue* m = params.get("material")) {
      if (m->v[0] < 0 || m->v[0] > double(UINT32_MAX))
        throw Error(ErrorCode::InvalidArgument, "mesh material index must be in [0, 2^32)");
      desc.material = uint32_t(m->v[0]);
    }
    if (desc.positions.empty()) throw Error(ErrorCode::InvalidArgument, "the mesh has no POSITION buffer");
    if (desc.indices.empty()) throw Error(ErrorCode::InvalidArgument, "the mesh has no INDEX buffer");
  }
  MeshDesc desc;
};

struct LightImpl : ConfigurableImpl {
  LightImpl(DeviceImpl* d, LightKind k) : ConfigurableImpl(Kind::Light, d, &kLightParams) { desc.kind = k; }
  void apply() override {
    LightDesc l = desc;
    l.color = params.f3("color", l.color);
    l.strength = params.f("strength", l.strength);
    l.position = params.f3("position", l.position);
    l.direction = params.f3("direction", l.direction);
    l.up = params.f3("up", l.up);
    l.radius = params.f("radius", l.radius);
    l.size_x = params.f("size_x", l.size_x);
    l.size_y = params.f("size_y", l.size_y);
    l.spot_size = params.f("spot_size", l.spot_size);
    l.spot_blend = params.f("spot_blend", l.spot_blend);
    l.angle = params.f("angle", l.angle);
    if (l.strength < 0 || min_component(l.color) < 0) throw Error(ErrorCode::InvalidArgument, "light strength and colour must not be negative");
    if (l.radius < 0) throw Error(ErrorCode::InvalidArgument, "light radius must not be negative");
    if ((l.kind == LightKind::Rect || l.kind == LightKind::Disk) && !(l.size_x > 0 && l.size_y > 0))
      throw Error(ErrorCode::InvalidArgument, "area light sizes must be > 0");
    if (l.kind != LightKind::Point && !(length(l.direction) > 0)) throw Error(ErrorCode::InvalidArgument, "light direction must not be zero");
    if (l.angle < 0 || l.angle >= kPi) throw Error(ErrorCode::InvalidArgument, "sun angle must be in [0, pi)");
    if (l.spot_size <= 0 || l.spot_size > kPi || l.spot_blend < 0 || l.spot_blend > 1)
      throw Error(ErrorCode::InvalidArgument, "spot_size must be in (0, pi] and spot_blend in [0, 1]");
    desc = l;
  }
  LightDesc desc;
};

struct CameraImpl : ConfigurableImpl {
  CameraImpl(DeviceImpl* d, bool ortho) : ConfigurableImpl(Kind::Camera, d, &kCameraParams) { desc.orthographic = ortho; }
  void apply() override {
    CameraDesc c = desc;
    if (const PValue* t = params.get("transform")) c.to_world = matrix_of(*t);
    c.fov = params.f("fov", c.fov);
    c.ortho_size = params.f("ortho_size", c.ortho_size);
    c.shift_x = params.f("shift_x", c.shift_x);
    c.shift_y = params.f("shift_y", c.shift_y);
    c.near_clip = params.f("near_clip", c.near_clip);
    c.aspect = params.f("aspect", c.aspect);
    if (const PValue* f = params.get("sensor_fit")) {
      if (f->s == "auto") c.fit = SensorFit::Auto;
      else if (f->s == "horizontal") c.fit = SensorFit::Horizontal;
      else if (f->s == "vertical") c.fit = SensorFit::Vertical;
      else throw Error(ErrorCode::InvalidArgument, "sensor_fit must be auto, horizontal or vertical (got '" + f->s + "')");
    }
    if (!(c.fov > 0 && c.fov < kPi)) throw Error(ErrorCode::InvalidArgument, "camera fov must be in (0, pi) radians");
    if (!(c.ortho_size > 0)) throw Error(ErrorCode::InvalidArgument, "camera ortho_size must be > 0");
    if (c.near_clip < 0) throw Error(ErrorCode::InvalidArgument, "camera near_clip must not be negative");
    if (std::abs(c.to_world.determinant()) < 1e-12f) throw Error(ErrorCode::InvalidArgument, "camera transform is singular");
    desc = c;
  }
  CameraDesc desc;
};

struct SceneImpl : ConfigurableImpl {
  explicit SceneImpl(DeviceImpl* d) : ConfigurableImpl(Kind::Scene, d, &kSceneParams) {}
  void apply() override {
    desc.world_color = params.f3("world_color", desc.world_color);
    SceneDesc d = desc;
    if (!d.has_camera) {
      d.camera = default_camera(d);
      device->warnings.warn("the scene has no camera: using a default camera that frames the scene");
    }
    committed_scene = std::make_shared<const Scene>(device->rtc, d, device->warnings);
  }
  SceneDesc desc;
  std::shared_ptr<const Scene> committed_scene;
};

struct RendererImpl : LTNObjectImpl {
  explicit RendererImpl(DeviceImpl* d) : LTNObjectImpl(Kind::Renderer, d), params(&renderer_param_specs()) {}
  ~RendererImpl() override {
    std::shared_ptr<RenderJob> j = job();
    if (j) j->cancel();
    if (worker.joinable()) worker.join();
  }
  std::shared_ptr<RenderJob> job() const {
    std::lock_guard<std::mutex> lock(mutex);
    return current;
  }
  ParamSet params;
  bool committed = false;
  RenderSettings settings;
  mutable std::mutex mutex;
  std::shared_ptr<RenderJob> current;
  std::thread worker;
  std::atomic<bool> busy{false};
  std::atomic<LTNError> async_result{LTN_ERROR_NONE};  // written by the worker, read by progress queries
  std::string async_message;
};

// Starts a job for `r` on `s` (both checked, committed, not running).
std::shared_ptr<RenderJob> new_job(RendererImpl* r, SceneImpl* s) {
  if (!r->committed) throw Error(ErrorCode::InvalidOperation, "the renderer was not committed (call ltnCommit first)");
  if (!s->committed_scene) throw Error(ErrorCode::InvalidOperation, "the scene was not committed (call ltnCommit first)");
  if (r->busy.load()) throw Error(ErrorCode::InvalidOperation, "the renderer is already rendering (ltnWait or ltnCancel first)");
  if (r->worker.joinable()) r->worker.join();
  // The scene is already allocated; it counts against memory_limit with the render.
  const SceneStats& st = s->committed_scene->stats();
  check_memory_budget(r->settings, double(st.bytes) + 64.0 * double(st.triangles));  // + Embree's BVH
  auto job = std::make_shared<RenderJob>(s->committed_scene, r->settings, r->device->warnings);
  std::lock_guard<std::mutex> lock(r->mutex);
  r->current = job;
  return job;
}

std::shared_ptr<RenderJob> rendered_job(RendererImpl* r) {
  std::shared_ptr<RenderJob> j = r->job();
  if (!j) throw Error(ErrorCode::InvalidOperation, "nothing has been rendered yet");
  return j;
}

template <typename T>
T* committed_part(LTNObject o, Kind k) {
  T* p = check<T>(o, k);
  if (!p->committed) throw Error(ErrorCode::InvalidOperation, std::string("the ") + kind_name(k) + " was not committed (call ltnCommit first)");
  return p;
}

void release_object(LTNObjectImpl* o) {
  if (o->refs.fetch_sub(1) != 1) return;
  {
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    registry().erase(o);
  }
  DeviceImpl* d = o->kind == Kind::Device ? nullptr : o->device;
  delete o;
  if (d) release_object(d);
}

template <typename T, typename... Args>
LTNObject make_object(DeviceImpl* d, Args&&... args) {
  T* o = new T(d, std::forward<Args>(args)...);
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  registry().insert(o);
  return o;
}

ConfigurableImpl* configurable(LTNObject o) {
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  require_live(o, "handle");
  if (o->kind == Kind::Device || o->kind == Kind::Renderer) return nullptr;
  return static_cast<ConfigurableImpl*>(o);
}

// Sets a parameter on any object: scene objects through their ParamStore,
// renderers through the core's ParamSet (validated at once).
void set_param(LTNObject o, const char* cname, PValue v) {
  std::string name = str(cname, "parameter name");
  if (ConfigurableImpl* c = configurable(o)) {
    c->params.set(name, kind_name(c->kind), std::move(v));
    c->committed = false;
    return;
  }
  if (o->kind == Kind::Device) throw Error(ErrorCode::UnknownParameter, "devices have no parameter '" + name + "'");
  auto* r = static_cast<RendererImpl*>(o);
  if (v.type == PType::String) r->params.set_string(name, v.s);
  else if (v.type == PType::Bool) r->params.set_number(name, ParamType::Bool, v.v[0]);
  else if (v.type == PType::Int) r->params.set_number(name, ParamType::Int, v.v[0]);
  else if (v.type == PType::Float) r->params.set_number(name, ParamType::Float, v.v[0]);
  else throw Error(ErrorCode::InvalidArgument, "renderer parameter '" + name + "' is not an array");
  r->committed = false;
}

}  // namespace

LTNObjectImpl::LTNObjectImpl(Kind k, DeviceImpl* d) : kind(k), device(d) { retain_device(d); }
LTNObjectImpl::~LTNObjectImpl() = default;

// ---- entry points -----------------------------------------------------------
extern "C" {

LTN_API int ltnGetVersion(void) { return LANTERN_VERSION; }

LTN_API LTNError ltnGetError(const char** message) {
  LTNError code = t_error.code;
  t_error.returned = t_error.message;
  if (message) *message = code == LTN_ERROR_NONE ? "" : t_error.returned.c_str();
  t_error.code = LTN_ERROR_NONE;
  t_error.message.clear();
  return code;
}

LTN_API void ltnRetain(LTNObject o) {
  guard(o, [&] {
    if (!o) throw Error(ErrorCode::InvalidArgument, "NULL handle");
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    if (!registry().count(o)) throw Error(ErrorCode::InvalidOperation, "ltnRetain on a handle that is not a live object");
    o->refs.fetch_add(1);
  });
}

LTN_API void ltnRelease(LTNObject o) {
  guard(nullptr, [&] {
    if (!o) return;  // like free(NULL)
    {
      std::lock_guard<std::mutex> lock(g_registry_mutex);
      if (!registry().count(o)) throw Error(ErrorCode::InvalidOperation, "ltnRelease on a handle that is not a live object (released twice?)");
    }
    release_object(o);
  });
}

LTN_API LTNError ltnSetInt(LTNObject o, const char* name, int64_t value) {
  return guard(o, [&] { set_param(o, name, PValue{PType::Int, {double(value)}, {}}); });
}
LTN_API LTNError ltnSetFloat(LTNObject o, const char* name, double value) {
  return guard(o, [&] { set_param(o, name, PValue{PType::Float, {value}, {}}); });
}
LTN_API LTNError ltnSetBool(LTNObject o, const char* name, int value) {
  return guard(o, [&] { set_param(o, name, PValue{PType::Bool, {value ? 1.0 : 0.0}, {}}); });
}
LTN_API LTNError ltnSetFloat3(LTNObject o, const char* name, float x, float y, float z) {
  return guard(o, [&] { set_param(o, name, PValue{PType::Float3, {x, y, z}, {}}); });
}
LTN_API LTNError ltnSetFloatArray(LTNObject o, const char* name, const float* values, size_t count) {
  return guard(o, [&] {
    if (!values) throw Error(ErrorCode::InvalidArgument, "values is NULL");
    PValue v{count == 16 ? PType::Matrix : (count == 3 ? PType::Float3 : PType::Float), {}, {}};
    if (count != 16 && count != 3 && count != 1)
      throw Error(ErrorCode::InvalidArgument, "arrays have 1, 3 or 16 elements (got " + std::to_string(count) + ")");
    for (size_t i = 0; i < count; ++i) v.v.push_back(values[i]);
    set_param(o, name, std::move(v));
  });
}
LTN_API LTNError ltnSetString(LTNObject o, const char* name, const char* value) {
  return guard(o, [&] { set_param(o, name, PValue{PType::String, {}, str(value, "value")}); });
}

LTN_API LTNError ltnCommit(LTNObject o) {
  return guard(o, [&] {
    if (ConfigurableImpl* c = configurable(o)) {
      c->apply();
      c->committed = true;
      return;
    }
    if (o->kind == Kind::Renderer) {
      auto* r = static_cast<RendererImpl*>(o);
      r->settings = render_settings(r->params);
      r->committed = true;
    }
  });
}

LTN_API LTNDevice ltnNewDevice(void) {
  LTNDevice d = nullptr;
  guard(nullptr, [&] {
    auto* impl = new DeviceImpl();
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    registry().insert(impl);
    d = impl;
  });
  return d;
}

LTN_API void ltnSetDeviceErrorFunction(LTNDevice device, LTNErrorFunction fn, void* user) {
  guard(device, [&] {
    auto* d = check<DeviceImpl>(device, Kind::Device);
    std::lock_guard<std::mutex> lock(d->callback_mutex);
    d->error_fn = fn;
    d->error_user = user;
  });
}

LTN_API void ltnSetDeviceLogFunction(LTNDevice device, LTNLogFunction fn, void* user) {
  guard(device, [&] {
    auto* d = check<DeviceImpl>(device, Kind::Device);
    std::lock_guard<std::mutex> lock(d->callback_mutex);
    d->log_fn = fn;
    d->log_user = user;
  });
}

LTN_API LTNMaterial ltnNewMaterial(LTNDevice device, const char* kind) {
  LTNObject out = nullptr;
  guard(device, [&] {
    auto* d = check<DeviceImpl>(device, Kind::Device);
    std::string k = str(kind, "material kind");
    MaterialKind mk;
    if (k == "diffuse") mk = MaterialKind::Diffuse;
    else if (k == "mirror" || k == "glossy") mk = MaterialKind::Glossy;
    else if (k == "glass") mk = MaterialKind::Glass;
    else if (k == "principled") mk = MaterialKind::Principled;
    else throw Error(ErrorCode::InvalidArgument, "unknown material kind '" + k + "' (diffuse, mirror, glossy, glass, principled)");
    out = make_object<MaterialImpl>(d, mk);
    if (mk == MaterialKind::Principled) static_cast<MaterialImpl*>(out)->desc.roughness = 0.5f;  // Blender's default
  });
  return out;
}

LTN_API LTNMesh ltnNewMesh(LTNDevice device) {
  LTNObject out = nullptr;
  guard(device, [&] { out = make_object<MeshImpl>(check<DeviceImpl>(device, Kind::Device)); });
  return out;
}

LTN_API LTNError ltnSetMeshBuffer(LTNMesh mesh, LTNBufferType type, const void* data, size_t count) {
  return guard(mesh, [&] {
    auto* m = check<MeshImpl>(mesh, Kind::Mesh);
    if (!data && count) throw Error(ErrorCode::InvalidArgument, "buffer data is NULL");
    if (count > (size_t(1) << 32)) throw Error(ErrorCode::InvalidArgument, "buffer has more than 2^32 elements");
    static const size_t kElementBytes[] = {12, 12, 8, 12, 4};
    int t = enum_value(type);
    if (t >= 0 && t < 5) check_scene_allocation(double(count) * double(kElementBytes[t]), "a mesh buffer of " + std::to_string(count) + " elements", "the buffer's size");
    const float* f = static_cast<const float*>(data);
    const uint32_t* u = static_cast<const uint32_t*>(data);
    switch (enum_value(type)) {
      case LTN_BUFFER_POSITION: m->desc.positions.assign(reinterpret_cast<const Vec3*>(f), reinterpret_cast<const Vec3*>(f) + count); break;
      case LTN_BUFFER_NORMAL: m->desc.normals.assign(reinterpret_cast<const Vec3*>(f), reinterpret_cast<const Vec3*>(f) + count); break;
      case LTN_BUFFER_UV: m->desc.uvs.assign(reinterpret_cast<const Vec2*>(f), reinterpret_cast<const Vec2*>(f) + count); break;
      case LTN_BUFFER_INDEX: m->desc.indices.assign(u, u + 3 * count); break;
      case LTN_BUFFER_MATERIAL: m->desc.materials.assign(u, u + count); break;
      default: throw Error(ErrorCode::InvalidArgument, "unknown buffer type " + std::to_string(enum_value(type)));
    }
    m->committed = false;
  });
}

LTN_API LTNLight ltnNewLight(LTNDevice device, const char* kind) {
  LTNObject out = nullptr;
  guard(device, [&] {
    auto* d = check<DeviceImpl>(device, Kind::Device);
    std::string k = str(kind, "light kind");
    LightKind lk;
    if (k == "point") lk = LightKind::Point;
    else if (k == "spot") lk = LightKind::Spot;
    else if (k == "rect") lk = LightKind::Rect;
    else if (k == "disk") lk = LightKind::Disk;
    else if (k == "sun") lk = LightKind::Sun;
    else throw Error(ErrorCode::InvalidArgument, "unknown light kind '" + k + "' (point, spot, rect, disk, sun)");
    out = make_object<LightImpl>(d, lk);
  });
  return out;
}

LTN_API LTNCamera ltnNewCamera(LTNDevice device, const char* kind) {
  LTNObject out = nullptr;
  guard(device, [&] {
    auto* d = check<DeviceImpl>(device, Kind::Device);
    std::string k = str(kind, "camera kind");
    if (k != "perspective" && k != "orthographic")
      throw Error(ErrorCode::InvalidArgument, "unknown camera kind '" + k + "' (perspective, orthographic)");
    out = make_object<CameraImpl>(d, k == "orthographic");
  });
  return out;
}

LTN_API LTNScene ltnNewScene(LTNDevice device) {
  LTNObject out = nullptr;
  guard(device, [&] { out = make_object<SceneImpl>(check<DeviceImpl>(device, Kind::Device)); });
  return out;
}

LTN_API int ltnSceneAttachMaterial(LTNScene scene, LTNMaterial material) {
  int index = -1;
  guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    auto* m = committed_part<MaterialImpl>(material, Kind::Material);
    MaterialDesc d = m->desc;
    for (auto [slot, ref] : {std::pair<const char*, TextureRef*>{"base_color_texture", &d.base_color_texture},
                             {"emission_texture", &d.emission_texture}, {"normal_texture", &d.normal_texture}}) {
      auto it = m->textures.find(slot);
      if (it == m->textures.end()) continue;
      ref->texture = int32_t(s->desc.textures.size());
      s->desc.textures.push_back(*it->second);
    }
    s->desc.materials.push_back(d);
    s->committed = false;
    index = int(s->desc.materials.size() - 1);
  });
  return index;
}

LTN_API int ltnSceneAttachMesh(LTNScene scene, LTNMesh mesh) {
  int index = -1;
  guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    auto* m = committed_part<MeshImpl>(mesh, Kind::Mesh);
    s->desc.meshes.push_back(m->desc);
    s->committed = false;
    index = int(s->desc.meshes.size() - 1);
  });
  return index;
}

LTN_API int ltnSceneAttachLight(LTNScene scene, LTNLight light) {
  int index = -1;
  guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    auto* l = committed_part<LightImpl>(light, Kind::Light);
    s->desc.lights.push_back(l->desc);
    s->committed = false;
    index = int(s->desc.lights.size() - 1);
  });
  return index;
}

LTN_API LTNError ltnSceneSetCamera(LTNScene scene, LTNCamera camera) {
  return guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    auto* c = committed_part<CameraImpl>(camera, Kind::Camera);
    s->desc.camera = c->desc;
    s->desc.has_camera = true;
    s->committed = false;
  });
}

LTN_API LTNError ltnSceneLoadGLTF(LTNScene scene, const char* path, const char* camera) {
  return guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    GltfLoadOptions options;
    if (camera) options.camera = camera;
    SceneDesc loaded = s->desc;  // all or nothing: a failing file leaves the scene as it was
    load_gltf(str(path, "path"), options, s->device->warnings, loaded);
    s->desc = std::move(loaded);
    s->committed = false;
  });
}

LTN_API LTNError ltnGetLightInfo(LTNScene scene, uint32_t light_id, LTNLightInfo* info) {
  return guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    if (!info) throw Error(ErrorCode::InvalidArgument, "info is NULL");
    if (!s->committed_scene) throw Error(ErrorCode::InvalidOperation, "the scene was not committed (call ltnCommit first)");
    const std::vector<Light>& lights = s->committed_scene->lights();
    if (light_id >= lights.size())
      throw Error(ErrorCode::InvalidArgument, "light id " + std::to_string(light_id) + " is out of range: the scene has " +
                                                  std::to_string(lights.size()) + " lights (ids 0 to " +
                                                  std::to_string(lights.size()) + " - 1)");
    const Light& l = lights[light_id];
    *info = LTNLightInfo{};
    info->kind = LTNLightKind(int(l.kind));
    info->power = l.power;
    if (l.kind != LightKind::Sun) {
      Vec3 c = (l.bounds_min + l.bounds_max) * 0.5f;
      for (int i = 0; i < 3; ++i) info->position[i] = c[i];
    }
    info->area = l.area;
  });
}

LTN_API int ltnGetSceneExtension(LTNScene scene, int index, LTNExtensionInfo* info) {
  int found = 0;
  guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    if (!info) throw Error(ErrorCode::InvalidArgument, "info is NULL");
    if (index < 0 || size_t(index) >= s->desc.gltf_extensions.size()) return;
    const std::string& name = s->desc.gltf_extensions[size_t(index)];
    info->name = name.c_str();
    info->honoured = gltf_extension_supported(name) ? 1 : 0;
    found = 1;
  });
  return found;
}

LTN_API LTNError ltnGetSceneInfo(LTNScene scene, LTNSceneInfo* info) {
  return guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    if (!info) throw Error(ErrorCode::InvalidArgument, "info is NULL");
    if (!s->committed_scene) throw Error(ErrorCode::InvalidOperation, "the scene was not committed (call ltnCommit first)");
    const SceneStats& st = s->committed_scene->stats();
    *info = LTNSceneInfo{};
    info->triangles = st.triangles;
    info->skipped_triangles = st.skipped_triangles;
    info->meshes = st.meshes;
    info->materials = st.materials;
    info->lights_mesh = st.lights_by_kind[int(LightKind::Mesh)];
    info->lights_point = st.lights_by_kind[int(LightKind::Point)];
    info->lights_spot = st.lights_by_kind[int(LightKind::Spot)];
    info->lights_rect = st.lights_by_kind[int(LightKind::Rect)];
    info->lights_disk = st.lights_by_kind[int(LightKind::Disk)];
    info->lights_sun = st.lights_by_kind[int(LightKind::Sun)];
    for (int i = 0; i < 3; ++i) {
      info->bounds_min[i] = st.bounds_min[i];
      info->bounds_max[i] = st.bounds_max[i];
    }
    info->bytes = st.bytes;
    info->camera_aspect = s->committed_scene->camera_desc().aspect;
  });
}

LTN_API LTNRenderer ltnNewRenderer(LTNDevice device) {
  LTNObject out = nullptr;
  guard(device, [&] { out = make_object<RendererImpl>(check<DeviceImpl>(device, Kind::Device)); });
  return out;
}

LTN_API int ltnGetParameterInfo(int index, LTNParameterInfo* info) {
  const auto& specs = renderer_param_specs();
  if (index < 0 || size_t(index) >= specs.size() || !info) return 0;
  const ParamSpec& s = specs[size_t(index)];
  *info = LTNParameterInfo{s.name, LTNParameterType(int(s.type)), s.default_value, s.min, s.max, s.choices, s.description};
  return 1;
}

LTN_API LTNError ltnRender(LTNRenderer renderer, LTNScene scene) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    std::shared_ptr<RenderJob> job = new_job(r, s);
    r->busy = true;
    try {
      job->run();
    } catch (...) {
      r->busy = false;
      throw;
    }
    r->busy = false;
    if (job->cancelled()) throw Error(ErrorCode::Cancelled, "the render was cancelled");
  });
}

LTN_API LTNError ltnRenderAsync(LTNRenderer renderer, LTNScene scene) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    std::shared_ptr<RenderJob> job = new_job(r, s);
    r->busy = true;
    r->async_result = LTN_ERROR_NONE;
    r->async_message.clear();
    r->worker = std::thread([r, job] {
      try {
        job->run();
        if (job->cancelled()) {
          r->async_result = LTN_ERROR_CANCELLED;
          r->async_message = "the render was cancelled";
        }
      } catch (const Error& e) {
        r->async_result = to_code(e.code());
        r->async_message = e.what();
      } catch (const std::bad_alloc&) {
        r->async_result = LTN_ERROR_OUT_OF_MEMORY;
        r->async_message = "out of memory";
      } catch (const std::exception& e) {
        r->async_result = LTN_ERROR_UNKNOWN;
        r->async_message = e.what();
      }
      r->busy = false;
    });
  });
}

LTN_API LTNError ltnCancel(LTNRenderer renderer) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    if (std::shared_ptr<RenderJob> j = r->job()) j->cancel();
  });
}

LTN_API LTNError ltnWait(LTNRenderer renderer) {
  LTNError result = LTN_ERROR_NONE;
  LTNError e = guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    if (r->worker.joinable()) r->worker.join();
    result = r->async_result;
    if (result != LTN_ERROR_NONE) record(r->device, result, r->async_message);
  });
  return e != LTN_ERROR_NONE ? e : result;
}

LTN_API LTNError ltnGetProgress(LTNRenderer renderer, LTNProgress* progress) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    if (!progress) throw Error(ErrorCode::InvalidArgument, "progress is NULL");
    *progress = LTNProgress{};
    std::shared_ptr<RenderJob> j = r->job();
    if (!j) return;
    ProgressInfo p = j->progress();
    Phase ph = p.phase;
    if (!r->busy.load() && r->async_result != LTN_ERROR_NONE && r->async_result != LTN_ERROR_CANCELLED) ph = Phase::Failed;
    *progress = LTNProgress{LTNPhase(int(ph)), p.fraction, p.elapsed, p.remaining, p.samples};
  });
}

LTN_API LTNError ltnReadFramebuffer(LTNRenderer renderer, float* rgba, size_t size, LTNRowOrder order) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    std::shared_ptr<RenderJob> j = rendered_job(r);
    const Film& f = j->film();
    size_t need = size_t(f.width()) * f.height() * 4 * sizeof(float);
    if (!rgba) throw Error(ErrorCode::InvalidArgument, "rgba is NULL");
    if (size < need)
      throw Error(ErrorCode::InvalidArgument, "framebuffer size " + std::to_string(size) + " bytes is too small: " +
                                                  std::to_string(f.width()) + " x " + std::to_string(f.height()) +
                                                  " RGBA float needs " + std::to_string(need));
    int o = enum_value(order);
    if (o != LTN_ROWS_TOP_DOWN && o != LTN_ROWS_BOTTOM_UP) throw Error(ErrorCode::InvalidArgument, "unknown row order " + std::to_string(o));
    f.read_rgba(rgba, o == LTN_ROWS_BOTTOM_UP);
  });
}

LTN_API LTNError ltnWriteImage(LTNRenderer renderer, const char* path) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    std::shared_ptr<RenderJob> j = rendered_job(r);
    std::string p = str(path, "path");
    const Film& f = j->film();
    std::vector<float> rgba(size_t(f.width()) * f.height() * 4);
    f.read_rgba(rgba.data(), false);
    RenderStats st = j->stats();
    std::vector<std::pair<std::string, std::string>> meta = {
        {"Software", "Lantern " + std::to_string(LANTERN_VERSION_MAJOR) + "." + std::to_string(LANTERN_VERSION_MINOR) + "." + std::to_string(LANTERN_VERSION_PATCH)},
        {"lantern:settings", r->params.describe()},
        {"lantern:samples_per_pixel", std::to_string(st.spp_done)},
        {"lantern:render_seconds", std::to_string(st.render_seconds)}};
    write_image(p, f.width(), f.height(), rgba.data(), meta);
  });
}

LTN_API LTNError ltnCheckImagePath(const char* path) {
  return guard(nullptr, [&] {
    const std::string why = image_format_problem(str(path, "path"));
    if (!why.empty()) throw Error(ErrorCode::InvalidArgument, why);
  });
}

LTN_API LTNError ltnGetStatistics(LTNRenderer renderer, LTNStatistics* stats) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    if (!stats) throw Error(ErrorCode::InvalidArgument, "stats is NULL");
    std::shared_ptr<RenderJob> j = rendered_job(r);
    RenderStats s = j->stats();
    *stats = LTNStatistics{s.samples, s.rays, s.invalid_samples, s.preprocess_seconds, s.render_seconds,
                           s.film_bytes, s.scene_bytes, s.peak_rss_bytes, s.spp_done, j->settings().width, j->settings().height,
                           s.integrator.importons, s.integrator.photons_traced, s.integrator.global_photons,
                           s.integrator.caustic_photons, s.integrator.photon_bytes, s.integrator.importon_bytes,
                           uint32_t(sizeof(Photon)), s.integrator.importance_scale,
                           s.integrator.photon_trace_seconds, s.integrator.photon_build_seconds,
                           s.integrator.light_sampler, s.shading_points,
                           s.shading_points ? double(s.lights_on) / double(s.shading_points) : 0.0,
                           s.integrator.light_id_photons, s.integrator.light_id_bytes, s.integrator.light_query_radius};
  });
}

LTN_API LTNError ltnQueryLights(LTNRenderer renderer, const float p[3], const float n[3], uint32_t* ids, size_t capacity,
                                size_t* count) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    if (!p || !n) throw Error(ErrorCode::InvalidArgument, "p and n must not be NULL");
    if (!ids && capacity) throw Error(ErrorCode::InvalidArgument, "ids is NULL");
    Vec3 pp(p[0], p[1], p[2]), nn(n[0], n[1], n[2]);
    if (!is_finite(pp) || !is_finite(nn) || !(length(nn) > 0))
      throw Error(ErrorCode::InvalidArgument, "p must be finite and n finite and non-zero");
    if (r->busy.load()) throw Error(ErrorCode::InvalidOperation, "the renderer is still rendering");
    std::shared_ptr<RenderJob> j = rendered_job(r);
    const LightSampler& lights = j->integrator().lights();
    if (!lights.light_ids())
      throw Error(ErrorCode::InvalidOperation, std::string("the last render used light.sampler ") +
                                                   strategy_name(lights.strategy()) + ", which traces no light-id photons");
    LightSet set;
    lights.plan(pp, normalize(nn), 0.5f, set);
    if (count) *count = size_t(set.count);
    for (size_t i = 0; i < std::min(capacity, size_t(set.count)); ++i) ids[i] = set.id[i];
  });
}

static const PhotonIntegrator& photon_integrator(RendererImpl* r) {
  std::shared_ptr<RenderJob> j = rendered_job(r);
  auto* p = dynamic_cast<const PhotonIntegrator*>(&j->integrator());
  if (!p) throw Error(ErrorCode::InvalidOperation, "the last render did not use the photon integrator");
  return *p;
}

LTN_API LTNError ltnReadPhotons(LTNRenderer renderer, LTNPhotonMap map, float* xyz, size_t capacity, size_t* count) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    int which = enum_value(map);
    if (which != LTN_PHOTON_MAP_GLOBAL && which != LTN_PHOTON_MAP_CAUSTIC)
      throw Error(ErrorCode::InvalidArgument, "unknown photon map " + std::to_string(which));
    if (!xyz && capacity) throw Error(ErrorCode::InvalidArgument, "xyz is NULL");
    if (r->busy.load()) throw Error(ErrorCode::InvalidOperation, "the renderer is still rendering");
    const PhotonIntegrator& p = photon_integrator(r);
    const KdTree<Photon>& m = which == LTN_PHOTON_MAP_GLOBAL ? p.maps().global : p.maps().caustic;
    if (count) *count = m.size();
    for (size_t i = 0; i < std::min(capacity, m.size()); ++i)
      for (int c = 0; c < 3; ++c) xyz[3 * i + c] = m.items()[i].pos[c];
  });
}

LTN_API LTNError ltnWritePhotonTopView(LTNRenderer renderer, const char* path, int width) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    if (width < 8 || width > 16384) throw Error(ErrorCode::InvalidArgument, "top view width must be in [8, 16384]");
    if (r->busy.load()) throw Error(ErrorCode::InvalidOperation, "the renderer is still rendering");
    const PhotonIntegrator& p = photon_integrator(r);
    const SceneStats& st = r->job()->scene().stats();
    int height = 0;
    const std::vector<float> rgba = photon_top_view(p.maps(), st.bounds_min, st.bounds_max, width, height);
    write_image(str(path, "path"), width, height, rgba.data(), {{"Software", "Lantern photon top view"}});
  });
}

}  // extern "C"
