#!/usr/bin/env bash
# The library boundary (scripts/test.sh runs it after the native build): `cmake --install` of
# build/ into a temporary prefix, examples/embed configured against it with find_package
# alone (no path into this tree), built, run, and its picture compared with `stripview
# render` of the same view (both without antialiasing).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== embed: install into $work/prefix, build examples/embed against it"
cmake --install build --prefix "$work/prefix" > "$work/install.log"
cp -r examples/embed "$work/src"  # out of the tree: nothing but the prefix to find stripview by
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" \
  || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j"$JOBS" > "$work/build.log" || { cat "$work/build.log"; exit 1; }

# The other way in: this tree as a subproject (configured only; a full build of the libraries
# again would double the native build's time).
cmake -S "$work/src" -B "$work/sub" -DSTRIPVIEW_SOURCE_DIR="$PWD" > "$work/sub.log" 2>&1 || { cat "$work/sub.log"; exit 1; }
if grep -q "^CLI11_DIR\|^STRIPVIEW_APP:BOOL=ON" "$work/sub/CMakeCache.txt"; then echo "FAIL: a subproject builds the CLI"; exit 1; fi

env -u DISPLAY "$work/build/embed_chain" "$work/embed.png" 0.5 200
build/stripview render --time 0.5 --zoom 200 --width 960 --height 540 --samples 1 -o "$work/render.png"
build/tests/compare_png "$work/render.png" "$work/embed.png" 8 0.002
mkdir -p out && cp "$work/embed.png" out/embed-chain.png
echo "embed: 1 passed, 0 failed"
