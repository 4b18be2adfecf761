#!/usr/bin/env bash
# Sets everything up (packages including Blender for the Cycles checks, build)
# and runs every test. Exits non-zero on any failure.
#   ./test.sh              the Release build and every test
#     (then the two libFuzzer targets for a minute each, tools/fuzz.sh)
#   ./test.sh --sanitize   the suite again under AddressSanitizer + UBSan (+ leak checks), in build-asan/
set -euo pipefail
root=$(cd "$(dirname "$0")" && pwd)
"$root/tools/install_deps.sh" --with-blender --with-fuzz
if [[ "${1:-}" == "--sanitize" ]]; then
  flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS="$flags" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" >/dev/null
  cmake --build "$root/build-asan" -j "$(nproc)"
  cd "$root/build-asan"
  # Blender (the Cycles check, the add-on) is not ours to instrument; everything else runs.
  ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --output-on-failure -j 2 --timeout 900 -E "cycles_crosscheck|blender_addon"
  exit 0
fi
# Today's Blender from PyPI (bpy: 4.2 LTS and the newest for python3), for the
# add-on suite; before the build, whose configure registers a test per environment.
"$root/tools/python_envs.sh" bpy-4.2 bpy-5.0
"$root/tools/build.sh"
cd "$root/build"
ctest --output-on-failure -j 2 --timeout 1200
"$root/tools/fuzz.sh" 60
