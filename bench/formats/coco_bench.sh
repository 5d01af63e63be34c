#!/usr/bin/env bash
# COCO benchmarks (formats-b): reading a COCO ground truth + results pair, and converting a
# 10,000-image COCO instances file to DOTA, each against its parse floor.
# usage: bench/formats/coco_bench.sh [WORK=/tmp/graspkit-coco-bench] [RUNS=3]
#   (after: scripts/build -DGRASPKIT_BENCH=ON)
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-/tmp/graspkit-coco-bench}
runs=${2:-3}
mkdir -p "$work"
[ -f "$work/scale/dt.json" ] || python3 ../shared/bench/make_coco_scale.py "$work/scale" >/dev/null
[ -f "$work/instances10k.json" ] || python3 bench/formats/coco_make_instances.py "$work/instances10k.json" 10000 >/dev/null
echo "== machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), load: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== read: COCO ground truth + results (make_coco_scale.py defaults, 55 MB)"
build/bench/formats/coco_read_bench "$work/scale/gt.json" "$work/scale/dt.json" "$runs"
echo "== convert: COCO -> DOTA, 10,000 images (coco_make_instances.py)"
build/bench/formats/coco_to_dota_bench "$work/instances10k.json" "$work/convert" "$runs" | sed -n '/^COCO -> DOTA/,$p'
echo "== the same through the binary (whole process, peak memory)"
rm -rf "$work/dota" "$work/dota.graspkit.json"
/usr/bin/time -f "wall %e s, user %U s, system %S s, peak %M kB" \
  build/cli/graspkit convert "$work/instances10k.json" "$work/dota" --to dota --images none
