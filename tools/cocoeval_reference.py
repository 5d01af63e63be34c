#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""pycocotools' COCOeval.evaluate() and accumulate() for bbox and RLE segm, rule by rule in
plain numpy (pycocotools is not packaged for Debian 12): the reference the tests of
graspkit.COCOeval compare eval['precision'], ['recall'] and ['scores'] with. Written from
pycocotools' documented algorithm (cocoapi PythonAPI/pycocotools/cocoeval.py); it shares
no code with graspkit (masks are decoded here from their own run lengths).

    tools/cocoeval_reference.py GT.json RESULTS.json bbox|segm OUT.npz [maxDets 1,10,100]
"""
import json
import sys
from collections import defaultdict

import numpy as np


def load_json(path):
    with open(path) as f:
        return json.load(f)


def rle_counts(segm):
    """Column-major run lengths of a COCO RLE (compressed string or list)."""
    counts = segm['counts']
    if isinstance(counts, list):
        return [int(c) for c in counts]
    s = counts.encode() if isinstance(counts, str) else counts
    out, p = [], 0
    while p < len(s):
        x, k, more = 0, 0, 1
        while more:
            c = s[p] - 48
            x |= (c & 0x1f) << (5 * k)
            more = c & 0x20
            p += 1
            k += 1
            if not more and (c & 0x10):
                x |= -1 << (5 * k)
        if len(out) > 2:
            x += out[-2]
        out.append(x)
    return out


def decode(segm):
    h, w = segm['size']
    flat = np.zeros(h * w, np.uint8)
    at, value = 0, 0
    for run in rle_counts(segm):
        flat[at:at + run] = value
        at += run
        value ^= 1
    return flat


def box_iou(d, g, crowd):
    out = np.zeros((len(d), len(g)))
    for j, G in enumerate(g):
        for i, D in enumerate(d):
            w = min(D[0] + D[2], G[0] + G[2]) - max(D[0], G[0])
            h = min(D[1] + D[3], G[1] + G[3]) - max(D[1], G[1])
            if w <= 0 or h <= 0:
                continue
            inter = w * h
            out[i, j] = inter / (D[2] * D[3] if crowd[j] else D[2] * D[3] + G[2] * G[3] - inter)
    return out


def mask_iou(d, g, crowd):
    out = np.zeros((len(d), len(g)))
    dm = [decode(x) for x in d]
    gm = [decode(x) for x in g]
    for j in range(len(g)):
        for i in range(len(d)):
            inter = float(np.count_nonzero(dm[i] & gm[j]))
            if inter == 0:
                continue
            da = float(dm[i].sum())
            out[i, j] = inter / (da if crowd[j] else da + float(gm[j].sum()) - inter)
    return out


def evaluate(gt, results, iou_type, max_dets=(1, 10, 100),
             area_rng=((0, 1e10), (0, 32 ** 2), (32 ** 2, 96 ** 2), (96 ** 2, 1e10)), with_images=False,
             iou_thrs=None, rec_thrs=None):
    """precision, recall, scores (and, with_images, evalImgs in COCOeval's order: for each
    category, each area range, each image); iou_thrs and rec_thrs: Params' (None: its defaults)."""
    if iou_thrs is None:
        iou_thrs = np.linspace(.5, 0.95, int(np.round((0.95 - .5) / .05)) + 1, endpoint=True)
    if rec_thrs is None:
        rec_thrs = np.linspace(.0, 1.00, int(np.round((1.00 - .0) / .01)) + 1, endpoint=True)
    iou_thrs, rec_thrs = np.asarray(iou_thrs, dtype=float), np.asarray(rec_thrs, dtype=float)
    img_ids = sorted(i['id'] for i in gt['images'])
    cat_ids = sorted(c['id'] for c in gt['categories'])
    # loadRes: ids 1..N, areas by the first result's kind.
    dts_all = [dict(r) for r in results]
    from_box = 'bbox' in dts_all[0] and dts_all[0]['bbox'] != []
    for n, d in enumerate(dts_all):
        d['id'] = n + 1
        d['iscrowd'] = 0
        d['area'] = d['bbox'][2] * d['bbox'][3] if from_box else float(decode(d['segmentation']).sum())
    gts, dts = defaultdict(list), defaultdict(list)
    for g in gt['annotations']:
        g = dict(g)
        g['ignore'] = 'iscrowd' in g and g['iscrowd']
        gts[g['image_id'], g['category_id']].append(g)
    for d in dts_all:
        dts[d['image_id'], d['category_id']].append(d)

    def geometry(objs):
        return [o['bbox'] for o in objs] if iou_type == 'bbox' else [o['segmentation'] for o in objs]

    ious = {}
    for i in img_ids:
        for c in cat_ids:
            g, d = gts[i, c], dts[i, c]
            if not g and not d:
                ious[i, c] = []
                continue
            d = [d[k] for k in np.argsort([-x['score'] for x in d], kind='mergesort')][:max_dets[-1]]
            if not g or not d:
                ious[i, c] = []
                continue
            crowd = [int(o['iscrowd']) for o in g]
            ious[i, c] = (box_iou if iou_type == 'bbox' else mask_iou)(geometry(d), geometry(g), crowd)

    def evaluate_img(i, c, a_rng, max_det):
        g, d = gts[i, c], dts[i, c]
        if not g and not d:
            return None
        for x in g:
            x['_ignore'] = 1 if (x['ignore'] or x['area'] < a_rng[0] or x['area'] > a_rng[1]) else 0
        gtind = np.argsort([x['_ignore'] for x in g], kind='mergesort')
        g = [g[k] for k in gtind]
        dtind = np.argsort([-x['score'] for x in d], kind='mergesort')
        d = [d[k] for k in dtind[0:max_det]]
        crowd = [int(o['iscrowd']) for o in g]
        iou = ious[i, c][:, gtind] if len(ious[i, c]) > 0 else ious[i, c]
        T, G, D = len(iou_thrs), len(g), len(d)
        gtm, dtm = np.zeros((T, G)), np.zeros((T, D))
        gt_ig = np.array([x['_ignore'] for x in g])
        dt_ig = np.zeros((T, D))
        if not len(iou) == 0:
            for t_i, t in enumerate(iou_thrs):
                for d_i, dd in enumerate(d):
                    best, m = min([t, 1 - 1e-10]), -1
                    for g_i, gg in enumerate(g):
                        if gtm[t_i, g_i] > 0 and not crowd[g_i]:
                            continue
                        if m > -1 and gt_ig[m] == 0 and gt_ig[g_i] == 1:
                            break
                        if iou[d_i, g_i] < best:
                            continue
                        best, m = iou[d_i, g_i], g_i
                    if m == -1:
                        continue
                    dt_ig[t_i, d_i] = gt_ig[m]
                    dtm[t_i, d_i] = g[m]['id']
                    gtm[t_i, m] = dd['id']
        out_of_range = np.array([x['area'] < a_rng[0] or x['area'] > a_rng[1] for x in d]).reshape((1, len(d)))
        dt_ig = np.logical_or(dt_ig, np.logical_and(dtm == 0, np.repeat(out_of_range, T, 0)))
        return {'image_id': i, 'category_id': c, 'aRng': a_rng, 'maxDet': max_det,
                'dtIds': [x['id'] for x in d], 'gtIds': [x['id'] for x in g], 'dtMatches': dtm, 'gtMatches': gtm,
                'dtScores': [x['score'] for x in d], 'gtIgnore': gt_ig, 'dtIgnore': dt_ig}

    if with_images:
        eval_imgs = [evaluate_img(i, c, a_rng, max_dets[-1]) for c in cat_ids for a_rng in area_rng for i in img_ids]
    T, R, K, A, M = len(iou_thrs), len(rec_thrs), len(cat_ids), len(area_rng), len(max_dets)
    precision, recall, scores = -np.ones((T, R, K, A, M)), -np.ones((T, K, A, M)), -np.ones((T, R, K, A, M))
    for k, c in enumerate(cat_ids):
        for a, a_rng in enumerate(area_rng):
            E = [evaluate_img(i, c, a_rng, max_dets[-1]) for i in img_ids]
            E = [e for e in E if e is not None]
            if not E:
                continue
            for m, max_det in enumerate(max_dets):
                dt_scores = np.concatenate([e['dtScores'][0:max_det] for e in E])
                inds = np.argsort(-dt_scores, kind='mergesort')
                sorted_scores = dt_scores[inds]
                dtm = np.concatenate([e['dtMatches'][:, 0:max_det] for e in E], axis=1)[:, inds]
                dt_ig = np.concatenate([e['dtIgnore'][:, 0:max_det] for e in E], axis=1)[:, inds]
                gt_ig = np.concatenate([e['gtIgnore'] for e in E])
                npig = np.count_nonzero(gt_ig == 0)
                if npig == 0:
                    continue
                tps = np.logical_and(dtm, np.logical_not(dt_ig))
                fps = np.logical_and(np.logical_not(dtm), np.logical_not(dt_ig))
                tp_sum = np.cumsum(tps, axis=1).astype(dtype=float)
                fp_sum = np.cumsum(fps, axis=1).astype(dtype=float)
                for t, (tp, fp) in enumerate(zip(tp_sum, fp_sum)):
                    nd = len(tp)
                    rc = tp / npig
                    pr = tp / (fp + tp + np.spacing(1))
                    q, ss = np.zeros((R,)), np.zeros((R,))
                    recall[t, k, a, m] = rc[-1] if nd else 0
                    pr = pr.tolist()
                    q = q.tolist()
                    for i in range(nd - 1, 0, -1):
                        if pr[i] > pr[i - 1]:
                            pr[i - 1] = pr[i]
                    found = np.searchsorted(rc, rec_thrs, side='left')
                    try:
                        for ri, pi in enumerate(found):
                            q[ri] = pr[pi]
                            ss[ri] = sorted_scores[pi]
                    except IndexError:
                        pass
                    precision[t, :, k, a, m] = np.array(q)
                    scores[t, :, k, a, m] = np.array(ss)
    if with_images:
        return precision, recall, scores, eval_imgs
    return precision, recall, scores


def main():
    gt_path, res_path, iou_type, out = sys.argv[1:5]
    max_dets = tuple(int(v) for v in sys.argv[5].split(',')) if len(sys.argv) > 5 else (1, 10, 100)
    precision, recall, scores = evaluate(load_json(gt_path), load_json(res_path), iou_type, max_dets)
    np.savez_compressed(out, precision=precision, recall=recall, scores=scores)


if __name__ == '__main__':
    main()
