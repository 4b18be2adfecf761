#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/, ASan + UBSan) and runs
# each for SECONDS (default 60) from the seed corpus in tests/fuzz/corpus/.
# A crash fails the run and leaves the input as build-fuzz/tests/fuzz/crash-*:
# fix it, then move it into tests/fuzz/corpus/<target>/ as a regression test.
#   tools/fuzz.sh [SECONDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLANTERN_FUZZ=ON -DFUZZ_SECONDS="$seconds" >/dev/null
cmake --build "$root/build-fuzz" -j "$(nproc)" --target fuzz_gltf fuzz_capi
cd "$root/build-fuzz"
ctest --output-on-failure -L fuzz -j 2 --timeout $((seconds + 300))
