#!/usr/bin/env bash
# Installs the Debian 12 packages Lantern builds, tests and benchmarks with.
# Only what is missing is installed; nothing happens when all are present.
#   tools/install_deps.sh [--with-blender] [--with-fuzz]
set -euo pipefail
packages=(cmake g++ make pkg-config libembree-dev libtbb-dev libtinygltf-dev nlohmann-json3-dev
          libstb-dev libopenimageio-dev openimageio-tools libgtest-dev libcli11-dev
          python3-numpy python3-matplotlib python3-openimageio valgrind)
for option in "$@"; do
  case "$option" in
    --with-blender) packages+=(blender) ;;
    --with-fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;  # libFuzzer and the sanitizers' runtimes
    *) echo "install_deps.sh: unknown option $option" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "lantern: installing ${missing[*]}" >&2
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
