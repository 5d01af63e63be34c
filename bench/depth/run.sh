#!/usr/bin/env bash
# The depth library's targets (issue 14), measured in one run: bench/depth/RESULTS.md.
#   bench/depth/run.sh [COUNT=1000] [WORK=/tmp/depthbench]
# 1. graspkit scenes: COUNT scenes of 640 x 480 on 2 cores and on 1 (scenes per second);
# 2. graspkit grasp + eval --metric grasp3d on them: clean and sensor-noise depth, from the
#    sorting cell's top-down camera and the fetch robot's oblique one;
# 3. grasp_bench: grasp estimation per object (one core), whole-image normals, PCL's
#    normals on the same neighbourhoods.
set -euo pipefail
cd "$(dirname "$0")/../.."
count=${1:-1000}
work=${2:-/tmp/depthbench}
gk=build/cli/graspkit
cmake --build build --target graspkit grasp_bench > /dev/null
mkdir -p "$work"
seconds() { local s e; s=$(date +%s.%N); "$@" > /dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }

echo "## scenes (count $count, $(nproc) cores)"
for threads in 2 1; do
  rm -rf "$work/speed"
  t=$(seconds $gk scenes --config samples/depth/scenes.yaml --count "$count" --out "$work/speed" --threads $threads --quiet)
  echo "threads $threads: $t s, $(echo "$count / $t" | bc -l | xargs printf '%.0f') scenes/s"
done
rm -rf "$work/speed"
t=$(seconds $gk scenes --config samples/depth/scenes.yaml --noise sensor --count "$count" --out "$work/speed" --threads 2 --quiet)
echo "sensor noise, threads 2: $t s, $(echo "$count / $t" | bc -l | xargs printf '%.0f') scenes/s"

for camera in scenes scenes-oblique; do
  for noise in clean sensor; do
    dir="$work/$camera-$noise"
    rm -rf "$dir" "$dir.json"
    $gk scenes --config samples/depth/$camera.yaml --noise $noise --count "$count" --out "$dir" --quiet > /dev/null
    $gk grasp --depth "$dir/depth" --camera "$dir/camera.yaml" --det "$dir/labels.json" \
      --base-from-camera "$dir/base_from_camera.json" --rules samples/depth/rules.yaml --out "$dir.json" --quiet \
      --threads 1 | sed -n 2p | sed "s/^/$camera $noise, /"
    echo "## $camera.yaml, $noise depth"
    $gk eval --metric grasp3d --gt "$dir/truth.json" --det "$dir.json"
  done
done

echo "## grasp_bench"
build/bench/depth/grasp_bench --scenes 200 --repeats 5 --config samples/depth/scenes.yaml
