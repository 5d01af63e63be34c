#!/usr/bin/env python3
"""Writes a COCO instances file for the formats benchmarks: IMAGES images of 640 x 480,
3-11 objects each (7 on average) over 80 categories with COCO's sparse ids, each a polygon of
8-24 vertices (a noisy ellipse, like hand-drawn outlines) with its bbox and a carried area,
and 1 % crowd regions as uncompressed RLE. Deterministic for a seed.
usage: coco_make_instances.py OUT.json [images=10000] [seed=0]"""
import json, math, random, sys

out = sys.argv[1]
n_images = int(sys.argv[2]) if len(sys.argv) > 2 else 10000
rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 0)
W, H = 640, 480
ids = [i for i in range(1, 91) if i not in (12, 26, 29, 30, 45, 66, 68, 69, 71, 83)]
categories = [{"id": c, "name": "class%d" % c, "supercategory": "thing"} for c in ids]
images, annotations = [], []
aid = 1
for i in range(1, n_images + 1):
    images.append({"id": i, "file_name": "%012d.jpg" % i, "width": W, "height": H, "license": 1})
    for _ in range(rng.randint(3, 11)):
        cx, cy = rng.uniform(40, W - 40), rng.uniform(40, H - 40)
        rx, ry = rng.uniform(5, 120), rng.uniform(5, 120)
        rx, ry = min(rx, cx, W - cx), min(ry, cy, H - cy)
        a0 = rng.uniform(0, math.pi)
        ann = {"id": aid, "image_id": i, "category_id": rng.choice(ids), "iscrowd": 0}
        if rng.random() < 0.01:
            # crowd: a rectangle as uncompressed column-major RLE
            x0, y0 = int(cx - rx), int(cy - ry)
            x1, y1 = min(int(cx + rx) + 1, W), min(int(cy + ry) + 1, H)
            counts, pos = [], 0
            for x in range(x0, x1):
                start = x * H + y0
                counts += [start - pos, y1 - y0]
                pos = start + (y1 - y0)
            counts.append(W * H - pos)
            ann.update(iscrowd=1, segmentation={"counts": counts, "size": [H, W]},
                       bbox=[x0, y0, x1 - x0, y1 - y0], area=(x1 - x0) * (y1 - y0))
        else:
            n = rng.randint(8, 24)
            ring = []
            for k in range(n):
                t = 2 * math.pi * k / n
                s = rng.uniform(0.85, 1.0)
                x = cx + s * (rx * math.cos(t) * math.cos(a0) - ry * math.sin(t) * math.sin(a0))
                y = cy + s * (rx * math.cos(t) * math.sin(a0) + ry * math.sin(t) * math.cos(a0))
                ring += [round(x, 2), round(y, 2)]
            xs, ys = ring[0::2], ring[1::2]
            area = 0.5 * abs(sum(xs[k] * ys[(k + 1) % n] - xs[(k + 1) % n] * ys[k] for k in range(n)))
            ann.update(segmentation=[ring], bbox=[min(xs), min(ys), round(max(xs) - min(xs), 2),
                       round(max(ys) - min(ys), 2)], area=round(area, 4))
        annotations.append(ann)
        aid += 1
info = {"description": "graspkit formats benchmark", "version": "1.0", "year": 2024}
licenses = [{"id": 1, "name": "CC BY 4.0", "url": "https://creativecommons.org/licenses/by/4.0/"}]
with open(out, "w") as f:
    json.dump({"info": info, "licenses": licenses, "images": images, "annotations": annotations,
               "categories": categories}, f)
print(len(images), "images", len(annotations), "annotations")
