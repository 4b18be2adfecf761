#!/usr/bin/env bash
# Leaks and memory errors under valgrind (issue 6): the C API soak for a few
# renders (path and photon, every light sampler: each preprocess runs) in one
# process. LeakSanitizer covers the whole test suite (./test.sh --sanitize);
# this is the independent second opinion. Writes bench/results/valgrind.txt.
#   bench/valgrind.sh [RENDERS]   (default 6; about 10 minutes on 2 cores)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
renders=${1:-6}
command -v valgrind >/dev/null || { echo "valgrind.sh: install valgrind (apt-get install valgrind)" >&2; exit 2; }
out="$root/bench/results/valgrind.txt"
stub="$root/build/libvalgrind_hwy_stub.so"
g++ -shared -fPIC -O2 -o "$stub" "$root/bench/valgrind_hwy_stub.cpp"
# Embree and TBB keep thread-local pools until exit ("still reachable"); only
# definite and indirect leaks and invalid accesses count as failures.
set +e
LD_PRELOAD="$stub" valgrind --leak-check=full --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect \
  --error-exitcode=3 "$root/build/bin/soak" "$root/scenes/cornell-glass.gltf" "$renders" > /dev/null 2> "$root/build/valgrind.log"
rc=$?
set -e
{
  echo "valgrind $(valgrind --version | sed 's/valgrind-//') on build/bin/soak scenes/cornell-glass.gltf $renders (exit $rc; 3 = errors found)"
  grep -E "ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|still reachable|Invalid|uninitialised" "$root/build/valgrind.log" | sed 's/^==[0-9]*== //'
} > "$out"
cat "$out"
exit $rc
