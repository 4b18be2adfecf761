#!/usr/bin/env bash
# Sets everything up (packages including Blender for the Cycles checks, build)
# and runs every test. Exits non-zero on any failure.
set -euo pipefail
root=$(cd "$(dirname "$0")" && pwd)
"$root/tools/install_deps.sh" --with-blender
"$root/tools/build.sh"
cd "$root/build"
ctest --output-on-failure -j 2 --timeout 900
