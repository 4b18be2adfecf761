#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/, ASan + UBSan) and runs
# them from the seed corpus in tests/fuzz/corpus/.
#   tools/fuzz.sh [SECONDS]           each target for SECONDS (default 60), as ./test.sh does
#   tools/fuzz.sh --runs N [WORKDIR]  long offline runs (issue 6): both targets at once,
#                                     one per core, until each has executed N inputs
# A crash fails the run and leaves the input as crash-* (build-fuzz/tests/fuzz/
# for short runs, WORKDIR/<target>/ for long ones): fix it, then move it into
# tests/fuzz/corpus/<target>/ as a regression test.
#
# A long run copies each executable and liblantern.so into WORKDIR (default
# /tmp/lantern-fuzz) before it starts, so rebuilding meanwhile cannot change
# what is being fuzzed; the inputs it finds stay in WORKDIR/<target>/corpus
# and a later run continues from them. It ends with one table row per target:
# commit, binary checksums, executions, rate, peak memory and crashes.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=""
if [[ "${1:-}" == "--runs" ]]; then
  runs=${2:?"--runs needs a count"}
  work=${3:-/tmp/lantern-fuzz}
  seconds=60
else
  seconds=${1:-60}
fi
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLANTERN_FUZZ=ON -DFUZZ_SECONDS="$seconds" >/dev/null
cmake --build "$root/build-fuzz" -j "$(nproc)" --target fuzz_gltf fuzz_capi

if [[ -z "$runs" ]]; then
  cd "$root/build-fuzz"
  ctest --output-on-failure -L fuzz -j 2 --timeout $((seconds + 300))
  exit
fi

commit=$(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet HEAD -- core capi tests/fuzz || echo "+changes")
declare -A max_len
for t in gltf capi; do
  max_len[$t]=$(awk -v t="$t" '$1 == t { print $2 }' "$root/tests/fuzz/max_len.txt")
  [[ -n "${max_len[$t]}" ]] || { echo "tests/fuzz/max_len.txt has no line for $t" >&2; exit 1; }
done
for t in gltf capi; do
  dir="$work/$t"
  mkdir -p "$dir/corpus"
  rm -f "$dir/fuzz_$t" "$dir"/liblantern.so*
  cp -a "$root/build-fuzz/bin/fuzz_$t" "$root"/build-fuzz/lib/liblantern.so* "$dir/"
  (cd "$dir"
   start=$(date +%s)
   if LD_LIBRARY_PATH="$dir" ./"fuzz_$t" -runs="$runs" -timeout=20 -rss_limit_mb=4096 -max_len="${max_len[$t]}" \
        -print_final_stats=1 corpus "$root/tests/fuzz/corpus/$t" >log.txt 2>&1; then
     echo 0 >exit_code
   else
     echo $? >exit_code
   fi
   echo $(($(date +%s) - start)) >seconds) &
  echo "fuzz_$t: $runs executions, log in $dir/log.txt"
done
wait

status=0
echo
echo "| target | code | fuzz binary md5 | liblantern.so md5 | executions | exec/s | peak RSS MB | wall s | crashes |"
echo "|---|---|---|---|---|---|---|---|---|"
for t in gltf capi; do
  dir="$work/$t"
  final_stat() { grep -m1 "stat::$1:" "$dir/log.txt" | awk '{print $2}'; }
  crashes=$(find "$dir" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  [[ "$(cat "$dir/exit_code")" == 0 && "$crashes" == 0 ]] || status=1
  lib=$( [[ $t == capi ]] && md5sum "$dir"/liblantern.so.*.*.* | cut -c1-8 || echo "- (static core)")
  echo "| fuzz_$t | $commit | $(md5sum "$dir/fuzz_$t" | cut -c1-8) | $lib | $(final_stat number_of_executed_units) |" \
       "$(final_stat average_exec_per_sec) | $(final_stat peak_rss_mb) | $(cat "$dir/seconds") | $crashes (exit $(cat "$dir/exit_code")) |"
done
exit $status
