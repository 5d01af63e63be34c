# SPDX-License-Identifier: MIT
"""Small re-creations of the network families graspkit's `infer` decodes, in plain PyTorch.

The heads follow the Ultralytics YOLOv8 / YOLO11 export graph node for node (DFL as a 1x1
convolution with arange weights, anchor points and strides as constants, `chunk`, the
sigmoid of the class logits; OBB's angle branch, Segment's coefficient branch and
prototypes), so that their stock ONNX exports fail in OpenCV 4.6 exactly as real exports
do. The head sits at `model.22` as in YOLOv8's yaml, so node names read `/model.22/...`.
YOLOv5's head follows its v7.0 export (grid and anchor grid constants, sigmoid, xy*2-0.5).

Also here: the reference post-processing (letterbox, Ultralytics' non_max_suppression,
scale_boxes, process_mask, regularize_rboxes), used to write the expected outputs of
graspkit's tests. Reference only: graspkit never runs Python.
"""
import math

import cv2
import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F
import torchvision


class Conv(nn.Module):
    """Conv2d + SiLU (an Ultralytics Conv with its BatchNorm fused, as exported)."""

    def __init__(self, c1, c2, k=3, s=1):
        super().__init__()
        self.conv = nn.Conv2d(c1, c2, k, s, k // 2, bias=True)
        self.act = nn.SiLU()

    def forward(self, x):
        return self.act(self.conv(x))


class DFL(nn.Module):
    def __init__(self, c1=16):
        super().__init__()
        self.conv = nn.Conv2d(c1, 1, 1, bias=False).requires_grad_(False)
        self.conv.weight.data[:] = torch.arange(c1, dtype=torch.float).view(1, c1, 1, 1)
        self.c1 = c1

    def forward(self, x):
        b, _, a = x.shape
        return self.conv(x.view(b, 4, self.c1, a).transpose(2, 1).softmax(1)).view(b, 4, a)


def make_anchors(feats, strides, offset=0.5):
    points, stride_tensor = [], []
    for f, stride in zip(feats, strides):
        _, _, h, w = f.shape
        sx = torch.arange(w, dtype=f.dtype) + offset
        sy = torch.arange(h, dtype=f.dtype) + offset
        sy, sx = torch.meshgrid(sy, sx, indexing="ij")
        points.append(torch.stack((sx, sy), -1).view(-1, 2))
        stride_tensor.append(torch.full((h * w, 1), stride, dtype=f.dtype))
    return torch.cat(points), torch.cat(stride_tensor)


def dist2bbox(distance, anchor_points, dim=1):
    lt, rb = distance.chunk(2, dim)
    x1y1 = anchor_points - lt
    x2y2 = anchor_points + rb
    return torch.cat(((x1y1 + x2y2) / 2, x2y2 - x1y1), dim)


def dist2rbox(pred_dist, pred_angle, anchor_points, dim=1):
    lt, rb = pred_dist.split(2, dim=dim)
    cos, sin = torch.cos(pred_angle), torch.sin(pred_angle)
    xf, yf = ((rb - lt) / 2).split(1, dim=dim)
    x, y = xf * cos - yf * sin, xf * sin + yf * cos
    xy = torch.cat([x, y], dim=dim) + anchor_points
    return torch.cat([xy, lt + rb], dim=dim)


class Detect(nn.Module):
    """YOLOv8 Detect. mode: 'stock' (decoded [1, 4+nc, N]), 'raw' (per-level maps), 'train'."""

    def __init__(self, nc, ch, strides, c2=None, c3=None, reg_max=16):
        super().__init__()
        self.nc, self.nl, self.reg_max = nc, len(ch), reg_max
        self.no = nc + 4 * reg_max
        self.stride = strides
        c2 = c2 or max(16, ch[0] // 4, 4 * reg_max)
        c3 = c3 or max(ch[0], min(nc, 100))
        self.cv2 = nn.ModuleList(nn.Sequential(Conv(x, c2, 3), Conv(c2, c2, 3), nn.Conv2d(c2, 4 * reg_max, 1)) for x in ch)
        self.cv3 = nn.ModuleList(nn.Sequential(Conv(x, c3, 3), Conv(c3, c3, 3), nn.Conv2d(c3, nc, 1)) for x in ch)
        self.dfl = DFL(reg_max)
        self.mode = "stock"
        self.shape = None  # anchors are cached per input shape, as Ultralytics does (constants in the export)

    def levels(self, x):
        return [torch.cat((self.cv2[i](x[i]), self.cv3[i](x[i])), 1) for i in range(self.nl)]

    def decode(self, x):
        shape = x[0].shape
        x_cat = torch.cat([xi.view(shape[0], self.no, -1) for xi in x], 2)
        if self.shape != shape:
            self.anchors, self.strides = (t.transpose(0, 1) for t in make_anchors(x, self.stride))
            self.shape = shape
        box, cls = x_cat.split((self.reg_max * 4, self.nc), 1)
        dbox = self.decode_bboxes(self.dfl(box), self.anchors.unsqueeze(0)) * self.strides
        return torch.cat((dbox, cls.sigmoid()), 1)

    def decode_bboxes(self, bboxes, anchors):
        return dist2bbox(bboxes, anchors, dim=1)

    def forward(self, x):
        x = self.levels(x)
        if self.mode in ("raw", "train"):
            return x
        return self.decode(x)


class OBB(Detect):
    def __init__(self, nc, ch, strides, ne=1, **kw):
        super().__init__(nc, ch, strides, **kw)
        self.ne = ne
        c4 = max(ch[0] // 4, ne)
        self.cv4 = nn.ModuleList(nn.Sequential(Conv(x, c4, 3), Conv(c4, c4, 3), nn.Conv2d(c4, ne, 1)) for x in ch)

    def forward(self, x):
        bs = x[0].shape[0]
        raw_angle = [self.cv4[i](x[i]) for i in range(self.nl)]
        levels = self.levels(x)
        if self.mode in ("raw", "train"):
            return levels + raw_angle
        angle = torch.cat([a.view(bs, self.ne, -1) for a in raw_angle], 2)
        self.angle = (angle.sigmoid() - 0.25) * math.pi
        return torch.cat([self.decode(levels), self.angle], 1)

    def decode_bboxes(self, bboxes, anchors):
        return dist2rbox(bboxes, self.angle, anchors, dim=1)


class Proto(nn.Module):
    def __init__(self, c1, c_=32, c2=32):
        super().__init__()
        self.cv1 = Conv(c1, c_, 3)
        self.upsample = nn.ConvTranspose2d(c_, c_, 2, 2, 0, bias=True)
        self.cv2 = Conv(c_, c_, 3)
        self.cv3 = Conv(c_, c2, 1)

    def forward(self, x):
        return self.cv3(self.cv2(self.upsample(self.cv1(x))))


class Segment(Detect):
    def __init__(self, nc, ch, strides, nm=32, npr=32, **kw):
        super().__init__(nc, ch, strides, **kw)
        self.nm = nm
        self.proto = Proto(ch[0], npr, nm)
        c4 = max(ch[0] // 4, nm)
        self.cv4 = nn.ModuleList(nn.Sequential(Conv(x, c4, 3), Conv(c4, c4, 3), nn.Conv2d(c4, nm, 1)) for x in ch)

    def forward(self, x):
        p = self.proto(x[0])
        bs = p.shape[0]
        raw_mc = [self.cv4[i](x[i]) for i in range(self.nl)]
        levels = self.levels(x)
        if self.mode in ("raw", "train"):
            return levels + raw_mc + [p]
        mc = torch.cat([m.view(bs, self.nm, -1) for m in raw_mc], 2)
        return torch.cat([self.decode(levels), mc], 1), p


class V5Detect(nn.Module):
    """YOLOv5 v7.0 Detect as exported: [1, N, 5+nc], xywh in input pixels, sigmoid scores;
    with nm > 0 its Segment: [1, N, 5+nc+nm] (coefficients not activated) and prototypes."""

    def __init__(self, nc, ch, strides, anchors, nm=0):
        super().__init__()
        self.nc, self.nm, self.no, self.nl, self.na = nc, nm, nc + 5 + nm, len(ch), len(anchors[0]) // 2
        self.proto = Proto(ch[0], 32, nm) if nm else None
        self.stride = strides
        self.register_buffer("anchors", torch.tensor(anchors, dtype=torch.float).view(self.nl, -1, 2))
        self.m = nn.ModuleList(nn.Conv2d(x, self.no * self.na, 1) for x in ch)
        self.grid = [torch.empty(0)] * self.nl  # cached per level, as YOLOv5 does (constants in the export)
        self.anchor_grid = [torch.empty(0)] * self.nl

    def forward(self, x):
        if self.proto is not None:
            p = self.proto(x[0])
            return self.detect(x), p
        return self.detect(x)

    def detect(self, x):
        z = []
        for i in range(self.nl):
            x[i] = self.m[i](x[i])
            bs, _, ny, nx = x[i].shape
            x[i] = x[i].view(bs, self.na, self.no, ny, nx).permute(0, 1, 3, 4, 2).contiguous()
            if self.grid[i].shape[2:4] != x[i].shape[2:4]:
                yv, xv = torch.meshgrid(torch.arange(ny, dtype=torch.float), torch.arange(nx, dtype=torch.float),
                                        indexing="ij")
                self.grid[i] = torch.stack((xv, yv), 2).expand(1, self.na, ny, nx, 2).clone() - 0.5
                self.anchor_grid[i] = self.anchors[i].view(1, self.na, 1, 1, 2).expand(1, self.na, ny, nx, 2).clone()
            if self.nm:  # Segment: the coefficients pass unactivated
                xy, wh, conf, mask = x[i].split((2, 2, self.nc + 1, self.nm), 4)
                xy = (xy.sigmoid() * 2 + self.grid[i]) * self.stride[i]
                wh = (wh.sigmoid() * 2) ** 2 * self.anchor_grid[i]
                y = torch.cat((xy, wh, conf.sigmoid(), mask), 4)
            else:
                xy, wh, conf = x[i].sigmoid().split((2, 2, self.nc + 1), 4)
                y = torch.cat(((xy * 2 + self.grid[i]) * self.stride[i], (wh * 2) ** 2 * self.anchor_grid[i], conf), 4)
            z.append(y.view(bs, self.na * nx * ny, self.no))
        return torch.cat(z, 1)


class Net(nn.Module):
    """A small backbone (strides 8, 16, 32) and one of the heads above at model.22."""

    def __init__(self, head="detect", nc=3, width=(16, 32, 48, 64, 96), head_c=None, v5_anchors=None):
        super().__init__()
        w = width
        layers = [Conv(3, w[0], 3, 2), Conv(w[0], w[1], 3, 2), Conv(w[1], w[2], 3, 2), Conv(w[2], w[2], 3),
                  Conv(w[2], w[3], 3, 2), Conv(w[3], w[3], 3), Conv(w[3], w[4], 3, 2), Conv(w[4], w[4], 3)]
        layers += [nn.Identity() for _ in range(22 - len(layers))]
        ch, strides = (w[2], w[3], w[4]), (8.0, 16.0, 32.0)
        kw = {} if head_c is None else {"c2": head_c[0], "c3": head_c[1]}
        if head == "detect":
            layers.append(Detect(nc, ch, strides, **kw))
        elif head == "obb":
            layers.append(OBB(nc, ch, strides, **kw))
        elif head == "seg":
            layers.append(Segment(nc, ch, strides, **kw))
        elif head in ("yolov5", "yolov5-seg"):
            layers.append(V5Detect(nc, ch, (8, 16, 32), v5_anchors or
                                   [[10, 13, 16, 30, 33, 23], [30, 61, 62, 45, 59, 119], [116, 90, 156, 198, 373, 326]],
                                   nm=32 if head == "yolov5-seg" else 0))
        else:
            raise ValueError(head)
        self.model = nn.ModuleList(layers)
        self.head = head

    def forward(self, x):
        m = self.model
        x = m[2](m[1](m[0](x)))
        p3 = m[3](x)
        p4 = m[5](m[4](p3))
        p5 = m[7](m[6](p4))
        return m[22]([p3, p4, p5])


# ---- reference pre- and post-processing (Ultralytics' predict path) ----

def letterbox(img, new_hw, color=114):
    """Ultralytics LetterBox(auto=False, scaleup=True, center=True). Returns image, gain, (padw, padh)."""
    h, w = img.shape[:2]
    r = min(new_hw[0] / h, new_hw[1] / w)
    new_unpad = int(round(w * r)), int(round(h * r))
    dw, dh = (new_hw[1] - new_unpad[0]) / 2, (new_hw[0] - new_unpad[1]) / 2
    if (w, h) != new_unpad:
        img = cv2.resize(img, new_unpad, interpolation=cv2.INTER_LINEAR)
    top, bottom = int(round(dh - 0.1)), int(round(dh + 0.1))
    left, right = int(round(dw - 0.1)), int(round(dw + 0.1))
    img = cv2.copyMakeBorder(img, top, bottom, left, right, cv2.BORDER_CONSTANT, value=(color, color, color))
    return img, r, (left, top)


def to_blob(img):
    return torch.from_numpy(np.ascontiguousarray(img[:, :, ::-1].transpose(2, 0, 1))).float()[None] / 255.0


def xywh2xyxy(x):
    y = x.clone()
    y[..., 0] = x[..., 0] - x[..., 2] / 2
    y[..., 1] = x[..., 1] - x[..., 3] / 2
    y[..., 2] = x[..., 0] + x[..., 2] / 2
    y[..., 3] = x[..., 1] + x[..., 3] / 2
    return y


def _covariance(boxes):
    gbbs = torch.cat((boxes[:, 2:4].pow(2) / 12, boxes[:, 4:]), dim=-1)
    a, b, c = gbbs.split(1, dim=-1)
    cos, sin = c.cos(), c.sin()
    return a * cos.pow(2) + b * sin.pow(2), a * sin.pow(2) + b * cos.pow(2), (a - b) * cos * sin


def batch_probiou(obb1, obb2, eps=1e-7):
    x1, y1 = obb1[..., :2].split(1, dim=-1)
    x2, y2 = (x.squeeze(-1)[None] for x in obb2[..., :2].split(1, dim=-1))
    a1, b1, c1 = _covariance(obb1)
    a2, b2, c2 = (x.squeeze(-1)[None] for x in _covariance(obb2))
    t1 = (((a1 + a2) * (y1 - y2).pow(2) + (b1 + b2) * (x1 - x2).pow(2)) /
          ((a1 + a2) * (b1 + b2) - (c1 + c2).pow(2) + eps)) * 0.25
    t2 = (((c1 + c2) * (x2 - x1) * (y1 - y2)) / ((a1 + a2) * (b1 + b2) - (c1 + c2).pow(2) + eps)) * 0.5
    t3 = (((a1 + a2) * (b1 + b2) - (c1 + c2).pow(2)) /
          (4 * ((a1 * b1 - c1.pow(2)).clamp_(0) * (a2 * b2 - c2.pow(2)).clamp_(0)).sqrt() + eps) + eps).log() * 0.5
    bd = (t1 + t2 + t3).clamp(eps, 100.0)
    hd = (1.0 - (-bd).exp() + eps).sqrt()
    return 1 - hd


def stable_order(scores):
    """Descending scores, exact ties in candidate (anchor) order: torchvision's nms sorts
    stably; Ultralytics' argsort calls leave ties to torch's unstable sort, which differs
    between runs and builds, so graspkit and this reference both take them in anchor order."""
    return torch.sort(scores, descending=True, stable=True).indices


def nms_rotated(boxes, scores, threshold):
    """Ultralytics' rotated NMS: Fast NMS on probiou (a suppressed box still suppresses)."""
    order = stable_order(scores)
    ious = batch_probiou(boxes[order], boxes[order]).triu_(diagonal=1)
    pick = torch.nonzero((ious >= threshold).sum(0) <= 0).squeeze_(-1)
    return order[pick]


def non_max_suppression(pred, nc, conf=0.25, iou=0.7, max_det=300, agnostic=False, rotated=False, max_nms=30000,
                        max_wh=7680):
    """Ultralytics ops.non_max_suppression for one image of a [1, 4+nc+extra, N] output."""
    x = pred[0].transpose(0, 1).clone()
    x = x[x[:, 4:4 + nc].amax(1) > conf]
    if not rotated:
        x[:, :4] = xywh2xyxy(x[:, :4])
    box, cls, extra = x.split((4, nc, x.shape[1] - 4 - nc), 1)
    score, j = cls.max(1, keepdim=True)
    x = torch.cat((box, score, j.float(), extra), 1)[score.view(-1) > conf]
    if x.shape[0] > max_nms:
        x = x[stable_order(x[:, 4])[:max_nms]]
    c = x[:, 5:6] * (0 if agnostic else max_wh)
    if rotated:
        keep = nms_rotated(torch.cat((x[:, :2] + c, x[:, 2:4], x[:, -1:]), -1), x[:, 4], iou)
    else:
        keep = torchvision.ops.nms(x[:, :4] + c, x[:, 4], iou)
    return x[keep[:max_det]]


def v5_non_max_suppression(pred, conf=0.25, iou=0.45, max_det=300, max_wh=7680, nm=0):
    """YOLOv5 utils/general.py non_max_suppression (best class only) for one image of [1, N, 5+nc+nm]."""
    x = pred[0].clone()
    x = x[x[:, 4] > conf]
    mi = x.shape[1] - nm
    x[:, 5:mi] *= x[:, 4:5]
    box = xywh2xyxy(x[:, :4])
    score, j = x[:, 5:mi].max(1, keepdim=True)
    x = torch.cat((box, score, j.float(), x[:, mi:]), 1)[score.view(-1) > conf]
    x = x[stable_order(x[:, 4])[:30000]]
    keep = torchvision.ops.nms(x[:, :4] + x[:, 5:6] * max_wh, x[:, 4], iou)
    return x[keep[:max_det]]


def scale_boxes(boxes, gain, pad, shape_hw, xywh=False):
    b = boxes.clone()
    b[:, 0] -= pad[0]
    b[:, 1] -= pad[1]
    if not xywh:
        b[:, 2] -= pad[0]
        b[:, 3] -= pad[1]
    b[:, :4] /= gain
    b[:, 0].clamp_(0, shape_hw[1])
    b[:, 1].clamp_(0, shape_hw[0])
    b[:, 2].clamp_(0, shape_hw[1])
    b[:, 3].clamp_(0, shape_hw[0])
    return b


def regularize_rboxes(rboxes):
    x, y, w, h, t = rboxes.unbind(dim=-1)
    swap = t % math.pi >= math.pi / 2
    w_ = torch.where(swap, h, w)
    h_ = torch.where(swap, w, h)
    t = t % (math.pi / 2)
    return torch.stack([x, y, w_, h_, t], dim=-1)


def crop_mask(masks, boxes):
    _, h, w = masks.shape
    x1, y1, x2, y2 = torch.chunk(boxes[:, :, None], 4, 1)
    r = torch.arange(w, dtype=x1.dtype)[None, None, :]
    c = torch.arange(h, dtype=x1.dtype)[None, :, None]
    return masks * ((r >= x1) * (r < x2) * (c >= y1) * (c < y2))


def process_mask(protos, coeffs, boxes_xyxy, input_hw, sigmoid=False):
    """Ultralytics process_mask(upsample=True): logits cropped at prototype scale, upsampled, > 0.
    YOLOv5's (sigmoid=True): the sigmoid taken before the crop and the upsampling, > 0.5."""
    c, mh, mw = protos.shape
    masks = (coeffs @ protos.float().view(c, -1)).view(-1, mh, mw)
    if sigmoid:
        masks = masks.sigmoid()
    b = boxes_xyxy.clone()
    b[:, 0] *= mw / input_hw[1]
    b[:, 2] *= mw / input_hw[1]
    b[:, 1] *= mh / input_hw[0]
    b[:, 3] *= mh / input_hw[0]
    masks = crop_mask(masks, b)
    masks = F.interpolate(masks[None], input_hw, mode="bilinear", align_corners=False)[0]
    return masks.gt_(0.5 if sigmoid else 0.0)


def masks_to_image(masks, gain, pad, shape_hw):
    """Ultralytics scale_image: cut the letterbox padding, resize (bilinear) to the image, > 0.5."""
    h, w = shape_hw
    out = []
    for m in masks.numpy().astype(np.float32):
        new_w, new_h = int(round(w * gain)), int(round(h * gain))
        m = m[pad[1]:pad[1] + new_h, pad[0]:pad[0] + new_w]
        out.append(cv2.resize(m, (w, h), interpolation=cv2.INTER_LINEAR) > 0.5)
    return out


class DetectionOutputNet(nn.Module):
    """A network whose output has the layout of OpenCV's DetectionOutput layer, as the Caffe
    and TensorFlow SSD / Faster R-CNN graphs give it: [1, 1, N, 7] rows of (image id,
    label, confidence, x0, y0, x1, y1), coordinates in [0, 1] of the input; image id -1
    ends the list. Labels are fixed per row (1..nc, 0 = background never appears), the
    confidences and boxes follow the photo."""

    def __init__(self, rows=12, nc=3):
        super().__init__()
        self.rows = rows
        self.features = nn.Sequential(nn.Conv2d(3, 8, 3, 4, 1), nn.ReLU(), nn.Conv2d(8, 8, 3, 4, 1), nn.ReLU(),
                                      nn.AdaptiveAvgPool2d(1))
        self.fc = nn.Linear(8, rows * 5)
        labels = torch.tensor([1 + k % nc for k in range(rows)], dtype=torch.float).view(1, 1, rows, 1)
        ids = torch.zeros(1, 1, rows, 1)
        ids[0, 0, -1, 0] = -1  # the end marker
        self.register_buffer("labels", labels)
        self.register_buffer("ids", ids)

    def forward(self, x):
        v = self.fc(self.features(x).flatten(1)).view(1, 1, self.rows, 5)
        conf = torch.sigmoid(v[..., 0:1] * 4)
        x0 = torch.sigmoid(v[..., 1:2]) * 0.6
        y0 = torch.sigmoid(v[..., 2:3]) * 0.6
        x1 = x0 + torch.sigmoid(v[..., 3:4]) * 0.6
        y1 = y0 + torch.sigmoid(v[..., 4:5]) * 0.6
        return torch.cat([self.ids, self.labels, conf, x0, y0, x1, y1], 3)


class OddOutputs(nn.Module):
    """A network whose output matches no detection family: [1, 10] scores."""

    def __init__(self):
        super().__init__()
        self.conv = nn.Conv2d(3, 10, 3, 4, 1)
        self.pool = nn.AdaptiveAvgPool2d(1)

    def forward(self, x):
        return self.pool(self.conv(x)).flatten(1)
