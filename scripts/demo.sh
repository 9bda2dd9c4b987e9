#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the built-in demo chain (1000
# plates) rendered at zoom 1 and at the default zoom (auto: from the run's largest
# deformation), whole and as a close-up of the tight span.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target stripview
mkdir -p out
for zoom in 1 auto; do
  build/stripview render -o "out/chain-zoom$zoom.png" --zoom "$zoom" --verbose
  build/stripview render -o "out/chain-tight-span-zoom$zoom.png" --zoom "$zoom" --focus 790:829 \
    --width 960 --height 540
done
echo "wrote out/chain-zoom1.png, out/chain-zoomauto.png and the tight-span close-ups"
