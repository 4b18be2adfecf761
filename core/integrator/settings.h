// Typed render settings: the renderer's parameters (render/params.cpp), read
// once at commit (render/settings.h). Here, below render/, because the
// integrators read them.
#pragma once
#include <cstdint>
#include <string>

#include "light/light_params.h"

namespace lantern {

// photon.retrace_maps: which maps a render retraces as it goes.
enum class RetraceMaps { None, Caustic, All };

struct PhotonParams {
  int64_t count = 500000;
  float q = 0.25f;
  bool importance = true;
  bool guide_emission = true;
  int64_t importons = 0;  // 0: the pixel count
  int importon_neighbours = 32;
  float eps = 0.01f;
  bool eps_discard = false;
  int gather_rays = 1;
  int global_neighbours = 64, caustic_neighbours = 48;
  float max_radius = 0;  // 0: automatic, 5% of the scene's bounding radius
  bool visualize = false;
  bool precompute = true;
  float glossy_threshold = 0.5f;
  int retrace_spp = 0;  // samples per pixel per set of photon maps; 0: automatic
  RetraceMaps retrace_maps = RetraceMaps::Caustic;
};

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
  PhotonParams photon;
  LightParams light;
};

}  // namespace lantern
