#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target stripview
echo '{"l": 2.0,
 "state": {"A":[-1,0,0], "B":[1,0,0], "phi0":0, "phi1":0.2, "du0":0.1, "du1":-0.05},
 "zoom": 10, "points": [[-1.2,0.1,0.02],[0.3,-0.2,0.01]], "normals": [[0,0,1],[0,1,0]]}' \
 | build/stripview deform
