#!/usr/bin/env bash
# The bench programs meet bad input as the `lantern` command does: one line
# naming the program and the problem and a non-zero exit, never an abort
# (before, a missing scene or `--help` ended in std::terminate). They run
# nothing long here: each fails at its arguments or at loading the scene.
#   bench_bad_input_test.sh BIN_DIR
set -u
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/expect.sh"

printf 'not json at all' > "$tmp/garbage.gltf"
for b in ray_throughput cancel_latency photon_share soak; do
  expect 0 "Usage: $b" -- "$bin/$b" --help
  expect 1 "^$b: cannot open '$tmp/nope.gltf'" -- "$bin/$b" "$tmp/nope.gltf"
  expect 1 "^$b: cannot load glTF" -- "$bin/$b" "$tmp/garbage.gltf"
  expect "10[5-9]" "scene is required" -- "$bin/$b"
done
expect "10[5-9]" "not in range" -- "$bin/ray_throughput" "$tmp/nope.gltf" --spp lots
expect "10[5-9]" "not expected" -- "$bin/ray_throughput" "$tmp/nope.gltf" --bogus 3
expect "10[5-9]" "not in range" -- "$bin/cancel_latency" "$tmp/nope.gltf" 0
expect "10[5-9]" "not in range" -- "$bin/photon_share" "$tmp/nope.gltf" 1000 2.5
expect "10[5-9]" "not in|clamp" -- "$bin/photon_share" "$tmp/nope.gltf" 1000 0.01 smear
expect "10[5-9]" "not in range" -- "$bin/soak" "$tmp/nope.gltf" -4
# Built only where libnanoflann-dev is installed (bench/run_all.sh installs it).
if [[ -x "$bin/kdtree_vs_nanoflann" ]]; then
  expect 0 "Usage: kdtree_vs_nanoflann" -- "$bin/kdtree_vs_nanoflann" --help
  expect 1 "^kdtree_vs_nanoflann: cannot open" -- "$bin/kdtree_vs_nanoflann" "$tmp/nope.gltf"
fi
expect 0 "Usage: scale_mesh" -- "$bin/scale_mesh" --help
expect "10[5-9]" "not in range" -- "$bin/scale_mesh" lots
expect "10[5-9]" "not in range" -- "$bin/scale_mesh" 1

expect_summary
