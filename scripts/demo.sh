#!/usr/bin/env bash
# `make demo`: generate the shipped kitchenware, build their bundles (cached
# by source hash: an up-to-date bundle is not rebuilt), run a short grasping
# experiment in simulation and print its summary table.
set -euo pipefail
kgrasp=${1:-build/kgrasp}
out=${2:-out}
objects=(mug wine_glass soda_can tapered_cup bowl plate)
mkdir -p "$out/models" "$out/bundles" "$out/demo"

echo "== kitchenware models"
"$kgrasp" models -o "$out/models"

echo "== model bundles (PPF model, grasp set, CDS reaching, collision pieces)"
for name in "${objects[@]}"; do
  "$kgrasp" bundle build --object "$name" -o "$out/bundles/$name.h5"
done
"$kgrasp" bundle inspect "$out/bundles/mug.h5"

echo "== one episode, with pictures in $out/demo"
"$kgrasp" run --random --seed 1 --objects mug --bundles "$out/bundles" --png "$out/demo" \
  --html "$out/demo/episode.html"

echo "== experiment: 20 episodes on mug and wine glass, camera noise on"
"$kgrasp" experiment --objects mug,wine_glass --trials 20 --seed 1 --bundles "$out/bundles" \
  --json "$out/demo/experiment.json" --png "$out/demo/experiment.png"
