#!/usr/bin/env bash
# Benchmark of `graspkit augment` (issue 7): the floor (decode + encode with OpenCV only),
# graspkit, and the Python OpenCV baseline, on the same 1,000 images, in interleaved
# rounds; then graspkit's peak memory at 1,000 and 10,000 images.
# usage: bench/augment/run.sh [WORK_DIR] [ROUNDS]     (results: bench/augment/RESULTS.md)
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-/tmp/graspkit-bench-augment}
rounds=${2:-3}
threads=2
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGRASPKIT_BENCH=ON >/dev/null
cmake --build build --target graspkit augment_bench_data augment_codec_floor -j2 >/dev/null
graspkit=build/cli/graspkit
mkdir -p "$work"
for n in 1000 10000; do
  [ -d "$work/data$n" ] || build/bench/augment/augment_bench_data $n "$work/data$n"
done

measure() {  # label, command...: prints "label: wall s, peak RSS"
  local label=$1; shift
  /usr/bin/time -f "$label: %e s wall, %U s user + %S s sys CPU, %M KB peak RSS" "$@" >/dev/null 2>"$work/time.txt" || { cat "$work/time.txt"; exit 1; }
  tail -1 "$work/time.txt"
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
for round in $(seq "$rounds"); do
  echo "round $round"
  rm -rf "$work/floor" "$work/out" "$work/out.graspkit.json" "$work/py"
  measure "  floor (OpenCV decode + encode q95, $threads threads)" \
    build/bench/augment/augment_codec_floor "$work/data1000" "$work/floor" $threads
  measure "  graspkit augment ($threads threads)" \
    $graspkit augment "$work/data1000" "$work/out" --config bench/augment/pipeline.yaml --threads $threads --quiet
  measure "  python3-opencv baseline ($threads processes)" \
    /usr/bin/python3 bench/augment/baseline.py "$work/data1000" "$work/py" $threads
  measure "  python3-opencv baseline, glibc malloc tuned ($threads processes)" \
    env GLIBC_TUNABLES=glibc.malloc.mmap_threshold=67108864:glibc.malloc.trim_threshold=268435456 \
    /usr/bin/python3 bench/augment/baseline.py "$work/data1000" "$work/py2" $threads
  rm -rf "$work/py2"
done
rm -rf "$work/out10000" "$work/out10000.graspkit.json"
measure "graspkit augment, 10,000 images ($threads threads)" \
  $graspkit augment "$work/data10000" "$work/out10000" --config bench/augment/pipeline.yaml --threads $threads --quiet
rm -rf "$work/out10000"
