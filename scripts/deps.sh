#!/usr/bin/env bash
# Installs the Debian 12 packages stripview builds and tests with (root or sudo).
#   scripts/deps.sh                 the native build and every test
#   scripts/deps.sh --cross arm64   what a board build for arm64 (or armhf) needs besides: the
#                                   cross compiler, the target's EGL/GLES/DRM/GBM/GoogleTest as
#                                   multiarch packages, Mesa and qemu to run its tests here
#                                   (cmake/toolchains/, scripts/test-cross.sh)
set -euo pipefail
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
CROSS=""
if [ "${1:-}" = "--cross" ]; then
  CROSS=${2:?"usage: deps.sh [--cross arm64|armhf]"}
  case "$CROSS" in arm64|armhf) ;; *) echo "deps.sh: --cross takes arm64 or armhf, not '$CROSS'" >&2; exit 2 ;; esac
fi
if [ -z "$CROSS" ]; then
PACKAGES=(
  cmake g++ make pkg-config
  libglm-dev nlohmann-json3-dev libcli11-dev libstb-dev    # core, io, CLI, PNG
  libfmt-dev libfast-float-dev                             # numbers to and from text (headers)
  libfreetype-dev fonts-dejavu-core                        # the pictures' text (image/font.hpp)
  libcairo2-dev poppler-utils                              # plots to PNG/SVG/PDF (plot_cairo.cpp); pdftoppm in their tests
  libcurl4-openssl-dev nginx-light                         # results at URLs (io/http_file.cpp); serve-web.sh and its tests
  libgtest-dev libbenchmark-dev                            # tests, micro-benchmarks
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri      # headless EGL + Mesa llvmpipe
  libavcodec-dev libavformat-dev libavfilter-dev libswscale-dev ffmpeg  # stripview video; ffprobe in its tests
  glslang-tools                                            # strict GLSL ES 1.00 validation
  libx11-dev xvfb xdotool                                  # the viewer's X11 window; its tests
  libdrm-dev libgbm-dev                                    # the viewer on DRM/KMS (boards)
  libwayland-dev wayland-protocols libwayland-bin weston   # the viewer on Wayland; its test
  clang libfuzzer-14-dev                                   # scripts/fuzz.sh (libFuzzer)
  emscripten chromium                                      # the web viewer and its browser tests
  firefox-esr                                              # the browser tests' second engine (under xvfb)
  pybind11-dev python3-dev python3-numpy python3-pytest    # the Python package and its tests
  python3-nbclient python3-nbformat python3-ipykernel      # its example notebook, run by the tests
  python3-venv python3-pip                                 # pip install ./python, offline, in its test
  python3-distributed                                      # stripview.study on a Dask LocalCluster (its test)
  python3-paraview                                         # pvpython (and paraview): reads the exports in a test;
                                                           # it replaces python3-vtk9 (the two conflict)
)
# npm installs the browser tests' drivers (playwright-core for chromium, puppeteer-core for
# firefox-esr over WebDriver BiDi); a Node from elsewhere brings its own.
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)
else
# The header-only libraries are the host's (Architecture all, or only headers used: stb);
# everything linked is the target's. Multi-Arch "same" packages must have the host's version,
# so apt may upgrade the host's copies (libc6, Mesa) to the same point release.
A=$CROSS
PACKAGES=(
  cmake make pkg-config ccache "crossbuild-essential-$A"  # the cross compiler, libc, libstdc++
  libglm-dev nlohmann-json3-dev libcli11-dev libstb-dev      # headers, shared with the host
  libfmt-dev libfast-float-dev                               # headers only, as the host's
  fonts-dejavu-core                                          # the font, embedded (text by stb_truetype)
  "libegl-dev:$A" "libgles-dev:$A" "libdrm-dev:$A" "libgbm-dev:$A" "libgtest-dev:$A"
  qemu-user-static "libegl-mesa0:$A" "libgl1-mesa-dri:$A"   # the tests: llvmpipe under qemu
)
dpkg --print-foreign-architectures | grep -qx "$A" || $SUDO dpkg --add-architecture "$A"
fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "deps: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
