#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: the README's test command and CI's.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=$(nproc)
# Each stage's wall time, printed as it ends and again at the end (CI's budget: 45 minutes).
times=() t_stage=$SECONDS
took() { times+=("$(printf '%5d s  %s' $((SECONDS - t_stage)) "$1")"); echo "== $1 took $((SECONDS - t_stage)) s"; t_stage=$SECONDS; }
summary() { printf '== stage times (total %d s)\n' "$SECONDS"; printf '%s\n' "${times[@]}"; }
trap summary EXIT
bash scripts/deps.sh
took "deps"

echo "== build (Release) and run all tests"
# The tests batched (CMakeLists.txt), the libraries and the CLI file by file as the README's plain
# build compiles them: a file that compiles only beside its batch-mates fails here.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSTRIPVIEW_UNITY_BUILD=ON -DSTRIPVIEW_UNITY_LIBRARIES=OFF -DSTRIPVIEW_PYTHON=ON
cmake --build build -j"$JOBS"
took "native build"
ctest --test-dir build --output-on-failure -j"$JOBS"
took "native tests"
bash scripts/test-embed.sh  # cmake --install, then examples/embed through find_package(stripview)
took "embed"
bash scripts/test-web.sh  # the web viewer: Emscripten build, CPU tests as wasm, chromium and firefox-esr
took "web (build and browsers)"

echo "== CPU and CLI tests under AddressSanitizer + UndefinedBehaviorSanitizer"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DSTRIPVIEW_SANITIZE=ON -DSTRIPVIEW_BENCHMARKS=OFF -DSTRIPVIEW_UNITY_BUILD=ON \
  -DSTRIPVIEW_FONT_BACKEND=freetype  # the other text backend (cmake/EmbedFont.cmake): its tests too
cmake --build build-asan -j"$JOBS" --target stripview stripview_cpu_tests stripview_cli_tests
ctest --test-dir build-asan --output-on-failure -j"$JOBS" -L cpu
took "sanitizers"

echo "== fuzz the results readers (bounded; FUZZ_SECONDS, default 60)"
bash scripts/fuzz.sh
took "fuzz"

echo "== board builds: arm64 and armhf cross-built, their tests under qemu (bounded; CROSS_TIMEOUT)"
bash scripts/test-cross.sh arm64  # CPU suite + the GL subset on the target's llvmpipe
took "arm64"
bash scripts/test-cross.sh armhf  # CPU suite
took "armhf"
