// What a finished render can tell a host beyond its statistics
// (statistics.cpp): the lights the light-id photons found at a point, the
// photons themselves and their top view.
#include <string>
#include <vector>

#include "capi/src/objects.h"
#include "integrator/photon.h"
#include "io/image_io.h"
#include "light/light_sampler.h"
#include "photon/photon.h"
#include "photon/top_view.h"

using namespace lantern;
using namespace lantern::capi;

extern "C" {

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
