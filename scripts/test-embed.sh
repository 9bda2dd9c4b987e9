#!/usr/bin/env bash
# The library boundary (scripts/test.sh runs it after the native build): `cmake --install` of
# build/ into a temporary prefix, examples/embed configured against it with find_package
# alone (no path into this tree), built, run, and its picture compared with `stripview
# render` of the same view (both without antialiasing). Before that: the installed headers
# are the public ones, each compiling on its own against the prefix.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== embed: install into $work/prefix, build examples/embed against it"
cmake --install build --prefix "$work/prefix" > "$work/install.log"

# The installed headers are the public ones (CMakeLists.txt STRIPVIEW_PUBLIC_HEADERS): each is
# reached from the entry points below through includes, none includes GL or a renderer's
# header, and each compiles on its own against the prefix, so nothing it includes was left out.
inc="$work/prefix/include/stripview"
entry="viewer/viewer.hpp viewer/settings.hpp chain/demo_chain.hpp chain/csv_results.hpp chain/results_file.hpp chain/memory_source.hpp platform/surface.hpp"
entry="$entry $(sed -n 's/^#[[:space:]]*include "\([a-z_]*\/[^"]*\)".*/\1/p' examples/embed/main.cpp)"
declare -A reached=()
todo=($entry)
while ((${#todo[@]})); do
  h=${todo[0]}; todo=("${todo[@]:1}")
  [[ -n ${reached[$h]+x} ]] && continue
  reached[$h]=1
  [[ -f $inc/$h ]] || { echo "FAIL: $h is included by a public header but not installed"; exit 1; }
  todo+=($(sed -n 's/^#[[:space:]]*include "\([a-z_]*\/[^"]*\)".*/\1/p' "$inc/$h"))
done
installed=$(cd "$inc" && find . -name '*.[hc]pp' | sed 's|^\./||' | sort)
if gl=$(cd "$inc" && grep -lE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"](GLES[23]?|EGL|GL)/' $installed); then
  echo "FAIL: installed headers include GL: $gl"; exit 1
fi
for h in $installed; do
  [[ -n ${reached[$h]+x} ]] || { echo "FAIL: $h is installed, but no public header includes it (an internal header?)"; exit 1; }
done
mkdir -p "$work/headers"
{ echo 'cmake_minimum_required(VERSION 3.20)'
  echo 'project(stripview_headers LANGUAGES CXX)'
  echo 'set(CMAKE_CXX_STANDARD 17)'
  echo 'find_package(stripview 0.1 REQUIRED)'
  echo 'add_library(headers OBJECT)'
  echo 'target_link_libraries(headers PRIVATE stripview::viewer stripview::platform)'
} > "$work/headers/CMakeLists.txt"
n=0
for h in $installed; do
  n=$((n + 1))
  echo "#include \"$h\"" > "$work/headers/h$n.cpp"
  echo "target_sources(headers PRIVATE h$n.cpp)" >> "$work/headers/CMakeLists.txt"
done
cmake -S "$work/headers" -B "$work/headers/build" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/headers.log" 2>&1 \
  && cmake --build "$work/headers/build" -j"$JOBS" >> "$work/headers.log" 2>&1 \
  || { grep -B2 -A6 'error' "$work/headers.log" | head -40; echo "FAIL: an installed header does not compile on its own"; exit 1; }
echo "embed: $n installed headers, each public and compiling on its own"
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
echo "embed: 2 passed, 0 failed"
