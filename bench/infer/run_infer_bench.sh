#!/usr/bin/env bash
# The inference engine's benchmark (bench/infer/RESULTS.md):
#   bench/infer/run_infer_bench.sh [IMAGES=1000] [REPEATS=3]
# 1. composite scenes from the samples (COCO, 640 x 480), IMAGES of them and 10,000 for memory;
# 2. graspkit infer with the bundled model on 2 threads against a python3-opencv runner of
#    the same graph doing the same work (bench/infer/cv2_runner.py), run alternately;
# 3. the forward passes' share of graspkit's wall time (its own stage timings);
# 4. peak memory at IMAGES and at 10,000 images;
# 5. eval --model against infer + eval run separately;
# 6. for the record, PyTorch's CPU forward of the same network (bench/infer/torch_forward.py).
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-1000}
repeats=${2:-3}
gk=build/cli/graspkit
model=samples/models/tabletop-yolov8.onnx
work=/tmp/gk-infer-bench
mkdir -p "$work"
for count in "$n" 10000; do
  if [ ! -d "$work/scenes-$count" ]; then
    $gk composite --objects samples/tabletop/labelme --backgrounds samples/synthesis/backgrounds --count "$count" \
      --out "$work/scenes-$count" --to coco --config samples/synthesis/composite.yaml --seed 99 --quiet >/dev/null
  fi
done
$gk infer --check "$model" --export-cut "$work/cut.onnx" --overwrite >/dev/null
images="$work/scenes-$n/images/default"
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$repeats"); do
  /usr/bin/time -f "graspkit: %e s wall, %M KB peak" $gk infer --model "$model" --images "$work/scenes-$n" \
    --out "$work/det.json" --overwrite --threads 2 --quiet --json > "$work/gk.json"
  /usr/bin/python3 -c "import json; r=json.load(open('$work/gk.json'))['result']; print(f\"graspkit infer: {r['images']} images in {r['wall_s']:.2f} s ({r['images_per_s']:.1f} images/s; {r['streams']} forward streams busy {100*r['forward_busy']:.1f} % of the wall time)\")"
  /usr/bin/time -f "cv2 runner: %e s wall, %M KB peak" /usr/bin/python3 bench/infer/cv2_runner.py "$work/cut.onnx" "$images" \
    "$work/cv2.json" 2
done
echo "== memory: 1,000 and 10,000 images, from an image folder and from the COCO dataset"
for count in "$n" 10000; do
  /usr/bin/time -f "graspkit folder $count: %e s wall, %M KB peak" $gk infer --model "$model" \
    --images "$work/scenes-$count/images/default" --out "$work/det-f$count.json" --overwrite --threads 2 --quiet >/dev/null
  /usr/bin/time -f "graspkit coco $count: %e s wall, %M KB peak" $gk infer --model "$model" --images "$work/scenes-$count" \
    --out "$work/det-c$count.json" --overwrite --threads 2 --quiet >/dev/null
done
echo "== one forward stream on both cores (--streams 1) against the default (one per core)"
$gk infer --model "$model" --images "$work/scenes-$n" --out "$work/det1.json" --overwrite --threads 2 --streams 1 --quiet \
  --json | /usr/bin/python3 -c "import json,sys; r=json.load(sys.stdin)['result']; print(f\"--streams 1: {r['images_per_s']:.1f} images/s, forward busy {100*r['forward_busy']:.1f} %\")"
echo "== eval --model against infer + eval"
/usr/bin/time -f "eval --model: %e s wall" $gk eval --model "$model" --gt "$work/scenes-$n" --metric coco --quiet \
  > "$work/evalmodel.txt"
/usr/bin/time -f "infer (conf 0.001): %e s wall" $gk infer --model "$model" --images "$work/scenes-$n" --out "$work/det001.json" \
  --conf 0.001 --overwrite --quiet >/dev/null
/usr/bin/time -f "eval: %e s wall" $gk eval --det "$work/det001.json" --gt "$work/scenes-$n" --metric coco > "$work/eval.txt"
grep -m1 "Average Precision  (AP) @\[ IoU=0.50 " "$work/evalmodel.txt" | sed 's/^/eval --model: /'
grep -m1 "Average Precision  (AP) @\[ IoU=0.50 " "$work/eval.txt" | sed 's/^/infer + eval: /'
echo "== PyTorch CPU forward of the same network, for the record"
/usr/bin/python3 bench/infer/torch_forward.py samples/models/tabletop-yolov8.pt "$work/cut.onnx"
