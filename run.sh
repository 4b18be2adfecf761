#!/usr/bin/env bash
# Sets everything up (packages, build) and renders the default scene.
set -euo pipefail
root=$(cd "$(dirname "$0")" && pwd)
"$root/tools/install_deps.sh"
"$root/tools/build.sh" >&2
out="$root/build/cornell-glass.png"
"$root/build/bin/lantern" render "$root/scenes/cornell-glass.gltf" -o "$out" "$@"
echo "Rendered image: $out"
