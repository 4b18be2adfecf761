#include "render/settings.h"

namespace lantern {

RenderSettings RenderSettings::from(const ParamSet& p) {
  RenderSettings s;
  s.integrator = p.text("integrator");
  s.width = int(p.number("width"));
  s.height = int(p.number("height"));
  s.spp = int(p.number("spp"));
  s.time_limit = p.number("time_limit");
  s.seed = uint32_t(p.number("seed"));
  s.threads = int(p.number("threads"));
  s.max_depth = int(p.number("path.max_depth"));
  s.rr_depth = int(p.number("path.rr_depth"));
  PhotonParams& ph = s.photon;
  ph.count = int64_t(p.number("photon.count"));
  ph.q = float(p.number("photon.q"));
  ph.importance = p.number("photon.importance") != 0;
  ph.importons = int64_t(p.number("photon.importons"));
  ph.importon_neighbours = int(p.number("photon.importon_neighbours"));
  ph.eps = float(p.number("photon.eps"));
  ph.eps_discard = p.text("photon.eps_mode") == "discard";
  ph.gather_rays = int(p.number("photon.gather_rays"));
  ph.global_neighbours = int(p.number("photon.global_neighbours"));
  ph.caustic_neighbours = int(p.number("photon.caustic_neighbours"));
  ph.max_radius = float(p.number("photon.max_radius"));
  ph.visualize = p.number("photon.visualize") != 0;
  ph.precompute = p.number("photon.precompute") != 0;
  if (s.integrator == "photon" && ph.count == 0)
    throw Error(ErrorCode::InvalidArgument, "photon.count = 0: the photon integrator needs photons (or use integrator path)");
  if (s.spp == 0 && s.time_limit <= 0)
    throw Error(ErrorCode::InvalidArgument, "spp = 0 means 'until the time limit', but time_limit is 0");
  return s;
}

}  // namespace lantern
