#include "render/memory_budget.h"

#include <algorithm>
#include <cstdio>

#include "render/border.h"
#include "render/film.h"
#include "integrator/settings.h"
#include "util/error.h"

namespace lantern {

std::vector<MemoryItem> memory_estimate(const RenderSettings& s) {
  const double pixels = double(s.width) * double(s.height);
  std::vector<MemoryItem> items;
  // the film's sums and counts (the render border's pixels alone), and one
  // RGBA float copy of the image a host reads back
  const PixelRect border = border_pixels(s);
  const double delivered = s.use_crop_to_border ? border.area() : pixels;
  items.push_back({"image of " + std::to_string(s.width) + " x " + std::to_string(s.height), "width and height",
                   double(Film::bytes_for(1, 1)) * border.area() + 16 * delivered});
  if (s.use_pass_z || s.use_pass_normal || s.use_pass_albedo)
    items.push_back({"first-hit passes", "use_pass_z, use_pass_normal, use_pass_albedo", double(kPassFloats * sizeof(double)) * border.area()});
  if (s.integrator == "photon") {
    const PhotonParams& p = s.photon;
    // Planning figures, measured on the benchmark scenes and rounded up:
    // about two 24-byte records per trajectory while tracing (chunk buffers
    // and the final arrays overlap once), plus cache sites and kd-tree axes.
    items.push_back({"photon maps", "photon.count", double(p.count) * 64});
    if (p.importance) {
      // Per importon path: door-slit deposits 3.4 importons (the most of the
      // benchmark scenes), 124 B of importon map per path, measured; the
      // radiance cache sits at every importon: 57 B each, and 24 B each
      // while its sites are gathered.
      // Automatic importons follow the pixel count, so then the image size is
      // what the user should lower.
      const double paths = p.importons > 0 ? double(p.importons) : pixels;
      const std::string lower = p.importons > 0 ? "photon.importons" : "width and height (photon.importons follows them)";
      items.push_back({"importon map", lower, paths * 128});
      items.push_back({"radiance cache", lower, paths * 288});
    }
  }
  if (s.light.uses_photons())
    items.push_back({"light-id photons", "light.photons", double(s.light.photons) * 72});  // record + site + decoded copy
  return items;
}

double memory_budget(const RenderSettings& s) {
  return s.memory_limit > 0 ? s.memory_limit : 0.75 * double(physical_memory_bytes());
}

void check_memory_budget(const RenderSettings& s, double scene_bytes) {
  std::vector<MemoryItem> items = memory_estimate(s);
  if (scene_bytes > 0) items.push_back({"the scene", "the scene's size", scene_bytes});
  double total = 0;
  for (const MemoryItem& i : items) total += i.bytes;
  const double budget = memory_budget(s);
  if (total <= budget) return;
  const MemoryItem& big = *std::max_element(items.begin(), items.end(),
                                            [](const MemoryItem& a, const MemoryItem& b) { return a.bytes < b.bytes; });
  throw Error(ErrorCode::OutOfMemory,
              "this render would need about " + human_bytes(total) + " (" + big.what + ": " + human_bytes(big.bytes) + "), more than " +
                  (s.memory_limit > 0 ? "memory_limit (" : "3/4 of this machine's memory (") + human_bytes(budget) +
                  "): lower " + big.parameter + (s.memory_limit > 0 ? " or raise memory_limit" : ""));
}

}  // namespace lantern
