#!/usr/bin/env bash
# Benchmark of sharded runs and `graspkit merge` (issue 21).
#  1. augment of 1,000 images: one 2-thread run, then 4 shards as 4 parallel 1-thread
#     processes on the 2 cores followed by the merge; the merged bytes are compared with
#     the one run's and the walls reported in interleaved rounds.
#  2. merge of 200 COCO shards of 500 images each (labels only): wall and peak RSS.
# usage: bench/shards/run.sh [WORK_DIR] [ROUNDS]     (results: bench/shards/RESULTS.md)
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-/tmp/graspkit-bench-shards}
rounds=${2:-3}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGRASPKIT_BENCH=ON >/dev/null
cmake --build build --target graspkit augment_bench_data -j2 >/dev/null
graspkit=${GRASPKIT:-$PWD/build/cli/graspkit}
mkdir -p "$work"
[ -d "$work/data1000" ] || build/bench/augment/augment_bench_data 1000 "$work/data1000"

now() { date +%s.%N; }
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== augment, 1,000 images (bench/augment/pipeline.yaml)"
for round in $(seq "$rounds"); do
  rm -rf "$work"/one* "$work"/part-* "$work"/merged*
  t0=$(now)
  $graspkit augment "$work/data1000" "$work/one" --config bench/augment/pipeline.yaml --threads 2 --quiet >/dev/null
  t1=$(now)
  for k in 0 1 2 3; do
    $graspkit augment "$work/data1000" "$work/part-$k" --config bench/augment/pipeline.yaml --threads 1 \
      --shard $k/4 --quiet >/dev/null &
  done
  wait
  t2=$(now)
  $graspkit merge "$work"/part-* --out "$work/merged" >/dev/null
  t3=$(now)
  same=$(diff -r "$work/one" "$work/merged" >/dev/null && echo "identical bytes" || echo "DIFFERENT")
  awk -v r="$round" -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" -v same="$same" 'BEGIN {
    one = b - a; shards = c - b; merge = d - c;
    printf "round %d: one run %.2f s; 4 shards %.2f s + merge %.2f s = %.2f s (%.3fx the one run); %s\n",
      r, one, shards, merge, shards + merge, (shards + merge) / one, same }'
done

echo "== merge of 200 COCO shards of 500 images (labels only)"
if [ ! -f "$work/coco200/part-199/annotations/instances_default.json" ] && [ ! -d "$work/coco200/part-199" ]; then
  rm -rf "$work/coco200"; mkdir -p "$work/coco200"
  /usr/bin/python3 bench/formats/coco_make_instances.py "$work/coco100k.json" 100000 >/dev/null
  for k in $(seq 0 199); do
    $graspkit convert "$work/coco100k.json" "$work/coco200/part-$k" --to coco --images none --shard $k/200 >/dev/null
  done
fi
$graspkit convert "$work/coco100k.json" "$work/coco-one" --to coco --images none --overwrite >/dev/null
for round in $(seq "$rounds"); do
  rm -rf "$work/coco-merged" "$work/coco-merged.graspkit.json"
  /usr/bin/time -f "round $round: merge %e s wall, %U s user + %S s sys CPU, %M KB peak RSS" \
    $graspkit merge "$work"/coco200/part-* --out "$work/coco-merged" --images none >/dev/null 2>"$work/time.txt"
  tail -1 "$work/time.txt"
done
diff -r "$work/coco-one" "$work/coco-merged" >/dev/null && echo "merged = one conversion of the 100,000 images: identical bytes" \
  || echo "merged differs from one conversion"
