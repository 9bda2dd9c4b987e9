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
msg=$(env -u DISPLAY "$stripview" view --frames 1 2>&1) && failed=$((failed + 1))
echo "$msg" | grep -q "DISPLAY is not set" || { echo "FAIL: auto without a display: $msg"; failed=$((failed + 1)); }
msg=$(env -u WAYLAND_DISPLAY XDG_RUNTIME_DIR=/nonexistent "$stripview" view --backend wayland --frames 1 2>&1) && failed=$((failed + 1))
echo "$msg" | grep -q "wayland: cannot connect" || { echo "FAIL: wayland: $msg"; failed=$((failed + 1)); }
echo "$((4 - failed)) passed, $failed failed"
[ "$failed" -eq 0 ]
