// Typed render settings, read once from the renderer's ParamSet at commit.
#pragma once
#include <cstdint>
#include <string>

#include "render/params.h"

namespace lantern {

struct PhotonParams {
  int64_t count = 500000;
  float q = 0.25f;
  bool importance = true;
  int64_t importons = 0;  // 0: the pixel count
  int importon_neighbours = 32;
  float eps = 1e-4f;
  bool eps_discard = false;
  int gather_rays = 4;
  int global_neighbours = 64, caustic_neighbours = 48;
  float max_radius = 0;  // 0: automatic, 5% of the scene's bounding radius
  bool visualize = false;
  bool precompute = true;
};

struct RenderSettings {
  std::string integrator = "path";
  int width = 640, height = 480;
  int spp = 16;             // 0: until time_limit
  double time_limit = 0;    // seconds; 0: none
  uint32_t seed = 0;
  int threads = 0;
  int max_depth = 32;
  int rr_depth = 3;
  PhotonParams photon;

  static RenderSettings from(const ParamSet& p);  // throws on inconsistent values
};

}  // namespace lantern
