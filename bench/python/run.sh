#!/usr/bin/env bash
# graspkit.COCOeval from Python at val2017 scale (issue 22): bench/python/RESULTS.md.
#   bench/python/run.sh [WORK=/tmp/graspkit-coco-scale]
# The same 5,000 images / 500,000 box results as bench/infer/coco_scale.sh; three runs of
# coco_eval_bench.py, then the command line's eval of the same files for comparison; then
# the augmentation call's overhead (augment_overhead.py).
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-/tmp/graspkit-coco-scale}
cmake --build build --target _graspkit graspkit > /dev/null
[ -f "$work/dt.json" ] || /usr/bin/python3 ../shared/bench/make_coco_scale.py "$work"
for _ in 1 2 3; do
  PYTHONPATH=build/python /usr/bin/python3 bench/python/coco_eval_bench.py "$work"
done
/usr/bin/time -f "graspkit eval --metric coco (reads both files): %e s, %M KB" \
  build/cli/graspkit eval --metric coco --gt "$work/gt.json" --det "$work/dt.json" --json > /dev/null
# What the binding adds to an augmentation call, as Augmenter(config) sets the allocator
# and with glibc's default (python3-opencv decodes the photos).
for setting in "" --glibc-default; do
  # shellcheck disable=SC2086
  PYTHONPATH=build/python /usr/bin/python3 bench/python/augment_overhead.py 300 $setting
done
