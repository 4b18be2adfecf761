#!/usr/bin/env bash
# Runs every benchmark and writes its tables and figures under bench/results/.
# Benchmarks are programs, not tests: run them on a quiet machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install_deps.sh" --with-blender
"$root/tools/build.sh" >/dev/null
mkdir -p "$root/bench/results"
out="$root/bench/results/throughput.md"
{
  echo "# Ray throughput: Lantern path (full render) vs raw Embree rtcIntersect1/rtcOccluded1"
  echo
  echo "| scene | size | Lantern Mrays/s | raw Embree Mrays/s | Lantern / raw | note |"
  echo "|---|---|---|---|---|---|"
  for s in cornell-box cornell-glass rooms-10x10; do
    "$root/build/bin/ray_throughput" "$root/scenes/$s.gltf" --spp 64
  done
  echo
  "$root/build/bin/cancel_latency" "$root/scenes/cornell-glass.gltf" 20
} > "$out"
/usr/bin/python3 "$root/bench/equal_time.py" "$@"
cat "$out"
