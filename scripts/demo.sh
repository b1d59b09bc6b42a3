#!/usr/bin/env bash
# The main job on bundled data: analyse the bundled scene, print the summary, write the overlay
# picture and the JSON report into out/ (existing outputs there are replaced: out/ is the demo's own).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
./build/landsite analyze data/model-scene.ppm --grid 15x15 --overlay out/overlay.png --json out/report.json --force
echo "wrote out/overlay.png and out/report.json"
