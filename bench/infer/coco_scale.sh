#!/usr/bin/env bash
# COCO bbox at val2017 scale: 5,000 images, 34,802 truths, 500,000 detections.
# usage: bench/infer/coco_scale.sh [OUT_DIR]  (run from the repository root after scripts/build)
set -euo pipefail
out="${1:-/tmp/graspkit-coco-scale}"
[ -f "$out/dt.json" ] || python3 ../shared/bench/make_coco_scale.py "$out"
/usr/bin/time -v build/cli/graspkit eval --metric coco --gt "$out/gt.json" --det "$out/dt.json" 2> "$out/time.txt" | grep stats
grep -E "Elapsed|Maximum resident|User time|System time" "$out/time.txt"
