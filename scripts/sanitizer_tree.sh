#!/usr/bin/env bash
# Configures (once) the clang tree with AddressSanitizer, UndefinedBehaviorSanitizer
# and the libFuzzer targets (-DKG_FUZZ=ON) that scripts/check_sanitize.sh and
# scripts/fuzz.sh share, and builds TARGET in it (default: everything).
#
#   scripts/sanitizer_tree.sh BUILD_DIR [TARGET]
set -euo pipefail
cd "$(dirname "$0")/.."
build="$1"
target="${2:-all}"
# -O1 with line tables only: the optimisation ASan recommends, stack traces
# with file and line, and less debug information to compile than -g.
if [ ! -f "$build/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_FLAGS_RELEASE="-O1 -gline-tables-only -DNDEBUG" \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -gline-tables-only -DNDEBUG" -DKG_FUZZ=ON
fi
cmake --build "$build" --target "$target" -j "$(nproc)"
