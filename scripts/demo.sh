#!/usr/bin/env bash
# The main job on bundled data: analyse the bundled scene, print the summary, write the overlay
# picture and the JSON report into out/ (existing outputs there are replaced: out/ is the demo's own).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
# The bundled scene is the thesis's model landing site: its clear ground fits a small vehicle's
# disc (0.25 m radius), not the default 0.5 m one (which gets "no landing site").
./build/landsite analyze data/model-scene.ppm --grid 15x15 --vehicle-radius 0.25 --margin 0.1 \
    --overlay out/overlay.png --json out/report.json --force
echo "wrote out/overlay.png and out/report.json"
