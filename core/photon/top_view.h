// The paper's Figures 1, 2 and 4: stored photon positions seen from above
// (looking down -Y onto the XZ plane), global photons blue, caustic orange.
#pragma once
#include <vector>

#include "photon/photon_tracer.h"

namespace lantern {

// A `width`-pixel-wide picture of the bounds' XZ extent, linear RGBA rows
// from -Z down; its height (from the extent's aspect) into `height`.
std::vector<float> photon_top_view(const PhotonMaps& maps, Vec3 bounds_min, Vec3 bounds_max, int width, int& height);

}  // namespace lantern
