// Rendering through the C API: renderers, synchronous and asynchronous
// renders, progress, cancel, the framebuffer and images.
#include <string>
#include <vector>

#include "capi/src/objects.h"
#include "io/image_io.h"
#include "render/memory_budget.h"

using namespace lantern;
using namespace lantern::capi;

namespace lantern::capi {

RendererImpl::~RendererImpl() {
  std::shared_ptr<RenderJob> j = job();
  if (j) j->cancel();
  {
    std::lock_guard<std::mutex> lock(worker_mutex);
    if (worker.joinable()) worker.join();
  }
  if (camera) release_object(camera);
}

std::shared_ptr<RenderJob> new_job(RendererImpl* r, SceneImpl* s) {
  // One rule (lantern.h, ltnCommit): nothing with changes since its commit renders.
  r->state.require("renderer");
  s->require_current();
  if (r->camera) r->camera->state.require("renderer's camera");
  // One render per renderer: of two threads calling at once, exactly one
  // wins this exchange (a load then a store let both through).
  bool idle = false;
  if (!r->busy.compare_exchange_strong(idle, true))
    throw Error(ErrorCode::InvalidOperation, "the renderer is already rendering (ltnWait or ltnCancel first)");
  try {
    {
      std::lock_guard<std::mutex> lock(r->worker_mutex);
      if (r->worker.joinable()) r->worker.join();
    }
    // The scene is already allocated; it counts against memory_limit with the render.
    const SceneStats& st = s->committed_scene->stats();
    check_memory_budget(r->settings, double(st.bytes) + 64.0 * double(st.triangles));  // + Embree's BVH
    RenderSettings settings = r->settings;
    if (r->camera) settings.camera = static_cast<CameraImpl*>(r->camera)->desc;
    auto job = std::make_shared<RenderJob>(s->committed_scene, settings, r->device->warnings);
    if (LTNProgressFunction fn = r->progress_fn) {
      void* user = r->progress_user;
      job->set_progress_callback([fn, user](const ProgressInfo& p) {
        const LTNProgress lp{LTNPhase(int(p.phase)), p.fraction, p.elapsed, p.remaining, p.samples};
        return fn(user, &lp) != 0;
      });
    }
    std::lock_guard<std::mutex> lock(r->mutex);
    r->current = job;
    return job;
  } catch (...) {
    r->busy = false;
    throw;
  }
}

std::shared_ptr<RenderJob> rendered_job(RendererImpl* r) {
  std::shared_ptr<RenderJob> j = r->job();
  if (!j) throw Error(ErrorCode::InvalidOperation, "nothing has been rendered yet");
  return j;
}

}  // namespace lantern::capi

extern "C" {

LTN_API LTNRenderer ltnNewRenderer(LTNDevice device) {
  LTNObject out = nullptr;
  guard(device, [&] { out = make_object<RendererImpl>(check<DeviceImpl>(device, Kind::Device)); });
  return static_cast<LTNRenderer>(out);
}

LTN_API LTNError ltnRendererSetCamera(LTNRenderer renderer, LTNCamera camera) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    CameraImpl* c = camera ? committed_part<CameraImpl>(camera, Kind::Camera) : nullptr;
    if (r->busy.load()) throw Error(ErrorCode::InvalidOperation, "the renderer is rendering: set its camera between renders");
    if (c) c->refs.fetch_add(1);
    if (r->camera) release_object(r->camera);
    r->camera = c;
  });
}

LTN_API LTNError ltnSetRendererProgressFunction(LTNRenderer renderer, LTNProgressFunction fn, void* user) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    if (r->busy.load()) throw Error(ErrorCode::InvalidOperation, "the renderer is rendering: set its progress function between renders");
    r->progress_fn = fn;
    r->progress_user = user;
  });
}

LTN_API int ltnGetParameterInfo(int index, LTNParameterInfo* info) {
  int found = 0;
  guard(nullptr, [&] {
    const auto& specs = renderer_param_specs();
    if (!info) throw Error(ErrorCode::InvalidArgument, "info is NULL");
    if (index < 0 || size_t(index) >= specs.size()) return;
    const ParamSpec& s = specs[size_t(index)];
    *info = LTNParameterInfo{s.name, LTNParameterType(int(s.type)), s.default_value.c_str(), s.min, s.max, s.choices.c_str(), s.description};
    found = 1;
  });
  return found;
}

LTN_API LTNError ltnRender(LTNRenderer renderer, LTNScene scene) {
  bool cancelled = false;
  LTNError e = guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    std::shared_ptr<RenderJob> job = new_job(r, check<SceneImpl>(scene, Kind::Scene));
    try {
      job->run();
    } catch (...) {
      r->busy = false;
      throw;
    }
    r->busy = false;
    cancelled = job->cancelled();
  });
  // A cancel is the outcome the host asked for: returned, not recorded.
  return e != LTN_ERROR_NONE ? e : cancelled ? LTN_ERROR_CANCELLED : LTN_ERROR_NONE;
}

LTN_API LTNError ltnRenderAsync(LTNRenderer renderer, LTNScene scene) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    std::shared_ptr<RenderJob> job = new_job(r, check<SceneImpl>(scene, Kind::Scene));
    std::lock_guard<std::mutex> lock(r->worker_mutex);
    r->async_result = LTN_ERROR_NONE;
    r->async_message.clear();
    try {
      r->worker = std::thread([r, job] {
        // Nothing may escape a thread of its own: an escaping exception ends the host.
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
        } catch (...) {
          r->async_result = LTN_ERROR_UNKNOWN;
          r->async_message = "the render failed with an unknown exception";
        }
        r->busy = false;
      });
    } catch (...) {  // no thread could be started
      r->busy = false;
      throw;
    }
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
    std::string message;
    {
      std::lock_guard<std::mutex> lock(r->worker_mutex);
      if (r->worker.joinable()) r->worker.join();
      result = r->async_result;
      message = r->async_message;
    }
    if (result != LTN_ERROR_NONE && result != LTN_ERROR_CANCELLED) record(r->device, result, message);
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
    // The worker may not have started the job yet: the render has begun for the host.
    if (ph == Phase::Idle && r->busy.load()) ph = Phase::Preprocess;
    if (!r->busy.load() && r->async_result != LTN_ERROR_NONE && r->async_result != LTN_ERROR_CANCELLED) ph = Phase::Failed;
    *progress = LTNProgress{LTNPhase(int(ph)), p.fraction, p.elapsed, p.remaining, p.samples};
  });
}

}  // extern "C"

namespace {

// Both readers' body. The row order is the int the host passed: an enum
// argument out of range must not be passed on as the enum type (undefined
// behaviour; the C API fuzzer found it).
LTNError read_pass(LTNRenderer renderer, const char* pass, float* data, size_t size, int o) {
  return guard(renderer, [&] {
    auto* r = check<RendererImpl>(renderer, Kind::Renderer);
    const std::string name = str(pass, "pass");
    std::shared_ptr<RenderJob> j = rendered_job(r);
    const Film& f = j->film();
    int kind = -1;  // -1: combined
    if (name != "combined") {
      for (int k = 0; k < kPassKinds; ++k)
        if (name == pass_name(PassKind(k))) kind = k;
      if (kind < 0) throw Error(ErrorCode::InvalidArgument, "unknown pass '" + name + "' (combined, z, normal, albedo)");
      if (!f.has_pass(PassKind(kind)))
        throw Error(ErrorCode::InvalidOperation, "the last render kept no " + name + " pass (set use_pass_" + name + " before rendering)");
    }
    const int channels = kind < 0 ? 4 : pass_channels(PassKind(kind));
    const size_t need = size_t(f.width()) * size_t(f.height()) * size_t(channels) * sizeof(float);
    if (!data) throw Error(ErrorCode::InvalidArgument, (kind < 0 ? "rgba" : "data") + std::string(" is NULL"));
    if (size < need)
      throw Error(ErrorCode::InvalidArgument, (kind < 0 ? std::string("framebuffer") : "pass " + name) + " size " + std::to_string(size) + " bytes is too small: " +
                                                  std::to_string(f.width()) + " x " + std::to_string(f.height()) + " x " +
                                                  std::to_string(channels) + " floats need " + std::to_string(need));
    if (o != LTN_ROWS_TOP_DOWN && o != LTN_ROWS_BOTTOM_UP) throw Error(ErrorCode::InvalidArgument, "unknown row order " + std::to_string(o));
    if (kind < 0) f.read_rgba(data, o == LTN_ROWS_BOTTOM_UP);
    else f.read_pass(PassKind(kind), data, o == LTN_ROWS_BOTTOM_UP);
  });
}

}  // namespace

extern "C" {

LTN_API LTNError ltnReadFramebuffer(LTNRenderer renderer, float* rgba, size_t size, LTNRowOrder order) {
  return read_pass(renderer, "combined", rgba, size, enum_value(order));
}

LTN_API LTNError ltnReadPass(LTNRenderer renderer, const char* pass, float* data, size_t size, LTNRowOrder order) {
  return read_pass(renderer, pass, data, size, enum_value(order));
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

}  // extern "C"
