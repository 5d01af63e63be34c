# SPDX-License-Identifier: MIT
"""Makes the tiny per-family ONNX models of graspkit's infer tests and their expected outputs.

    /usr/bin/python3 tools/models/make_test_models.py tests/infer/models

For each family a seeded network with random weights (yolo_nets.Net) is exported as the
stock Ultralytics graph (opset 12, and for detect also opset 17), and as raw per-level
maps. Its own PyTorch decode and Ultralytics' post-processing on the tabletop sample
photos is the reference: `<model>.expected.json` holds, per image, every kept detection
in image pixels (boxes xyxy, rotated boxes xywhr in radians, masks as pixel counts and
their box), the thresholds used, and the model's input size. Deterministic: torch's seed
is fixed; the files are committed and tests only read them.
"""
import json
import os
import sys

import cv2
import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import yolact_net as yl  # noqa: E402
import yolo_nets as yn  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
IMAGES = [os.path.join(ROOT, "samples/tabletop/labelme", f"tabletop_{i:02d}.jpg") for i in (1, 2, 3, 4)]


def class_logits(net, head, nc, blob):
    """The class (and YOLOv5 objectness) logits of every anchor of one photo, bias excluded."""
    m = net.model[22]
    with torch.no_grad():
        if head in ("yolov5", "yolov5-seg"):
            out = net(blob)
            out = out[0] if head == "yolov5-seg" else out
            return torch.logit(out[0, :, 4:5 + m.nc].clamp(1e-6, 1 - 1e-6)).flatten()
        m.mode = "raw"
        levels = net(blob)[:m.nl]
        m.mode = "stock"
        return torch.cat([lv[0, -nc:].flatten() for lv in levels])


def spread_scores(net, head, nc, hw, conf, seed, target=150):
    """Random heads give near-constant scores (a random backbone's features vary little),
    which would leave the kept set to ties. Scale the class convolutions until their
    logits spread with a standard deviation of 2 over the anchors of the first photo, then
    shift their biases so that about `target` candidates pass `conf`."""
    g = torch.Generator().manual_seed(seed)
    m = net.model[22]
    if head in ("yolov5", "yolov5-seg"):
        convs = list(m.m)
        channels = [c for a in range(m.na) for c in range(a * m.no + 4, a * m.no + 5 + m.nc)]
    else:
        convs, channels = [seq[-1] for seq in m.cv3], None
        for seq in m.cv2:
            seq[-1].weight.data = torch.randn(seq[-1].weight.shape, generator=g) * 0.2
    blob = yn.to_blob(yn.letterbox(cv2.imread(IMAGES[0]), hw)[0])
    for conv in convs:
        if channels is None:
            conv.weight.data = torch.randn(conv.weight.shape, generator=g)
        else:
            conv.weight.data[channels] = torch.randn(conv.weight.data[channels].shape, generator=g)
    for _ in range(3):
        spread = float(class_logits(net, head, nc, blob).std())
        for conv in convs:
            if channels is None:
                conv.weight.data *= 2.0 / spread
                conv.bias.data *= 2.0 / spread
            else:
                conv.weight.data[channels] *= 2.0 / spread
                conv.bias.data[channels] *= 2.0 / spread
    for _ in range(4):
        m.mode = "stock"
        with torch.no_grad():
            out = net(blob)
        out = out[0] if head in ("seg", "yolov5-seg") else out
        if head in ("yolov5", "yolov5-seg"):
            scores = (out[0, :, 4:5] * out[0, :, 5:5 + m.nc]).amax(1)
        else:
            scores = out[0, 4:4 + nc].amax(0)
        s = scores.sort(descending=True).values[target].clamp(1e-6, 1 - 1e-6)
        delta = float(torch.logit(torch.tensor(conf)) - torch.logit(s))
        if head in ("yolov5", "yolov5-seg"):
            delta /= 2  # obj and cls both move
        for conv in convs:
            if channels is None:
                conv.bias.data += delta
            else:
                conv.bias.data[channels] += delta


def export(net, path, hw, opset, names):
    with torch.no_grad():
        net(torch.zeros(1, 3, *hw))  # the dry run that caches anchors, as Ultralytics' exporter does
    torch.onnx.export(net, torch.zeros(1, 3, *hw), path, opset_version=opset, input_names=["images"],
                      output_names=names, do_constant_folding=True)


def reference(net, head, hw, nc, conf, iou):
    images = []
    for path in IMAGES:
        img = cv2.imread(path)
        lb, gain, pad = yn.letterbox(img, hw)
        net.model[22].mode = "stock"
        with torch.no_grad():
            out = net(yn.to_blob(lb))
        dets = []
        if head in ("yolov5", "yolov5-seg"):
            pred, protos = out if head == "yolov5-seg" else (out, None)
            x = yn.v5_non_max_suppression(pred, conf, iou, nm=32 if protos is not None else 0)
            boxes = yn.scale_boxes(x[:, :4], gain, pad, img.shape[:2])
            masks = None
            if protos is not None and len(x):
                m = yn.process_mask(protos[0], x[:, 6:], x[:, :4], hw, sigmoid=True)
                masks = yn.masks_to_image(m, gain, pad, img.shape[:2])
            for k, (b, row) in enumerate(zip(boxes, x)):
                d = {"class": int(row[5]), "score": float(row[4]), "box": [float(v) for v in b]}
                if masks is not None:
                    d["mask_rle"] = rle(masks[k])
                dets.append(d)
        elif head == "obb":
            x = yn.non_max_suppression(out, nc, conf, iou, rotated=True)
            rb = yn.regularize_rboxes(torch.cat([x[:, :4], x[:, -1:]], 1))
            rb[:, :4] = yn.scale_boxes(rb[:, :4], gain, pad, img.shape[:2], xywh=True)
            for r, row in zip(rb, x):
                dets.append({"class": int(row[5]), "score": float(row[4]), "rbox": [float(v) for v in r]})
        else:
            pred, protos = out if head == "seg" else (out, None)
            x = yn.non_max_suppression(pred, nc, conf, iou)
            boxes = yn.scale_boxes(x[:, :4], gain, pad, img.shape[:2])
            masks = None
            if head == "seg" and len(x):
                m = yn.process_mask(protos[0], x[:, 6:], x[:, :4], hw)
                masks = yn.masks_to_image(m, gain, pad, img.shape[:2])
            for k, (b, row) in enumerate(zip(boxes, x)):
                d = {"class": int(row[5]), "score": float(row[4]), "box": [float(v) for v in b]}
                if masks is not None:
                    ys, xs = np.nonzero(masks[k])
                    d["mask_pixels"] = int(len(xs))
                    d["mask_rle"] = rle(masks[k])
                dets.append(d)
        images.append({"image": os.path.relpath(path, ROOT), "detections": dets})
    return images


def rle(mask):
    """Column-major run lengths starting with a 0-run (COCO's uncompressed counts)."""
    flat = mask.astype(np.uint8).flatten(order="F")
    counts, current, run = [], 0, 0
    for v in flat:
        if v != current:
            counts.append(run)
            current, run = v, 0
        run += 1
    counts.append(run)
    return counts


FAMILIES = [
    # name, head, nc, input (h, w), seed, conf, iou
    ("yolov8-detect", "detect", 3, (320, 320), 1, 0.25, 0.7),
    ("yolov8-detect-256x320", "detect", 3, (256, 320), 2, 0.25, 0.7),
    ("yolov8-obb", "obb", 2, (320, 320), 3, 0.25, 0.7),
    ("yolov8-seg", "seg", 2, (320, 320), 4, 0.25, 0.7),
    ("yolov5-detect", "yolov5", 3, (320, 320), 5, 0.25, 0.45),
    ("yolov5-seg", "yolov5-seg", 2, (320, 320), 7, 0.25, 0.45),
]


def make_yolact(out, size=550, nc=3, seed=6, conf=0.05, target=60):
    """YOLACT cut before Detect: conf logits spread (std 2 over the priors of the first
    photo), then the background bias raised until about `target` priors pass `conf`."""
    torch.manual_seed(seed)
    net = yl.Yolact(nc).eval()
    blob = yl.preprocess(cv2.imread(IMAGES[0]), size)
    for _ in range(3):
        with torch.no_grad():
            f = net.stem(blob)
            logits = net.conf(f)
        spread = float(logits.std())
        net.conf.weight.data *= 2.0 / spread
        net.conf.bias.data *= 2.0 / spread
    background = [a * (nc + 1) for a in range(3)]
    for _ in range(6):
        with torch.no_grad():
            conf_out = net(blob)[1]
        best = conf_out[0, :, 1:].max(1).values.sort(descending=True).values[target]
        # Raising the background logit by d scales every class probability by about exp(-d).
        net.conf.bias.data[background] += float(torch.log(best / conf))
    priors = yl.make_priors(size)
    torch.onnx.export(net, torch.zeros(1, 3, size, size), os.path.join(out, "yolact.onnx"), opset_version=12,
                      input_names=["input"], output_names=["loc", "conf", "mask", "proto"])
    images = []
    for path in IMAGES:
        img = cv2.imread(path)
        with torch.no_grad():
            loc, conf_out, mask, proto = net(yl.preprocess(img, size))
        boxes, coeffs, classes, scores = yl.detect(loc, conf_out, mask, priors, conf_thresh=conf)
        dets = []
        if len(scores):
            ints, masks = yl.postprocess(boxes, coeffs, proto, img.shape[1], img.shape[0])
            for k in range(len(scores)):
                dets.append({"class": int(classes[k]), "score": float(scores[k]), "box": [float(v) for v in ints[k]],
                             "mask_rle": rle(masks[k].numpy())})
        images.append({"image": os.path.relpath(path, ROOT), "detections": dets})
    expected = {"model": "yolact.onnx", "family": "yolact", "classes": nc, "input_hw": [size, size], "conf": conf,
                "iou": 0.5, "images": images}
    with open(os.path.join(out, "yolact.expected.json"), "w") as f:
        json.dump(expected, f, indent=1)
    print(f"yolact: detections per image {[len(i['detections']) for i in images]}")


def make_detection_output(out, size=300, seed=8, conf=0.3):
    """The DetectionOutput layout [1, 1, N, 7] of SSD / Faster R-CNN graphs: graspkit keeps
    rows with image id >= 0 and confidence > conf, label L as class L - 1 (0 is the
    background), boxes times the photo's size, clipped."""
    torch.manual_seed(seed)
    net = yn.DetectionOutputNet().eval()
    torch.onnx.export(net, torch.zeros(1, 3, size, size), os.path.join(out, "detection-output.onnx"), opset_version=12,
                      input_names=["image"], output_names=["detection_out"])
    images = []
    for path in IMAGES:
        img = cv2.imread(path)
        h, w = img.shape[:2]
        blob = torch.from_numpy(cv2.resize(img, (size, size), interpolation=cv2.INTER_LINEAR)[:, :, ::-1].copy())
        blob = blob.permute(2, 0, 1).float()[None]
        with torch.no_grad():
            rows = net(blob)[0, 0]
        dets = []
        for r in rows:
            if r[0] < 0:
                break
            if r[2] > conf:
                box = [float(min(max(float(r[3]), 0), 1) * w), float(min(max(float(r[4]), 0), 1) * h),
                       float(min(max(float(r[5]), 0), 1) * w), float(min(max(float(r[6]), 0), 1) * h)]
                dets.append({"class": int(r[1]) - 1, "score": float(r[2]), "box": box})
        dets.sort(key=lambda d: -d["score"])
        images.append({"image": os.path.relpath(path, ROOT), "detections": dets})
    expected = {"model": "detection-output.onnx", "family": "ssd", "classes": 3, "input_hw": [size, size],
                "conf": conf, "iou": 0, "images": images}
    with open(os.path.join(out, "detection-output.expected.json"), "w") as f:
        json.dump(expected, f, indent=1)
    print(f"detection-output: detections per image {[len(i['detections']) for i in images]}")
    torch.onnx.export(yn.OddOutputs().eval(), torch.zeros(1, 3, 64, 64), os.path.join(out, "odd-outputs.onnx"),
                      opset_version=12, input_names=["image"], output_names=["scores"])


def main(out):
    os.makedirs(out, exist_ok=True)
    for name, head, nc, hw, seed, conf, iou in FAMILIES:
        torch.manual_seed(seed)
        net = yn.Net(head, nc, width=(8, 16, 24, 32, 48), head_c=(32, 24)).eval()
        spread_scores(net, head, nc, hw, conf, seed, target=40 if head.startswith("yolov5") else 150)
        if head.startswith("yolov5"):
            export(net, os.path.join(out, f"{name}.onnx"), hw, 12,
                   ["output0", "output1"] if head == "yolov5-seg" else ["output0"])
        else:
            names = ["output0", "output1"] if head == "seg" else ["output0"]
            net.model[22].mode = "stock"
            export(net, os.path.join(out, f"{name}.onnx"), hw, 12, names)
            if name == "yolov8-detect":
                export(net, os.path.join(out, f"{name}-opset17.onnx"), hw, 17, names)
                net.model[22].mode = "raw"
                export(net, os.path.join(out, f"{name}-raw.onnx"), hw, 12, ["p3", "p4", "p5"])
        expected = {"model": f"{name}.onnx", "family": head, "classes": nc, "input_hw": list(hw), "conf": conf,
                    "iou": iou, "images": reference(net, head, hw, nc, conf, iou)}
        with open(os.path.join(out, f"{name}.expected.json"), "w") as f:
            json.dump(expected, f, indent=1)
        counts = [len(i["detections"]) for i in expected["images"]]
        print(f"{name}: detections per image {counts}")
    make_yolact(out)
    make_detection_output(out)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "tests/infer/models"))
