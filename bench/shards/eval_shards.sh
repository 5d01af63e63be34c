#!/usr/bin/env bash
# Sharded evaluation: eval --shard K/N --partial of N shards (default 10), then graspkit
# merge, against one eval. The merged report must equal one eval's byte for byte (the
# twelve numbers included). Prints the wall and CPU time of one run, of each shard, and of
# the merge. Two cases:
#   bbox: the COCO benchmark at val2017 scale of bench/infer/coco_scale.sh (5,000 images,
#         34,802 truths, 500,000 detections; made by ../shared/bench/make_coco_scale.py)
#   segm: the 20-vertex polygon benchmark of bench/infer (make_segm_scale.py: 1,000 images,
#         6,984 truths, 100,000 polygon results)
# usage: bench/shards/eval_shards.sh [SHARDS] [BBOX_DIR] [SEGM_DIR]   (repository root, Release build)
set -euo pipefail
shards="${1:-10}"
bbox="${2:-/tmp/graspkit-coco-scale}"
segm="${3:-/tmp/segm_scale}"
bin=build/cli/graspkit
[ -f "$bbox/dt.json" ] || python3 ../shared/bench/make_coco_scale.py "$bbox"
[ -f "$segm/dt.json" ] || python3 bench/infer/make_segm_scale.py "$segm"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# run NAME CMD...: runs CMD, appends "NAME wall_s cpu_s" to $work/times.
run() {
  local name=$1; shift
  /usr/bin/time -f "$name %e %U %S" -a -o "$work/times" "$@"
}

bench() {
  local case=$1; shift
  local args=(eval --metric coco "$@")
  : > "$work/times"
  "$bin" "${args[@]}" --json > /dev/null  # warm the page cache
  run one "$bin" "${args[@]}" --json > "$work/$case-one.json"
  for ((k = 0; k < shards; k++)); do
    run "shard$k" "$bin" "${args[@]}" --shard "$k/$shards" --partial "$work/$case-part$k.json" > /dev/null
  done
  run merge "$bin" merge "$work/$case"-part*.json --json > "$work/$case-merged.json"
  echo "== $case: ${args[*]}"
  awk -v n="$shards" '
    { wall[$1] = $2; cpu[$1] = $3 + $4 }
    END {
      printf "one run:  %.2f s wall, %.2f s CPU\n", wall["one"], cpu["one"];
      for (k = 0; k < n; k++) { w = wall["shard" k]; c = cpu["shard" k]; sw += w; sc += c;
        if (w > mw) mw = w; if (!k || w < lw) lw = w }
      printf "%d shards: %.2f-%.2f s wall each (%.2f s one after another), %.2f s CPU in all\n", n, lw, mw, sw, sc;
      printf "merge:    %.2f s wall, %.2f s CPU\n", wall["merge"], cpu["merge"];
    }' "$work/times"
  printf 'parts: %s bytes in all\n' "$(cat "$work/$case"-part*.json | wc -c)"
  python3 -c 'import json,sys; print("twelve stats:", " ".join("%.10f" % v for v in json.load(open(sys.argv[1]))["result"]["stats_array"]))' "$work/$case-one.json"
  if cmp -s "$work/$case-one.json" "$work/$case-merged.json"; then
    echo "merged report == one run's report, byte for byte"
  else
    echo "MERGED REPORT DIFFERS" >&2
    diff "$work/$case-one.json" "$work/$case-merged.json" | head -20 >&2
    exit 1
  fi
}

uptime
bench bbox --gt "$bbox/gt.json" --det "$bbox/dt.json"
bench segm --iou-type segm --gt "$segm/gt.json" --det "$segm/dt.json"
