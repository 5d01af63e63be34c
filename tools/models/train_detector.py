# SPDX-License-Identifier: MIT
"""Trains the small YOLOv8-style detector bundled as samples/models/tabletop-yolov8.onnx.

    build/cli/graspkit composite --objects samples/tabletop/labelme \
        --backgrounds samples/synthesis/backgrounds --count 2400 --out /tmp/gk-train \
        --to coco --config samples/synthesis/composite.yaml --seed 11
    build/cli/graspkit composite ... --count 200 --out /tmp/gk-val --seed 12
    /usr/bin/python3 tools/models/train_detector.py /tmp/gk-train /tmp/gk-val samples/models

writes samples/models/tabletop-yolov8.{pt,onnx,names}; `train_detector.py export
samples/models` makes the ONNX file again from the weights.

The network is yolo_nets.Net with the YOLOv8 Detect head (strides 8/16/32, DFL with 16
bins), exported with the stock head at opset 12: the graph OpenCV 4.6 cannot import and
graspkit runs by cutting it. Training (CPU, a few minutes on 2 cores): each ground-truth
box owns the anchor points inside it within 2.5 strides of its centre, on every level
(the smallest box wins a point two boxes claim); loss = BCE of the class scores against
the IoU of the predicted box (0 elsewhere) + GIoU + DFL. Images are letterboxed exactly as
at inference. Deterministic for a given torch build: seeds fixed.
"""
import json
import math
import os
import sys
import time

import cv2
import numpy as np
import torch
import torch.nn.functional as F
import torchvision

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import yolo_nets as yn  # noqa: E402

IMGSZ = (320, 320)
CLASSES = ["bottle", "cup", "mug", "flashlight", "bowl"]


def load_coco(folder):
    """Letterboxed images (uint8 NCHW RGB) and boxes [cls, x0, y0, x1, y1] in input pixels."""
    coco = json.load(open(os.path.join(folder, "annotations", "instances_default.json")))
    names = {c["id"]: c["name"] for c in coco["categories"]}
    by_image = {}
    for a in coco["annotations"]:
        by_image.setdefault(a["image_id"], []).append(a)
    images, targets = [], []
    for im in coco["images"]:
        path = os.path.join(folder, "images", "default", im["file_name"])
        img = cv2.imread(path)
        lb, gain, pad = yn.letterbox(img, IMGSZ)
        images.append(torch.from_numpy(np.ascontiguousarray(lb[:, :, ::-1].transpose(2, 0, 1))))
        t = []
        for a in by_image.get(im["id"], []):
            x, y, w, h = a["bbox"]
            if w < 2 or h < 2:
                continue
            t.append([CLASSES.index(names[a["category_id"]]), x * gain + pad[0], y * gain + pad[1],
                      (x + w) * gain + pad[0], (y + h) * gain + pad[1]])
        targets.append(torch.tensor(t, dtype=torch.float).view(-1, 5))
    return torch.stack(images), targets


def anchor_grid(head):
    feats = [torch.zeros(1, 1, IMGSZ[0] // int(s), IMGSZ[1] // int(s)) for s in head.stride]
    points, strides = yn.make_anchors(feats, head.stride)
    return points * strides, strides.squeeze(1)  # anchor centres in input pixels, stride per point


def assign(targets, points, strides):
    """Per image: the ground-truth index of each anchor point (-1 = background)."""
    out = []
    for t in targets:
        owner = torch.full((len(points),), -1, dtype=torch.long)
        if len(t):
            x, y = points[:, 0:1], points[:, 1:2]
            inside = (x > t[:, 1]) & (x < t[:, 3]) & (y > t[:, 2]) & (y < t[:, 4])
            cx, cy = (t[:, 1] + t[:, 3]) / 2, (t[:, 2] + t[:, 4]) / 2
            near = (torch.maximum((x - cx).abs(), (y - cy).abs()) < 2.5 * strides[:, None])
            ltrb = torch.stack([x - t[:, 1], y - t[:, 2], t[:, 3] - x, t[:, 4] - y], -1).amax(-1)
            fits = ltrb < (15.9 * strides[:, None])
            ok = inside & near & fits
            area = ((t[:, 3] - t[:, 1]) * (t[:, 4] - t[:, 2]))[None].expand_as(ok)
            area = torch.where(ok, area, torch.full_like(area, float("inf")))
            best = area.argmin(1)
            owner = torch.where(ok.any(1), best, owner)
        out.append(owner)
    return out


def decode(raw, head, points, strides):
    b = raw[0].shape[0]
    x = torch.cat([r.view(b, head.no, -1) for r in raw], 2)  # [B, 64+nc, N]
    box, cls = x.split((64, head.nc), 1)
    dist = box.view(b, 4, 16, -1)
    proj = torch.arange(16, dtype=torch.float)
    ltrb = (dist.softmax(2) * proj[None, None, :, None]).sum(2)  # [B, 4, N] in strides
    xy = points.t()[None]
    s = strides[None, None]
    boxes = torch.cat([xy - ltrb[:, :2] * s, xy + ltrb[:, 2:] * s], 1)  # xyxy
    return boxes.transpose(1, 2), cls.transpose(1, 2), dist.permute(0, 3, 1, 2)  # [B,N,4], [B,N,nc], [B,N,4,16]


def loss_fn(raw, targets, head, points, strides):
    boxes, logits, dist = decode(raw, head, points, strides)
    owners = assign(targets, points, strides)
    cls_target = torch.zeros_like(logits)
    box_loss = dfl_loss = torch.zeros(())
    npos = 0
    for i, (t, owner) in enumerate(zip(targets, owners)):
        pos = owner >= 0
        if not pos.any():
            continue
        gt = t[owner[pos]]
        pb = boxes[i, pos]
        iou = torchvision.ops.box_iou(pb, gt[:, 1:]).diagonal()
        cls_target[i, pos, gt[:, 0].long()] = iou.detach().clamp(0.05)
        box_loss = box_loss + (1 - torchvision.ops.generalized_box_iou(pb, gt[:, 1:]).diagonal()).sum()
        xy = points[pos]
        s = strides[pos, None]
        ltrb = torch.cat([xy - gt[:, 1:3], gt[:, 3:5] - xy], 1) / s
        ltrb = ltrb.clamp(0, 15 - 0.01)
        left = ltrb.floor().long()
        wl = left + 1 - ltrb
        logp = F.log_softmax(dist[i, pos], -1)
        dfl_loss = dfl_loss - (logp.gather(-1, left[..., None]).squeeze(-1) * wl +
                               logp.gather(-1, (left + 1)[..., None]).squeeze(-1) * (1 - wl)).mean(-1).sum()
        npos += int(pos.sum())
    npos = max(npos, 1)
    cls_loss = F.binary_cross_entropy_with_logits(logits, cls_target, reduction="sum") / npos
    return cls_loss + 7.5 * box_loss / npos + 1.5 * dfl_loss / npos


def average_precision_50(net, images, targets, conf=0.001):
    """COCO-style AP at IoU 0.5 (101 recall points), averaged over classes, in input pixels."""
    head = net.model[22]
    head.mode = "stock"
    dets = {c: [] for c in range(len(CLASSES))}
    npos = {c: 0 for c in range(len(CLASSES))}
    with torch.no_grad():
        for k in range(0, len(images), 32):
            out = net(images[k:k + 32].float() / 255)
            for j in range(out.shape[0]):
                x = yn.non_max_suppression(out[j:j + 1], len(CLASSES), conf, 0.7)
                t = targets[k + j]
                for c in range(len(CLASSES)):
                    gt = t[t[:, 0] == c, 1:]
                    npos[c] += len(gt)
                    xc = x[x[:, 5] == c]
                    used = torch.zeros(len(gt), dtype=torch.bool)
                    ious = torchvision.ops.box_iou(xc[:, :4], gt) if len(gt) and len(xc) else None
                    for n in range(len(xc)):
                        hit = False
                        if ious is not None:
                            iou, g = ious[n].max(0)
                            if iou >= 0.5 and not used[g]:
                                used[g], hit = True, True
                        dets[c].append((float(xc[n, 4]), hit))
    head.mode = "train"
    aps = []
    for c in dets:
        if npos[c] == 0:
            continue
        d = sorted(dets[c], key=lambda v: -v[0])
        tp = np.cumsum([h for _, h in d])
        fp = np.cumsum([not h for _, h in d])
        rec = tp / npos[c] if len(d) else np.zeros(0)
        prec = tp / np.maximum(tp + fp, 1e-9) if len(d) else np.zeros(0)
        prec = np.maximum.accumulate(prec[::-1])[::-1] if len(d) else prec
        ap = 0
        for r in np.linspace(0, 1, 101):
            idx = np.searchsorted(rec, r, side="left")
            ap += prec[idx] if idx < len(prec) else 0
        aps.append(ap / 101)
    return float(np.mean(aps))


def make_net():
    return yn.Net("detect", len(CLASSES), width=(16, 32, 48, 64, 96), head_c=(32, 48))


def export(out_dir):
    """tabletop-yolov8.pt -> tabletop-yolov8.onnx (stock head, opset 12) and .names."""
    net = make_net()
    net.load_state_dict(torch.load(os.path.join(out_dir, "tabletop-yolov8.pt")))
    net.eval()
    net.model[22].mode = "stock"
    with torch.no_grad():
        net(torch.zeros(1, 3, *IMGSZ))  # caches the anchors, as Ultralytics' exporter's dry run does
    path = os.path.join(out_dir, "tabletop-yolov8.onnx")
    torch.onnx.export(net, torch.zeros(1, 3, *IMGSZ), path, opset_version=12, input_names=["images"],
                      output_names=["output0"])
    add_metadata(path)
    with open(os.path.join(out_dir, "tabletop-yolov8.names"), "w") as f:
        f.write("\n".join(CLASSES) + "\n")


def add_metadata(path):
    """The metadata Ultralytics' exporter writes (names as a Python dict, imgsz, task,
    stride), which graspkit reads its class names from."""
    import onnx
    model = onnx.load(path)
    for key, value in {"names": str(dict(enumerate(CLASSES))), "imgsz": str(list(IMGSZ)), "task": "detect",
                       "stride": "32", "description": "graspkit tabletop detector (tools/models/train_detector.py)"
                       }.items():
        entry = model.metadata_props.add()
        entry.key, entry.value = key, value
    onnx.save(model, path)


def main(train_dir, val_dir, out_dir, minutes=float(os.environ.get("TRAIN_MINUTES", "14"))):
    torch.manual_seed(0)
    torch.set_num_threads(2)
    t0 = time.time()
    images, targets = load_coco(train_dir)
    val_images, val_targets = load_coco(val_dir)
    print(f"loaded {len(images)} training and {len(val_images)} validation scenes in {time.time() - t0:.0f} s",
          flush=True)
    net = make_net()
    head = net.model[22]
    head.mode = "train"
    points, strides = anchor_grid(head)
    for seq in head.cv3:  # class prior 0.01, as detectors start
        seq[-1].bias.data.fill_(-math.log(99))
    params = sum(p.numel() for p in net.parameters())
    print(f"{params} parameters", flush=True)
    opt = torch.optim.AdamW(net.parameters(), lr=2e-3, weight_decay=5e-4)
    batch, step, start = 16, 0, time.time()
    g = torch.Generator().manual_seed(1)
    best = -1
    while time.time() - start < minutes * 60:
        perm = torch.randperm(len(images), generator=g)
        net.train()
        for k in range(0, len(perm) - batch + 1, batch):
            idx = perm[k:k + batch]
            x = images[idx].float() / 255
            t = [targets[i].clone() for i in idx]
            flip = torch.rand(batch, generator=g) < 0.5
            x[flip] = x[flip].flip(-1)
            for n in range(batch):
                if flip[n] and len(t[n]):
                    t[n][:, [1, 3]] = IMGSZ[1] - t[n][:, [3, 1]]
            frac = min(1.0, (time.time() - start) / (minutes * 60))
            for group in opt.param_groups:
                group["lr"] = 2e-3 * (0.05 + 0.95 * 0.5 * (1 + math.cos(math.pi * frac)))
            loss = loss_fn(net(x), t, head, points, strides)
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(net.parameters(), 10.0)
            opt.step()
            step += 1
            if step % 50 == 0:
                print(f"step {step} ({step * batch} images, {time.time() - start:.0f} s): loss {loss.item():.3f}",
                      flush=True)
            if time.time() - start >= minutes * 60:
                break
        net.eval()
        ap = average_precision_50(net, val_images, val_targets)
        print(f"epoch done at step {step}: validation mAP@0.5 {ap:.3f}", flush=True)
        if ap > best:
            best = ap
            torch.save(net.state_dict(), os.path.join(out_dir, "tabletop-yolov8.pt"))
    # The weights stay beside the export: bench/infer runs PyTorch's forward of the same network.
    export(out_dir)
    print(f"best validation mAP@0.5 {best:.3f}; wrote {out_dir}/tabletop-yolov8.onnx", flush=True)


if __name__ == "__main__":
    if sys.argv[1] == "export":  # train_detector.py export samples/models: the ONNX file again from the .pt
        export(sys.argv[2])
    else:
        main(*sys.argv[1:4])
