#!/usr/bin/env bash
# Before/after of a change: two stripview binaries timed in turns, so that a shared machine's
# load hits both alike. A benchmark, not a test: it prints what it measured, never fails on a
# figure (BENCHMARKS.md keeps them).
#
#   bench/compare-builds.sh OLD_BINARY NEW_BINARY [ROUNDS]
#
# Per round and binary: `render` of the demo chain at 1280x720 (wall seconds), `video` of
# its first 0.5 s at 640x360 (wall seconds), and `bench --configs viewer,viewer-fine` on the
# 1000-plate demo (median frame ms, from its JSON). Prints the medians over the rounds and
# the ratio new / old.
set -euo pipefail
old=${1:?"usage: compare-builds.sh OLD NEW [ROUNDS]"}
new=${2:?"usage: compare-builds.sh OLD NEW [ROUNDS]"}
rounds=${3:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

seconds() {  # seconds COMMAND...: wall seconds of one run
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
viewerMs() {  # viewerMs BINARY CONFIG: median frame ms of a viewer config on the 1000-plate demo
  "$1" bench --json --configs "$2" --plates 1000 --tessellation default --frames 30 --budget 4 2>/dev/null |
    python3 -c "import json,sys; d=json.load(sys.stdin); print([r for r in d['results'] if r['config']==sys.argv[1]][0]['frame_ms']['median'])" "$2"
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

declare -A runs
for ((r = 0; r < rounds; ++r)); do
  for which in old new; do
    bin=${!which}
    runs[$which.render]+="$(seconds "$bin" render -o "$work/r.png")"$'\n'
    runs[$which.video]+="$(seconds "$bin" video --to 0.5 --width 640 --height 360 -o "$work/v.mp4")"$'\n'
    runs[$which.viewer]+="$(viewerMs "$bin" viewer)"$'\n'
    runs[$which.viewer-fine]+="$(viewerMs "$bin" viewer-fine)"$'\n'
  done
done
echo "load: $(cut -d' ' -f1-3 /proc/loadavg), $rounds rounds"
printf '| what | old | new | new / old |\n| --- | --- | --- | --- |\n'
for what in render video viewer viewer-fine; do
  o=$(printf '%s' "${runs[old.$what]}" | median)
  n=$(printf '%s' "${runs[new.$what]}" | median)
  unit=$([ "$what" = render ] || [ "$what" = video ] && echo s || echo "ms a frame")
  printf '| %s (%s) | %.3f | %.3f | %.2f |\n' "$what" "$unit" "$o" "$n" "$(echo "$n / $o" | bc -l)"
done
