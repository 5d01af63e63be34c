#!/usr/bin/env bash
# The motion targets (issue 15), measured in one run: bench/motion/RESULTS.md.
#   bench/motion/run.sh [WORK=/tmp/motionbench] [SEQUENCES=2000] [MANY=200000]
# 1. numbering: every method on conveyor, turntable and still-turntable videos (reordered
#    detections, 5 % misses, 2 % false positives), scored with eval --metric mot;
# 2. track speed: 10,000 frames x 20 objects, every method, against the paper's numbering
#    as a numpy script (the same ids: the outputs are compared);
# 3. prediction accuracy: every method on held-out conveyor and turntable sequences;
# 4. physics speed: MANY sequences, graspkit predict from labels and from masks, and the
#    predictors alone (predict_bench);
# 5. network runner: graspkit predict --method model against python3-opencv running the
#    same files, best of 3 each, alternating.
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-/tmp/motionbench}
count=${2:-2000}
many=${3:-200000}
gk=build/cli/graspkit
py=/usr/bin/python3
cmake --build build --target graspkit predict_bench > /dev/null
mkdir -p "$work"
seconds() { local s e; s=$(date +%s.%N); "$@" > /dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
best3() { local best=999999 t; for _ in 1 2 3; do t=$(seconds "$@"); best=$(echo "if ($t < $best) $t else $best" | bc); done; echo "$best"; }
objects=samples/tabletop/labelme

echo "## 1. numbering"
for set in conveyor:samples/motion/videos-conveyor.yaml turntable:samples/motion/videos-turntable.yaml \
           still-turntable:bench/motion/videos-still-turntable.yaml; do
  name=${set%%:*}; config=${set#*:}
  [ -d "$work/v-$name" ] || $gk videos --objects $objects --config "$config" --count 4 --no-images --out "$work/v-$name" --quiet > /dev/null
  if [ "$name" = conveyor ]; then prior="--motion cv"; prior_label=cv; else prior="--motion rotation --turntable-centre 320,240"; prior_label=rotation; fi
  for m in "greedy:--method greedy" "hungarian:--method hungarian" \
           "hungarian_${prior_label}_age_10:--method hungarian $prior --max-age 10" \
           "hungarian_${prior_label}_age_10_hits_3_fill_20:--method hungarian $prior --max-age 10 --min-hits 3 --fill-gaps 20" \
           "sort:--method sort" "bytetrack:--method bytetrack" "bytetrack_fill_20:--method bytetrack --fill-gaps 20"; do
    label=${m%%:*}; args=${m#*:}
    # shellcheck disable=SC2086
    $gk track --det "$work/v-$name" --out "$work/t-$name-$label" --overwrite --gt "$work/v-$name" --json $args \
      > "$work/track-$name--$label.json"
  done
done
$py bench/motion/summarize.py numbering "$work"

echo "## 2. track speed (10,000 frames x 20 objects)"
[ -d "$work/v-speed" ] || $gk videos --objects $objects --config bench/motion/videos-speed.yaml --out "$work/v-speed" --quiet > /dev/null
det="$work/v-speed/video_0000/det/det.txt"
echo "detections: $(wc -l < "$det")"
for m in greedy hungarian sort bytetrack; do
  echo "graspkit track --method $m: $(best3 $gk track --det "$det" --out "$work/speed-$m.txt" --method $m --overwrite --quiet) s (read, track, write)"
done
t=$(best3 $py bench/motion/baseline_track.py "$det" "$work/speed-python.txt")
echo "numpy greedy numbering (bench/motion/baseline_track.py, python3 start included): $t s"
if cmp -s <(cut -d, -f1-6 "$work/speed-greedy.txt") "$work/speed-python.txt"; then echo "same ids as graspkit greedy"; else echo "IDS DIFFER"; fi

echo "## 3. prediction accuracy ($count held-out sequences each)"
for platform in conveyor turntable; do
  seq="$work/s-$platform"
  [ -d "$seq" ] || $gk sequences --objects $objects --config samples/motion/sequences-test-$platform.yaml --count "$count" --out "$seq" --quiet > /dev/null
  run_method() {  # label, then predict's arguments
    local label=$1; shift
    $gk predict --sequences "$seq" --out "$work/p-$platform-$label.json" --overwrite --quiet "$@" > /dev/null
    $gk eval --metric prediction --gt "$seq" --det "$work/p-$platform-$label.json" --json > "$work/eval-$platform--$label.json"
  }
  for m in cv ca kalman circle; do run_method $m --method $m; done
  if [ $platform = conveyor ]; then
    run_method cv_belt_0 --method cv --belt-direction-deg 0
    run_method kalman_belt_0 --method kalman --belt-direction-deg 0
  else
    run_method circle_centre_from_all --method circle --centre-from-all
  fi
  for layout in net1 net2; do run_method $layout --method model --model samples/models/predict-$layout.onnx --layout $layout; done
done
$py bench/motion/summarize.py prediction "$work"

echo "## 4. physics speed ($many sequences)"
[ -d "$work/s-many" ] || $gk sequences --objects $objects --config samples/motion/sequences-test-turntable.yaml --seed 7 --count "$many" --out "$work/s-many" --quiet > /dev/null
for m in cv circle; do
  for observe in labels masks; do
    $gk predict --sequences "$work/s-many" --out "$work/many-$m.json" --method $m --observe $observe --overwrite --json \
      | $py -c "import json,sys; r=json.load(sys.stdin)['result']; print('graspkit predict --method $m --observe $observe: %d sequences in %.2f s (reading, observing, predicting; not writing)' % (r['predicted'], r['seconds']))"
  done
done
echo "wall, with writing the predictions: $(seconds $gk predict --sequences "$work/s-many" --out "$work/many-cv.json" --method cv --observe labels --overwrite --quiet) s (cv, labels)"
build/bench/motion/predict_bench physics "$work/s-turntable" $((many / count))

echo "## 5. network runner (held-out turntable sequences)"
for layout in net1 net2; do
  build/bench/motion/predict_bench model samples/models/predict-$layout.onnx $layout 4 2000
  for _ in 1 2 3; do
    $gk predict --sequences "$work/s-turntable" --out "$work/runner.json" --method model --model samples/models/predict-$layout.onnx \
      --layout $layout --overwrite --json | $py -c "import json,sys; r=json.load(sys.stdin)['result']; print('graspkit $layout: %.0f samples/s' % r['per_second'])"
    $py bench/motion/baseline_predict_opencv.py "$work/s-turntable" samples/models/predict-$layout.onnx $layout | sed "s/^/python3-opencv $layout: /"
  done
done
