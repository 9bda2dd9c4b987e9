#!/usr/bin/env bash
# Regenerates the golden images (tests/golden/*.png: the gallery and the demo chain) on Mesa
# llvmpipe, x86-64: the cross builds (scripts/test-cross.sh) compare their pictures with these.
# Look at the new pictures before committing them: the golden test exists to catch changes.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target stripview
# One sample: antialiasing differs between MSAA (ES 3) and supersampling (ES 2) contexts.
build/stripview gallery --samples 1 -o tests/golden
build/stripview render --samples 1 --width 640 --height 400 -o tests/golden/demo-chain.png  # tests/gl/test_render_images.cpp
echo "updated tests/golden; review with: git diff --stat tests/golden"
