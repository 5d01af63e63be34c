#!/usr/bin/env bash
# Conversion speed against the read + parse floor, on generated label sets without images.
# usage: bench/formats/run_convert_bench.sh [N=10000] [RUNS=5]
#   (after: scripts/build -DGRASPKIT_BENCH=ON)
# Prints, per conversion, the median wall time of RUNS runs of the floor (parse_floor:
# read the same files and parse them with the parser graspkit's reader uses, on all
# cores), of the reference floor (the same with tinyxml2 / nlohmann-json's parser, the
# libraries graspkit's own parsers replaced) and of `graspkit convert ... --images none`,
# the ratios, and graspkit's peak resident memory. For a target of one label file per
# image (YOLO) also the write floor: the floor plus creating one 200-byte file per input
# (parse_floor --write-each), the least such a conversion pays.
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-10000}
runs=${2:-5}
gk=build/cli/graspkit
bench=build/bench/formats
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bench/make_label_sets" "$work/in" "$n"
# The COCO instances file of the same size (polygons, 1 % crowd RLE), alone in its folder.
mkdir -p "$work/in/coco"
python3 bench/formats/coco_make_instances.py "$work/in/coco/instances.json" "$n" >/dev/null

# Median wall seconds, median CPU seconds (user + system) and the largest peak RSS (kB)
# of RUNS runs of a command.
measure() {
  local walls=() cpus=() peak=0
  for _ in $(seq "$runs"); do
    rm -rf "$work/out" "$work/out.graspkit.json"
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

echo "files: $n per set; $(nproc) cores; runs: $runs (median); load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-16s %8s %8s %8s %8s %6s %6s %7s %10s %10s %6s %8s\n' conversion floor_s ref_s write_s conv_s ratio r_ref r_write \
  floor_cpu conv_cpu ratio peak_MB
for case in "voc:coco:Annotations:xml:one" "coco:dota:.:coco:each" "labelme:yolo:.:json:each" "labelme:coco:.:json:one"; do
  IFS=: read -r from to sub ext files <<<"$case"
  src="$work/in/$from"
  [ "$from" = coco ] && src="$work/in/coco/instances.json"
  if ! "$gk" convert --help >/dev/null || ! "$gk" convert "$src" "$work/probe" --to "$to" --images none \
      >/dev/null 2>&1; then
    printf '%-16s %s\n' "$from -> $to" "(not available in this build)"
    continue
  fi
  rm -rf "$work/probe" "$work/probe.graspkit.json"
  read -r floor floor_cpu _ < <(measure "$bench/parse_floor" "$work/in/$from/$sub" "$ext" graspkit)
  read -r ref _ _ < <(measure "$bench/parse_floor" "$work/in/$from/$sub" "$ext" reference)
  write=- r_write=-
  if [ "$files" = each ]; then
    read -r write _ _ < <(measure "$bench/parse_floor" "$work/in/$from/$sub" "$ext" graspkit --write-each "$work/out")
  fi
  read -r convert convert_cpu peak < <(measure "$gk" convert "$src" "$work/out" --to "$to" --images none)
  [ "$write" = - ] || r_write=$(printf '%.2f' "$(echo "$convert / $write" | bc -l)")
  printf '%-16s %8.2f %8.2f %8s %8.2f %6.2f %6.2f %7s %10.2f %10.2f %6.2f %8.1f\n' "$from -> $to" "$floor" "$ref" "$write" "$convert" \
    "$(echo "$convert / $floor" | bc -l)" "$(echo "$convert / $ref" | bc -l)" "$r_write" "$floor_cpu" "$convert_cpu" \
    "$(echo "$convert_cpu / $floor_cpu" | bc -l)" "$(echo "$peak / 1024" | bc -l)"
done
