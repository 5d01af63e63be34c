#!/usr/bin/env python3
"""Write a COCO segm truth + results pair with 20-vertex polygons, for timing
`graspkit eval --metric coco --iou-type segm`.
usage: make_segm_scale.py OUT_DIR [images=1000] [gt_per_image=7] [dets_per_image=100] [seed=0]
Truth: 640 x 480 images, 80 classes, star-shaped 20-vertex polygons (area = polygon area),
1 % crowd; results: polygon segmentations (30 % near a truth), scores in [0, 1]."""
import json, math, os, random, sys

out = sys.argv[1]
n_img = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
n_gt = int(sys.argv[3]) if len(sys.argv) > 3 else 7
n_dt = int(sys.argv[4]) if len(sys.argv) > 4 else 100
rng = random.Random(int(sys.argv[5]) if len(sys.argv) > 5 else 0)
os.makedirs(out, exist_ok=True)


def polygon(cx, cy, r):
    pts = []
    for k in range(20):
        a = 2 * math.pi * k / 20
        rr = r * rng.uniform(0.7, 1.0)
        pts += [min(max(cx + rr * math.cos(a), 0), 639), min(max(cy + rr * math.sin(a), 0), 479)]
    return pts


def box_area(p):
    xs, ys = p[0::2], p[1::2]
    a = sum(xs[i] * ys[(i + 1) % 20] - xs[(i + 1) % 20] * ys[i] for i in range(20)) / 2
    return [min(xs), min(ys), max(xs) - min(xs), max(ys) - min(ys)], abs(a)


images, anns, dets, aid = [], [], [], 1
for i in range(1, n_img + 1):
    images.append({"id": i, "file_name": "%012d.jpg" % i, "width": 640, "height": 480})
    gts = []
    for _ in range(rng.randint(1, 2 * n_gt - 1)):
        cx, cy, r, c = rng.uniform(20, 620), rng.uniform(20, 460), rng.uniform(4, 120), rng.randint(1, 80)
        p = polygon(cx, cy, r)
        bb, area = box_area(p)
        anns.append({"id": aid, "image_id": i, "category_id": c, "segmentation": [p], "bbox": bb, "area": area,
                     "iscrowd": 1 if rng.random() < 0.01 else 0})
        gts.append((cx, cy, r, c)); aid += 1
    for _ in range(n_dt):
        if rng.random() < 0.3:
            cx, cy, r, c = rng.choice(gts)
            cx += rng.gauss(0, r * 0.1); cy += rng.gauss(0, r * 0.1); r *= rng.uniform(0.8, 1.2)
        else:
            cx, cy, r, c = rng.uniform(20, 620), rng.uniform(20, 460), rng.uniform(4, 120), rng.randint(1, 80)
        p = [round(v, 2) for v in polygon(cx, cy, r)]
        bb, _ = box_area(p)
        dets.append({"image_id": i, "category_id": c, "segmentation": [p], "bbox": bb, "score": round(rng.random(), 5)})
json.dump({"images": images, "annotations": anns, "categories": [{"id": k + 1, "name": "c%d" % k} for k in range(80)]},
          open(os.path.join(out, "gt.json"), "w"))
json.dump(dets, open(os.path.join(out, "dt.json"), "w"))
print(len(images), "images", len(anns), "truths", len(dets), "detections")
