#!/usr/bin/env bash
# The X11 viewer in a real window under Xvfb (run by ctest through xvfb-run):
#  1. `view --frames 5 --screenshot` (read back from the window's framebuffer) of a paused
#     time matches the headless `render` of the same view (same camera fit, same size, one
#     sample: the window has no multisampling) within a tolerance;
#  2. keys typed by a real X client (xdotool) change the viewer: '+' doubles the zoom, 'q' quits.
# usage: view_x11_test.sh STRIPVIEW COMPARE_TOOL
set -euo pipefail
stripview=$1
compare=$2
work=$(mktemp -d)
trap 'rm -rf "$work"; [ -n "${viewer:-}" ] && kill "$viewer" 2>/dev/null || true' EXIT
passed=0
failed=0
check() { if "$@"; then passed=$((passed + 1)); else echo "FAIL: $*"; failed=$((failed + 1)); fi; }

# 1. window screenshot vs headless render
"$stripview" view --paused --time 0.5 --frames 5 --width 480 --height 270 --screenshot "$work/window.png"
"$stripview" render --time 0.5 --width 480 --height 270 --samples 1 -o "$work/headless.png"
check "$compare" "$work/headless.png" "$work/window.png" 24 0.01

# 2. keys from a real X client
"$stripview" view --paused --frames 100000 --width 320 --height 180 --verbose > "$work/keys.log" 2>&1 &
viewer=$!
if xdotool search --sync --name "stripview" > "$work/wid" 2>/dev/null; then
  wid=$(head -n 1 "$work/wid")
  sleep 1
  xdotool key --window "$wid" plus
  sleep 2
  xdotool key --window "$wid" e
  sleep 2
  xdotool key --window "$wid" q
fi
for _ in $(seq 1 60); do kill -0 "$viewer" 2>/dev/null || break; sleep 1; done
check grep -q "zoom 200" "$work/keys.log"
check grep -q "simplified" "$work/keys.log"
check grep -q "quit" "$work/keys.log"
if kill -0 "$viewer" 2>/dev/null; then echo "FAIL: the viewer did not quit on 'q'"; failed=$((failed + 1)); fi
viewer=""
[ "$failed" -eq 0 ] || cat "$work/keys.log"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
