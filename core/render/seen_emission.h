// Pixels where the emission the camera sees directly varies: a lamp's
// edge, a roof against a bright sky. There a pixel's value jumps by the
// lamp's radiance between samples that land on either side, and the
// surfaces right beside a lamp are lit hardest and noisiest; on
// occluded-lights those 0.6% of the pixels held 35-65% of the photon
// integrator's squared error. The renderer traces camera.edge_paths
// samples per sample there (RenderJob; adaptive sampling decided before
// the first sample, so unbiased). Estimating only the seen emission apart
// with cheap extra rays was tried first: it adds variance wherever the
// emission and the rest are anti-correlated (glass against an emissive
// wall had zero variance and got 10% noise), and it left the lit
// surroundings' noise.
#pragma once
#include <atomic>
#include <cstdint>
#include <vector>

#include "math/vec.h"

namespace lantern {

class Camera;
class Scene;
struct RayCounter;
struct Ray;

// What `ray` sees emitted where it first lands: a lamp's radiance, or the
// world and the suns if it leaves the scene.
Vec3 seen_emission(const Scene& scene, const Ray& ray, RayCounter& counter);

// Pixels (row-major, width x height) whose seen emission varies: within the
// pixel, by four stratified rays, or against a neighbour's (an edge between
// two pixels the four rays missed). Empty when cancelled.
std::vector<uint8_t> seen_emission_edges(const Scene& scene, const Camera& camera, int width, int height,
                                         const std::atomic<bool>& cancel, RayCounter& counter);

// Paths per sample in the edge pixels: `most`, or fewer where edges cover
// much of the image (foliage against the sky), so that their extra paths
// stay within kEdgeShare of the image's pixels and a sample per pixel costs
// at most that much more. At least 2 while there are any.
constexpr double kEdgeShare = 0.35;
int paths_per_edge_pixel(const std::vector<uint8_t>& edges, int most);

}  // namespace lantern
