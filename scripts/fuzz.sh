#!/usr/bin/env bash
# Builds the libFuzzer target over the results readers (tests/fuzz/fuzz_results.cpp) with
# clang, ASan and UBSan in build-fuzz/, and runs it, bounded, from the seed corpus.
#   FUZZ_SECONDS=600 ./scripts/fuzz.sh      # longer run (default 60 s)
# New inputs it finds go to build-fuzz/corpus; a crash is saved as build-fuzz/crash-* and
# the script exits non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TO_RUN="${FUZZ_SECONDS:-60}"
OUT=build-fuzz
mkdir -p "$OUT/corpus"

CXX="${FUZZ_CXX:-clang++}"
# io/number_format.cpp is {fmt} header-only (FMT_HEADER_ONLY), as CMakeLists.txt builds it.
# Each file is compiled on its own, as many at once as there are cores, then linked.
flags=(-std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -DFMT_HEADER_ONLY -Isrc -I.)
sources=(tests/fuzz/fuzz_results.cpp src/chain/chain.cpp src/chain/results_file.cpp src/chain/csv_results.cpp
  src/chain/memory_source.cpp src/chain/interpolate.cpp src/chain/plate_mesh.cpp src/core/strip.cpp
  src/io/input_file.cpp src/io/output_file.cpp src/io/interrupt.cpp src/io/text.cpp src/io/number_format.cpp)
mkdir -p "$OUT/obj"
export FUZZ_OBJ="$OUT/obj"
printf '%s\0' "${sources[@]}" | xargs -0 -n1 -P "$(nproc)" bash -c \
  'f=${!#}; "${@:1:$#-1}" -c "$f" -o "$FUZZ_OBJ/$(basename "${f%.cpp}").o"' _ "$CXX" "${flags[@]}"
objects=()
for f in "${sources[@]}"; do objects+=("$OUT/obj/$(basename "${f%.cpp}").o"); done
"$CXX" "${flags[@]}" -o "$OUT/fuzz_results" "${objects[@]}"

# rss/malloc limits: a reader that trusts a count would allocate far beyond them.
"$OUT/fuzz_results" -max_total_time="$SECONDS_TO_RUN" -rss_limit_mb=1024 -malloc_limit_mb=256 \
  -timeout=10 -print_final_stats=1 -artifact_prefix="$OUT/" "$OUT/corpus" tests/fuzz/corpus
