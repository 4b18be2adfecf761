// Scene objects through the C API: their parameter tables, what commit
// makes of them, and the entry points that set, build and attach them.
#include "capi/src/objects.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "io/gltf_loader.h"
#include "io/image_io.h"
#include "scene/material_check.h"
#include "util/memory.h"

using namespace lantern;
using namespace lantern::capi;

namespace lantern::capi {

namespace {
constexpr double kMax = double(std::numeric_limits<float>::max());  // "any": the float range is checked for all
constexpr double kPiF = double(float(3.14159265358979323846));       // pi as the float a host passes
constexpr bool O = true, C = false;                                   // a bound open or closed
}  // namespace

// Each kind's parameters: name, type, default, range (each end closed C or
// open O), choices, meaning. Defaults follow Blender where it has the
// parameter, glTF otherwise.
const std::vector<PSpec> kMaterialParams = {
    {"base_color", PType::Float3, "0.8 0.8 0.8", 0, kMax, C, C, "", "diffuse colour, glossy reflectance or glass tint"},
    {"base_color_texture", PType::String, "", 0, 0, C, C, "", "image path: sRGB colour times base_color; its alpha times alpha"},
    {"roughness", PType::Float, "0", 0, 1, C, C, "", "microfacet alpha = roughness^2; principled materials start at 0.5, as in Blender"},
    {"metallic", PType::Float, "0", 0, 1, C, C, "", "principled: the metal's share"},
    {"specular", PType::Float, "0.5", 0, 1, C, C, "", "principled: dielectric F0 = 0.08 x specular"},
    {"transmission", PType::Float, "0", 0, 1, C, C, "", "principled: the glass's share (principled_v2: Transmission Weight)"},
    {"transmission_roughness", PType::Float, "0", 0, 1, C, C, "", "principled: roughness of the transmitted lobe"},
    {"ior", PType::Float, "1.5", 0, kMax, O, C, "", "index of refraction: glass, principled transmission, principled_v2 specular and transmission"},
    {"specular_ior_level", PType::Float, "0.5", 0, 1, C, C, "",
     "principled_v2: dielectric F0 = F0(ior) x 2 x this (0.5: the IOR's own, 0: no specular reflection, 1: twice at normal incidence)"},
    {"specular_tint", PType::Float3, "1 1 1", 0, kMax, C, C, "",
     "principled_v2: tints dielectric reflection at normal incidence, and metallic reflection near grazing (F82 tint)"},
    {"coat_weight", PType::Float, "0", 0, 1, C, C, "", "principled_v2: the coat layer's intensity, reflection and tint"},
    {"coat_roughness", PType::Float, "0.03", 0, 1, C, C, "", "principled_v2: roughness of the coat layer"},
    {"coat_ior", PType::Float, "1.5", 1, kMax, C, C, "", "principled_v2: the coat's index of refraction (its reflectivity and how its tint falls off)"},
    {"coat_tint", PType::Float3, "1 1 1", 0, kMax, C, C, "",
     "principled_v2: colour of the light through the coat at normal incidence (absorption, more saturated at grazing angles)"},
    {"sheen_weight", PType::Float, "0", 0, 1, C, C, "", "principled_v2: intensity of the sheen layer (microfibres on the surface)"},
    {"sheen_roughness", PType::Float, "0.5", 0, 1, C, C, "", "principled_v2: roughness of the sheen layer (low: fuzzy, high: dusty)"},
    {"sheen_tint", PType::Float3, "1 1 1", 0, kMax, C, C, "", "principled_v2: colour of the sheen reflection"},
    {"subsurface_weight", PType::Float, "0", 0, 1, C, C, "",
     "principled_v2: blend from diffuse to subsurface scattering; rendered as diffuse for now (a scene warns once)"},
    {"emission", PType::Float3, "0 0 0", 0, kMax, C, C, "", "emitted radiance (W/m^2/sr, both sides), times emission_strength"},
    {"emission_strength", PType::Float, "1", 0, kMax, C, C, "", "scales emission"},
    {"emission_texture", PType::String, "", 0, 0, C, C, "", "image path: sRGB colour multiplying the emission"},
    {"normal_texture", PType::String, "", 0, 0, C, C, "", "image path: tangent-space normal map, +Y up, read as data"},
    {"normal_strength", PType::Float, "1", -kMax, kMax, C, C, "", "scales the normal map's X and Y"},
    {"alpha", PType::Float, "1", 0, 1, C, C, "", "coverage, times the base colour texture's alpha"},
    {"alpha_mode", PType::String, "opaque", 0, 0, C, C, "opaque|mask|blend",
     "mask: covered where alpha >= alpha_cutoff; blend: a ray passes with probability 1 - alpha"},
    {"alpha_cutoff", PType::Float, "0.5", 0, 1, C, C, "", "alpha_mode mask: the coverage threshold"},
    {"metallic_roughness_texture", PType::String, "", 0, 0, C, C, "", "image path, data as glTF packs it: G multiplies roughness, B metallic"},
    {"transmission_texture", PType::String, "", 0, 0, C, C, "", "image path, data: R multiplies transmission"},
    {"base_color_texture_uv", PType::Int, "0", 0, 1, C, C, "", "the UV set base_color_texture reads (0: UV, 1: UV1)"},
    {"emission_texture_uv", PType::Int, "0", 0, 1, C, C, "", "the UV set emission_texture reads"},
    {"normal_texture_uv", PType::Int, "0", 0, 1, C, C, "", "the UV set normal_texture reads"},
    {"metallic_roughness_texture_uv", PType::Int, "0", 0, 1, C, C, "", "the UV set metallic_roughness_texture reads"},
    {"transmission_texture_uv", PType::Int, "0", 0, 1, C, C, "", "the UV set transmission_texture reads"}};
const std::vector<PSpec> kMeshParams = {
    {"transform", PType::Matrix, "identity", -kMax, kMax, C, C, "", "object to world, float[16] column-major"},
    {"material", PType::Int, "0", 0, double(UINT32_MAX), C, C, "", "the scene's material index for triangles without a MATERIAL buffer"}};
const std::vector<PSpec> kLightParams = {
    {"color", PType::Float3, "1 1 1", 0, kMax, C, C, "", "linear Rec.709 colour, times strength"},
    {"strength", PType::Float, "1", 0, kMax, C, C, "", "W/sr point and spot, W/m^2/sr rect and disk, W/m^2 sun"},
    {"position", PType::Float3, "0 0 0", -kMax, kMax, C, C, "", "point, spot, rect and disk: the centre"},
    {"direction", PType::Float3, "0 0 -1", -kMax, kMax, C, C, "", "spot axis, area normal (the emitting side), the sun's light's travel; not zero"},
    {"up", PType::Float3, "0 1 0", -kMax, kMax, C, C, "", "rect and disk: size_y runs along it"},
    {"radius", PType::Float, "0", 0, kMax, C, C, "", "point and spot: sphere radius (0: a true point)"},
    {"size_x", PType::Float, "1", 0, kMax, O, C, "", "rect: edge length; disk: diameter"},
    {"size_y", PType::Float, "1", 0, kMax, O, C, "", "rect: edge length; disk: diameter, along up"},
    {"spot_size", PType::Float, "0.785398", 0, kPiF, O, C, "", "spot: full cone angle (radians, Blender's spot_size)"},
    {"spot_blend", PType::Float, "0.15", 0, 1, C, C, "", "spot: Blender's spot_blend"},
    {"spot_axis_cosine", PType::Bool, "1", 0, 1, C, C, "", "spot: the cone's mask times the cosine to its axis, as Cycles 3.x; off: the mask alone, as Cycles 4.0 and later"},
    {"angle", PType::Float, "0", 0, kPiF, C, O, "", "sun: angular diameter (radians)"}};
const std::vector<PSpec> kCameraParams = {
    {"transform", PType::Matrix, "identity", -kMax, kMax, C, C, "", "camera to world, float[16] column-major; looks down -Z, +Y up"},
    {"fov", PType::Float, "0.6911", 0, kPiF, O, O, "", "perspective: angle across the fitted side (radians; Blender's 50 mm lens)"},
    {"sensor_fit", PType::String, "auto", 0, 0, C, C, "auto|horizontal|vertical", "which side fov and ortho_size span (auto: the longer)"},
    {"ortho_size", PType::Float, "2", 0, kMax, O, C, "", "orthographic: extent of the fitted side (Blender's ortho_scale)"},
    {"shift_x", PType::Float, "0", -kMax, kMax, C, C, "", "lens shift, in units of the fitted side"},
    {"shift_y", PType::Float, "0", -kMax, kMax, C, C, "", "lens shift, in units of the fitted side"},
    {"near_clip", PType::Float, "0", 0, kMax, C, C, "", "nothing nearer is seen"},
    {"aspect", PType::Float, "0", 0, kMax, C, C, "", "width / height the camera was made for (0: unknown)"}};
const std::vector<PSpec> kSceneParams = {
    {"world_color", PType::Float3, "0 0 0", 0, kMax, C, C, "", "the background's constant radiance"}};

namespace {

// A table default as a value ("identity", or numbers separated by spaces).
PValue default_of(const PSpec& p) {
  PValue v{p.type, {}, {}};
  if (p.type == PType::String) {
    v.s = p.default_value;
  } else if (p.type == PType::Matrix) {
    for (int i = 0; i < 16; ++i) v.v.push_back(i % 5 == 0 ? 1.0 : 0.0);
  } else {
    std::istringstream in(p.default_value);
    for (double x; in >> x;) v.v.push_back(x);
  }
  return v;
}

std::string range_text(const PSpec& p) {
  return std::string(p.open_min ? "(" : "[") + number_text(p.min) + ", " + number_text(p.max) + (p.open_max ? ")" : "]");
}

}  // namespace

ParamStore::ParamStore(const std::vector<PSpec>* table, const char* k) : specs(table), kind(k) {
  for (const PSpec& p : *specs)
    if (*p.default_value) values[p.name] = default_of(p);
}

void ParamStore::set(const std::string& name, PValue v) {
  const PSpec* p = nullptr;
  for (const PSpec& q : *specs)
    if (name == q.name) p = &q;
  const std::string what = std::string(kind) + " parameter '" + name + "'";
  if (!p) {  // the list of names is built only for the message
    std::string known;
    for (const PSpec& q : *specs) known += std::string(known.empty() ? "" : ", ") + q.name;
    throw Error(ErrorCode::UnknownParameter, "unknown " + what + " (known: " + known + ")");
  }
  bool ok = p->type == v.type || (p->type == PType::Float && v.type == PType::Int) ||
            (p->type == PType::Bool && v.type == PType::Int);
  if (!ok) throw Error(ErrorCode::InvalidArgument, what + " has another type");
  for (double x : v.v) {
    if (!std::isfinite(x)) throw Error(ErrorCode::InvalidArgument, what + " is NaN or infinite");
    if (std::abs(x) > kMax) throw Error(ErrorCode::InvalidArgument, what + " = " + number_text(x) + " is beyond the float range");
    if (x < p->min || x > p->max || (p->open_min && x == p->min) || (p->open_max && x == p->max))
      throw Error(ErrorCode::InvalidArgument, what + " = " + number_text(x) + " is outside " + range_text(*p));
    if (p->type == PType::Int && x != std::floor(x)) throw Error(ErrorCode::InvalidArgument, what + " must be a whole number");
  }
  if (*p->choices) {
    bool found = false;
    std::istringstream names(p->choices);
    for (std::string c; std::getline(names, c, '|');) found |= c == v.s;
    if (!found) throw Error(ErrorCode::InvalidArgument, what + " is '" + v.s + "', not one of " + p->choices);
  }
  v.type = p->type;
  values[name] = std::move(v);
}

namespace {

// The value a host's string names among `names`; throws naming `what` and
// listing them all.
template <class K>
K named(const char* value, const char* what, std::initializer_list<std::pair<const char*, K>> names) {
  const std::string v = str(value, what);
  std::string known;
  for (const auto& [name, k] : names) {
    if (v == name) return k;
    known += (known.empty() ? "" : ", ") + std::string(name);
  }
  throw Error(ErrorCode::InvalidArgument, "unknown " + std::string(what) + " '" + v + "' (" + known + ")");
}

Transform matrix_of(const PValue& v) {
  float m[16];
  for (int i = 0; i < 16; ++i) m[i] = float(v.v[i]);
  return Transform::from_column_major(m);
}
}  // namespace

const TextureSlot kTextureSlots[5] = {
    {"base_color_texture", "base_color_texture_uv", &MaterialDesc::base_color_texture, true},
    {"emission_texture", "emission_texture_uv", &MaterialDesc::emission_texture, true},
    {"normal_texture", "normal_texture_uv", &MaterialDesc::normal_texture, false},
    {"metallic_roughness_texture", "metallic_roughness_texture_uv", &MaterialDesc::metallic_roughness_texture, false},
    {"transmission_texture", "transmission_texture_uv", &MaterialDesc::transmission_texture, false}};

void MaterialImpl::apply() {
  MaterialDesc m = desc;
  m.base_color = params.f3("base_color", m.base_color);
  m.ior = params.f("ior", m.ior);
  m.emission = params.f3("emission", Vec3(0.0f)) * params.f("emission_strength", 1.0f);
  m.roughness = params.f("roughness", m.roughness);
  m.metallic = params.f("metallic", m.metallic);
  m.specular = params.f("specular", m.specular);
  m.transmission = params.f("transmission", m.transmission);
  m.transmission_roughness = params.f("transmission_roughness", m.transmission_roughness);
  PrincipledV2Inputs& v2 = m.v2;
  v2.specular_ior_level = params.f("specular_ior_level", v2.specular_ior_level);
  v2.specular_tint = params.f3("specular_tint", v2.specular_tint);
  v2.coat_weight = params.f("coat_weight", v2.coat_weight);
  v2.coat_roughness = params.f("coat_roughness", v2.coat_roughness);
  v2.coat_ior = params.f("coat_ior", v2.coat_ior);
  v2.coat_tint = params.f3("coat_tint", v2.coat_tint);
  v2.sheen_weight = params.f("sheen_weight", v2.sheen_weight);
  v2.sheen_roughness = params.f("sheen_roughness", v2.sheen_roughness);
  v2.sheen_tint = params.f3("sheen_tint", v2.sheen_tint);
  v2.subsurface_weight = params.f("subsurface_weight", v2.subsurface_weight);
  m.normal_scale = params.f("normal_strength", m.normal_scale);
  m.alpha = params.f("alpha", m.alpha);
  m.alpha_cutoff = params.f("alpha_cutoff", m.alpha_cutoff);
  if (const PValue* a = params.get("alpha_mode"))
    m.alpha_mode = named<AlphaMode>(a->s.c_str(), "material alpha_mode",
                                    {{"opaque", AlphaMode::Opaque}, {"mask", AlphaMode::Mask}, {"blend", AlphaMode::Blend}});
  // The core's own check, shared with the glTF loader (each value here was
  // already checked at its set, against kMaterialParams).
  check_material_values(m, "material", ErrorCode::InvalidArgument);
  // Image textures: from memory (ltnSetMaterialImage) or by path, each read
  // once here. Colour images are sRGB-decoded, the others are data.
  std::map<std::string, std::shared_ptr<const TextureDesc>> read;
  for (const TextureSlot& slot : kTextureSlots) {
    (m.*slot.ref).uv_set = uint8_t(params.f(slot.uv_param, 0));
    const PValue* t = params.get(slot.name);
    if (!t || t->s.empty()) continue;
    auto image = images.find(slot.name);
    if (t->s == kMemoryImage && image != images.end()) {
      read[slot.name] = image->second;
      continue;
    }
    try {
      if (t->s == kMemoryImage) throw Error(ErrorCode::InvalidArgument, std::string(slot.name) + " names no image given by ltnSetMaterialImage");
      read[slot.name] = std::make_shared<TextureDesc>(texture_from_file(t->s, slot.color));
    } catch (const Error& e) {
      if (e.code() == ErrorCode::OutOfMemory) throw;
      // A missing or broken image must not stop the render: magenta shows
      // where a colour is missing; a missing data image leaves the value untextured.
      device->warnings.warn(std::string(e.what()) + (slot.color ? ": using magenta instead" : ": ignoring the " + std::string(slot.name)));
      if (!slot.color) continue;
      TextureDesc magenta;
      magenta.name = t->s + " (missing)";
      magenta.width = magenta.height = 1;
      magenta.rgb = {1.0f, 0.0f, 1.0f};
      read[slot.name] = std::make_shared<TextureDesc>(std::move(magenta));
    }
  }
  textures = std::move(read);
  desc = m;
}

void MeshImpl::apply() {
  if (const PValue* t = params.get("transform")) desc.transform = matrix_of(*t);
  if (const PValue* m = params.get("material")) desc.material = uint32_t(m->v[0]);
  if (desc.positions.empty()) throw Error(ErrorCode::InvalidArgument, "the mesh has no POSITION buffer");
  if (desc.indices.empty()) throw Error(ErrorCode::InvalidArgument, "the mesh has no INDEX buffer");
}

void LightImpl::apply() {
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
  l.spot_axis_cosine = params.b("spot_axis_cosine", l.spot_axis_cosine);
  l.angle = params.f("angle", l.angle);
  // Each value's range was checked when it was set (kLightParams).
  if (l.kind != LightKind::Point && !(length(l.direction) > 0)) throw Error(ErrorCode::InvalidArgument, "light direction must not be zero");
  desc = l;
}

void CameraImpl::apply() {
  CameraDesc c = desc;
  if (const PValue* t = params.get("transform")) c.to_world = matrix_of(*t);
  c.fov = params.f("fov", c.fov);
  c.ortho_size = params.f("ortho_size", c.ortho_size);
  c.shift_x = params.f("shift_x", c.shift_x);
  c.shift_y = params.f("shift_y", c.shift_y);
  c.near_clip = params.f("near_clip", c.near_clip);
  c.aspect = params.f("aspect", c.aspect);
  if (const PValue* f = params.get("sensor_fit"))
    c.fit = named<SensorFit>(f->s.c_str(), "camera sensor_fit",
                             {{"auto", SensorFit::Auto}, {"horizontal", SensorFit::Horizontal}, {"vertical", SensorFit::Vertical}});
  // Each value's range was checked when it was set (kCameraParams).
  if (std::abs(c.to_world.determinant()) < 1e-12f) throw Error(ErrorCode::InvalidArgument, "camera transform is singular");
  desc = c;
}

void CommitState::require(const std::string& noun) const {
  if (committed) return;
  throw Error(ErrorCode::InvalidOperation, "the " + noun + (pending.empty() ? " was never committed" : " has changes not committed (" + pending + ")") +
                                               ": call ltnCommit on it first");
}

namespace {
std::string part_name(const PartRef& p) { return std::string(kind_name(p.object->kind)) + " " + std::to_string(p.index); }
}  // namespace

SceneImpl::~SceneImpl() {
  for (const PartRef& p : parts) release_object(p.object);
  if (camera.object) release_object(camera.object);
}

size_t SceneImpl::attach(ConfigurableImpl* part) {
  size_t index = 0;
  if (auto seen = attached.find(part); seen != attached.end())
    throw Error(ErrorCode::InvalidOperation, "the " + part_name(parts[seen->second]) +
                                                 " is already attached to this scene (objects are live: make another object for a second one)");
  switch (part->kind) {
    case Kind::Material: index = desc.materials.size(), desc.materials.emplace_back(); break;
    case Kind::Mesh: index = desc.meshes.size(), desc.meshes.emplace_back(); break;
    case Kind::Light: index = desc.lights.size(), desc.lights.emplace_back(); break;
    default: throw Error(ErrorCode::InvalidArgument, std::string("a ") + kind_name(part->kind) + " cannot be attached");
  }
  part->refs.fetch_add(1);
  attached.emplace(part, parts.size());
  parts.push_back(PartRef{part, index, 0});
  state.changed(std::string("a ") + kind_name(part->kind) + " was attached");
  return index;
}

void SceneImpl::set_camera(CameraImpl* c) {
  c->refs.fetch_add(1);
  if (camera.object) release_object(camera.object);
  camera = PartRef{c, 0, 0};
  desc.has_camera = true;  // a later glTF load keeps it unless it names a camera
  state.changed("the camera was set");
}

void SceneImpl::require_current() const {
  state.require("scene");
  for (const PartRef& p : parts) {
    p.object->state.require("scene's " + part_name(p));
    if (p.object->state.version != p.version)
      throw Error(ErrorCode::InvalidOperation, "the scene's " + part_name(p) + " was committed after the scene: commit the scene again");
  }
  if (camera.object) {
    camera.object->state.require("scene's camera");
    if (camera.object->state.version != camera.version)
      throw Error(ErrorCode::InvalidOperation, "the scene's camera was committed after the scene: commit the scene again");
  }
}

void SceneImpl::apply() {
  // The attached objects' committed state, at their indices among the
  // loaded content (lantern.h: objects are live).
  for (const PartRef& p : parts) p.object->state.require("scene's " + part_name(p));
  if (camera.object) camera.object->state.require("scene's camera");
  desc.world_color = params.f3("world_color", desc.world_color);
  SceneDesc d = desc;
  for (PartRef& p : parts) {
    if (p.object->kind == Kind::Material) {
      auto* m = static_cast<MaterialImpl*>(p.object);
      MaterialDesc md = m->desc;
      for (const TextureSlot& slot : kTextureSlots) {
        auto it = m->textures.find(slot.name);
        if (it == m->textures.end()) continue;
        (md.*slot.ref).texture = int32_t(d.textures.size());
        d.textures.push_back(*it->second);
      }
      d.materials[p.index] = md;
    } else if (p.object->kind == Kind::Mesh) {
      d.meshes[p.index] = static_cast<MeshImpl*>(p.object)->desc;
    } else {
      d.lights[p.index] = static_cast<LightImpl*>(p.object)->desc;
    }
  }
  if (camera.object) d.camera = static_cast<CameraImpl*>(camera.object)->desc;
  if (!d.has_camera) {
    d.camera = default_camera(d);
    device->warnings.warn("the scene has no camera: using a default camera that frames the scene");
  }
  committed_scene = std::make_shared<const Scene>(device->rtc, d, device->warnings);
  for (PartRef& p : parts) p.version = p.object->state.version;
  if (camera.object) camera.version = camera.object->state.version;
}

ConfigurableImpl* configurable(LTNObjectImpl* o) {
  if (o->kind == Kind::Device || o->kind == Kind::Renderer) return nullptr;
  return static_cast<ConfigurableImpl*>(o);
}

void set_param(LTNObject handle, const char* cname, PValue v) {
  std::string name = str(cname, "parameter name");
  LTNObjectImpl* o = live(handle, "handle");
  if (ConfigurableImpl* c = configurable(o)) {
    c->params.set(name, std::move(v));
    c->state.changed("'" + name + "' was set");
    return;
  }
  if (o->kind == Kind::Device) throw Error(ErrorCode::UnknownParameter, "devices have no parameter '" + name + "'");
  auto* r = static_cast<RendererImpl*>(o);
  if (v.type == PType::String) r->params.set_string(name, v.s);
  else if (v.type == PType::Bool) r->params.set_number(name, ParamType::Bool, v.v[0]);
  else if (v.type == PType::Int) r->params.set_number(name, ParamType::Int, v.v[0]);
  else if (v.type == PType::Float) r->params.set_number(name, ParamType::Float, v.v[0]);
  else throw Error(ErrorCode::InvalidArgument, "renderer parameter '" + name + "' is not an array");
  r->state.changed("'" + name + "' was set");
}

const PValue& get_param(LTNObject handle, const char* cname) {
  std::string name = str(cname, "parameter name");
  LTNObjectImpl* o = live(handle, "handle");
  if (ConfigurableImpl* c = configurable(o)) {
    ParamStore& ps = c->params;
    for (const PSpec& p : *ps.specs) {
      if (name != p.name) continue;
      auto it = ps.values.find(name);
      if (it == ps.values.end()) it = ps.values.emplace(name, default_of(p)).first;  // "": no texture
      return it->second;
    }
    throw Error(ErrorCode::UnknownParameter, "unknown " + std::string(ps.kind) + " parameter '" + name + "'");
  }
  if (o->kind == Kind::Device) throw Error(ErrorCode::UnknownParameter, "devices have no parameter '" + name + "'");
  auto* r = static_cast<RendererImpl*>(o);
  const ParamSpec& spec = r->params.spec(name);
  static constexpr PType kTypes[] = {PType::Int, PType::Float, PType::String, PType::Bool};
  // The renderer's table stores numbers and text, not PValues: a copy, kept
  // per name so a string read stays valid until the next set (lantern.h).
  PValue& out = r->read_back[name];
  out = PValue{kTypes[int(spec.type)], {}, {}};
  if (spec.type == ParamType::String) out.s = r->params.text(name);
  else out.v = {r->params.number(name)};
  return out;
}

namespace {

// The value of a parameter of one of `types`; throws naming the getter.
const PValue& typed(LTNObject o, const char* name, std::initializer_list<PType> types, const char* getter) {
  const PValue& v = get_param(o, name);
  for (PType t : types)
    if (v.type == t) return v;
  throw Error(ErrorCode::InvalidArgument, std::string("parameter '") + name + "' has another type than " + getter + " reads");
}

template <class T>
T* out_arg(T* p, const char* what) {
  if (!p) throw Error(ErrorCode::InvalidArgument, std::string(what) + " is NULL");
  return p;
}

// Attaches a committed part to the scene; its index there, or -1 (and the error recorded).
template <class Part>
int attach(LTNScene scene, LTNObject part, Kind kind) {
  int index = -1;
  guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    index = int(s->attach(committed_part<Part>(part, kind)));
  });
  return index;
}

}  // namespace

}  // namespace lantern::capi

extern "C" {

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

LTN_API LTNError ltnGetInt(LTNObject o, const char* name, int64_t* value) {
  return guard(o, [&] { *out_arg(value, "value") = int64_t(typed(o, name, {PType::Int, PType::Bool}, "ltnGetInt").v[0]); });
}
LTN_API LTNError ltnGetFloat(LTNObject o, const char* name, double* value) {
  return guard(o, [&] { *out_arg(value, "value") = typed(o, name, {PType::Float, PType::Int}, "ltnGetFloat").v[0]; });
}
LTN_API LTNError ltnGetBool(LTNObject o, const char* name, int* value) {
  return guard(o, [&] { *out_arg(value, "value") = typed(o, name, {PType::Bool}, "ltnGetBool").v[0] != 0; });
}
LTN_API LTNError ltnGetFloatArray(LTNObject o, const char* name, float* values, size_t capacity, size_t* count) {
  return guard(o, [&] {
    if (!values && capacity) throw Error(ErrorCode::InvalidArgument, "values is NULL");
    const PValue& v = typed(o, name, {PType::Float, PType::Float3, PType::Matrix}, "ltnGetFloatArray");
    for (size_t i = 0; i < std::min(capacity, v.v.size()); ++i) values[i] = float(v.v[i]);
    if (count) *count = v.v.size();
  });
}
LTN_API LTNError ltnGetString(LTNObject o, const char* name, const char** value) {
  return guard(o, [&] { *out_arg(value, "value") = typed(o, name, {PType::String}, "ltnGetString").s.c_str(); });
}

LTN_API LTNError ltnSetMaterialImage(LTNMaterial material, const char* cslot, const float* pixels, int width, int height, int channels,
                                     LTNRowOrder order, LTNColorSpace space) {
  return guard(material, [&] {
    auto* m = check<MaterialImpl>(material, Kind::Material);
    const std::string slot = str(cslot, "slot");
    const TextureSlot* found = nullptr;
    for (const TextureSlot& t : kTextureSlots)
      if (slot == t.name) found = &t;
    if (!found) {
      std::string known;
      for (const TextureSlot& t : kTextureSlots) known += std::string(known.empty() ? "" : ", ") + t.name;
      throw Error(ErrorCode::UnknownParameter, "unknown texture slot '" + slot + "' (known: " + known + ")");
    }
    if (!pixels) throw Error(ErrorCode::InvalidArgument, "pixels is NULL");
    if (width < 1 || height < 1 || width > 65536 || height > 65536)
      throw Error(ErrorCode::InvalidArgument, "image size " + std::to_string(width) + " x " + std::to_string(height) + " is outside [1, 65536]");
    if (channels < 1 || channels > 4) throw Error(ErrorCode::InvalidArgument, "channels = " + std::to_string(channels) + " is not 1, 2, 3 or 4");
    const int o = enum_value(order), cs = enum_value(space);
    if (o != LTN_ROWS_TOP_DOWN && o != LTN_ROWS_BOTTOM_UP) throw Error(ErrorCode::InvalidArgument, "unknown row order " + std::to_string(o));
    if (cs != LTN_COLORSPACE_SRGB && cs != LTN_COLORSPACE_LINEAR) throw Error(ErrorCode::InvalidArgument, "unknown colour space " + std::to_string(cs));
    const size_t n = size_t(width) * size_t(height);
    check_scene_allocation(double(n) * 16.0, "an image of " + std::to_string(width) + " x " + std::to_string(height), "its size");
    TextureDesc t;
    t.name = slot + " (memory)";
    t.width = width;
    t.height = height;
    t.srgb = cs == LTN_COLORSPACE_SRGB;
    t.rgb.resize(3 * n);
    if (channels == 2 || channels == 4) t.alpha.resize(n);
    for (int y = 0; y < height; ++y) {
      const float* row = pixels + size_t(o == LTN_ROWS_TOP_DOWN ? y : height - 1 - y) * size_t(width) * size_t(channels);
      for (int x = 0; x < width; ++x) {
        const float* px = row + size_t(x) * size_t(channels);
        const size_t i = size_t(y) * size_t(width) + size_t(x);
        for (int c = 0; c < channels; ++c)
          if (!std::isfinite(px[c])) throw Error(ErrorCode::InvalidArgument, "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is NaN or infinite");
        const bool grey = channels < 3;
        for (int c = 0; c < 3; ++c) t.rgb[3 * i + size_t(c)] = std::max(0.0f, grey ? px[0] : px[c]);
        if (!t.alpha.empty()) t.alpha[i] = std::min(1.0f, std::max(0.0f, px[channels - 1]));
      }
    }
    m->images[slot] = std::make_shared<const TextureDesc>(std::move(t));
    set_param(material, cslot, PValue{PType::String, {}, kMemoryImage});
  });
}

LTN_API int ltnGetObjectParameterInfo(const char* kind, int index, LTNParameterInfo* info) {
  int found = 0;
  guard(nullptr, [&] {
    const std::string k = str(kind, "kind");
    if (!info) throw Error(ErrorCode::InvalidArgument, "info is NULL");
    if (k == "renderer") {
      found = ltnGetParameterInfo(index, info);
      return;
    }
    const std::vector<PSpec>* table = named<const std::vector<PSpec>*>(kind, "object kind",
        {{"material", &kMaterialParams}, {"mesh", &kMeshParams}, {"light", &kLightParams}, {"camera", &kCameraParams},
         {"scene", &kSceneParams}, {"renderer", nullptr}});
    if (index < 0 || size_t(index) >= table->size()) return;
    const PSpec& p = (*table)[size_t(index)];
    static constexpr LTNParameterType kTypes[] = {LTN_TYPE_INT, LTN_TYPE_FLOAT, LTN_TYPE_FLOAT3, LTN_TYPE_MATRIX, LTN_TYPE_STRING, LTN_TYPE_BOOL};
    *info = LTNParameterInfo{p.name, kTypes[int(p.type)], p.default_value, p.min, p.max, p.choices, p.description};
    found = 1;
  });
  return found;
}

LTN_API LTNError ltnCommit(LTNObject handle) {
  return guard(handle, [&] {
    LTNObjectImpl* o = live(handle, "handle");
    if (ConfigurableImpl* c = configurable(o)) {
      c->apply();
      c->state.commit();
      return;
    }
    if (o->kind == Kind::Renderer) {
      auto* r = static_cast<RendererImpl*>(o);
      r->settings = render_settings(r->params);
      r->state.commit();
    }
  });
}

LTN_API LTNMaterial ltnNewMaterial(LTNDevice device, const char* kind) {
  LTNObject out = nullptr;
  guard(device, [&] {
    auto* d = check<DeviceImpl>(device, Kind::Device);
    const MaterialKind mk = named<MaterialKind>(kind, "material kind", {{"diffuse", MaterialKind::Diffuse},
        {"mirror", MaterialKind::Glossy}, {"glossy", MaterialKind::Glossy}, {"glass", MaterialKind::Glass},
        {"principled", MaterialKind::Principled}, {"principled_v2", MaterialKind::PrincipledV2}});
    out = make_object<MaterialImpl>(d, mk);
  });
  return static_cast<LTNMaterial>(out);
}

LTN_API LTNMesh ltnNewMesh(LTNDevice device) {
  LTNObject out = nullptr;
  guard(device, [&] { out = make_object<MeshImpl>(check<DeviceImpl>(device, Kind::Device)); });
  return static_cast<LTNMesh>(out);
}

LTN_API LTNError ltnSetMeshBuffer(LTNMesh mesh, LTNBufferType type, const void* data, size_t count) {
  return guard(mesh, [&] {
    auto* m = check<MeshImpl>(mesh, Kind::Mesh);
    if (!data && count) throw Error(ErrorCode::InvalidArgument, "buffer data is NULL");
    if (count > (size_t(1) << 32)) throw Error(ErrorCode::InvalidArgument, "buffer has more than 2^32 elements");
    static const size_t kElementBytes[] = {12, 12, 8, 12, 4, 8};
    int t = enum_value(type);
    if (t >= 0 && t < 6) check_scene_allocation(double(count) * double(kElementBytes[t]), "a mesh buffer of " + std::to_string(count) + " elements", "the buffer's size");
    const float* f = static_cast<const float*>(data);
    const uint32_t* u = static_cast<const uint32_t*>(data);
    switch (enum_value(type)) {
      case LTN_BUFFER_POSITION: m->desc.positions.assign(reinterpret_cast<const Vec3*>(f), reinterpret_cast<const Vec3*>(f) + count); break;
      case LTN_BUFFER_NORMAL: m->desc.normals.assign(reinterpret_cast<const Vec3*>(f), reinterpret_cast<const Vec3*>(f) + count); break;
      case LTN_BUFFER_UV: m->desc.uvs.assign(reinterpret_cast<const Vec2*>(f), reinterpret_cast<const Vec2*>(f) + count); break;
      case LTN_BUFFER_INDEX: m->desc.indices.assign(u, u + 3 * count); break;
      case LTN_BUFFER_MATERIAL: m->desc.materials.assign(u, u + count); break;
      case LTN_BUFFER_UV1: m->desc.uvs1.assign(reinterpret_cast<const Vec2*>(f), reinterpret_cast<const Vec2*>(f) + count); break;
      default: throw Error(ErrorCode::InvalidArgument, "unknown buffer type " + std::to_string(enum_value(type)));
    }
    m->state.changed("a buffer was set");
  });
}

LTN_API LTNLight ltnNewLight(LTNDevice device, const char* kind) {
  LTNObject out = nullptr;
  guard(device, [&] {
    auto* d = check<DeviceImpl>(device, Kind::Device);
    const LightKind lk = named<LightKind>(kind, "light kind", {{"point", LightKind::Point}, {"spot", LightKind::Spot},
        {"rect", LightKind::Rect}, {"disk", LightKind::Disk}, {"sun", LightKind::Sun}});
    out = make_object<LightImpl>(d, lk);
  });
  return static_cast<LTNLight>(out);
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
  return static_cast<LTNCamera>(out);
}

LTN_API LTNScene ltnNewScene(LTNDevice device) {
  LTNObject out = nullptr;
  guard(device, [&] { out = make_object<SceneImpl>(check<DeviceImpl>(device, Kind::Device)); });
  return static_cast<LTNScene>(out);
}

LTN_API int ltnSceneAttachMaterial(LTNScene scene, LTNMaterial material) {
  return attach<MaterialImpl>(scene, material, Kind::Material);
}

LTN_API int ltnSceneAttachMesh(LTNScene scene, LTNMesh mesh) { return attach<MeshImpl>(scene, mesh, Kind::Mesh); }

LTN_API int ltnSceneAttachLight(LTNScene scene, LTNLight light) { return attach<LightImpl>(scene, light, Kind::Light); }

LTN_API LTNError ltnSceneSetCamera(LTNScene scene, LTNCamera camera) {
  return guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    s->set_camera(committed_part<CameraImpl>(camera, Kind::Camera));
  });
}

LTN_API LTNError ltnSceneLoadGLTFTransformed(LTNScene scene, const char* path, const char* camera, const float transform[16]) {
  return guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    GltfLoadOptions options;
    if (camera) options.camera = camera;
    if (transform) {
      for (int i = 0; i < 16; ++i)
        if (!std::isfinite(transform[i])) throw Error(ErrorCode::InvalidArgument, "the transform has a NaN or infinite element");
      options.transform = Transform::from_column_major(transform);
      if (std::abs(options.transform.determinant()) < 1e-12f) throw Error(ErrorCode::InvalidArgument, "the transform is singular");
    }
    SceneDesc loaded = s->desc;  // all or nothing: a failing file leaves the scene as it was
    load_gltf(str(path, "path"), options, s->device->warnings, loaded);
    s->desc = std::move(loaded);
    // A camera the call named replaces the scene's live camera.
    if (!options.camera.empty() && s->camera.object) {
      release_object(s->camera.object);
      s->camera = PartRef{};
    }
    s->state.changed("a glTF file was loaded");
  });
}

LTN_API LTNError ltnSceneLoadGLTF(LTNScene scene, const char* path, const char* camera) {
  return ltnSceneLoadGLTFTransformed(scene, path, camera, nullptr);
}

LTN_API LTNError ltnGetLightInfo(LTNScene scene, uint32_t light_id, LTNLightInfo* info) {
  return guard(scene, [&] {
    auto* s = check<SceneImpl>(scene, Kind::Scene);
    if (!info) throw Error(ErrorCode::InvalidArgument, "info is NULL");
    if (!s->committed_scene) throw Error(ErrorCode::InvalidOperation, "the scene was not committed (call ltnCommit first)");
    const std::vector<Light>& lights = s->committed_scene->lights();
    if (light_id >= lights.size())
      throw Error(ErrorCode::InvalidArgument, "light id " + std::to_string(light_id) + " is out of range: " +
                                                  (lights.empty() ? std::string("the scene has no lights")
                                                                  : "the scene has " + std::to_string(lights.size()) + " lights, ids 0 to " +
                                                                        std::to_string(lights.size() - 1)));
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

}  // extern "C"
