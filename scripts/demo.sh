#!/usr/bin/env bash
# `make demo`: generate the shipped kitchenware, build their bundles (cached
# by source hash), run the grasping pipeline in simulation, print a summary.
set -euo pipefail
kgrasp=${1:-build/kgrasp}
out=${2:-out}
mkdir -p "$out/models" "$out/bundles"
"$kgrasp" models -o "$out/models"
for bundle in "$out"/bundles/*.h5; do
  [ -e "$bundle" ] || continue
  "$kgrasp" bundle inspect "$bundle"
done
