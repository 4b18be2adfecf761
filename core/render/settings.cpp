#include "render/settings.h"

#include "render/border.h"
#include "render/memory_budget.h"

#include <cmath>
#include <string>

namespace lantern {

RenderSettings render_settings(const ParamSet& p) {
  RenderSettings s;
  s.integrator = p.text("integrator");
  s.width = int(p.number("width"));
  s.height = int(p.number("height"));
  s.spp = int(p.number("spp"));
  s.time_limit = p.number("time_limit");
  s.seed = uint32_t(p.number("seed"));
  s.threads = int(p.number("threads"));
  s.memory_limit = p.number("memory_limit");
  s.edge_paths = int(p.number("camera.edge_paths"));
  s.max_depth = int(p.number("path.max_depth"));
  s.rr_depth = int(p.number("path.rr_depth"));
  s.texture_filter = p.number("texture.filter") != 0;
  pixel_filter_from_name(p.text("filter_type"), s.filter_type);  // the table allows only names that exist
  s.filter_width = float(p.number("filter_width"));
  s.use_border = p.number("use_border") != 0;
  s.use_crop_to_border = p.number("use_crop_to_border") != 0;
  s.border_min_x = float(p.number("border_min_x"));
  s.border_max_x = float(p.number("border_max_x"));
  s.border_min_y = float(p.number("border_min_y"));
  s.border_max_y = float(p.number("border_max_y"));
  s.film_exposure = float(p.number("film_exposure"));
  s.use_pass_z = p.number("use_pass_z") != 0;
  s.use_pass_normal = p.number("use_pass_normal") != 0;
  s.use_pass_albedo = p.number("use_pass_albedo") != 0;
  PhotonParams& ph = s.photon;
  ph.count = int64_t(p.number("photon.count"));
  ph.q = float(p.number("photon.q"));
  ph.importance = p.number("photon.importance") != 0;
  ph.guide_emission = p.number("photon.guide_emission") != 0;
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
  ph.glossy_threshold = float(p.number("photon.glossy_threshold"));
  ph.retrace_spp = int(p.number("photon.retrace_spp"));
  const std::string retrace = p.text("photon.retrace_maps");
  ph.retrace_maps = retrace == "all" ? RetraceMaps::All : retrace == "none" ? RetraceMaps::None : RetraceMaps::Caustic;
  LightParams& l = s.light;
  strategy_from_name(p.text("light.sampler").c_str(), l.sampler);  // the table allows only names that exist
  l.shadow_rays = int(p.number("light.shadow_rays"));
  l.offset_rays = float(p.number("light.offset_rays"));
  l.biased = p.number("light.biased") != 0;
  l.query_radius = float(p.number("light.query_radius"));
  l.photons = int64_t(p.number("light.photons"));
  if (l.uses_photons() && !l.biased && float(l.shadow_rays) <= std::floor(l.offset_rays))
    throw Error(ErrorCode::InvalidArgument,
                "light.shadow_rays = " + std::to_string(l.shadow_rays) + " leaves no ray for the lights the photons found "
                "after light.offset_rays = " + std::to_string(int(l.offset_rays)) +
                "; raise light.shadow_rays, lower light.offset_rays or set light.biased");
  if (l.uses_photons() && l.photons == 0)
    throw Error(ErrorCode::InvalidArgument, "light.photons = 0: light.sampler " + std::string(strategy_name(l.sampler)) +
                                                " needs photons to find the lights (or use light.sampler power)");
  if (s.integrator == "photon" && ph.count == 0)
    throw Error(ErrorCode::InvalidArgument, "photon.count = 0: the photon integrator needs photons (or use integrator path)");
  if (s.spp == 0 && s.time_limit <= 0)
    throw Error(ErrorCode::InvalidArgument, "spp = 0 means 'until the time limit', but time_limit is 0");
  border_pixels(s);  // throws naming the border parameters that do not go together
  check_memory_budget(s);  // refused here, before anything is allocated
  return s;
}

}  // namespace lantern
