#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The sequence benchmark's baseline: conveyor mask sequences written by hand with
Python's OpenCV bindings and NumPy: per sample one LabelMe polygon's mask, a random
scale, rotation and start point, 3 frames 0.5 s apart rendered with warpAffine (nearest)
at 128x128, and 5 future grasp labels (centroid and second-moment angle moved with the
pose); shards of 1,000 samples saved with numpy.save plus a JSON labels file.

usage: synth_sequences_baseline.py OBJECTS_DIR COUNT OUT_DIR PROCESSES
"""
import glob
import json
import math
import multiprocessing
import os
import sys

import cv2
import numpy as np

MASKS = []
SHARD = 1000


def init_worker(objects_dir):
    cv2.setNumThreads(1)
    for path in sorted(glob.glob(os.path.join(objects_dir, "*.json"))):
        with open(path) as f:
            label = json.load(f)
        for shape in label["shapes"]:
            if shape.get("shape_type", "polygon") != "polygon":
                continue
            points = np.array(shape["points"], np.float64)
            x0, y0 = np.floor(points.min(0)).astype(int)
            x1, y1 = np.ceil(points.max(0)).astype(int)
            mask = np.zeros((y1 - y0, x1 - x0), np.uint8)
            cv2.fillPoly(mask, [np.round(points - (x0, y0)).astype(np.int32)], 1)
            mo = cv2.moments(mask, True)
            centroid = np.array([mo["m10"] / mo["m00"], mo["m01"] / mo["m00"]])
            axis = 0.5 * math.atan2(2 * mo["mu11"], mo["mu20"] - mo["mu02"]) + math.pi / 2
            MASKS.append((shape["label"], mask, centroid, axis))


def shard(job):
    index, count, out_dir = job
    rng = np.random.default_rng(index)
    masks = np.zeros((count, 3, 128, 128), np.uint8)
    labels = []
    for i in range(count):
        name, mask, centroid, axis = MASKS[rng.integers(len(MASKS))]
        s, a = rng.uniform(0.15, 0.25), rng.uniform(-math.pi, math.pi)
        v = rng.uniform(3, 6) * 4 * np.array([1.0, 0.0])  # px/s
        start = rng.uniform(20, 108, 2)
        r = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]]) * s
        for t in range(3):
            m = np.hstack([r, (start + v * 0.5 * t - r @ centroid)[:, None]])
            masks[i, t] = cv2.warpAffine(mask, m, (128, 128), flags=cv2.INTER_NEAREST)
        future = []
        for k in range(1, 6):
            p = start + v * (1.0 + 0.5 * k)
            th = a + axis
            future.append({"step": k, "x": round(p[0], 4), "y": round(p[1], 4),
                           "sin2": round(math.sin(2 * th), 6), "cos2": round(math.cos(2 * th), 6)})
        labels.append({"sample": index * SHARD + i, "class": name, "future": future})
    np.save(os.path.join(out_dir, f"shard_{index:05d}.npy"), masks)
    with open(os.path.join(out_dir, f"shard_{index:05d}.json"), "w") as f:
        json.dump({"samples": labels}, f)


def main():
    objects_dir, count, out_dir, processes = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4])
    os.makedirs(out_dir, exist_ok=True)
    jobs = [(i, min(SHARD, count - i * SHARD), out_dir) for i in range((count + SHARD - 1) // SHARD)]
    with multiprocessing.Pool(processes, init_worker, (objects_dir,)) as pool:
        pool.map(shard, jobs, chunksize=1)


if __name__ == "__main__":
    main()
