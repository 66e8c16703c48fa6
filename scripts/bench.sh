#!/usr/bin/env bash
# `make bench`: every benchmark, each writing JSON (and a PNG) into one folder.
# Figures are printed; nothing here is a pass/fail test.
set -euo pipefail
kgrasp=${1:-build/kgrasp}
out=${2:-out/bench}
lasa=${LASA_DIR:-../shared/data/lasa}
mkdir -p "$out"
if [ -f "$lasa/Angle.csv" ]; then
  "$kgrasp" bench lasa --data "$lasa" --json "$out/lasa.json"
else
  echo "bench lasa skipped: no LASA data at $lasa (set LASA_DIR)"
fi
"$kgrasp" bench cds --json "$out/cds.json"
"$kgrasp" bench graspdb --json "$out/graspdb.json"
"$kgrasp" bench sim --json "$out/sim.json"
"$kgrasp" bench ppf --json "$out/ppf.json" --png "$out/ppf.png"
