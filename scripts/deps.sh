#!/usr/bin/env bash
# Installs the Debian 12 packages stripview builds and tests with (root or sudo).
set -euo pipefail
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
PACKAGES=(
  cmake g++ make pkg-config
  libglm-dev nlohmann-json3-dev libcli11-dev libstb-dev    # core, io, CLI, PNG
  libgtest-dev libbenchmark-dev                            # tests, micro-benchmarks
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri      # headless EGL + Mesa llvmpipe
  libavcodec-dev libavformat-dev libavfilter-dev libswscale-dev ffmpeg  # stripview video; ffprobe in its tests
  glslang-tools                                            # strict GLSL ES 1.00 validation
  libx11-dev xvfb xdotool                                  # the viewer's X11 window; its tests
  libdrm-dev libgbm-dev                                    # the viewer on DRM/KMS (boards)
  libwayland-dev wayland-protocols libwayland-bin weston   # the viewer on Wayland; its test
  clang libfuzzer-14-dev                                   # scripts/fuzz.sh (libFuzzer)
  emscripten chromium                                      # the web viewer and its browser tests
)
# npm installs the browser tests' driver (playwright-core); a Node from elsewhere brings its own.
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "deps: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
