# SPDX-License-Identifier: MIT
"""pycocotools.mask, function for function: encode, decode, area, toBbox, merge, iou,
frPyObjects, with the same inputs and outputs (RLEs as {'size': [h, w], 'counts': bytes},
masks as h x w [x n] uint8 arrays in Fortran order). The work is graspkit's core/rle.h.

One difference: encode takes masks in any memory order (pycocotools insists on Fortran
order and raises otherwise); the RLEs are the same.
"""
import numpy as np

from . import _graspkit as _g

__all__ = ['encode', 'decode', 'area', 'toBbox', 'merge', 'iou', 'frPyObjects']


def encode(bimask):
    """RLE of an h x w mask, or the list of RLEs of an h x w x n stack."""
    bimask = np.asarray(bimask)
    if bimask.ndim == 3:
        return _g.mask_encode(bimask)
    if bimask.ndim == 2:
        h, w = bimask.shape
        return _g.mask_encode(bimask.reshape((h, w, 1), order='F'))[0]
    raise ValueError('encode takes an h x w or h x w x n array')


def decode(rleObjs):
    """h x w x n uint8 array of a list of RLEs, h x w of one."""
    if isinstance(rleObjs, list):
        return _g.mask_decode(rleObjs)
    return _g.mask_decode([rleObjs])[:, :, 0]


def area(rleObjs):
    """Pixel counts (uint32) of a list of RLEs, or the count of one."""
    if isinstance(rleObjs, list):
        return _g.mask_area(rleObjs)
    return _g.mask_area([rleObjs])[0]


def toBbox(rleObjs):
    """n x 4 boxes [x, y, w, h] of a list of RLEs, or the 4 of one."""
    if isinstance(rleObjs, list):
        return _g.mask_to_bbox(rleObjs)
    return _g.mask_to_bbox([rleObjs])[0]


def merge(rleObjs, intersect=0):
    """The union (intersect=0) or intersection of a list of RLEs, as one RLE."""
    return _g.mask_merge(list(rleObjs), bool(intersect))


def _kind(objs):
    """'boxes' (an n x 4 array or list of 4-lists), 'rles' (a list of RLE dicts), or None
    for an empty input, as pycocotools' _preproc tells them apart."""
    if isinstance(objs, np.ndarray):
        if objs.size == 0:
            return None, objs
        if objs.ndim == 2 and objs.shape[1] == 4:
            return 'boxes', objs.astype(np.float64)
        raise Exception('numpy ndarray input is only for *bounding boxes* and should have Nx4 dimension')
    if isinstance(objs, list):
        if len(objs) == 0:
            return None, objs
        if all(isinstance(o, (list, np.ndarray)) and len(o) == 4 for o in objs):
            return 'boxes', np.array(objs, dtype=np.float64).reshape(-1, 4)
        if all(isinstance(o, dict) and 'counts' in o and 'size' in o for o in objs):
            return 'rles', objs
        raise Exception('list input can be bounding box (Nx4) or RLEs ([RLE])')
    raise Exception('unrecognized type.  The following type: RLEs (rle), np.ndarray (box), and list (box) are supported.')


def iou(dt, gt, pyiscrowd):
    """d x g IoU of detections and truths, both boxes (n x 4, [x, y, w, h]) or both RLEs;
    a crowd truth's IoU is intersection over the detection's area (pycocotools' rule)."""
    dt_kind, dt = _kind(dt)
    gt_kind, gt = _kind(gt)
    if dt_kind is None or gt_kind is None:
        return []
    iscrowd = [int(c) for c in np.asarray(pyiscrowd, dtype=np.uint8).ravel()]
    if len(iscrowd) != len(gt):
        raise Exception('iscrowd must have one flag per ground truth')
    if dt_kind != gt_kind:
        raise Exception('The dt and gt should have the same data type, either RLEs, list or np.ndarray')
    if dt_kind == 'boxes':
        return _g.mask_iou_boxes(dt, gt, iscrowd)
    return _g.mask_iou_rles(dt, gt, iscrowd)


def frPyObjects(pyobj, h, w):
    """RLEs of polygons (a list of flat [x0, y0, x1, y1, ...] lists: one RLE per polygon),
    boxes (n x 4 array or list of 4-lists), uncompressed RLEs (dicts whose 'counts' is a
    list of run lengths); one RLE for one box, polygon or uncompressed RLE. The tests run
    in pycocotools' order (so a list of 4-key dicts counts as boxes, as there)."""
    if isinstance(pyobj, np.ndarray):
        return _g.mask_from_boxes(pyobj.astype(np.float64).reshape(-1, 4), h, w)
    if isinstance(pyobj, list) and len(pyobj) > 0:
        first = pyobj[0]
        if hasattr(first, '__len__') and len(first) == 4:
            return _g.mask_from_boxes(np.array(pyobj, dtype=np.float64).reshape(-1, 4), h, w)
        if hasattr(first, '__len__') and not isinstance(first, dict) and len(first) > 4:
            return _g.mask_from_polygons([[float(v) for v in p] for p in pyobj], h, w)
        if isinstance(first, dict) and 'counts' in first and 'size' in first:
            return _g.mask_from_uncompressed(pyobj)
        if len(pyobj) == 4:
            return _g.mask_from_boxes(np.array([pyobj], dtype=np.float64), h, w)[0]
        if len(pyobj) > 4:
            return _g.mask_from_polygons([[float(v) for v in pyobj]], h, w)[0]
    if isinstance(pyobj, dict) and 'counts' in pyobj and 'size' in pyobj:
        return _g.mask_from_uncompressed([pyobj])[0]
    raise Exception('input type is not supported.')
