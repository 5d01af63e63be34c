#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The benchmark baseline: the pipeline of bench/augment/pipeline.yaml written with Python's
OpenCV bindings (Debian's python3-opencv) and NumPy, the way Albumentations calls them:
read LabelMe JSON and JPEG, flip (p 0.5), rotate +-10 deg (p 0.5), random crop 0.7-0.9
(p 0.3), Gaussian blur sigma 0.5-1.5 (p 0.2), Gaussian noise std 2-8 (p 0.2), write
JPEG quality 95 and LabelMe JSON. Polygon points follow the image (flip, affine, crop
offset) and are clamped to it, as with Albumentations' keypoint route; no exact
clipping, no visibility rule: less label work than graspkit does.

usage: baseline.py IN_FOLDER OUT_FOLDER PROCESSES
"""
import json
import math
import multiprocessing
import os
import sys
import time

import cv2
import numpy as np


def init_worker():
    cv2.setNumThreads(1)  # one process per core, as Albumentations advises


def augment(job):
    src, dst, name, seed = job
    rng = np.random.default_rng(seed)
    with open(os.path.join(src, name)) as f:
        label = json.load(f)
    image = cv2.imread(os.path.join(src, label["imagePath"]), cv2.IMREAD_UNCHANGED)
    shapes = [np.array(s["points"], dtype=np.float64) for s in label["shapes"]]
    h, w = image.shape[:2]
    if rng.random() < 0.5:
        image = cv2.flip(image, 1)
        for p in shapes:
            p[:, 0] = w - p[:, 0]
    if rng.random() < 0.5:
        angle = rng.uniform(-10, 10)
        m = cv2.getRotationMatrix2D((w / 2, h / 2), -angle, 1.0)  # clockwise on screen
        image = cv2.warpAffine(image, m, (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT)
        for i, p in enumerate(shapes):
            shapes[i] = np.hstack([p, np.ones((len(p), 1))]) @ m.T
    if rng.random() < 0.3:
        s = rng.uniform(0.7, 0.9)
        cw, ch = round(s * w), round(s * h)
        x, y = int(rng.integers(0, w - cw + 1)), int(rng.integers(0, h - ch + 1))
        image = image[y:y + ch, x:x + cw].copy()
        for p in shapes:
            p -= (x, y)
        w, h = cw, ch
    if rng.random() < 0.2:
        sigma = rng.uniform(0.5, 1.5)
        k = 2 * math.ceil(3 * sigma) + 1
        image = cv2.GaussianBlur(image, (k, k), sigma)
    if rng.random() < 0.2:
        noise = rng.normal(0, rng.uniform(2, 8), image.shape).astype(np.float32)
        image = np.clip(image.astype(np.float32) + noise, 0, 255).astype(np.uint8)
    out_name = os.path.splitext(label["imagePath"])[0] + "_aug1.jpg"
    cv2.imwrite(os.path.join(dst, out_name), image, [cv2.IMWRITE_JPEG_QUALITY, 95])
    kept = []
    for shape, p in zip(label["shapes"], shapes):
        p[:, 0] = np.clip(p[:, 0], 0, w)
        p[:, 1] = np.clip(p[:, 1], 0, h)
        if np.ptp(p[:, 0]) > 0 and np.ptp(p[:, 1]) > 0:
            kept.append(dict(shape, points=p.tolist()))
    label.update(shapes=kept, imagePath=out_name, imageWidth=w, imageHeight=h, imageData=None)
    with open(os.path.join(dst, os.path.splitext(out_name)[0] + ".json"), "w") as f:
        json.dump(label, f)


def main():
    src, dst, processes = sys.argv[1], sys.argv[2], int(sys.argv[3])
    os.makedirs(dst, exist_ok=True)
    names = sorted(n for n in os.listdir(src) if n.endswith(".json"))
    jobs = [(src, dst, n, i) for i, n in enumerate(names)]
    start = time.monotonic()
    with multiprocessing.Pool(processes, initializer=init_worker) as pool:
        pool.map(augment, jobs, chunksize=16)
    seconds = time.monotonic() - start
    print(f"baseline: {len(names)} images in {seconds:.3f} s = {len(names) / seconds:.1f} images/s")


if __name__ == "__main__":
    main()
