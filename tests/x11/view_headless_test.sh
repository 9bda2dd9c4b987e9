#!/usr/bin/env bash
# `view --backend headless` for scripted runs without a display: its screenshot equals the
# headless render of the same view; backends that cannot start say why and what to try.
set -euo pipefail
stripview=$1
compare=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
env -u DISPLAY "$stripview" view --backend headless --paused --time 0.25 --frames 3 --width 400 --height 240 \
  --screenshot "$work/view.png"
"$stripview" render --time 0.25 --width 400 --height 240 -o "$work/render.png"
"$compare" "$work/render.png" "$work/view.png" 8 0.002 || failed=$((failed + 1))
# --low-memory (no antialiasing, draws flushed every 100 plates): render --samples 1's picture,
# not the antialiased one; its frame-time line says so.
msg=$(env -u DISPLAY "$stripview" view --backend headless --paused --low-memory --time 0.25 --frames 3 --width 400 \
  --height 240 --fps --screenshot "$work/view-low.png" 2>&1)
echo "$msg" | grep -q "(antialias: off;" || { echo "FAIL: --low-memory --fps: $msg"; failed=$((failed + 1)); }
"$stripview" render --time 0.25 --width 400 --height 240 --samples 1 -o "$work/render-1.png"
"$compare" "$work/render-1.png" "$work/view-low.png" 8 0.002 || failed=$((failed + 1))
"$compare" "$work/render.png" "$work/view-low.png" 8 0.002 2>/dev/null &&
  { echo "FAIL: --low-memory drew the antialiased picture"; failed=$((failed + 1)); }
# A view state (as the web viewer's URL holds it) gives the same picture in view and render.
state='zoom=250&time=0.07&mode=simplified&rigid=1&overlay=1&normal=exact&field=1&map=coolwarm&range=frame&view=top&speed=1&loop=1&pick=12&cam=0.05,-0.32,0.21,0.02,0.01,-0.01,0,0,1'
env -u DISPLAY "$stripview" view --backend headless --paused --state "$state" --frames 2 --width 400 --height 240 \
  --screenshot "$work/view-state.png"
"$stripview" render --state "$state" --width 400 --height 240 -o "$work/render-state.png"
"$compare" "$work/render-state.png" "$work/view-state.png" 8 0.002 || failed=$((failed + 1))
# The same in a true ES 2.0 context, where the headless target is supersampled.
MESA_GLES_VERSION_OVERRIDE=2.0 env -u DISPLAY "$stripview" view --backend headless --paused --state "$state" --frames 2 \
  --width 400 --height 240 --screenshot "$work/view-state-es2.png"
MESA_GLES_VERSION_OVERRIDE=2.0 "$stripview" render --state "$state" --width 400 --height 240 -o "$work/render-state-es2.png"
"$compare" "$work/render-state-es2.png" "$work/view-state-es2.png" 8 0.002 || failed=$((failed + 1))
"$compare" "$work/render.png" "$work/render-state.png" 8 0.01 && { echo "FAIL: the state changed nothing"; failed=$((failed + 1)); }
# A saved view file says the same.
printf '# saved\n%s\n' "$state" > "$work/saved.view"
"$stripview" render --state "@$work/saved.view" --width 400 --height 240 -o "$work/render-file.png"
"$compare" "$work/render-state.png" "$work/render-file.png" 0 0 || failed=$((failed + 1))
msg=$(env -u DISPLAY "$stripview" view --backend headless 2>&1) && failed=$((failed + 1))
echo "$msg" | grep -q "needs --frames" || { echo "FAIL: headless without --frames: $msg"; failed=$((failed + 1)); }
msg=$(env -u DISPLAY "$stripview" view --frames 1 2>&1) && failed=$((failed + 1))
echo "$msg" | grep -q "DISPLAY is not set" || { echo "FAIL: auto without a display: $msg"; failed=$((failed + 1)); }
msg=$(env -u WAYLAND_DISPLAY XDG_RUNTIME_DIR=/nonexistent "$stripview" view --backend wayland --frames 1 2>&1) && failed=$((failed + 1))
echo "$msg" | grep -q "wayland: cannot connect" || { echo "FAIL: wayland: $msg"; failed=$((failed + 1)); }
# Without XDG_RUNTIME_DIR: one line of ours, not libwayland's own first.
msg=$(env -u WAYLAND_DISPLAY -u XDG_RUNTIME_DIR "$stripview" view --backend wayland --frames 1 2>&1) && failed=$((failed + 1))
[ "$(echo "$msg" | wc -l)" -eq 1 ] && echo "$msg" | grep -q "XDG_RUNTIME_DIR is not set" ||
  { echo "FAIL: wayland without XDG_RUNTIME_DIR: $msg"; failed=$((failed + 1)); }
echo "$((14 - failed)) passed, $failed failed"
[ "$failed" -eq 0 ]
