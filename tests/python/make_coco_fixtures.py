#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Writes the COCOeval fixtures in tests/python/data/ (run once; the files are committed):
a small instance set with masks (crowd regions, objects of every area range, a category
with no ground truth, images without objects) and results for it (boxes and masks, misses,
false positives, tied scores, more results on some images than maxDets keeps), and the
arrays tools/cocoeval_reference.py (pycocotools' logic in numpy) makes of them.

    tests/python/make_coco_fixtures.py
"""
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'tools'))
import cocoeval_reference as reference  # noqa: E402

H, W = 120, 160


def counts_of(mask):
    flat = mask.flatten(order='F')
    counts, value, run = [], 0, 0
    for v in flat:
        if v != value:
            counts.append(run)
            run, value = 0, v
        run += 1
    counts.append(run)
    return counts


def compress(counts):
    """pycocotools' rleToString: 6-bit groups, deltas from the fourth count on."""
    out = []
    for i, c in enumerate(counts):
        x = c - counts[i - 2] if i > 2 else c
        more = True
        while more:
            ch = x & 0x1f
            x >>= 5
            more = (x != -1) if (ch & 0x10) else (x != 0)
            if more:
                ch |= 0x20
            out.append(chr(ch + 48))
    return ''.join(out)


def blob(rng, cx, cy, rx, ry):
    yy, xx = np.mgrid[0:H, 0:W]
    if rng.random() < 0.5:
        m = ((xx - cx) / rx) ** 2 + ((yy - cy) / ry) ** 2 <= 1
    else:
        m = (np.abs(xx - cx) <= rx) & (np.abs(yy - cy) <= ry)
    return m.astype(np.uint8)


def bbox_of(mask):
    ys, xs = np.nonzero(mask)
    return [float(xs.min()), float(ys.min()), float(xs.max() - xs.min() + 1), float(ys.max() - ys.min() + 1)]


def main():
    rng = np.random.default_rng(22)
    images = [{'id': i, 'file_name': '%03d.jpg' % i, 'height': H, 'width': W} for i in range(1, 13)]
    categories = [{'id': c, 'name': 'c%d' % c, 'supercategory': 's'} for c in (1, 2, 5, 7)]  # 7: no truths
    annotations, bbox_results, segm_results = [], [], []
    next_id = 1
    for img in images:
        if img['id'] in (4, 9):
            count = 0
        else:
            count = int(rng.integers(1, 6))
        for _ in range(count):
            cat = int(rng.choice([1, 2, 5]))
            # Radii for every area range, and ellipses whose mask and box fall in different ones
            # (18: pi 18^2 < 32^2 < 37^2; 54: pi 54^2 < 96^2 < 109^2).
            size = rng.choice([4, 12, 18, 40, 54])
            cx, cy = rng.uniform(10, W - 10), rng.uniform(10, H - 10)
            m = blob(rng, cx, cy, size * rng.uniform(0.7, 1.3), size * rng.uniform(0.7, 1.3))
            if m.sum() == 0:
                continue
            crowd = int(rng.random() < 0.12)
            annotations.append({'id': next_id, 'image_id': img['id'], 'category_id': cat, 'iscrowd': crowd,
                                'area': float(m.sum()), 'bbox': bbox_of(m),
                                'segmentation': {'size': [H, W], 'counts': counts_of(m)}})
            next_id += 1
            for _ in range(int(rng.integers(0, 3))):  # 0: a miss; 2: a duplicate
                d = blob(rng, cx + rng.normal(0, size * 0.2), cy + rng.normal(0, size * 0.2),
                         size * rng.uniform(0.6, 1.4), size * rng.uniform(0.6, 1.4))
                if d.sum() == 0:
                    continue
                score = float(np.round(rng.uniform(0.05, 1.0), 1))  # rounded: ties
                bbox_results.append({'image_id': img['id'], 'category_id': cat, 'bbox': bbox_of(d), 'score': score})
                segm_results.append({'image_id': img['id'], 'category_id': cat, 'score': score,
                                     'segmentation': {'size': [H, W], 'counts': compress(counts_of(d))}})
        # False positives, many on some images (past maxDets 10).
        for _ in range(int(rng.integers(8, 14)) if img['id'] % 3 == 0 else int(rng.integers(0, 3))):
            d = blob(rng, rng.uniform(0, W), rng.uniform(0, H), rng.uniform(3, 30), rng.uniform(3, 30))
            if d.sum() == 0:
                continue
            cat = 1 if img['id'] % 3 == 0 else int(rng.choice([1, 2, 5, 7]))
            score = float(np.round(rng.uniform(0.05, 0.9), 1))
            bbox_results.append({'image_id': img['id'], 'category_id': cat, 'bbox': bbox_of(d), 'score': score})
            segm_results.append({'image_id': img['id'], 'category_id': cat, 'score': score,
                                 'segmentation': {'size': [H, W], 'counts': compress(counts_of(d))}})
    gt = {'images': images, 'categories': categories, 'annotations': annotations}
    segm_with_box = [dict(s, bbox=b['bbox']) for s, b in zip(segm_results, bbox_results)]
    files = {'small_gt.json': gt, 'small_bbox_results.json': bbox_results,
             'small_segm_results.json': segm_results, 'small_segm_box_results.json': segm_with_box}
    for name, content in files.items():
        with open(os.path.join(HERE, 'data', name), 'w') as f:
            json.dump(content, f)
    runs = {'small_bbox': (bbox_results, 'bbox', (1, 10, 100)),
            'small_bbox_maxdets_1_5_10': (bbox_results, 'bbox', (1, 5, 10)),
            'small_segm': (segm_results, 'segm', (1, 10, 100)),
            'small_segm_box_area': (segm_with_box, 'segm', (1, 10, 100))}
    for name, (results, iou_type, max_dets) in runs.items():
        precision, recall, scores = reference.evaluate(gt, results, iou_type, max_dets)
        np.savez_compressed(os.path.join(HERE, 'data', name + '.npz'), precision=precision, recall=recall,
                            scores=scores)
    print('%d truths (%d crowd), %d results' % (len(annotations), sum(a['iscrowd'] for a in annotations),
                                               len(bbox_results)))


if __name__ == '__main__':
    main()
