#!/usr/bin/env bash
# Benchmarks of `graspkit composite` and `graspkit sequences` (issue 4) against hand-written
# Python OpenCV baselines, on the project's own samples (samples/tabletop/labelme: 10
# photos; samples/synthesis/backgrounds: a conveyor and a turntable), 2 threads.
# usage: bench/augment/synth_run.sh [WORK_DIR] [ROUNDS] [PYTHON yes|no]   (results: bench/augment/RESULTS_synth.md)
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-/tmp/graspkit-bench-synth}
rounds=${2:-2}
python=${3:-yes}  # "no" skips the (slow) Python baselines
threads=2
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGRASPKIT_BENCH=ON >/dev/null
cmake --build build --target graspkit augment_codec_floor -j2 >/dev/null
graspkit=build/cli/graspkit
objects=samples/tabletop/labelme
backgrounds=samples/synthesis/backgrounds
mkdir -p "$work"

measure() {  # label, command...: prints "label: wall s, peak RSS"
  local label=$1; shift
  /usr/bin/time -f "$label: %e s wall, %U s user, %S s sys, %M KB peak RSS" "$@" >/dev/null 2>"$work/time.txt" || { cat "$work/time.txt"; exit 1; }
  tail -1 "$work/time.txt"
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
for round in $(seq "$rounds"); do
  echo "round $round"
  rm -rf "$work/scenes" "$work/scenes.stacking" "$work/scenes.graspkit.json" "$work/py_scenes"
  measure "  graspkit composite, 5,000 images, COCO ($threads threads)" \
    $graspkit composite --objects $objects --backgrounds $backgrounds --count 5000 --out "$work/scenes" --to coco \
    --config bench/augment/synth_composite.yaml --threads $threads --quiet
  rm -rf "$work/floor"
  measure "  floor: OpenCV decode + encode (q95) of those 5,000 images ($threads threads)" \
    build/bench/augment/augment_codec_floor "$work/scenes/images/default" "$work/floor" $threads
  [ "$python" = no ] || measure "  python3-opencv composite baseline, 5,000 images ($threads processes)" \
    /usr/bin/python3 bench/augment/synth_composite_baseline.py $objects $backgrounds 5000 "$work/py_scenes" $threads
  rm -rf "$work/seq" "$work/seq.graspkit.json" "$work/py_seq"
  measure "  graspkit sequences, 200,000 samples 3x128x128, 5 steps ($threads threads)" \
    $graspkit sequences --objects $objects --platform conveyor --count 200000 --out "$work/seq" --threads $threads --quiet
  rm -rf "$work/seq"
  measure "  floor: writing the same 9.8 GB in 48 MB blocks (dd, page cache, no sync)" \
    dd if=/dev/zero of="$work/floor.bin" bs=48M count=195
  rm -f "$work/floor.bin"
  [ "$python" = no ] || measure "  python3-opencv sequences baseline, 20,000 samples ($threads processes)" \
    /usr/bin/python3 bench/augment/synth_sequences_baseline.py $objects 20000 "$work/py_seq" $threads
  rm -rf "$work/py_seq"
done
rm -rf "$work/seq20k" "$work/seq20k.graspkit.json"
measure "graspkit sequences, 20,000 samples (memory at a tenth of the count)" \
  $graspkit sequences --objects $objects --platform conveyor --count 20000 --out "$work/seq20k" --threads $threads --quiet
rm -rf "$work/seq20k"
