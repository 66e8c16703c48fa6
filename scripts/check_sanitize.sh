#!/usr/bin/env bash
# The whole ctest suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# (clang, the tree scripts/fuzz.sh also uses). Any report, leak or failed test
# makes it exit non-zero.
#
#   scripts/check_sanitize.sh            (make check-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${KG_FUZZ_BUILD:-build-fuzz}"
scripts/sanitizer_tree.sh "$build"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
