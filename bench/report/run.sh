#!/usr/bin/env bash
# graspkit report at scale (issue targets: the 5,000-image COCO evaluation with 50 images
# drawn under 3 s; a 10,000-image dataset with 100 thumbnails under 5 s, on 2 cores).
# Baselines in the same run: the commands whose figures the pages show (eval; info + lint).
# usage: bench/report/run.sh [WORK=/tmp/graspkit-report-bench]  (from the repository root,
# after scripts/build with -DGRASPKIT_BENCH=ON, which builds augment_bench_data)
set -euo pipefail
work=${1:-/tmp/graspkit-report-bench}
gk=build/cli/graspkit
mkdir -p "$work"
coco=/tmp/graspkit-coco-scale  # bench/infer/coco_scale.sh's set: 5,000 images, 500,000 detections
[ -f "$coco/dt.json" ] || /usr/bin/python3 ../shared/bench/make_coco_scale.py "$coco"
[ -f "$work/ds10k/009999.json" ] || build/bench/augment/augment_bench_data 10000 "$work/ds10k" > /dev/null
timed() {  # timed LABEL COMMAND...: wall, user + system CPU, peak memory, three runs
  local label=$1
  shift
  for run in 1 2 3; do
    /usr/bin/time -f "$label run $run: %e s wall, %U + %S s CPU, %M KB peak" "$@" > /dev/null 2>> "$work/times.txt" || true
  done
}
: > "$work/times.txt"
timed "eval coco (baseline)" $gk eval --metric coco --gt "$coco/gt.json" --det "$coco/dt.json" --quiet
timed "report eval coco, 50 images" $gk report eval --metric coco --gt "$coco/gt.json" --det "$coco/dt.json" \
  --max-images 50 --out "$work/eval.html" --overwrite --quiet
timed "info (baseline)" $gk info "$work/ds10k"
timed "lint (baseline)" $gk lint "$work/ds10k"
timed "report dataset, 100 images" $gk report dataset "$work/ds10k" --max-images 100 --out "$work/dataset.html" \
  --overwrite --quiet
grep "KB peak" "$work/times.txt"
ls -l "$work/eval.html" "$work/dataset.html" | awk '{print $9 ": " $5 " bytes"}'
