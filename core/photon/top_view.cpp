#include "photon/top_view.h"

#include <algorithm>
#include <cmath>

namespace lantern {

std::vector<float> photon_top_view(const PhotonMaps& maps, Vec3 lo, Vec3 hi, int width, int& height) {
  float ex = std::max(hi.x - lo.x, 1e-6f), ez = std::max(hi.z - lo.z, 1e-6f);
  height = std::max(1, int(width * ez / ex + 0.5f));
  std::vector<float> global(size_t(width) * height, 0), caustic(size_t(width) * height, 0);
  auto splat = [&](const KdTree<Photon>& map, std::vector<float>& counts) {
    for (const Photon& p : map.items()) {
      int x = int((p.pos[0] - lo.x) / ex * (width - 1) + 0.5f);
      int y = int((p.pos[2] - lo.z) / ez * (height - 1) + 0.5f);
      if (x >= 0 && y >= 0 && x < width && y < height) counts[size_t(y) * width + x] += 1;
    }
  };
  splat(maps.global, global);
  splat(maps.caustic, caustic);
  // Exposure: the 90th percentile of occupied pixels reaches ~0.7.
  std::vector<float> occupied;
  for (size_t i = 0; i < global.size(); ++i)
    if (global[i] + caustic[i] > 0) occupied.push_back(global[i] + caustic[i]);
  float ref = 1;
  if (!occupied.empty()) {
    std::nth_element(occupied.begin(), occupied.begin() + long(occupied.size() * 9 / 10), occupied.end());
    ref = occupied[occupied.size() * 9 / 10];
  }
  float k = 1.2f / ref;
  std::vector<float> rgba(size_t(width) * height * 4);
  for (size_t i = 0; i < global.size(); ++i) {
    float g = 1 - std::exp(-k * global[i]), c = 1 - std::exp(-k * caustic[i]);
    // linear values; the PNG writer applies sRGB
    rgba[4 * i + 0] = std::min(1.0f, 0.05f * g + 1.0f * c);
    rgba[4 * i + 1] = std::min(1.0f, 0.25f * g + 0.45f * c);
    rgba[4 * i + 2] = std::min(1.0f, 1.0f * g + 0.05f * c);
    rgba[4 * i + 3] = 1;
  }
  return rgba;
}

}  // namespace lantern
