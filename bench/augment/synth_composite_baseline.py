#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The composite benchmark's baseline: copy-paste scenes written by hand with Python's
OpenCV bindings and NumPy, as the moving-object paper and Dwibedi et al.'s
syndata-generation do: cut each LabelMe polygon out of its photo, then per scene pick a
background and 2-4 objects, scale 0.7-1.1, rotate, flip (p 0.5), warpAffine the crop and
its mask, paste (hard edge), transform the polygon points with the same matrix, write
JPEG quality 95, and one COCO JSON (polygons, boxes from the moved points) at the end.
Less label work than graspkit: no clipping to the image, no occlusion update of covered
objects, no stacking graph.

usage: synth_composite_baseline.py OBJECTS_DIR BACKGROUNDS_DIR COUNT OUT_DIR PROCESSES
"""
import glob
import json
import math
import multiprocessing
import os
import sys

import cv2
import numpy as np

CUTOUTS = []
BACKGROUNDS = []


def load(objects_dir, backgrounds_dir):
    for path in sorted(glob.glob(os.path.join(objects_dir, "*.json"))):
        with open(path) as f:
            label = json.load(f)
        photo = cv2.imread(os.path.join(objects_dir, label["imagePath"]), cv2.IMREAD_COLOR)
        for shape in label["shapes"]:
            if shape.get("shape_type", "polygon") != "polygon":
                continue
            points = np.array(shape["points"], np.float64)
            x0, y0 = np.floor(points.min(0)).astype(int)
            x1, y1 = np.ceil(points.max(0)).astype(int)
            x0, y0 = max(x0, 0), max(y0, 0)
            crop = photo[y0:y1, x0:x1].copy()
            mask = np.zeros(crop.shape[:2], np.uint8)
            cv2.fillPoly(mask, [np.round(points - (x0, y0)).astype(np.int32)], 1)
            CUTOUTS.append((shape["label"], crop, mask, points - (x0, y0)))
    for path in sorted(glob.glob(os.path.join(backgrounds_dir, "*.jpg"))):
        BACKGROUNDS.append(cv2.resize(cv2.imread(path, cv2.IMREAD_COLOR), (640, 480)))


def init_worker(objects_dir, backgrounds_dir):
    cv2.setNumThreads(1)
    load(objects_dir, backgrounds_dir)


def scene(job):
    index, out_dir = job
    rng = np.random.default_rng(index)
    image = BACKGROUNDS[rng.integers(len(BACKGROUNDS))].copy()
    annotations = []
    for _ in range(rng.integers(2, 5)):
        name, crop, mask, points = CUTOUTS[rng.integers(len(CUTOUTS))]
        s = rng.uniform(0.7, 1.1) * (-1 if rng.random() < 0.5 else 1)
        a = rng.uniform(-math.pi, math.pi)
        cx, cy = rng.uniform(0, 640), rng.uniform(0, 480)
        h, w = mask.shape
        c, d = math.cos(a) * abs(s), math.sin(a) * abs(s)
        m = np.array([[c * np.sign(s), -d, 0], [d * np.sign(s), c, 0]])
        m[:, 2] = (cx, cy) - m[:, :2] @ (w / 2, h / 2)
        warped = cv2.warpAffine(crop, m, (640, 480), flags=cv2.INTER_LINEAR)
        alpha = cv2.warpAffine(mask, m, (640, 480), flags=cv2.INTER_NEAREST).astype(bool)
        image[alpha] = warped[alpha]
        moved = points @ m[:, :2].T + m[:, 2]
        x0, y0 = moved.min(0)
        x1, y1 = moved.max(0)
        annotations.append({"category": name, "segmentation": [moved.round(2).ravel().tolist()],
                            "bbox": [x0, y0, x1 - x0, y1 - y0]})
    file = f"{index:06d}.jpg"
    cv2.imwrite(os.path.join(out_dir, file), image, [cv2.IMWRITE_JPEG_QUALITY, 95])
    return file, annotations


def main():
    objects_dir, backgrounds_dir, count, out_dir, processes = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], int(sys.argv[5])
    os.makedirs(out_dir, exist_ok=True)
    with multiprocessing.Pool(processes, init_worker, (objects_dir, backgrounds_dir)) as pool:
        results = pool.map(scene, [(i, out_dir) for i in range(count)], chunksize=16)
    categories = sorted({a["category"] for _, anns in results for a in anns})
    coco = {"images": [], "annotations": [], "categories": [{"id": i + 1, "name": n} for i, n in enumerate(categories)]}
    for image_id, (file, anns) in enumerate(results, 1):
        coco["images"].append({"id": image_id, "file_name": file, "width": 640, "height": 480})
        for a in anns:
            coco["annotations"].append({"id": len(coco["annotations"]) + 1, "image_id": image_id,
                                        "category_id": categories.index(a["category"]) + 1, "segmentation": a["segmentation"],
                                        "bbox": a["bbox"], "area": a["bbox"][2] * a["bbox"][3], "iscrowd": 0})
    with open(os.path.join(out_dir, "annotations.json"), "w") as f:
        json.dump(coco, f)


if __name__ == "__main__":
    main()
