#!/usr/bin/env bash
# Where a path-traced ray's instructions go (issue 2's throughput target):
# callgrind counts every instruction of a `path` render, and this splits the
# render loop's into Embree's (rtcIntersect1 / rtcOccluded1, inclusive) and
# Lantern's own (sampling, shading, light selection, film). Unlike seconds,
# the counts are the same on every run, so they show what a change to the
# shading code saves on a machine too noisy to time it. At equal speed per
# instruction, Lantern's rays per second reach 50% of raw Embree's where
# its own instructions per ray are at most Embree's.
#   bench/ray_instructions.sh   (~2 min on 2 cores; writes bench/results/ray_instructions.md)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
command -v valgrind >/dev/null || { echo "ray_instructions.sh: install valgrind (apt-get install valgrind)" >&2; exit 2; }
out="$root/bench/results/ray_instructions.md"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# libhwy (under OpenImageIO) probes the CPU with an instruction valgrind lacks.
stub="$tmp/libvalgrind_hwy_stub.so"
g++ -shared -fPIC -O2 -o "$stub" "$root/bench/valgrind_hwy_stub.cpp"
{
  echo "# Instructions per ray: Lantern's own against Embree's"
  echo
  echo "callgrind on build/bin/lantern, integrator path, 128x96 16 spp, one thread (bench/ray_instructions.sh)."
  echo "Embree's: rtcIntersect1 and rtcOccluded1, inclusive. Lantern's: the render loop's (tile tasks), less Embree's."
  echo "Counted inside the render loop only; rays: the render's statistics less the edge probe's (4 a pixel, traced before the loop). Embree runs the kernels it picks for the CPU valgrind reports."
  echo
  echo "| scene | rays | Embree instructions / ray | Lantern's own instructions / ray | Lantern / Embree |"
  echo "|---|---|---|---|---|"
  for s in cornell-box cornell-glass; do
    # Counted only inside the render loop: the edge probe and the loading stay out.
    LD_PRELOAD="$stub" valgrind --tool=callgrind --callgrind-out-file="$tmp/$s.cg" \
      --toggle-collect='*preprocess_and_render()::{lambda(tbb::detail::d1::blocked_range<int> const&)#1}::operator()*' \
      "$root/build/bin/lantern" render \
      "$root/scenes/$s.gltf" -o "$tmp/$s.exr" --integrator path --width 128 --height 96 --spp 16 --threads 1 -q \
      --stats-json "$tmp/$s.json" 2>/dev/null
    callgrind_annotate --inclusive=yes --threshold=100 "$tmp/$s.cg" > "$tmp/$s.txt" 2>/dev/null
    /usr/bin/python3 - "$s" "$tmp/$s.txt" "$tmp/$s.json" <<'EOF'
import json, re, sys
scene, listing, stats = sys.argv[1], open(sys.argv[2]).read().splitlines(), json.load(open(sys.argv[3]))
def inclusive(pattern):
    best = 0
    for line in listing:
        m = re.match(r"\s*([\d,]+)\s", line)
        if m and re.search(pattern, line):
            best = max(best, int(m.group(1).replace(",", "")))
    return best
embree = inclusive(r"rtcIntersect1 ") + inclusive(r"rtcOccluded1 ")
loop = inclusive(r"preprocess_and_render\(\)::\{lambda\(tbb::detail::d1::blocked_range<int> const&\)#1\}::operator\(\)")
# The statistics' rays include the seen-emission edge probe's (4 a pixel,
# camera.edge_paths 8 by default), traced before the loop.
rays = stats["rays"] - 4 * 128 * 96
if not (embree and loop and rays):
    sys.exit("ray_instructions: no counts for %s (embree %d, loop %d, rays %d)" % (scene, embree, loop, rays))
own = loop - embree
print("| %s | %d | %.0f | %.0f | %.2f |" % (scene, rays, embree / rays, own / rays, own / embree))
EOF
  done
} > "$out"
cat "$out"
