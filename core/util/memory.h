// Physical memory, and the check that refuses scene content too large for
// it before it is allocated (scenes exist before any renderer and its
// memory_limit). The render's own budget is render/memory_budget.h.
#pragma once
#include <cstddef>
#include <string>

namespace lantern {

size_t physical_memory_bytes();

// Throws Error(OutOfMemory) when `bytes` alone would pass 3/4 of physical
// memory: mesh buffers, glTF accessors, the scene's arrays. `what` names the
// allocation, `lower` what to make smaller.
void check_scene_allocation(double bytes, const std::string& what, const std::string& lower);

// Planning figures for a scene's own arrays and Embree's BVH, measured with
// bench/scale.py (10M triangles: about 170 bytes per triangle) and rounded.
// Per vertex: position, normal, two uv sets, and a tangent where normal maps need one.
constexpr double kSceneBytesPerTriangle = 160, kSceneBytesPerVertex = 52;

// "1.5 GiB", "300.0 MiB": sizes as the messages above give them.
std::string human_bytes(double bytes);

}  // namespace lantern
