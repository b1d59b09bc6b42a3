#!/usr/bin/env bash
# The viewer's frame in a real window (Xvfb) against the offscreen frame of the same view
# (`landsite render --bench`), measured one after the other in one run (issue 10, item 8; the
# figures in docs/performance.md, "The window against offscreen"). Needs a build (build/landsite),
# xvfb-run and xdotool.
#   bash scripts/bench-window.sh [FRAMES]        (LANDSITE=... to time another build)
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-120}
landsite=${LANDSITE:-$PWD/build/landsite}  # another build to compare: LANDSITE=path/to/landsite
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$landsite" synth --scene pallet --out "$work/pallet.ppm" > /dev/null
# The window is 1000 x 700 with the 360-wide panel: the view is 640 x 700. On a software GL the
# viewer draws at most 150,000 points in 3D; the offscreen frame is given the same budget.
budget=150000
for view in 2 3; do
  state="$work/state-$view.json"
  cat > "$work/drive.sh" <<SH
"$landsite" view "$work/pallet.ppm" --size 1000x700 --no-vsync --max-points $budget --report-state "$state" --exit-after-frames $frames &
pid=\$!
wid=\$(timeout 60 xdotool search --sync --name 'pallet\\.ppm\$' | head -n 1)
# The pointer rests over the middle of the view, as an operator's would (where it rests changes
# the 3D figures under Xvfb: docs/performance.md).
xdotool mousemove --window "\$wid" 680 350; xdotool windowfocus "\$wid"; sleep 0.3; xdotool key $view
wait \$pid
SH
  timeout 300 xvfb-run -a -s '-screen 0 1280x1024x24' sh "$work/drive.sh"
  # The median time between frames once the scene is on show (the smoothed fps is noisier).
  window=$(tr -d ' \n' < "$state" | sed -n 's/.*"frame_interval_ms":{"frames":[0-9]*,"median":\([0-9.eE+-]*\)}.*/\1/p')
  if [ -z "$window" ]; then  # a build from before the median: 1000 / its smoothed fps
    window=$(sed -n 's/^ *"fps": \([0-9.eE+-]*\).*/\1/p' "$state" | head -n 1 | awk '{ printf "%.3f", 1000 / $1 }')
  fi
  work_ms=$(sed -n 's/^ *"frame_ms": \([0-9.eE+-]*\).*/\1/p' "$state" | head -n 1)
  bench=$("$landsite" render "$work/pallet.ppm" --view ${view}d --size 640x700 --max-points $budget \
      --bench 20 -o "$work/frame-$view.png")
  offscreen=$(printf '%s\n' "$bench" | sed -n 's/.*points, on [^:]*: mean \([0-9.]*\) ms.*/\1/p')
  resolved=$(printf '%s\n' "$bench" | sed -n 's/.*resolved: mean \([0-9.]*\) ms.*/\1/p')
  awk -v v="${view}D" -v fps="$window" -v work="$work_ms" -v off="$offscreen" -v res="$resolved" 'BEGIN {
    frame = fps
    printf "%s: window %.1f ms a frame (median; CPU work %.1f ms); offscreen %.1f ms drawn, %.1f ms resolved: %.2f, %.2f times\n",
           v, frame, work, off, res, frame / off, frame / res }'
done
