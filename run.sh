#!/usr/bin/env bash
# Sets everything up (packages, build) and renders the default scene.
set -euo pipefail
root=$(cd "$(dirname "$0")" && pwd)
"$root/tools/install_deps.sh"
"$root/tools/build.sh" >&2
out="$root/build/cornell-glass.png"
# The photon integrator (the default) at 32 samples per pixel unless the caller
# says otherwise: about 13 s on 2 cores, preprocess included
if [[ $# -eq 0 ]]; then set -- --spp 32; fi
"$root/build/bin/lantern" render "$root/scenes/cornell-glass.gltf" -o "$out" "$@"
echo "Rendered image: $out"
