#!/usr/bin/env bash
# The X11 viewer in a real window under Xvfb (run by ctest through xvfb-run):
#  1. `view --frames 5 --screenshot` (read back from the window's framebuffer) of a paused
#     time matches the headless `render` of the same view (same camera fit, same size) within a
#     tolerance: 4 samples, as the viewer antialiases the window's picture at rest on llvmpipe
#     (settings aa=auto), and with --aa off one sample (the window has no multisampling);
#  2. keys typed by a real X client (xdotool) change the viewer: '+' doubles the zoom, 't' tracks
#     the picked plate, 'v' records the chain as an MP4 (ffprobe: codec, size, frames), 'q' quits.
# usage: view_x11_test.sh STRIPVIEW COMPARE_TOOL
set -euo pipefail
stripview=$(realpath "$1")
compare=$2
work=$(mktemp -d)
trap 'rm -rf "$work"; [ -n "${viewer:-}" ] && kill "$viewer" 2>/dev/null || true' EXIT
passed=0
failed=0
check() { if "$@"; then passed=$((passed + 1)); else echo "FAIL: $*"; failed=$((failed + 1)); fi; }

# 1. window screenshot vs headless render
"$stripview" view --paused --time 0.5 --frames 5 --width 480 --height 270 --screenshot "$work/window.png"
"$stripview" render --time 0.5 --width 480 --height 270 -o "$work/headless.png"
check "$compare" "$work/headless.png" "$work/window.png" 24 0.01
# The screenshot is the still picture of the state whatever the window's own antialiasing
# (aa is the window's frames'): render's, one picture per state.
"$stripview" view --paused --time 0.5 --frames 5 --width 480 --height 270 --aa off --screenshot "$work/window-1.png"
check "$compare" "$work/headless.png" "$work/window-1.png" 24 0.01

# 2. keys and a click from a real X client; each waits for the viewer's answer in its log.
#    A close-up (--focus), so the middle of the window is on a plate.
answered() {  # PATTERN [SECONDS]: true once the log has it (30 s by default)
  for _ in $(seq 1 $((${2:-30} * 5))); do grep -q "$1" "$work/keys.log" && return 0; sleep 0.2; done
  echo "no '$1' in the viewer's log"; return 1
}
(cd "$work" && exec "$stripview" view --paused --frames 1000000 --width 320 --height 180 --focus 500:509 --zoom 100 --verbose) \
  > "$work/keys.log" 2>&1 &
viewer=$!
if timeout 60 xdotool search --sync --name "stripview" > "$work/wid" 2>/dev/null && answered "showing demo"; then
  wid=$(head -n 1 "$work/wid")
  xdotool key --window "$wid" plus
  check answered "zoom 200"
  xdotool key --window "$wid" e
  check answered "simplified"
  xdotool mousemove --window "$wid" 160 90 click 1
  check answered "^plate [0-9]* (pitch [0-9.]* mm): strain"
  xdotool key --window "$wid" w
  check answered "wrote stripview-1.view: zoom=200&.*&mode=simplified&.*&focus=500:509&pick=[0-9]"
  xdotool key --window "$wid" t
  check answered "^tracking plate [0-9]*$"
  xdotool key --window "$wid" v
  check answered "wrote stripview-2.mp4" 600
  xdotool key --window "$wid" q
  check answered "quit"
else
  check false "the viewer window did not show"
fi
for _ in $(seq 1 60); do kill -0 "$viewer" 2>/dev/null || break; sleep 1; done
# The saved view opens in render as the window showed it: the plate picked there is highlighted.
check "$stripview" render --state "@$work/stripview-1.view" --width 320 --height 180 -o "$work/saved.png"
# The recording: the demo's 0 .. 1.983 s at speed 1 and 30 fps is 60 frames, at the window's size.
if command -v ffprobe > /dev/null; then
  probe=$(ffprobe -v error -count_frames -show_entries stream=codec_name,width,height,nb_read_frames -of csv=p=0 \
          "$work/stripview-2.mp4" 2>&1 || true)
  check test "$probe" = "h264,320,180,60"
fi
if kill -0 "$viewer" 2>/dev/null; then echo "FAIL: the viewer did not quit on 'q'"; failed=$((failed + 1)); fi
viewer=""
[ "$failed" -eq 0 ] || cat "$work/keys.log"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
