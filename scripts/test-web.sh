#!/usr/bin/env bash
# The browser viewer's build and tests (scripts/test.sh runs it after the native build, whose
# stripview makes the reference renders and test files; STRIPVIEW_BIN overrides its path):
#   1. the Emscripten build in build-web/ (the viewer in build-web/site, the CPU tests as wasm),
#   2. the CPU test suite as WebAssembly under Node,
#   3. the viewer in Debian's headless chromium, driven by playwright-core (tests/web).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
export NODE_PATH=/usr/share/nodejs  # Debian's emcc finds its node-acorn through it

echo "== web: Emscripten build (build-web)"
npm ci --prefix web --no-audit --no-fund --loglevel=error  # the muxers the page bundles
emcmake cmake -S . -B build-web -DCMAKE_BUILD_TYPE=Release
cmake --build build-web -j"$JOBS"

echo "== web: the CPU tests as WebAssembly under Node"
ctest --test-dir build-web --output-on-failure -L wasm

echo "== web: the viewer in headless chromium"
npm ci --prefix tests/web --no-audit --no-fund --loglevel=error
STRIPVIEW_BIN=${STRIPVIEW_BIN:-build/stripview} timeout 1800 node --test tests/web/viewer.test.mjs tests/web/video.test.mjs
