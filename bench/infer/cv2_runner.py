# SPDX-License-Identifier: MIT
"""The baseline of bench/infer: a python3-opencv runner doing the work `graspkit infer` does.

    /usr/bin/python3 bench/infer/cv2_runner.py CUT.onnx IMAGES_DIR OUT.json [THREADS]

CUT.onnx is the graph `graspkit infer --check MODEL --export-cut CUT.onnx` writes (stock
YOLOv8 exports do not import in OpenCV 4.6; the cut one does, with the raw head maps as
outputs). Per image: cv2.imread, Ultralytics' letterbox, cv2.dnn.blobFromImage, forward,
numpy decode (DFL softmax, anchors, strides, sigmoid), confidence > 0.25, cv2.dnn.NMSBoxes
per class (boxes shifted by class * 7680, as torchvision's batched NMS; 4.6 has no
NMSBoxesBatched), boxes mapped back to the photo, a COCO results list written with json.
Prints the wall time and the forward passes' share of it.
"""
import json
import os
import sys
import time

import cv2
import numpy as np


def letterbox(img, hw):
    h, w = img.shape[:2]
    r = min(hw[0] / h, hw[1] / w)
    nw, nh = int(round(w * r)), int(round(h * r))
    dw, dh = (hw[1] - nw) / 2, (hw[0] - nh) / 2
    if (w, h) != (nw, nh):
        img = cv2.resize(img, (nw, nh), interpolation=cv2.INTER_LINEAR)
    top, bottom, left, right = int(round(dh - 0.1)), int(round(dh + 0.1)), int(round(dw - 0.1)), int(round(dw + 0.1))
    return cv2.copyMakeBorder(img, top, bottom, left, right, cv2.BORDER_CONSTANT, value=(114, 114, 114)), r, (left, top)


def decode(levels, hw, conf):
    boxes, scores, classes = [], [], []
    for m in levels:
        _, c, h, w = m.shape
        stride = hw[0] / h
        x = m[0].reshape(c, -1)
        logits = x[64:]
        best = logits.argmax(0)
        score = 1 / (1 + np.exp(-logits.max(0)))
        keep = score > conf
        if not keep.any():
            continue
        bins = x[:64, keep].reshape(4, 16, -1)
        e = np.exp(bins - bins.max(1, keepdims=True))
        d = (e / e.sum(1, keepdims=True) * np.arange(16, dtype=np.float32)[None, :, None]).sum(1)
        idx = np.nonzero(keep)[0]
        ax, ay = idx % w + 0.5, idx // w + 0.5
        x0, y0, x1, y1 = (ax - d[0]) * stride, (ay - d[1]) * stride, (ax + d[2]) * stride, (ay + d[3]) * stride
        boxes.append(np.stack([x0, y0, x1, y1], 1))
        scores.append(score[keep])
        classes.append(best[keep])
    if not boxes:
        return np.zeros((0, 4)), np.zeros(0), np.zeros(0, int)
    return np.concatenate(boxes), np.concatenate(scores), np.concatenate(classes)


def main(model, folder, out, threads=2):
    cv2.setNumThreads(int(threads))
    net = cv2.dnn.readNetFromONNX(model)
    names = net.getUnconnectedOutLayersNames()
    shape = None
    images = sorted(f for f in os.listdir(folder) if f.lower().endswith((".jpg", ".jpeg", ".png")))
    results, forward_s = [], 0.0
    start = time.perf_counter()
    for image_id, name in enumerate(images, 1):
        img = cv2.imread(os.path.join(folder, name))
        if shape is None:
            shape = (320, 320)
        lb, gain, pad = letterbox(img, shape)
        blob = cv2.dnn.blobFromImage(lb, 1 / 255.0, swapRB=True)
        t = time.perf_counter()
        net.setInput(blob)
        outs = net.forward(names)
        forward_s += time.perf_counter() - t
        levels = sorted(outs, key=lambda o: -o.shape[2])
        boxes, scores, classes = decode(levels, shape, 0.25)
        if len(scores):
            shifted = boxes + classes[:, None] * 7680.0
            xywh = np.concatenate([shifted[:, :2], shifted[:, 2:] - shifted[:, :2]], 1)
            keep = cv2.dnn.NMSBoxes(xywh.tolist(), scores.tolist(), 0.25, 0.7, top_k=300)
            for k in np.array(keep).reshape(-1):
                b = boxes[k].copy()
                b[[0, 2]] = np.clip((b[[0, 2]] - pad[0]) / gain, 0, img.shape[1])
                b[[1, 3]] = np.clip((b[[1, 3]] - pad[1]) / gain, 0, img.shape[0])
                results.append({"image_id": image_id, "category_id": int(classes[k]) + 1,
                                "bbox": [float(b[0]), float(b[1]), float(b[2] - b[0]), float(b[3] - b[1])],
                                "score": float(scores[k])})
    with open(out, "w") as f:
        json.dump(results, f)
    wall = time.perf_counter() - start
    print(f"cv2 runner: {len(images)} images, {len(results)} detections in {wall:.2f} s "
          f"({len(images) / wall:.1f} images/s; forward {100 * forward_s / wall:.0f} % of the wall time)")


if __name__ == "__main__":
    main(*sys.argv[1:])
