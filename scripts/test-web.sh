#!/usr/bin/env bash
# The browser viewer's build and tests (scripts/test.sh runs it after the native build, whose
# stripview makes the reference renders and test files; STRIPVIEW_BIN overrides its path):
#   1. the Emscripten build in build-web/ (the viewer in build-web/site, the CPU tests as wasm),
#   2. the CPU test suite as WebAssembly under Node,
#   3. the viewer in Debian's headless chromium (playwright-core) with WebGL 1: every browser
#      test, phone and tablet screens with touch, WebGL turned off, keys and labels, loading,
#      the plots panel and chain map, runs at a URL, the HTML study;
#   4. the same in chromium with WebGL 2 (?webgl=2), the tests whose outcome depends on the
#      GL most (the two native comparisons, a streamed file, batching, a lost context);
#   5. the viewer in Debian's firefox-esr (puppeteer-core over WebDriver BiDi), windowed under
#      xvfb-run (headless Firefox has no WebGL): every test that needs no Chromium-only API
#      (the HTML study among them), and the WebGL 2 subset. tests/web/engines.mjs gives both
#      engines one driver interface.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
export NODE_PATH=/usr/share/nodejs  # Debian's emcc finds its node-acorn through it

echo "== web: Emscripten build (build-web)"
npm ci --prefix web --no-audit --no-fund --loglevel=error  # the muxers the page bundles
emcmake cmake -S . -B build-web -DCMAKE_BUILD_TYPE=Release -DSTRIPVIEW_UNITY_BUILD=ON
cmake --build build-web -j"$JOBS"

echo "== web: the CPU tests as WebAssembly under Node"
ctest --test-dir build-web --output-on-failure -L wasm

npm ci --prefix tests/web --no-audit --no-fund --loglevel=error
export STRIPVIEW_BIN=${STRIPVIEW_BIN:-build/stripview}
T=tests/web
kWebGl2="native render|file input|uniform batch|lost WebGL|render --state"  # ~40 s each engine
timed() {  # timed NAME command...: runs the command, then says how long it took
  local name=$1 t0=$SECONDS
  shift
  "$@"
  echo "== web: $name took $((SECONDS - t0)) s"
}
echo "== web: chromium (headless), WebGL 1"
timed chromium timeout 1800 node --test $T/viewer.test.mjs $T/video.test.mjs $T/no-webgl.test.mjs $T/keys.test.mjs $T/settings.test.mjs \
  $T/screens.test.mjs $T/loading.test.mjs $T/plots.test.mjs $T/compare.test.mjs $T/gltf.test.mjs $T/url.test.mjs $T/study.test.mjs
echo "== web: chromium (headless), WebGL 2"
timed chromium-webgl2 env STRIPVIEW_WEBGL=2 timeout 900 node --test --test-name-pattern="$kWebGl2" $T/viewer.test.mjs
echo "== web: firefox-esr (windowed, xvfb-run), WebGL 1 and 2"
timed firefox env STRIPVIEW_BROWSER=firefox timeout 1200 xvfb-run -a -s "-screen 0 1280x1024x24" \
  node --test $T/viewer.test.mjs $T/no-webgl.test.mjs $T/keys.test.mjs $T/settings.test.mjs $T/compare.test.mjs \
  $T/study.test.mjs
# The plots panel: the time cursor, the chain map, envelope colours (~30 s; the two-plate pick
# and CSV test, 35 s in firefox, runs in chromium only).
timed firefox-plots env STRIPVIEW_BROWSER=firefox timeout 600 xvfb-run -a -s "-screen 0 1280x1024x24" \
  node --test --test-name-pattern="time cursor|chain map|max:strain" $T/plots.test.mjs
timed firefox-webgl2 env STRIPVIEW_BROWSER=firefox STRIPVIEW_WEBGL=2 timeout 900 xvfb-run -a -s "-screen 0 1280x1024x24" \
  node --test --test-name-pattern="$kWebGl2" $T/viewer.test.mjs
