# SPDX-License-Identifier: MIT
"""A small re-creation of YOLACT (dbolya/yolact, yolact_base_config) cut before its
Detect step, as the ONNX exports that OpenCV runs are made, and YOLACT's own eval-time
post-processing (layers/functions/detection.py, layers/output_utils.py) as the reference.

Outputs, in YOLACT's order: loc [1, P, 4] (variance-encoded offsets), conf [1, P, 1+nc]
(softmax over background and classes, as Yolact.forward leaves it in eval mode), mask
[1, P, 32] (tanh), proto [1, S/4, S/4, 32] (ReLU, channels last). P = 3 anchors per cell
of five levels whose sizes halve (ceil) from S/8: 69, 35, 18, 9, 5 at S = 550.
"""
from itertools import product
from math import sqrt

import cv2
import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

MEANS = (103.94, 116.78, 123.68)  # BGR
STD = (57.38, 57.12, 58.40)
SCALES = (24, 48, 96, 192, 384)
ASPECT_RATIOS = (1, 0.5, 2)


class Yolact(nn.Module):
    def __init__(self, nc=3, width=16, nm=32):
        super().__init__()
        self.nc, self.nm = nc, nm
        c = width
        self.stem = nn.Sequential(nn.Conv2d(3, c, 3, 2, 1), nn.ReLU(), nn.Conv2d(c, c, 3, 2, 1), nn.ReLU(),
                                  nn.Conv2d(c, c, 3, 2, 1), nn.ReLU())
        self.down = nn.ModuleList(nn.Sequential(nn.Conv2d(c, c, 3, 2, 1), nn.ReLU()) for _ in range(4))
        self.proto = nn.Sequential(nn.Conv2d(c, c, 3, 1, 1), nn.ReLU(), nn.Upsample(scale_factor=2, mode="bilinear",
                                                                                    align_corners=False),
                                   nn.Conv2d(c, nm, 3, 1, 1), nn.ReLU())
        self.loc = nn.Conv2d(c, 4 * 3, 3, 1, 1)
        self.conf = nn.Conv2d(c, (nc + 1) * 3, 3, 1, 1)
        self.mask = nn.Conv2d(c, nm * 3, 3, 1, 1)

    def forward(self, x):
        levels = [self.stem(x)]
        for d in self.down:
            levels.append(d(levels[-1]))
        b = x.shape[0]
        loc = torch.cat([self.loc(f).permute(0, 2, 3, 1).reshape(b, -1, 4) for f in levels], 1)
        conf = torch.cat([self.conf(f).permute(0, 2, 3, 1).reshape(b, -1, self.nc + 1) for f in levels], 1)
        mask = torch.cat([torch.tanh(self.mask(f)).permute(0, 2, 3, 1).reshape(b, -1, self.nm) for f in levels], 1)
        proto = self.proto(levels[0]).permute(0, 2, 3, 1)
        return loc, F.softmax(conf, -1), mask, proto


def level_sizes(size):
    s = size
    for _ in range(3):
        s = (s + 1) // 2
    sizes = [s]
    for _ in range(4):
        sizes.append((sizes[-1] + 1) // 2)
    return sizes


def make_priors(size):
    """yolact_base_config: pixel scales (of 550, scaled to the input), sqrt of the aspect
    ratios, and square anchors (YOLACT's backward-compatible bug: h = w)."""
    priors = []
    for conv, base in zip(level_sizes(size), SCALES):
        scale = base if size == 550 else int(base / 550 * size)
        for j, i in product(range(conv), range(conv)):
            x, y = (i + 0.5) / conv, (j + 0.5) / conv
            for ar in ASPECT_RATIOS:
                w = scale * sqrt(ar) / size
                priors += [x, y, w, w]
    return torch.tensor(priors, dtype=torch.float).view(-1, 4)


def preprocess(img, size):
    """FastBaseTransform: float BGR resized bilinearly (no letterbox), (x - mean) / std, RGB."""
    x = torch.from_numpy(img).float().permute(2, 0, 1)[None]
    x = F.interpolate(x, (size, size), mode="bilinear", align_corners=False)
    x = (x - torch.tensor(MEANS).view(1, 3, 1, 1)) / torch.tensor(STD).view(1, 3, 1, 1)
    return x[:, (2, 1, 0)].contiguous()


def decode(loc, priors):
    boxes = torch.cat((priors[:, :2] + loc[:, :2] * 0.1 * priors[:, 2:], priors[:, 2:] * torch.exp(loc[:, 2:] * 0.2)),
                      1)
    boxes[:, :2] -= boxes[:, 2:] / 2
    boxes[:, 2:] += boxes[:, :2]
    return boxes


def jaccard(a, b):
    """IoU of [n, k, 4] against [n, m, 4] boxes, batched (YOLACT's box_utils.jaccard)."""
    max_xy = torch.min(a[:, :, None, 2:], b[:, None, :, 2:])
    min_xy = torch.max(a[:, :, None, :2], b[:, None, :, :2])
    inter = torch.clamp(max_xy - min_xy, min=0).prod(3)
    area_a = ((a[:, :, 2] - a[:, :, 0]) * (a[:, :, 3] - a[:, :, 1]))[:, :, None]
    area_b = ((b[:, :, 2] - b[:, :, 0]) * (b[:, :, 3] - b[:, :, 1]))[:, None, :]
    return inter / (area_a + area_b - inter)


def detect(loc, conf, mask, priors, conf_thresh=0.05, nms_thresh=0.5, top_k=200, max_det=100):
    """YOLACT's Detect with Fast NMS: per class, every candidate whose best class score
    passes conf_thresh, ranked by that class's score (top_k), dropped when a better one of
    the class overlaps it by more than nms_thresh (dropped ones still suppress); the best
    max_det over all classes. Sorts are stable (ties in prior order), as graspkit's."""
    boxes = decode(loc[0], priors)
    scores_all = conf[0, :, 1:].t()
    keep = scores_all.max(0).values > conf_thresh
    scores, boxes, masks = scores_all[:, keep], boxes[keep], mask[0, keep]
    if scores.shape[1] == 0:
        return boxes[:0], masks[:0], torch.zeros(0, dtype=torch.long), scores[0, :0]
    scores, idx = torch.sort(scores, dim=1, descending=True, stable=True)
    idx, scores = idx[:, :top_k], scores[:, :top_k]
    ncls, ndet = idx.shape
    b = boxes[idx.reshape(-1)].view(ncls, ndet, 4)
    m = masks[idx.reshape(-1)].view(ncls, ndet, -1)
    iou = jaccard(b, b).triu_(diagonal=1)
    kept = iou.max(1).values <= nms_thresh
    classes = torch.arange(ncls)[:, None].expand_as(kept)[kept]
    b, m, scores = b[kept], m[kept], scores[kept]
    scores, order = torch.sort(scores, dim=0, descending=True, stable=True)
    order, scores = order[:max_det], scores[:max_det]
    return b[order], m[order], classes[order], scores


def sanitize(x1, x2, size, padding=0):
    x1, x2 = x1 * size, x2 * size
    lo, hi = torch.min(x1, x2), torch.max(x1, x2)
    return torch.clamp(lo - padding, min=0), torch.clamp(hi + padding, max=size)


def postprocess(boxes, coeffs, proto, w, h):
    """output_utils.postprocess(crop_masks=True): masks sigmoid(proto @ coeffs), cropped to
    the box (1 px padding) at prototype scale, resized bilinearly to the photo, > 0.5;
    boxes scaled to the photo, sanitised and truncated to integers."""
    masks = torch.sigmoid(proto[0] @ coeffs.t())  # [mh, mw, n]
    mh, mw, n = masks.shape
    x1, x2 = sanitize(boxes[:, 0], boxes[:, 2], mw, 1)
    y1, y2 = sanitize(boxes[:, 1], boxes[:, 3], mh, 1)
    rows = torch.arange(mw, dtype=x1.dtype)[None, :, None].expand(mh, mw, n)
    cols = torch.arange(mh, dtype=x1.dtype)[:, None, None].expand(mh, mw, n)
    crop = (rows >= x1.view(1, 1, -1)) * (rows < x2.view(1, 1, -1)) * (cols >= y1.view(1, 1, -1)) * (
        cols < y2.view(1, 1, -1))
    masks = (masks * crop.float()).permute(2, 0, 1)
    masks = F.interpolate(masks[None], (h, w), mode="bilinear", align_corners=False)[0] > 0.5
    bx1, bx2 = sanitize(boxes[:, 0], boxes[:, 2], w)
    by1, by2 = sanitize(boxes[:, 1], boxes[:, 3], h)
    out = torch.stack([bx1, by1, bx2, by2], 1).long()
    return out, masks
