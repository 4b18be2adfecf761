// Typed render settings: the renderer's parameters (render/params.cpp), read
// once at commit (render/settings.h). Here, below render/, because the
// integrators read them.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "light/light_params.h"
#include "photon/photon_params.h"
#include "sample/pixel_filter.h"
#include "scene/scene_desc.h"

namespace lantern {

struct RenderSettings {
  std::string integrator = "photon";
  int width = 640, height = 480;
  int spp = 16;             // 0: until time_limit
  double time_limit = 0;    // seconds; 0: none
  uint32_t seed = 0;
  int threads = 0;
  double memory_limit = 0;  // bytes; 0: 3/4 of physical memory
  int edge_paths = 8;    // camera.edge_paths
  int max_depth = 32;
  int rr_depth = 3;
  bool texture_filter = true;  // texture footprints (Integrator::set_texture_footprint)
  // A box of 1 pixel, not Blender's Blackman-Harris of 1.5: what Lantern has
  // always rendered, and what the comparisons with Cycles set Cycles to.
  PixelFilterType filter_type = PixelFilterType::Box;
  float filter_width = 1.0f;  // pixels
  // Blender's render border: fractions of the frame, y from its bottom
  // (render/border.h turns them into pixels). Without crop the image keeps the
  // frame's size and only the border is rendered.
  bool use_border = false, use_crop_to_border = false;
  float border_min_x = 0, border_max_x = 1, border_min_y = 0, border_max_y = 1;
  float film_exposure = 1.0f;
  // First-hit passes (render/passes.h): Blender's use_pass_z and
  // use_pass_normal, and the denoiser's albedo.
  bool use_pass_z = false, use_pass_normal = false, use_pass_albedo = false;  // Cycles' film_exposure: a linear scale of the image (render/film.h)
  PhotonParams photon;
  LightParams light;
  std::optional<CameraDesc> camera;  // the host's camera for this render (ltnRendererSetCamera); none: the scene's
};

}  // namespace lantern
