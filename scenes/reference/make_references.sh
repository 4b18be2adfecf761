#!/usr/bin/env bash
# Renders the Cycles references for every benchmark scene (shared/BENCHMARKS.md):
# two renders with different seeds per scene; their mean is the reference and
# half their difference's RMS is the reference's own noise.
#   scenes/reference/make_references.sh [THREADS]
# Output: scenes/reference/<scene>.seed1.exr and .seed2.exr (256x192).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
threads=${1:-0}
render() {  # scene samples
  for seed in 1 2; do
    blender -b --factory-startup --python "$here/render_cycles.py" -- \
      "$here/../$1.gltf" "$here/$1.seed$seed.exr" --width 256 --height 192 \
      --samples "$2" --seed "$seed" --threads "$threads" 2>&1 | grep LANTERN_CYCLES_RENDER_SECONDS \
      | sed "s/^/$1 seed $seed: /"
  done
}
render cornell-box 2048
render cornell-glass 2048
render door-slit 1024
render indirect-caustic 1024
# The many-light scenes at 8192: at 1024 the reference's own noise MSE was half
# of the photon integrator's measured error at 16 s (equal_time_many_lights.md).
# 8192 took 810-1340 s per render on this 2-core machine.
render rooms-10x10 8192
render occluded-lights 8192
render glossy-interior 1024
# Issue 39's scenes: 64 lamps in closed boxes (the hall's noise is the light
# tree's, as in the other many-light scenes), and a bulb's caustics through a
# glass cube, which Cycles finds only by BSDF rays that hit the 10 cm bulb.
render shop-hall 4096
render glass-cube 4096
