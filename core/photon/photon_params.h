// The photon.* parameters as the photon integrator reads them, with their
// defaults: declared here once; the renderer's parameter table
// (render/params.cpp) and the photon pass's own settings take them from here.
#pragma once
#include <cstdint>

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

// The parameter's spelling of a choice ("caustic"), and all of them as the
// parameter table lists them.
inline const char* retrace_maps_name(RetraceMaps r) {
  return r == RetraceMaps::All ? "all" : r == RetraceMaps::None ? "none" : "caustic";
}
inline const char* retrace_maps_choices() { return "none|caustic|all"; }

}  // namespace lantern
