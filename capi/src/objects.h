// The C API's objects: scene objects (material, mesh, light, camera,
// scene), configured by named parameters and turned into core descriptions
// at commit, and renderers, whose parameters are the core's table
// (render/params.cpp). Internal to liblantern.so.
#pragma once
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "capi/src/handles.h"
#include "render/params.h"
#include "render/renderer.h"
#include "render/settings.h"
#include "scene/scene.h"
#include "scene/scene_desc.h"
#include "util/number_text.h"

namespace lantern::capi {

// ---- named parameters of scene objects -------------------------------------
enum class PType { Int, Float, Float3, Matrix, String, Bool };
// One row of a kind's parameter table (objects.cpp): the one place a scene
// object's parameter is declared. It feeds validation at the set, the
// object's starting values and ltnGetObjectParameterInfo.
struct PSpec {
  const char* name;
  PType type;
  const char* default_value;  // what a new object holds ("identity" for matrices; "": unset, e.g. no texture)
  double min, max;            // every number set is checked against them
  bool open_min, open_max;    // the bound itself is outside: (0, pi) rather than [0, pi]
  const char* choices;        // strings: the '|'-separated values taken, or "" for any
  const char* description;
};
struct PValue {
  PType type;
  std::vector<double> v;
  std::string s;
};

// An object's parameter values: its table's defaults, then what was set,
// each value checked on its own when set (what depends on several values
// is checked at commit).
struct ParamStore {
  ParamStore(const std::vector<PSpec>* table, const char* kind);
  void set(const std::string& name, PValue v);
  const std::vector<PSpec>* specs;
  const char* kind;
  std::map<std::string, PValue> values;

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
  bool b(const char* name, bool fallback) const {
    const PValue* v = get(name);
    return v ? v->v[0] != 0 : fallback;
  }
};

// An object's commit state, one rule for every kind (lantern.h, ltnCommit):
// a change since the last commit makes the object unusable until the next.
struct CommitState {
  bool committed = false;
  uint64_t version = 0;  // commits so far: a scene knows whether a part changed since it read it
  std::string pending;   // the first change since the last commit, for the message
  void changed(const std::string& what) {
    if (committed || pending.empty()) pending = what;
    committed = false;
  }
  void commit() {
    committed = true;
    pending.clear();
    ++version;
  }
  // Throws INVALID_OPERATION naming `noun` and what is not committed.
  void require(const std::string& noun) const;
};

// The parameter tables of each scene object kind (objects.cpp).
extern const std::vector<PSpec> kMaterialParams, kMeshParams, kLightParams, kCameraParams, kSceneParams;

// An object configured by a ParamStore; `apply` turns committed values into its description.
struct ConfigurableImpl : LTNObjectImpl {
  ConfigurableImpl(Kind k, DeviceImpl* d, const std::vector<PSpec>* specs) : LTNObjectImpl(k, d), params(specs, kind_name(k)) {}
  virtual void apply() = 0;
  ParamStore params;
  CommitState state;
};

// A material's texture slots: the string parameter naming the image, the
// int parameter naming its UV set, where the core description keeps it, and
// whether it is a colour (sRGB-decoded, magenta when missing) or data.
struct TextureSlot {
  const char* name;
  const char* uv_param;
  TextureRef MaterialDesc::*ref;
  bool color;
};
extern const TextureSlot kTextureSlots[5];
// What a slot's parameter reads once ltnSetMaterialImage gave it an image.
constexpr const char* kMemoryImage = "<memory>";

struct MaterialImpl : ConfigurableImpl {
  MaterialImpl(DeviceImpl* d, MaterialKind k) : ConfigurableImpl(Kind::Material, d, &kMaterialParams) {
    desc.kind = k;
    if (k == MaterialKind::Principled || k == MaterialKind::PrincipledV2)
      params.set("roughness", PValue{PType::Float, {0.5}, {}});  // Blender's default
  }
  void apply() override;
  MaterialDesc desc;
  std::map<std::string, std::shared_ptr<const TextureDesc>> textures;  // committed: slot name -> image
  std::map<std::string, std::shared_ptr<const TextureDesc>> images;    // ltnSetMaterialImage's, read at commit
};

struct MeshImpl : ConfigurableImpl {
  explicit MeshImpl(DeviceImpl* d) : ConfigurableImpl(Kind::Mesh, d, &kMeshParams) {}
  void apply() override;
  MeshDesc desc;
};

struct LightImpl : ConfigurableImpl {
  LightImpl(DeviceImpl* d, LightKind k) : ConfigurableImpl(Kind::Light, d, &kLightParams) { desc.kind = k; }
  void apply() override;
  LightDesc desc;
};

struct CameraImpl : ConfigurableImpl {
  CameraImpl(DeviceImpl* d, bool ortho) : ConfigurableImpl(Kind::Camera, d, &kCameraParams) { desc.orthographic = ortho; }
  void apply() override;
  CameraDesc desc;
};

// A reference a scene or renderer holds to a live object (lantern.h: objects
// are live), and the object's commit it last read.
struct PartRef {
  ConfigurableImpl* object = nullptr;
  size_t index = 0;      // in the scene's list of its kind
  uint64_t version = 0;  // object->state.version when the scene was committed
};

struct SceneImpl : ConfigurableImpl {
  explicit SceneImpl(DeviceImpl* d) : ConfigurableImpl(Kind::Scene, d, &kSceneParams) {}
  ~SceneImpl() override;
  void apply() override;
  // Holds `part` as the next object of its kind; its index.
  size_t attach(ConfigurableImpl* part);
  void set_camera(CameraImpl* camera);
  // Throws when the scene or an object it holds changed since the scene's commit.
  void require_current() const;
  // glTF content, in load order, and a placeholder at each attached object's index.
  SceneDesc desc;
  std::vector<PartRef> parts;  // attached materials, meshes and lights, retained
  std::unordered_map<const ConfigurableImpl*, size_t> attached;  // object -> its place in parts
  PartRef camera;              // object null: the loaded or default camera
  std::shared_ptr<const Scene> committed_scene;
};

struct RendererImpl : LTNObjectImpl {
  explicit RendererImpl(DeviceImpl* d) : LTNObjectImpl(Kind::Renderer, d), params(&renderer_param_specs()) {}
  ~RendererImpl() override;
  std::shared_ptr<RenderJob> job() const {
    std::lock_guard<std::mutex> lock(mutex);
    return current;
  }
  ParamSet params;
  CommitState state;
  RenderSettings settings;
  CameraImpl* camera = nullptr;  // ltnRendererSetCamera's, retained; null: the scene's
  std::map<std::string, PValue> read_back;  // ltnGet*'s copies of the ParamSet's values
  LTNProgressFunction progress_fn = nullptr;
  void* progress_user = nullptr;
  mutable std::mutex mutex;
  std::shared_ptr<RenderJob> current;
  std::mutex worker_mutex;  // guards worker and async_message: ltnWait may run on another thread
  std::thread worker;
  std::atomic<bool> busy{false};  // claimed by one compare-exchange in new_job, cleared when the render ends
  std::atomic<LTNError> async_result{LTN_ERROR_NONE};  // written by the worker, read by progress queries
  std::string async_message;
};

// The committed scene object of kind k behind a handle (throws when it was
// changed since its last commit, or never committed).
template <typename T>
T* committed_part(LTNObject o, Kind k) {
  T* p = check<T>(o, k);
  p->state.require(kind_name(k));
  return p;
}

// A live object as a scene object; null for devices and renderers.
ConfigurableImpl* configurable(LTNObjectImpl* o);

// Sets a parameter on any object: scene objects through their ParamStore,
// renderers through the core's ParamSet (validated at once).
void set_param(LTNObject o, const char* name, PValue v);

// Starts a job for `r` on `s` (both checked, committed, not running).
std::shared_ptr<RenderJob> new_job(RendererImpl* r, SceneImpl* s);
// The renderer's last job; throws when it has rendered nothing yet.
std::shared_ptr<RenderJob> rendered_job(RendererImpl* r);

}  // namespace lantern::capi
