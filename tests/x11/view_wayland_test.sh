#!/usr/bin/env bash
# The Wayland viewer backend in a real window of a headless compositor (weston's headless
# backend, pixman renderer): its back buffer after a few frames matches the headless render of
# the same view (4 samples: the viewer antialiases the picture at rest on llvmpipe, aa=auto). Without weston, or where it cannot start, exits 77 (ctest: skipped).
# (weston headless has no input devices, so keys are tested under X11 only.)
set -euo pipefail
stripview=$1
compare=$2
command -v weston > /dev/null || { echo "skipped: weston is not installed"; exit 77; }
work=$(mktemp -d)
export XDG_RUNTIME_DIR=$work/runtime
mkdir -m 700 "$XDG_RUNTIME_DIR"
weston --backend=headless-backend.so --socket=stripview-test --use-pixman --width=1024 --height=768 \
  > "$work/weston.log" 2>&1 &
compositor=$!
trap 'kill $compositor 2>/dev/null || true; rm -rf "$work"' EXIT
for _ in $(seq 1 50); do [ -S "$XDG_RUNTIME_DIR/stripview-test" ] && break; sleep 0.2; done
[ -S "$XDG_RUNTIME_DIR/stripview-test" ] || { echo "skipped: weston did not start:"; cat "$work/weston.log"; exit 77; }
WAYLAND_DISPLAY=stripview-test "$stripview" view --backend wayland --paused --time 0.5 --frames 5 \
  --width 480 --height 270 --screenshot "$work/window.png"
"$stripview" render --time 0.5 --width 480 --height 270 -o "$work/headless.png"
if "$compare" "$work/headless.png" "$work/window.png" 24 0.01; then echo "1 passed, 0 failed"; else echo "0 passed, 1 failed"; exit 1; fi
