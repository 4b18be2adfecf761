// The paper's Figures 1, 2 and 4: stored photon positions seen from above
// (looking down -Y onto the XZ plane), global photons blue, caustic orange.
#pragma once
#include <string>

#include "photon/photon_tracer.h"

namespace lantern {

// Writes a `width`-pixel-wide image of the bounds' XZ extent (OpenImageIO).
void write_photon_top_view(const PhotonMaps& maps, Vec3 bounds_min, Vec3 bounds_max, int width, const std::string& path);

}  // namespace lantern
