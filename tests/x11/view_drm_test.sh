#!/usr/bin/env bash
# The DRM/KMS viewer backend: runs a few frames on the first connected output where a DRM
# device exists; elsewhere checks that it says why it cannot start and exits 77 (ctest: skipped).
set -euo pipefail
stripview=$1
if ls /dev/dri/card* > /dev/null 2>&1; then
  "$stripview" view --backend drm --frames 30 --fps
  echo "1 passed, 0 failed"
  exit 0
fi
out=$("$stripview" view --backend drm --frames 1 2>&1) && { echo "FAIL: drm started without a device"; exit 1; }
echo "$out" | grep -q "no usable DRM device" || { echo "FAIL: message: $out"; exit 1; }
echo "$out" | grep -q "try --backend x11" || { echo "FAIL: no alternative named: $out"; exit 1; }
echo "skipped: no DRM device on this machine (/dev/dri/card* missing); the backend is built and says so"
exit 77
