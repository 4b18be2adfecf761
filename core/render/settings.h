// Typed render settings, read once from the renderer's ParamSet at commit.
#pragma once
#include <cstdint>
#include <string>

#include "render/params.h"

namespace lantern {

struct RenderSettings {
  std::string integrator = "path";
  int width = 640, height = 480;
  int spp = 16;             // 0: until time_limit
  double time_limit = 0;    // seconds; 0: none
  uint32_t seed = 0;
  int threads = 0;
  int max_depth = 32;
  int rr_depth = 3;

  static RenderSettings from(const ParamSet& p);  // throws on inconsistent values
};

}  // namespace lantern
