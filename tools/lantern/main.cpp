// `lantern`: the command line host. A thin layer over the C API (lantern.h):
// everything it does, any other host can do.
//   lantern render SCENE.gltf -o OUT.exr|OUT.png [--spp N | --time S] ...
//   lantern info SCENE.gltf
#include <lantern/lantern.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <atomic>
#include <chrono>
#include <fstream>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

std::atomic<bool> g_interrupted{false};
void on_sigint(int) { g_interrupted = true; }

void log_warning(void*, const char* message) { std::fprintf(stderr, "lantern: warning: %s\n", message); }

// Prints the thread's pending Lantern error and returns the exit code 1.
int report(const char* what) {
  const char* message = "";
  LTNError e = ltnGetError(&message);
  std::fprintf(stderr, "lantern: error: %s%s%s\n", what, e != LTN_ERROR_NONE ? ": " : "", e != LTN_ERROR_NONE ? message : "");
  return 1;
}

std::string human_bytes(double b) {
  char buf[64];
  if (b >= 1 << 30) std::snprintf(buf, sizeof buf, "%.2f GiB", b / (1 << 30));
  else std::snprintf(buf, sizeof buf, "%.1f MiB", b / (1 << 20));
  return buf;
}

std::string seconds(double s) {
  char buf[64];
  if (s < 0) return "?";
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  return buf;
}

const char* phase_label(LTNPhase p) {
  switch (p) {
    case LTN_PHASE_PREPROCESS: return "preprocess";
    case LTN_PHASE_RENDER: return "render";
    case LTN_PHASE_DONE: return "done";
    case LTN_PHASE_CANCELLED: return "cancelled";
    case LTN_PHASE_FAILED: return "failed";
    case LTN_PHASE_IMPORTONS: return "importons";
    case LTN_PHASE_PHOTONS: return "photons";
    case LTN_PHASE_BUILD: return "build";
    case LTN_PHASE_LIGHT_IDS: return "light ids";
    default: return "starting";
  }
}

// A finished render's statistics by name (lantern.h: ltnGetStatisticInfo).
struct Stats {
  LTNRenderer r;
  int64_t i(const char* name) const {
    int64_t v = 0;
    ltnGetStatisticInt(r, name, &v);
    return v;
  }
  unsigned long long u(const char* name) const { return (unsigned long long)i(name); }
  double f(const char* name) const {
    double v = 0;
    ltnGetStatisticFloat(r, name, &v);
    return v;
  }
  const char* s(const char* name) const {
    const char* v = "";
    ltnGetStatisticString(r, name, &v);
    return v;
  }
};

// Every statistic the library has, as JSON under its C API name.
bool write_stats_json(const Stats& st, bool cancelled, const std::string& path) {
  nlohmann::json j = {{"cancelled", cancelled}};
  LTNStatisticInfo info;
  for (int k = 0; ltnGetStatisticInfo(k, &info); ++k) {
    if (info.type == LTN_TYPE_INT) j[info.name] = st.i(info.name);
    else if (info.type == LTN_TYPE_FLOAT) j[info.name] = st.f(info.name);
    else j[info.name] = st.s(info.name);
  }
  std::ofstream f(path);
  f << j.dump(2) << "\n";
  return bool(f);
}

// Applies one --set name=value, converting by the parameter's declared type.
bool apply_set(LTNRenderer r, const std::string& assignment) {
  size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    std::fprintf(stderr, "lantern: error: --set expects name=value, got '%s'\n", assignment.c_str());
    return false;
  }
  std::string name = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  LTNParameterInfo info;
  for (int i = 0; ltnGetParameterInfo(i, &info); ++i) {
    if (name != info.name) continue;
    char* end = nullptr;
    LTNError e;
    if (info.type == LTN_TYPE_STRING) {
      e = ltnSetString(r, name.c_str(), value.c_str());
    } else if (info.type == LTN_TYPE_BOOL) {
      bool on = value == "on" || value == "true" || value == "1";
      bool off = value == "off" || value == "false" || value == "0";
      if (!on && !off) {
        std::fprintf(stderr, "lantern: error: --set %s expects on or off, got '%s'\n", name.c_str(), value.c_str());
        return false;
      }
      e = ltnSetBool(r, name.c_str(), on);
    } else {
      double v = std::strtod(value.c_str(), &end);
      if (value.empty() || *end) {
        std::fprintf(stderr, "lantern: error: --set %s expects a number, got '%s'\n", name.c_str(), value.c_str());
        return false;
      }
      e = info.type == LTN_TYPE_INT ? ltnSetInt(r, name.c_str(), int64_t(v)) : ltnSetFloat(r, name.c_str(), v);
      if (info.type == LTN_TYPE_INT && v != double(int64_t(v))) {
        std::fprintf(stderr, "lantern: error: --set %s expects a whole number, got '%s'\n", name.c_str(), value.c_str());
        return false;
      }
    }
    if (e != LTN_ERROR_NONE) {
      report(("--set " + assignment).c_str());
      return false;
    }
    return true;
  }
  std::string known;
  for (int i = 0; ltnGetParameterInfo(i, &info); ++i) known += std::string(known.empty() ? "" : ", ") + info.name;
  std::fprintf(stderr, "lantern: error: unknown parameter '%s' (known: %s)\n", name.c_str(), known.c_str());
  return false;
}

void print_params() {
  LTNParameterInfo info;
  std::printf("Renderer parameters (set with --set name=value):\n");
  for (int i = 0; ltnGetParameterInfo(i, &info); ++i)
    std::printf("  %-16s %-7s default %-6s %s\n", info.name,
                info.type == LTN_TYPE_INT ? "int" : info.type == LTN_TYPE_FLOAT ? "float" : info.type == LTN_TYPE_BOOL ? "on|off" : "string",
                info.default_value, info.description);
}

// The C API's range of a renderer parameter, for the options that set one:
// a bad value is refused with the same bounds `--set` would give (CLI11's
// own "positive number" check printed the largest double as the bound).
CLI::Range param_range(const char* name) {
  LTNParameterInfo info;
  for (int i = 0; ltnGetParameterInfo(i, &info); ++i)
    if (std::strcmp(info.name, name) == 0)
      return info.type == LTN_TYPE_INT ? CLI::Range((long long)info.min, (long long)info.max) : CLI::Range(info.min, info.max);
  throw std::logic_error(std::string("no renderer parameter ") + name);  // a typo here, caught by cli_bad_input
}

// Why a file could not be written at `path`, or "" if it can be, checked
// before rendering: a typo in the output's directory was found only when the
// finished render was saved, and the render was lost.
std::string output_problem(const std::string& path, const char* kinds) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "'" + path + "' is a directory: name a file in it (" + kinds + ")";
  const fs::path p(path);
  if (!p.has_extension()) return "'" + path + "' has no extension (" + kinds + ")";
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) return "cannot write '" + path + "': the directory '" + dir.string() + "' does not exist";
  if (access(dir.c_str(), W_OK) != 0) return "cannot write in '" + dir.string() + "': " + std::strerror(errno);
  return "";
}

// Why the library could not write an image at `path` in its extension's
// format ("" if it can): an unknown extension is refused before the render.
std::string image_format_problem(const std::string& path) {
  if (ltnCheckImagePath(path.c_str()) == LTN_ERROR_NONE) return "";
  const char* message = "";
  ltnGetError(&message);
  return message;
}

struct Output {
  std::string path;
  const char* kinds;  // what the name may end in, for the messages
  bool image;         // written by the library, in the format its extension names
};

// Prints the problem with each output and returns false if there is one.
bool outputs_writable(std::initializer_list<Output> outputs) {
  bool ok = true;
  for (const auto& [path, kinds, image] : outputs) {
    if (path.empty()) continue;
    std::string why = output_problem(path, kinds);
    if (why.empty() && image) why = image_format_problem(path);
    if (why.empty()) continue;
    std::fprintf(stderr, "lantern: error: %s\n", why.c_str());
    ok = false;
  }
  return ok;
}

// Loads and commits a glTF scene; prints the error and returns NULL on failure.
LTNScene load_scene(LTNDevice device, const std::string& path, const std::string& camera) {
  LTNScene scene = ltnNewScene(device);
  if (!scene || ltnSceneLoadGLTF(scene, path.c_str(), camera.c_str()) != LTN_ERROR_NONE || ltnCommit(scene) != LTN_ERROR_NONE) {
    report(("cannot load " + path).c_str());
    ltnRelease(scene);
    return nullptr;
  }
  return scene;
}

struct RenderOptions {
  std::string scene, output, camera, integrator;
  int spp = -1, width = 0, height = 0, threads = -1;
  int64_t seed = -1;
  double time = -1;
  std::vector<std::string> sets;
  bool quiet = false;
  std::string stats_json;
};

int run_render(const RenderOptions& o) {
  LTNDevice device = ltnNewDevice();
  if (!device) return report("cannot create a device");
  ltnSetDeviceLogFunction(device, log_warning, nullptr);
  LTNScene scene = load_scene(device, o.scene, o.camera);
  if (!scene) return 1;
  LTNSceneInfo info;
  ltnGetSceneInfo(scene, &info);
  LTNRenderer r = ltnNewRenderer(device);
  int width = o.width, height = o.height;
  if (width <= 0 && height <= 0) width = 640;
  float aspect = info.camera_aspect > 0 ? info.camera_aspect : 4.0f / 3.0f;
  if (width <= 0) width = std::max(1, int(height * aspect + 0.5f));
  if (height <= 0) height = std::max(1, int(width / aspect + 0.5f));
  bool ok = ltnSetInt(r, "width", width) == LTN_ERROR_NONE && ltnSetInt(r, "height", height) == LTN_ERROR_NONE;
  if (ok && o.time >= 0) ok = ltnSetFloat(r, "time_limit", o.time) == LTN_ERROR_NONE && (o.spp >= 0 || ltnSetInt(r, "spp", 0) == LTN_ERROR_NONE);
  if (ok && o.spp >= 0) ok = ltnSetInt(r, "spp", o.spp) == LTN_ERROR_NONE;
  if (ok && o.seed >= 0) ok = ltnSetInt(r, "seed", o.seed) == LTN_ERROR_NONE;
  if (ok && o.threads >= 0) ok = ltnSetInt(r, "threads", o.threads) == LTN_ERROR_NONE;
  if (ok && !o.integrator.empty()) ok = ltnSetString(r, "integrator", o.integrator.c_str()) == LTN_ERROR_NONE;
  if (!ok) return report("invalid render option");
  for (const std::string& s : o.sets)
    if (!apply_set(r, s)) return 1;
  if (ltnCommit(r) != LTN_ERROR_NONE) return report("invalid render settings");

  std::signal(SIGINT, on_sigint);
  if (ltnRenderAsync(r, scene) != LTN_ERROR_NONE) return report("cannot start rendering");
  bool tty = isatty(STDERR_FILENO) && !o.quiet;
  LTNProgress p;
  for (;;) {
    ltnGetProgress(r, &p);
    if (p.phase == LTN_PHASE_DONE || p.phase == LTN_PHASE_CANCELLED || p.phase == LTN_PHASE_FAILED) break;
    if (g_interrupted.exchange(false)) {
      ltnCancel(r);
      std::fprintf(stderr, "\nlantern: interrupted: stopping and writing the partial image\n");
    }
    if (tty) {
      int filled = int(p.fraction * 30);
      std::fprintf(stderr, "\r[%-30s] %3d%% %-10s %s elapsed, ETA %s   ", std::string(size_t(filled), '#').c_str(),
                   int(p.fraction * 100), phase_label(p.phase), seconds(p.elapsed).c_str(), seconds(p.remaining).c_str());
      std::fflush(stderr);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  LTNError result = ltnWait(r);
  if (tty) std::fprintf(stderr, "\r%90s\r", "");
  if (result != LTN_ERROR_NONE && result != LTN_ERROR_CANCELLED) return report("rendering failed");
  ltnGetError(nullptr);  // a cancel is not a failure: the partial image is written
  if (ltnWriteImage(r, o.output.c_str()) != LTN_ERROR_NONE) return report("could not save the render");
  const Stats st{r};
  const double render_seconds = st.f("render_seconds"), preprocess_seconds = st.f("preprocess_seconds");
  double mrays = render_seconds > 0 ? double(st.i("rays")) / render_seconds * 1e-6 : 0;
  // "render" is everything after the scene was loaded: preprocess (photons) + pixels.
  std::fprintf(stderr, "lantern: %s%d x %d, %d spp, render %.2f s, %.1f Mrays/s, peak memory %s -> %s\n",
               result == LTN_ERROR_CANCELLED ? "CANCELLED (partial image): " : "", int(st.i("width")), int(st.i("height")),
               int(st.i("spp_done")), preprocess_seconds + render_seconds, mrays, human_bytes(st.f("peak_memory_bytes")).c_str(),
               o.output.c_str());
  if (st.i("photons_traced"))
    std::fprintf(stderr, "lantern: photons: %llu traced, %llu global + %llu caustic stored (%llu B each, maps %s), %llu importons, "
                 "preprocess %.2f s (tracing %.2f s, kd-trees %.2f s)\n",
                 st.u("photons_traced"), st.u("global_photons"), st.u("caustic_photons"), st.u("photon_record_bytes"),
                 human_bytes(st.f("photon_map_bytes")).c_str(), st.u("importons"), preprocess_seconds, st.f("photon_trace_seconds"),
                 st.f("photon_build_seconds"));
  if (st.i("light_id_photons"))
    std::fprintf(stderr, "lantern: direct light: light.sampler %s, %.2f lights in L_on per shading point on average, "
                 "%llu light-id photons (%s), query radius %.3g\n",
                 st.s("light_sampler"), st.f("average_lights_on"), st.u("light_id_photons"), human_bytes(st.f("light_id_bytes")).c_str(),
                 st.f("light_query_radius"));
  else
    std::fprintf(stderr, "lantern: direct light: light.sampler %s\n", st.s("light_sampler"));
  if (!o.stats_json.empty() && !write_stats_json(st, result == LTN_ERROR_CANCELLED, o.stats_json))
    return report(("could not save the statistics to " + o.stats_json).c_str());
  if (st.i("invalid_samples"))
    std::fprintf(stderr, "lantern: warning: %llu samples were NaN/Inf/negative and were discarded\n", st.u("invalid_samples"));
  ltnRelease(r);
  ltnRelease(scene);
  ltnRelease(device);
  return result == LTN_ERROR_CANCELLED ? 130 : 0;
}

// Traces the photon maps as a photon render would (one sample, no gathering)
// and draws the stored photons from above.
int run_photons(const std::string& path, const std::string& out, int width, const std::vector<std::string>& sets) {
  LTNDevice device = ltnNewDevice();
  if (!device) return report("cannot create a device");
  ltnSetDeviceLogFunction(device, log_warning, nullptr);
  LTNScene scene = load_scene(device, path, "");
  if (!scene) return 1;
  LTNRenderer r = ltnNewRenderer(device);
  ltnSetString(r, "integrator", "photon");
  ltnSetInt(r, "spp", 1);
  ltnSetInt(r, "photon.gather_rays", 0);
  for (const std::string& s : sets)
    if (!apply_set(r, s)) return 1;
  if (ltnCommit(r) != LTN_ERROR_NONE) return report("invalid settings");
  if (ltnRender(r, scene) != LTN_ERROR_NONE) return report("photon tracing failed");
  if (ltnWritePhotonTopView(r, out.c_str(), width) != LTN_ERROR_NONE) return report("could not save the top view");
  const Stats st{r};
  std::fprintf(stderr, "lantern: %llu trajectories, %llu global + %llu caustic photons stored (%llu B each, maps %s), %llu importons -> %s\n",
               st.u("photons_traced"), st.u("global_photons"), st.u("caustic_photons"), st.u("photon_record_bytes"),
               human_bytes(st.f("photon_map_bytes")).c_str(), st.u("importons"), out.c_str());
  ltnRelease(r);
  ltnRelease(scene);
  ltnRelease(device);
  return 0;
}

int run_info(const std::string& path, const std::string& camera) {
  LTNDevice device = ltnNewDevice();
  if (!device) return report("cannot create a device");
  ltnSetDeviceLogFunction(device, log_warning, nullptr);
  LTNScene scene = load_scene(device, path, camera);
  if (!scene) return 1;
  LTNSceneInfo i;
  if (ltnGetSceneInfo(scene, &i) != LTN_ERROR_NONE) return report("cannot read scene info");
  std::printf("scene       %s\n", path.c_str());
  std::printf("triangles   %llu (%llu zero-area skipped) in %llu meshes\n", (unsigned long long)i.triangles,
              (unsigned long long)i.skipped_triangles, (unsigned long long)i.meshes);
  std::printf("materials   %llu\n", (unsigned long long)i.materials);
  std::printf("lights      %llu emissive meshes, %llu point, %llu spot, %llu rect, %llu disk, %llu sun\n",
              (unsigned long long)i.lights_mesh, (unsigned long long)i.lights_point, (unsigned long long)i.lights_spot,
              (unsigned long long)i.lights_rect, (unsigned long long)i.lights_disk, (unsigned long long)i.lights_sun);
  std::printf("bounds      (%g, %g, %g) .. (%g, %g, %g)\n", i.bounds_min[0], i.bounds_min[1], i.bounds_min[2], i.bounds_max[0],
              i.bounds_max[1], i.bounds_max[2]);
  std::printf("memory      %s\n", human_bytes(double(i.bytes)).c_str());
  LTNExtensionInfo ext;
  std::string honoured, ignored;
  for (int k = 0; ltnGetSceneExtension(scene, k, &ext); ++k)
    (ext.honoured ? honoured : ignored) += std::string(" ") + ext.name;
  std::printf("extensions  honoured:%s\n", honoured.empty() ? " none" : honoured.c_str());
  std::printf("            ignored:%s\n", ignored.empty() ? " none" : ignored.c_str());
  ltnRelease(scene);
  ltnRelease(device);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Lantern: a physically based renderer (Keller & Wald photon maps)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::to_string(LANTERN_VERSION_MAJOR) + "." + std::to_string(LANTERN_VERSION_MINOR) + "." +
                                        std::to_string(LANTERN_VERSION_PATCH));

  RenderOptions ro;
  bool help_params = false;
  CLI::App* render = app.add_subcommand("render", "render a glTF scene to an image");
  render->add_option("scene", ro.scene, "glTF 2.0 file (.gltf or .glb)");
  render->add_option("-o,--output", ro.output, "output image: .exr (linear float) or .png (sRGB)");
  render->add_option("--spp", ro.spp, "samples per pixel (default 16)")->check(param_range("spp"));
  render->add_option("--time", ro.time, "render for this many seconds (samples unlimited unless --spp)")->check(param_range("time_limit"));
  render->add_option("--width", ro.width, "image width (default 640, or from --height and the camera aspect)")->check(param_range("width"));
  render->add_option("--height", ro.height, "image height (default from the width and the camera aspect)")->check(param_range("height"));
  render->add_option("--integrator", ro.integrator, "light transport algorithm: photon (default) or path");
  render->add_option("--seed", ro.seed, "random seed")->check(param_range("seed"));
  render->add_option("--threads", ro.threads, "worker threads (0 = all cores)")->check(param_range("threads"));
  render->add_option("--camera", ro.camera, "camera node or camera name in the file (default: the first)");
  render->add_option("--set", ro.sets, "set a renderer parameter: name=value (see --help-params)");
  render->add_flag("--help-params", help_params, "list every renderer parameter with its default and meaning");
  render->add_flag("-q,--quiet", ro.quiet, "no progress bar");
  render->add_option("--stats-json", ro.stats_json, "also write the render statistics to this JSON file (for scripts and farms)");

  std::string info_scene, info_camera;
  CLI::App* info = app.add_subcommand("info", "print a scene's counts (triangles, lights, materials) and bounds");
  info->add_option("scene", info_scene, "glTF 2.0 file")->required();
  info->add_option("--camera", info_camera, "camera to check");

  std::string ph_scene, ph_out;
  int ph_width = 800;
  std::vector<std::string> ph_sets;
  CLI::App* photons = app.add_subcommand("photons", "trace the photon maps and draw the stored photons from above");
  photons->add_option("scene", ph_scene, "glTF 2.0 file")->required();
  photons->add_option("--top-view", ph_out, "output image (.png)")->required();
  photons->add_option("--size", ph_width, "image width in pixels")->check(CLI::Range(8, 16384));
  photons->add_option("--set", ph_sets, "renderer parameter name=value, e.g. photon.importance=off");

  CLI11_PARSE(app, argc, argv);
  if (*photons) {
    if (!outputs_writable({{ph_out, ".png", true}})) return 1;
    return run_photons(ph_scene, ph_out, ph_width, ph_sets);
  }
  if (*render) {
    if (help_params) {
      print_params();
      return 0;
    }
    if (ro.scene.empty() || ro.output.empty()) {
      std::fprintf(stderr, "lantern: error: render needs a SCENE and -o OUTPUT (see lantern render --help)\n");
      return 2;
    }
    // The C API's time_limit 0 is "no limit", so --time 0 alone would ask
    // for samples until a limit that never comes.
    if (ro.time == 0 && ro.spp < 0) {
      std::fprintf(stderr, "lantern: error: --time 0 sets no time limit: give --time more than 0 seconds, or --spp N\n");
      return 2;
    }
    if (!outputs_writable({{ro.output, ".exr for linear float, .png for sRGB", true}, {ro.stats_json, ".json", false}})) return 1;
    return run_render(ro);
  }
  return run_info(info_scene, info_camera);
}
