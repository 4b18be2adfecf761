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
  if (s.spp == 0 && s.time_limit <= 0)
    throw Error(ErrorCode::InvalidArgument, "spp = 0 means 'until the time limit', but time_limit is 0");
  return s;
}

}  // namespace lantern
