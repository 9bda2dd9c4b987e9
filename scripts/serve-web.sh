#!/usr/bin/env bash
# Serves the built web viewer on 127.0.0.1 only (never the network): http://127.0.0.1:8080/
#   emcmake cmake -S . -B build-web && cmake --build build-web -j2   # build it first
#   scripts/serve-web.sh [DIR]        # DIR: build-web/site; PORT=... picks another port
set -euo pipefail
cd "$(dirname "$0")/.."
exec node web/serve.mjs "${1:-build-web/site}" "${PORT:-8080}"
