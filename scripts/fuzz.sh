#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, AddressSanitizer and UBSan),
# seeds them from the project's own writers (fuzz/make_seeds.cc) and runs
# each for SECONDS, keeping the grown corpus and any crashing input under OUT.
# Prints executions, coverage and crashes per target, writes OUT/fuzz.json,
# and exits 1 when any target crashed, leaked, hung or ran out of memory.
#
#   scripts/fuzz.sh [SECONDS per target, default 60] [OUT, default out/fuzz]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
out="${2:-out/fuzz}"
build="${KG_FUZZ_BUILD:-build-fuzz}"

scripts/sanitizer_tree.sh "$build" fuzzers
"$build/fuzz/make_seeds" . "$out/seeds"

targets=(pcd_fuzzer ply_fuzzer demo_csv_fuzzer scene_fuzzer bundle_fuzzer mesh_fuzzer depth_png_fuzzer
  intrinsics_fuzzer)
failed=0
json="["
printf '%-18s %12s %8s %8s %s\n' target executions cov features result
for t in "${targets[@]}"; do
  mkdir -p "$out/corpus/$t" "$out/crashes/$t"
  log="$out/$t.log"
  set +e
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0" \
    "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$out/crashes/$t/" "$out/corpus/$t" "$out/seeds/$t" \
    >"$log" 2>&1
  rc=$?
  set -e
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)"
  ft="$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)"
  crashes="$(find "$out/crashes/$t" -type f | wc -l)"
  result=ok
  if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    result="FAILED (exit $rc, $crashes inputs in $out/crashes/$t; see $log)"
    failed=1
  fi
  printf '%-18s %12s %8s %8s %s\n' "$t" "${execs:-0}" "${cov:-0}" "${ft:-0}" "$result"
  [ "$json" = "[" ] || json="$json,"
  json="$json{\"target\":\"$t\",\"seconds\":$seconds,\"executions\":${execs:-0},\"coverage\":${cov:-0},\"features\":${ft:-0},\"crashes\":$crashes,\"exit_code\":$rc}"
done
echo "$json]" >"$out/fuzz.json.tmp" && mv "$out/fuzz.json.tmp" "$out/fuzz.json"
echo "wrote $out/fuzz.json"
exit "$failed"
