#!/usr/bin/env bash
# Creates the Python virtual environments the tests and benchmarks use, one
# per requirements file, from PyPI with every version pinned:
#   tools/python_envs.sh bpy-4.2 bpy-5.0   ->  .venv/bpy-4.2, .venv/bpy-5.0
# (tools/requirements/NAME.txt). An environment already made from the same
# file is kept; pip's own error stops the script when a package cannot be had.
# The interpreter is python3 on PATH (3.11, the version bpy's wheels are built
# for), not Debian's /usr/bin/python3.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
for name in "$@"; do
  req="$root/tools/requirements/$name.txt"
  venv="$root/.venv/$name"
  [[ -f "$req" ]] || { echo "python_envs.sh: no $req" >&2; exit 2; }
  if [[ -f "$venv/requirements.txt" ]] && cmp -s "$req" "$venv/requirements.txt"; then
    continue
  fi
  echo "lantern: creating $venv from tools/requirements/$name.txt" >&2
  rm -rf "$venv"
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check --no-deps -r "$req" >&2
  cp "$req" "$venv/requirements.txt"  # the stamp: made from this file
done
