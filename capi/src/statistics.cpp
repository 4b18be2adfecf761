// A render's statistics by name (lantern.h: ltnGetStatisticInfo): one table
// declares each statistic once, with its type, unit, meaning and how it is
// read from the core's RenderStats, so a new statistic never changes the ABI
// and hosts (the CLI's --stats JSON, the Blender add-on) list them all
// without mirroring a struct.
#include <string>
#include <variant>
#include <vector>

#include "capi/src/objects.h"
#include "photon/photon.h"

using namespace lantern;
using namespace lantern::capi;

namespace {

using StatValue = std::variant<int64_t, double, const char*>;

struct Statistic {
  const char* name;
  LTNParameterType type;
  const char* unit;
  const char* description;
  StatValue (*read)(const RenderStats& s, const RenderJob& j);
};

StatValue count(uint64_t v) { return int64_t(v); }

const std::vector<Statistic>& statistics() {
  static const std::vector<Statistic> table = {
      {"samples", LTN_TYPE_INT, "", "pixel samples taken", [](const RenderStats& s, const RenderJob&) { return count(s.samples); }},
      {"rays", LTN_TYPE_INT, "", "camera, bounce and shadow rays traced", [](const RenderStats& s, const RenderJob&) { return count(s.rays); }},
      {"invalid_samples", LTN_TYPE_INT, "", "NaN, infinite or negative samples discarded",
       [](const RenderStats& s, const RenderJob&) { return count(s.invalid_samples); }},
      {"preprocess_seconds", LTN_TYPE_FLOAT, "s", "time before the first pixel (light ids, importons, photons)",
       [](const RenderStats& s, const RenderJob&) { return StatValue(s.preprocess_seconds); }},
      {"render_seconds", LTN_TYPE_FLOAT, "s", "time spent on pixels (so far, while rendering)",
       [](const RenderStats& s, const RenderJob&) { return StatValue(s.render_seconds); }},
      {"film_bytes", LTN_TYPE_INT, "bytes", "the image being accumulated", [](const RenderStats& s, const RenderJob&) { return count(s.film_bytes); }},
      {"scene_bytes", LTN_TYPE_INT, "bytes", "the committed scene's geometry, materials and textures",
       [](const RenderStats& s, const RenderJob&) { return count(s.scene_bytes); }},
      {"peak_memory_bytes", LTN_TYPE_INT, "bytes", "the whole process's peak resident memory so far (getrusage), the host's included",
       [](const RenderStats& s, const RenderJob&) { return count(s.peak_rss_bytes); }},
      {"spp_done", LTN_TYPE_INT, "", "complete passes over every pixel", [](const RenderStats& s, const RenderJob&) { return StatValue(int64_t(s.spp_done)); }},
      {"width", LTN_TYPE_INT, "", "the image's width in pixels (what ltnReadFramebuffer writes)",
       [](const RenderStats&, const RenderJob& j) { return StatValue(int64_t(j.film().width())); }},
      {"height", LTN_TYPE_INT, "", "the image's height in pixels",
       [](const RenderStats&, const RenderJob& j) { return StatValue(int64_t(j.film().height())); }},
      {"importons", LTN_TYPE_INT, "", "photon integrator: importons traced from the camera",
       [](const RenderStats& s, const RenderJob&) { return count(s.integrator.importons); }},
      {"photons_traced", LTN_TYPE_INT, "", "photon integrator: photon paths started at the lights",
       [](const RenderStats& s, const RenderJob&) { return count(s.integrator.photons_traced); }},
      {"global_photons", LTN_TYPE_INT, "", "photon integrator: photons stored in the global map",
       [](const RenderStats& s, const RenderJob&) { return count(s.integrator.global_photons); }},
      {"caustic_photons", LTN_TYPE_INT, "", "photon integrator: photons stored in the caustic map",
       [](const RenderStats& s, const RenderJob&) { return count(s.integrator.caustic_photons); }},
      {"photon_map_bytes", LTN_TYPE_INT, "bytes", "photon integrator: both maps, kd-trees included",
       [](const RenderStats& s, const RenderJob&) { return count(s.integrator.photon_bytes); }},
      {"importon_map_bytes", LTN_TYPE_INT, "bytes", "photon integrator: the importance map",
       [](const RenderStats& s, const RenderJob&) { return count(s.integrator.importon_bytes); }},
      {"photon_record_bytes", LTN_TYPE_INT, "bytes", "bytes per stored photon",
       [](const RenderStats&, const RenderJob&) { return StatValue(int64_t(sizeof(Photon))); }},
      {"importance_scale", LTN_TYPE_FLOAT, "", "photon integrator: f of Keller and Wald, section 2.2",
       [](const RenderStats& s, const RenderJob&) { return StatValue(double(s.integrator.importance_scale)); }},
      {"photon_trace_seconds", LTN_TYPE_FLOAT, "s", "photon integrator: tracing photons",
       [](const RenderStats& s, const RenderJob&) { return StatValue(s.integrator.photon_trace_seconds); }},
      {"photon_build_seconds", LTN_TYPE_FLOAT, "s", "photon integrator: building the photon kd-trees",
       [](const RenderStats& s, const RenderJob&) { return StatValue(s.integrator.photon_build_seconds); }},
      {"light_sampler", LTN_TYPE_STRING, "", "the light.sampler used",
       [](const RenderStats& s, const RenderJob&) { return StatValue(s.integrator.light_sampler); }},
      {"shading_points", LTN_TYPE_INT, "", "points where direct light was estimated",
       [](const RenderStats& s, const RenderJob&) { return count(s.shading_points); }},
      {"average_lights_on", LTN_TYPE_FLOAT, "", "mean number of lights found unoccluded per shading point (photon samplers; 0 otherwise)",
       [](const RenderStats& s, const RenderJob&) {
         return StatValue(s.shading_points ? double(s.lights_on) / double(s.shading_points) : 0.0);
       }},
      {"light_id_photons", LTN_TYPE_INT, "", "photons stored in the light-id map",
       [](const RenderStats& s, const RenderJob&) { return count(s.integrator.light_id_photons); }},
      {"light_id_bytes", LTN_TYPE_INT, "bytes", "the light-id map", [](const RenderStats& s, const RenderJob&) { return count(s.integrator.light_id_bytes); }},
      {"light_query_radius", LTN_TYPE_FLOAT, "m", "the light-id map's query radius (automatic or light.query_radius)",
       [](const RenderStats& s, const RenderJob&) { return StatValue(double(s.integrator.light_query_radius)); }},
  };
  return table;
}

// The named statistic of the renderer's last render.
StatValue read_statistic(LTNRenderer renderer, const char* cname) {
  auto* r = check<RendererImpl>(renderer, Kind::Renderer);
  const std::string name = str(cname, "statistic name");
  for (const Statistic& st : statistics()) {
    if (name != st.name) continue;
    std::shared_ptr<RenderJob> j = rendered_job(r);
    return st.read(j->stats(), *j);
  }
  throw Error(ErrorCode::UnknownParameter, "unknown statistic '" + name + "' (ltnGetStatisticInfo lists them)");
}

template <class T>
T* out_arg(T* p) {
  if (!p) throw Error(ErrorCode::InvalidArgument, "value is NULL");
  return p;
}

}  // namespace

extern "C" {

LTN_API int ltnGetStatisticInfo(int index, LTNStatisticInfo* info) {
  int found = 0;
  guard(nullptr, [&] {
    if (!info) throw Error(ErrorCode::InvalidArgument, "info is NULL");
    if (index < 0 || size_t(index) >= statistics().size()) return;
    const Statistic& s = statistics()[size_t(index)];
    *info = LTNStatisticInfo{s.name, s.type, s.unit, s.description};
    found = 1;
  });
  return found;
}

LTN_API LTNError ltnGetStatisticInt(LTNRenderer renderer, const char* name, int64_t* value) {
  return guard(renderer, [&] {
    StatValue v = read_statistic(renderer, name);
    if (!std::holds_alternative<int64_t>(v)) throw Error(ErrorCode::InvalidArgument, std::string("statistic '") + name + "' is not an integer");
    *out_arg(value) = std::get<int64_t>(v);
  });
}

LTN_API LTNError ltnGetStatisticFloat(LTNRenderer renderer, const char* name, double* value) {
  return guard(renderer, [&] {
    StatValue v = read_statistic(renderer, name);
    if (std::holds_alternative<const char*>(v)) throw Error(ErrorCode::InvalidArgument, std::string("statistic '") + name + "' is a string");
    *out_arg(value) = std::holds_alternative<double>(v) ? std::get<double>(v) : double(std::get<int64_t>(v));
  });
}

LTN_API LTNError ltnGetStatisticString(LTNRenderer renderer, const char* name, const char** value) {
  return guard(renderer, [&] {
    StatValue v = read_statistic(renderer, name);
    if (!std::holds_alternative<const char*>(v)) throw Error(ErrorCode::InvalidArgument, std::string("statistic '") + name + "' is not a string");
    *out_arg(value) = std::get<const char*>(v);
  });
}

}  // extern "C"
