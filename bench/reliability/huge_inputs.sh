#!/usr/bin/env bash
# Memory on huge inputs (issue 17): peak resident memory and time of `graspkit info` and
# `graspkit convert` on generated files, beside the file's size (the baseline: what
# holding the bytes once costs).
#   bench/reliability/huge_inputs.sh [WORK_DIR] [GRASPKIT]
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-/tmp/graspkit-huge}
gk=${2:-build/cli/graspkit}
mkdir -p "$work"
# 1,000,000 boxes with polygons in one 4000 x 3000 image, as COCO (about 200 MB).
[ -f "$work/one_image_1m.json" ] || /usr/bin/python3 - "$work/one_image_1m.json" <<'PY'
import random, sys
random.seed(1)
with open(sys.argv[1], 'w') as f:
    f.write('{"images": [{"id": 1, "file_name": "a.jpg", "width": 4000, "height": 3000}], '
            '"categories": [{"id": 1, "name": "cup"}], "annotations": [')
    for i in range(1000000):
        x, y = random.uniform(0, 3900), random.uniform(0, 2900)
        f.write(('' if i == 0 else ',') + '{"id": %d, "image_id": 1, "category_id": 1, "bbox": [%.2f, %.2f, 20, 30], '
                '"area": 600, "iscrowd": 0, "segmentation": [[%.2f, %.2f, %.2f, %.2f, %.2f, %.2f, %.2f, %.2f]]}'
                % (i + 1, x, y, x, y, x + 20, y, x + 20, y + 30, x, y + 30))
    f.write(']}')
PY
# One LabelMe file whose imageData is a 200 MB base64 string (a 150 MB BMP).
if [ ! -f "$work/labelme/big.json" ]; then
  mkdir -p "$work/labelme"
  /usr/bin/python3 - "$work/labelme/big.json" <<'PY'
import base64, json, struct, sys
w, h = 10000, 5000  # 24-bit BMP: 150 MB of pixels
row = (w * 3 + 3) // 4 * 4
header = b'BM' + struct.pack('<IHHI', 54 + row * h, 0, 0, 54) + struct.pack('<IiiHHIIiiII', 40, w, h, 1, 24, 0, row * h, 2835, 2835, 0, 0)
data = base64.b64encode(header + bytes(row * h)).decode()
json.dump({"version": "5.2.1", "flags": {}, "shapes": [{"label": "cup", "points": [[1, 1], [50, 50]], "group_id": None,
           "shape_type": "rectangle", "flags": {}}], "imagePath": "big.bmp", "imageData": data,
           "imageHeight": h, "imageWidth": w}, open(sys.argv[1], 'w'))
PY
fi
measure() {
  local what=$1
  shift
  /usr/bin/time -f "$what: %M KB peak resident, %e s wall, %U s user" "$@" > /dev/null 2> "$work/time.txt" || true
  tail -1 "$work/time.txt"
}
echo "one_image_1m.json: $(stat -c %s "$work/one_image_1m.json") bytes"
measure "info (COCO, 1,000,000 objects)" "$gk" info "$work/one_image_1m.json"
measure "convert to YOLO (COCO, 1,000,000 objects)" "$gk" convert "$work/one_image_1m.json" "$work/yolo" --to yolo \
  --images none --quiet --overwrite
echo "labelme/big.json: $(stat -c %s "$work/labelme/big.json") bytes"
measure "info (LabelMe, 200 MB imageData)" "$gk" info "$work/labelme"
measure "convert to VOC with the image (LabelMe, 200 MB imageData)" "$gk" convert "$work/labelme" "$work/voc" --to voc \
  --images copy --quiet --overwrite
