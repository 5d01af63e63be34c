#!/usr/bin/env bash
# Conversion speed against the read + parse floor, on generated label sets without images.
# usage: bench/formats/run_convert_bench.sh [N=10000] [RUNS=5]
#   (after: scripts/build -DGRASPKIT_BENCH=ON)
# Prints, per conversion, the median wall time of RUNS runs of the floor (parse_floor:
# read the same files and parse them with the same parser on all cores) and of
# `graspkit convert ... --images none`, their ratio, and graspkit's peak resident memory.
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-10000}
runs=${2:-5}
gk=build/cli/graspkit
bench=build/bench/formats
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bench/make_label_sets" "$work/in" "$n"

# Median wall seconds and the largest peak RSS (kB) of RUNS runs of a command.
measure() {
  local times=() peak=0
  for _ in $(seq "$runs"); do
    rm -rf "$work/out" "$work/out.graspkit.json"
    /usr/bin/time -f "%e %M" -o "$work/time" "$@" >/dev/null 2>&1
    local line
    line=$(tail -1 "$work/time")
    times+=("${line% *}")
    local rss=${line#* }
    (( rss > peak )) && peak=$rss
  done
  local median
  median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (runs + 1) / 2 ))p")
  echo "$median $peak"
}

echo "files: $n per set; $(nproc) cores; runs: $runs (median)"
printf '%-18s %10s %10s %8s %14s\n' conversion floor_s convert_s ratio peak_rss_MB
for case in "voc:coco:Annotations:xml" "labelme:yolo:.:json" "labelme:coco:.:json"; do
  IFS=: read -r from to sub ext <<<"$case"
  if ! "$gk" convert --help >/dev/null || ! "$gk" convert "$work/in/$from" "$work/probe" --to "$to" --images none \
      >/dev/null 2>&1; then
    printf '%-18s %s\n' "$from -> $to" "(not available in this build)"
    continue
  fi
  rm -rf "$work/probe" "$work/probe.graspkit.json"
  read -r floor _ < <(measure "$bench/parse_floor" "$work/in/$from/$sub" "$ext")
  read -r convert peak < <(measure "$gk" convert "$work/in/$from" "$work/out" --to "$to" --images none)
  printf '%-18s %10s %10s %8.2f %14.1f\n' "$from -> $to" "$floor" "$convert" \
    "$(echo "$convert / $floor" | bc -l)" "$(echo "$peak / 1024" | bc -l)"
done
