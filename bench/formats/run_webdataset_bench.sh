#!/usr/bin/env bash
# `convert` to webdataset shards against `convert` to YOLO, on a LabelMe set with JPEG images.
# usage: bench/formats/run_webdataset_bench.sh SRC [N=1000] [RUNS=3]
#   SRC: a LabelMe folder (NNNNNN.jpg + NNNNNN.json); its first N pairs are copied to a
#   temporary folder (SRC is not modified).   (after: scripts/build)
# Prints, per case, the median wall and CPU (user + system) seconds of RUNS runs, the
# largest peak resident memory, and the output's size. GNU tar of the same input folder
# (`tar cf`) is the floor: one sequential copy of the bytes into a tar.
set -euo pipefail
cd "$(dirname "$0")/../.."
src=${1:?usage: run_webdataset_bench.sh SRC [N] [RUNS]}
n=${2:-1000}
runs=${3:-3}
gk=$PWD/build/cli/graspkit
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/in"
for json in $(ls "$src"/*.json | sort | head -n "$n"); do
  cp "$json" "${json%.json}.jpg" "$work/in/"
done

measure() {
  local walls=() cpus=() peak=0
  for _ in $(seq "$runs"); do
    rm -rf "$work/out" "$work/out.graspkit.json" "$work/out.tar"
    sync
    /usr/bin/time -f "%e %U %S %M" -o "$work/time" "$@" >/dev/null 2>&1
    local wall user sys rss
    read -r wall user sys rss < <(tail -1 "$work/time")
    walls+=("$wall")
    cpus+=("$(echo "$user + $sys" | bc -l)")
    (( rss > peak )) && peak=$rss
  done
  local middle=$(( (runs + 1) / 2 ))
  echo "$(printf '%s\n' "${walls[@]}" | sort -n | sed -n "${middle}p")" \
       "$(printf '%s\n' "${cpus[@]}" | sort -n | sed -n "${middle}p")" "$peak"
}

size_mb() { du -sm "$1" | cut -f1; }

echo "images: $n ($(size_mb "$work/in") MB with labels); $(nproc) cores; runs: $runs (median);" \
     "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-34s %8s %8s %9s %8s\n' case wall_s cpu_s peak_MB out_MB
row() {
  local name=$1 out=$2; shift 2
  read -r wall cpu peak < <(measure "$@")
  printf '%-34s %8s %8s %9d %8s\n' "$name" "$wall" "$cpu" $(( peak / 1024 )) "$(size_mb "$out")"
}
row "tar cf (floor)" "$work/out.tar" tar cf "$work/out.tar" -C "$work/in" .
row "labelme -> yolo" "$work/out" "$gk" convert "$work/in" "$work/out" --to yolo
row "labelme -> webdataset (1 GB)" "$work/out" "$gk" convert "$work/in" "$work/out" --to webdataset
row "labelme -> webdataset (10 MB)" "$work/out" "$gk" convert "$work/in" "$work/out" --to webdataset --tar-size 10MB
"$gk" convert "$work/in" "$work/wds" --to webdataset --tar-size 10MB >/dev/null
row "webdataset -> yolo" "$work/out" "$gk" convert "$work/wds" "$work/out" --to yolo
row "info labelme" "$work/in" "$gk" info "$work/in"
row "info webdataset" "$work/wds" "$gk" info "$work/wds"
# Streaming: augment writes one sample at a time (one copy per image, flipped).
printf 'seed: 1\ncopies: 1\ntransforms:\n  - {type: hflip, p: 0.5}\n' > "$work/p.yaml"
row "augment labelme -> yolo" "$work/out" "$gk" augment "$work/in" "$work/out" --config "$work/p.yaml" --to yolo --quiet
row "augment labelme -> webdataset" "$work/out" "$gk" augment "$work/in" "$work/out" --config "$work/p.yaml" \
  --to webdataset --quiet
row "augment webdataset -> webdataset" "$work/out" "$gk" augment "$work/wds" "$work/out" --config "$work/p.yaml" \
  --to webdataset --quiet
