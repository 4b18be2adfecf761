// The memory a render will need, estimated from its settings before anything
// is allocated, and checked against `memory_limit` (default: 3/4 of this
// machine's memory): a render that would not fit is refused with an error
// that names what to lower, never killed by the out-of-memory killer.
// (Scene content is checked against physical memory alone: util/memory.h.)
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "util/memory.h"

namespace lantern {

struct RenderSettings;

struct MemoryItem {
  std::string what;       // "photon maps", ...
  std::string parameter;  // what to lower: "photon.count", ...
  double bytes;
};

// The large allocations of a render with these settings (the scene is
// already allocated when a render starts and is not counted).
std::vector<MemoryItem> memory_estimate(const RenderSettings& s);

// The budget in bytes: memory_limit, or 3/4 of physical memory when it is 0.
double memory_budget(const RenderSettings& s);

// Throws Error(OutOfMemory) when the estimate, plus the scene's bytes when
// the render starts, exceeds the budget.
void check_memory_budget(const RenderSettings& s, double scene_bytes = 0);

}  // namespace lantern
