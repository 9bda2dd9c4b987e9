#!/usr/bin/env bash
# Regenerates the golden images of the gallery (tests/golden/*.png) on Mesa llvmpipe.
# Look at the new pictures before committing them: the golden test exists to catch changes.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target stripview
# One sample: antialiasing differs between MSAA (ES 3) and supersampling (ES 2) contexts.
build/stripview gallery --samples 1 -o tests/golden
echo "updated tests/golden; review with: git diff --stat tests/golden"
