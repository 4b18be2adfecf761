#include "render/params.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "integrator/settings.h"
#include "util/number_text.h"

namespace lantern {

namespace {

// Defaults as the table writes them: numbers as a person would ("0.01", "500000").
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
std::string flag(bool v) { return v ? "1" : "0"; }

}  // namespace

// Each parameter's default is the one its settings struct declares
// (integrator/settings.h, light/light_params.h): written once, there.
const std::vector<ParamSpec>& renderer_param_specs() {
  static const RenderSettings d;
  static const PhotonParams& ph = d.photon;
  static const LightParams& l = d.light;
  static const std::vector<ParamSpec> specs = {
      {"integrator", ParamType::String, d.integrator, 0, 0, "path|photon",
       "light transport algorithm: photon (importance-driven photon maps, the default) or path (unbiased path tracing, the reference)"},
      {"width", ParamType::Int, num(d.width), 1, 1 << 20, "", "image width in pixels"},
      {"height", ParamType::Int, num(d.height), 1, 1 << 20, "", "image height in pixels"},
      {"spp", ParamType::Int, num(d.spp), 0, 1 << 24, "", "samples per pixel; 0 = no limit (needs time_limit)"},
      {"time_limit", ParamType::Float, num(d.time_limit), 0, 1e7, "", "stop after this many seconds of rendering; 0 = no limit"},
      {"seed", ParamType::Int, num(d.seed), 0, 4294967295.0, "", "random seed; the same seed gives the same image at any thread count"},
      {"threads", ParamType::Int, num(d.threads), 0, 4096, "", "worker threads for the whole render, preprocess included; 0 = all cores"},
      {"memory_limit", ParamType::Float, num(d.memory_limit), 0, 1e15, "",
       "bytes a render may allocate (image, photon maps); renders that would need more are refused; 0 = 3/4 of this machine's memory"},
      {"texture.filter", ParamType::Bool, flag(d.texture_filter), 0, 1, "",
       "filter textures over a pixel's footprint from their MIP pyramids (max(1/8, 1/sqrt(spp)) pixels wide, as pbrt-v4); "
       "off: read full resolution bilinearly, as Cycles"},
      {"filter_type", ParamType::String, pixel_filter_name(d.filter_type), 0, 0, pixel_filter_choices(),
       "pixel filter, importance sampled as Cycles does (each sample's offset from the pixel centre is drawn from "
       "the filter; every sample weighs 1): box, gaussian or blackman_harris, Blender's pixel_filter_type BOX, "
       "GAUSSIAN, BLACKMAN_HARRIS in lower case (Blender's default is blackman_harris)"},
      {"filter_width", ParamType::Float, num(d.filter_width), 0.01, 10, "",
       "pixel filter width in pixels, as Cycles' filter_width: a box covers this width, a gaussian has sigma = "
       "width / 4 and reaches 1.5 widths either side, blackman_harris reaches one width either side (Blender's default 1.5)"},
      {"use_border", ParamType::Bool, flag(d.use_border), 0, 1, "",
       "render only the region border_min_x..border_max_x by border_min_y..border_max_y, as Blender's render "
       "border (render.use_border); the pixels outside are 0, alpha 0"},
      {"use_crop_to_border", ParamType::Bool, flag(d.use_crop_to_border), 0, 1, "",
       "with use_border: the image is the border's size (Blender's render.use_crop_to_border); off: the frame's size"},
      {"border_min_x", ParamType::Float, num(d.border_min_x), 0, 1, "", "render border's left edge, a fraction of the width"},
      {"border_max_x", ParamType::Float, num(d.border_max_x), 0, 1, "", "render border's right edge, a fraction of the width"},
      {"border_min_y", ParamType::Float, num(d.border_min_y), 0, 1, "",
       "render border's lower edge, a fraction of the height measured from the image's bottom, as Blender"},
      {"border_max_y", ParamType::Float, num(d.border_max_y), 0, 1, "",
       "render border's upper edge, a fraction of the height measured from the image's bottom, as Blender"},
      {"film_exposure", ParamType::Float, num(d.film_exposure), 0, 10, "",
       "image brightness scale, as Cycles' film_exposure: the framebuffer's and written images' colours are "
       "multiplied by it (alpha is not)"},
      {"use_pass_z", ParamType::Bool, flag(d.use_pass_z), 0, 1, "",
       "keep the z pass: each pixel's depth along the camera's view axis at the first hit (1e10 where nothing is), "
       "as Blender's use_pass_z; read with ltnReadPass (one more ray per sample for all first-hit passes)"},
      {"use_pass_normal", ParamType::Bool, flag(d.use_pass_normal), 0, 1, "",
       "keep the normal pass: the world shading normal at the first hit, facing the camera, as Blender's use_pass_normal"},
      {"use_pass_albedo", ParamType::Bool, flag(d.use_pass_albedo), 0, 1, "",
       "keep the albedo pass: the base colour at the first hit, textures included (0 on lamps and the background): "
       "what Open Image Denoise takes beside the normal"},
      {"camera.edge_paths", ParamType::Int, num(d.edge_paths), 1, 4096, "",
       "paths per sample in the pixels where the emission seen directly varies (a lamp's edge, a roof against the "
       "sky), found by 4 rays per pixel before rendering; fewer (at least 2) where such pixels are so many that "
       "their extra paths would exceed 35% of the image's; 1 = every pixel alike"},
      {"path.max_depth", ParamType::Int, num(d.max_depth), 0, 100000, "", "maximum number of bounces of a camera path"},
      {"path.rr_depth", ParamType::Int, num(d.rr_depth), 1, 100000, "", "bounces before Russian roulette may end a path"},
      {"photon.count", ParamType::Int, num(ph.count), 0, 1e10, "", "photon trajectories traced from the lights (N)"},
      {"photon.q", ParamType::Float, num(ph.q), 1e-6, 1, "", "share of trajectories that also fill the global map; the caustic map gets 1/q times its resolution"},
      {"photon.importance", ParamType::Bool, flag(ph.importance), 0, 1, "", "store photons where the camera will see them (off: the standard photon map)"},
      {"photon.guide_emission", ParamType::Bool, flag(ph.guide_emission), 0, 1, "",
       "with importance on: emit from each light in proportion to the importance a pilot of its photons found, not by power alone (unbiased)"},
      {"photon.importons", ParamType::Int, num(ph.importons), 0, 1e9, "", "importon paths traced from the camera; 0 = one per pixel"},
      {"photon.importon_neighbours", ParamType::Int, num(ph.importon_neighbours), 1, 256, "", "importons in each importance density estimate"},
      {"photon.eps", ParamType::Float, num(ph.eps), 1e-9, 1, "", "smallest deposition probability (clamp: photons below it are kept with p = eps, so none carries more than 1/eps times its power)"},
      {"photon.eps_mode", ParamType::String, ph.eps_discard ? "discard" : "clamp", 0, 0, "clamp|discard", "below eps: clamp p to eps (unbiased) or discard the photon (biased, fewer strong photons)"},
      {"photon.gather_rays", ParamType::Int, num(ph.gather_rays), 0, 4096, "", "final gathering rays per camera sample at the first diffuse hit (1 is best at equal time: more camera samples); 0 = read indirect light from the global map there (faster, biased)"},
      {"photon.global_neighbours", ParamType::Int, num(ph.global_neighbours), 1, 512, "", "photons in each global map radiance estimate"},
      {"photon.caustic_neighbours", ParamType::Int, num(ph.caustic_neighbours), 1, 512, "", "photons in each caustic map radiance estimate"},
      {"photon.max_radius", ParamType::Float, num(ph.max_radius), 0, 1e9, "", "largest radiance estimate radius; 0 = 5% of the scene's bounding radius"},
      {"photon.precompute", ParamType::Bool, flag(ph.precompute), 0, 1, "", "gather rays read precomputed radiance at photon sites (Christensen 1999) instead of two k-nearest queries"},
      {"light.sampler", ParamType::String, strategy_name(l.sampler), 0, 0, strategy_choices(),
       "how each shading point picks lights for shadow rays: uniform; power (as Cycles 3.4); bvh (a light tree, as "
       "Cycles 3.5 and pbrt-v4); photon (Keller & Wald: only lights whose photons reach the point, plus one ray for "
       "the rest); photon-guided (as photon, weighted by the light each lamp's photons bring)"},
      {"light.shadow_rays", ParamType::Int, num(l.shadow_rays), 1, 4096, "", "shadow rays per shading point (S), whatever the number of lights"},
      {"light.offset_rays", ParamType::Float, num(l.offset_rays), 0.001, 4096, "",
       "of those, rays for the lights no photon found near the point (keeps photon samplers unbiased); "
       "a fraction such as 0.25 traces that ray at a quarter of the points, with 4x the weight"},
      {"light.biased", ParamType::Bool, flag(l.biased), 0, 1, "",
       "photon samplers: skip the lights no photon found (faster, slightly darker where photons were too sparse)"},
      {"light.query_radius", ParamType::Float, num(l.query_radius), 0, 1e9, "",
       "radius around a shading point in which photons tell which lights reach it; 0 = automatic from the photon density"},
      {"light.photons", ParamType::Int, num(l.photons), 0, 1e10, "",
       "photon trajectories traced to find which lights reach where (photon samplers only)"},
      {"photon.glossy_threshold", ParamType::Float, num(ph.glossy_threshold), 0, 1, "",
       "photons are stored on surfaces at least this rough (and on every diffuse one); smoother glossy surfaces pass them on as specular ones do, so caustics through them stay"},
      {"photon.retrace_spp", ParamType::Int, num(ph.retrace_spp), 0, 1e6, "",
       "samples per pixel rendered with one set of photon maps before photon.retrace_maps traces a new, independent "
       "one; the image averages the sets, so the maps' noise keeps falling with samples; 0 = automatic (a new set "
       "once rendering has traced 6 times the first set's rays)"},
      {"photon.retrace_maps", ParamType::String, retrace_maps_name(ph.retrace_maps), 0, 0, retrace_maps_choices(),
       "which maps are retraced during the render: none (one set for the whole render), the caustic map alone "
       "(nothing to do in a scene without caustics), or both maps and the radiance cache"},
      {"photon.visualize", ParamType::Bool, flag(ph.visualize), 0, 1, "", "show the photon maps' radiance estimate at the first diffuse hit (no gathering)"},
  };
  return specs;
}

const ParamSpec& ParamSet::spec(const std::string& name) const {
  for (const ParamSpec& s : *specs_)
    if (name == s.name) return s;
  std::string known;
  for (const ParamSpec& s : *specs_) known += std::string(known.empty() ? "" : ", ") + s.name;
  throw Error(ErrorCode::UnknownParameter, "unknown parameter '" + name + "' (known: " + known + ")");
}

static const char* type_name(ParamType t) {
  switch (t) {
    case ParamType::Int: return "an integer";
    case ParamType::Float: return "a number";
    case ParamType::String: return "a string";
    case ParamType::Bool: return "a boolean";
  }
  return "?";
}

void ParamSet::set_number(const std::string& name, ParamType type, double value) {
  const ParamSpec& s = spec(name);
  bool ok = s.type == type || (s.type == ParamType::Float && type == ParamType::Int) ||
            (s.type == ParamType::Bool && type == ParamType::Int && (value == 0 || value == 1));
  if (!ok) throw Error(ErrorCode::InvalidArgument, "parameter '" + name + "' is " + type_name(s.type));
  if (!std::isfinite(value)) throw Error(ErrorCode::InvalidArgument, "parameter '" + name + "' must be finite");
  if (value < s.min || value > s.max) {
    throw Error(ErrorCode::InvalidArgument, "parameter '" + name + "' = " + number_text(value) + " is outside [" +
                                                number_text(s.min) + ", " + number_text(s.max) + "]");
  }
  if (s.type == ParamType::Int && value != std::floor(value))
    throw Error(ErrorCode::InvalidArgument, "parameter '" + name + "' must be a whole number");
  ParamValue v;
  v.type = s.type;
  v.number = value;
  values_[name] = v;
}

void ParamSet::set_string(const std::string& name, const std::string& value) {
  const ParamSpec& s = spec(name);
  if (s.type != ParamType::String) throw Error(ErrorCode::InvalidArgument, "parameter '" + name + "' is " + type_name(s.type));
  std::string choices = s.choices;
  if (!choices.empty()) {
    bool found = false;
    std::stringstream ss(choices);
    for (std::string c; std::getline(ss, c, '|');) found |= c == value;
    if (!found)
      throw Error(ErrorCode::InvalidArgument, "parameter '" + name + "' = '" + value + "' is not one of: " + choices);
  }
  ParamValue v;
  v.type = ParamType::String;
  v.text = value;
  values_[name] = v;
}

double ParamSet::number(const std::string& name) const {
  auto it = values_.find(name);
  if (it != values_.end()) return it->second.number;
  return std::strtod(spec(name).default_value.c_str(), nullptr);
}

const std::string& ParamSet::text(const std::string& name) const {
  auto it = values_.find(name);
  if (it != values_.end()) return it->second.text;
  return spec(name).default_value;  // the table's: lives as long as the program
}

std::string ParamSet::describe() const {
  std::ostringstream o;
  for (const ParamSpec& s : *specs_) {
    o << s.name << "=";
    if (s.type == ParamType::String) o << text(s.name);
    else o << number(s.name);
    o << "\n";
  }
  return o.str();
}

}  // namespace lantern
