#!/usr/bin/env bash
# The `lantern` command meets bad input with a clear message and a non-zero
# exit, never a crash (exit codes >= 128 would be signals).
#   bad_input_test.sh LANTERN_BINARY SCENES_DIR
set -u
lantern=$1
scenes=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/expect.sh"

printf '{"asset": {"version": "2.0"' > "$tmp/broken.gltf"
printf 'not json at all' > "$tmp/garbage.gltf"
printf 'glTF\x02\x00\x00\x00\xff\xff\x00\x00' > "$tmp/truncated.glb"
cat > "$tmp/nolights.gltf" <<'JSON'
{"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],
"bufferViews":[{"buffer":0,"byteLength":36}],
"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]}
JSON
cat > "$tmp/missingbin.gltf" <<'JSON'
{"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],
"bufferViews":[{"buffer":0,"byteLength":36}],
"buffers":[{"byteLength":36,"uri":"missing.bin"}]}
JSON

ok="$scenes/cornell-box.gltf"
expect 1 "cannot open" -- "$lantern" render "$tmp/nope.gltf" -o "$tmp/o.png"
expect 1 "cannot load glTF" -- "$lantern" render "$tmp/broken.gltf" -o "$tmp/o.png"
expect 1 "cannot load glTF" -- "$lantern" render "$tmp/garbage.gltf" -o "$tmp/o.png"
expect 1 "cannot load glTF" -- "$lantern" render "$tmp/truncated.glb" -o "$tmp/o.png"
expect 1 "missing.bin|cannot load" -- "$lantern" render "$tmp/missingbin.gltf" -o "$tmp/o.png"
expect 0 "no lights" -- "$lantern" render "$tmp/nolights.gltf" -o "$tmp/black.png" --spp 1 --width 8
expect 1 "unknown parameter 'bogus'" -- "$lantern" render "$ok" -o "$tmp/o.png" --set bogus=1
expect 1 "expects a number" -- "$lantern" render "$ok" -o "$tmp/o.png" --set spp=lots
expect 1 "outside" -- "$lantern" render "$ok" -o "$tmp/o.png" --set path.max_depth=-3
expect 1 "name=value" -- "$lantern" render "$ok" -o "$tmp/o.png" --set spp
expect 1 "unknown integrator|not one of" -- "$lantern" render "$ok" -o "$tmp/o.png" --integrator magic
# An unknown format is refused before the render: this one would take hours.
expect 1 "cannot write '$tmp/o.unknownext': no image format for extension '.unknownext'" -- timeout 60 "$lantern" render "$ok" -o "$tmp/o.unknownext" --spp 100000 --width 4096 --height 4096
expect 1 "no image format for extension '.unknownext'" -- timeout 60 "$lantern" photons "$ok" --top-view "$tmp/t.unknownext"
# Outputs are checked before rendering (these messages come only from that check).
expect 1 "the directory '$tmp/nodir' does not exist" -- "$lantern" render "$ok" -o "$tmp/nodir/o.png" --spp 1 --width 8
expect 1 "is a directory: name a file in it" -- "$lantern" render "$ok" -o "$tmp" --spp 1 --width 8
expect 1 "has no extension" -- "$lantern" render "$ok" -o "$tmp/image" --spp 1 --width 8
expect 1 "the directory '$tmp/nodir' does not exist" -- "$lantern" render "$ok" -o "$tmp/o.png" --stats-json "$tmp/nodir/s.json"
expect 1 "the directory '$tmp/nodir' does not exist" -- "$lantern" photons "$ok" --top-view "$tmp/nodir/t.png"
expect 1 "is a directory, not a glTF file" -- "$lantern" render "$tmp" -o "$tmp/o.png"
expect 1 "no camera named" -- "$lantern" render "$ok" -o "$tmp/o.png" --camera Nope
expect 2 "needs a SCENE" -- "$lantern" render -o "$tmp/o.png"
expect 2 "--time 0 sets no time limit" -- "$lantern" render "$ok" -o "$tmp/o.png" --time 0
expect 0 "1 spp" -- "$lantern" render "$ok" -o "$tmp/o.png" --time 0 --spp 1 --width 8
# CLI11's argument errors exit 105-109; the bounds are the C API's parameter ranges.
expect "10[5-9]" "--width: Value -5 not in range 1 to 1048576" -- "$lantern" render "$ok" -o "$tmp/o.png" --width -5
expect "10[5-9]" "--spp: Value -1 not in range 0 to" -- "$lantern" render "$ok" -o "$tmp/o.png" --spp -1
expect "10[5-9]" "--seed: Value x not in range 0 to 4294967295" -- "$lantern" render "$ok" -o "$tmp/o.png" --seed x
expect 0 "spp" -- "$lantern" render --help-params
expect 0 "triangles" -- "$lantern" info "$ok"
expect 0 "1 x 1" -- "$lantern" render "$ok" -o "$tmp/tiny.exr" --spp 1 --width 1 --height 1

expect_summary
