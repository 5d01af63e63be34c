#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Tracking metrics written out from TrackEval's definitions (CLEAR, Identity, HOTA;
trackeval/metrics/{clear,identity,hota}.py) with numpy and scipy, for the test fixtures
of graspkit's own implementation (motion/mot_metrics.h). Not a runtime dependency.

    /usr/bin/python3 tools/mot_reference.py GT.txt RESULTS.txt   -> JSON figures on stdout

It reads MOTChallenge text as TrackEval does: truth rows with a consider flag of 0 are
removed, ids are relabelled densely in sorted order, boxes are xywh, similarity is IoU.
"""
import json
import sys

import numpy as np
from scipy.optimize import linear_sum_assignment

EPS = np.finfo('float').eps


def read(path, truth):
    rows = np.loadtxt(path, delimiter=',', ndmin=2)
    if truth and rows.size:
        rows = rows[rows[:, 6] != 0]
    return rows


def ious(a, b):
    a = a.copy(); b = b.copy()
    a[:, 2] += a[:, 0]; a[:, 3] += a[:, 1]; b[:, 2] += b[:, 0]; b[:, 3] += b[:, 1]
    mn = np.minimum(a[:, None, 2:], b[None, :, 2:]); mx = np.maximum(a[:, None, :2], b[None, :, :2])
    inter = np.maximum(mn[..., 0] - mx[..., 0], 0) * np.maximum(mn[..., 1] - mx[..., 1], 0)
    area1 = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1]); area2 = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    union = area1[:, None] + area2[None, :] - inter
    inter[area1 <= 0 + EPS, :] = 0; inter[:, area2 <= 0 + EPS] = 0
    inter[inter < 0 + EPS] = 0; inter[union <= 0 + EPS] = 0; union[union <= 0 + EPS] = 1
    return inter / union


def prepare(gt, tr):
    frames = int(max(gt[:, 0].max() if gt.size else 0, tr[:, 0].max() if tr.size else 0))
    gu = np.unique(gt[:, 1]) if gt.size else np.array([]); tu = np.unique(tr[:, 1]) if tr.size else np.array([])
    data = {'gt_ids': [], 'tr_ids': [], 'sim': [], 'num_gt_ids': len(gu), 'num_tracker_ids': len(tu),
            'num_gt_dets': len(gt), 'num_tracker_dets': len(tr)}
    for f in range(1, frames + 1):
        g = gt[gt[:, 0] == f] if gt.size else np.zeros((0, 10)); t = tr[tr[:, 0] == f] if tr.size else np.zeros((0, 10))
        data['gt_ids'].append(np.searchsorted(gu, g[:, 1]).astype(int))
        data['tr_ids'].append(np.searchsorted(tu, t[:, 1]).astype(int))
        data['sim'].append(ious(g[:, 2:6], t[:, 2:6]))
    return data


def clear(data, th=0.5):
    r = dict(TP=0, FN=0, FP=0, IDSW=0, MT=0, PT=0, ML=0, Frag=0, MOTP_sum=0.0)
    if data['num_tracker_dets'] == 0:
        r['FN'] = data['num_gt_dets']; r['ML'] = data['num_gt_ids']; return r, False
    if data['num_gt_dets'] == 0:
        r['FP'] = data['num_tracker_dets']; return r, False
    n = data['num_gt_ids']
    gt_count = np.zeros(n); matched = np.zeros(n); frag = np.zeros(n)
    prev = np.nan * np.zeros(n); prev_step = np.nan * np.zeros(n)
    for g, t, sim in zip(data['gt_ids'], data['tr_ids'], data['sim']):
        if len(g) == 0:
            r['FP'] += len(t); continue
        if len(t) == 0:
            r['FN'] += len(g); gt_count[g] += 1; continue
        score = 1000 * (t[None, :] == prev_step[g[:, None]]) + sim
        score[sim < th - EPS] = 0
        rows, cols = linear_sum_assignment(-score)
        ok = score[rows, cols] > 0 + EPS
        rows, cols = rows[ok], cols[ok]
        mg, mt = g[rows], t[cols]
        pm = prev[mg]
        r['IDSW'] += int(np.sum(~np.isnan(pm) & (mt != pm)))
        gt_count[g] += 1; matched[mg] += 1
        not_prev = np.isnan(prev_step)
        prev[mg] = mt; prev_step[:] = np.nan; prev_step[mg] = mt
        frag += not_prev & ~np.isnan(prev_step)
        r['TP'] += len(mg); r['FN'] += len(g) - len(mg); r['FP'] += len(t) - len(mg)
        if len(mg): r['MOTP_sum'] += float(sim[rows, cols].sum())
    ratio = matched[gt_count > 0] / gt_count[gt_count > 0]
    r['MT'] = int(np.sum(ratio > 0.8)); r['PT'] = int(np.sum(ratio >= 0.2)) - r['MT']; r['ML'] = n - r['MT'] - r['PT']
    r['Frag'] = int(np.sum(frag[frag > 0] - 1))
    return r, True


def clear_final(r):
    gt = max(1, r['TP'] + r['FN'])
    r['MOTA'] = (r['TP'] - r['FP'] - r['IDSW']) / gt
    r['MOTP'] = r['MOTP_sum'] / max(1, r['TP'])
    r['MODA'] = (r['TP'] - r['FP']) / gt
    r['MOTAL'] = (r['TP'] - r['FP'] - (np.log10(r['IDSW']) if r['IDSW'] > 0 else 0)) / gt
    r['sMOTA'] = (r['MOTP_sum'] - r['FP'] - r['IDSW']) / gt
    r['CLR_Re'] = r['TP'] / gt; r['CLR_Pr'] = r['TP'] / max(1, r['TP'] + r['FP'])
    r['CLR_F1'] = r['TP'] / max(1.0, r['TP'] + 0.5 * r['FN'] + 0.5 * r['FP'])
    return r


def identity(data, th=0.5):
    r = dict(IDTP=0, IDFN=0, IDFP=0)
    if data['num_tracker_dets'] == 0:
        r['IDFN'] = data['num_gt_dets']; return r
    if data['num_gt_dets'] == 0:
        r['IDFP'] = data['num_tracker_dets']; return r
    ng, nt = data['num_gt_ids'], data['num_tracker_ids']
    pot = np.zeros((ng, nt)); gc = np.zeros(ng); tc = np.zeros(nt)
    for g, t, sim in zip(data['gt_ids'], data['tr_ids'], data['sim']):
        mi, mj = np.nonzero(sim >= th)
        pot[g[mi], t[mj]] += 1; gc[g] += 1; tc[t] += 1
    fp = np.zeros((ng + nt, ng + nt)); fn = np.zeros((ng + nt, ng + nt))
    fp[ng:, :nt] = 1e10; fn[:ng, nt:] = 1e10
    for i in range(ng):
        fn[i, :nt] = gc[i]; fn[i, nt + i] = gc[i]
    for j in range(nt):
        fp[:ng, j] = tc[j]; fp[j + ng, j] = tc[j]
    fn[:ng, :nt] -= pot; fp[:ng, :nt] -= pot
    rows, cols = linear_sum_assignment(fn + fp)
    r['IDFN'] = int(fn[rows, cols].sum()); r['IDFP'] = int(fp[rows, cols].sum()); r['IDTP'] = int(gc.sum() - r['IDFN'])
    return r


def identity_final(r):
    r['IDR'] = r['IDTP'] / max(1, r['IDTP'] + r['IDFN']); r['IDP'] = r['IDTP'] / max(1, r['IDTP'] + r['IDFP'])
    r['IDF1'] = r['IDTP'] / max(1.0, r['IDTP'] + 0.5 * r['IDFP'] + 0.5 * r['IDFN'])
    return r


ALPHAS = np.arange(0.05, 0.99, 0.05)


def hota(data):
    k = len(ALPHAS)
    r = {f: np.zeros(k) for f in ['TP', 'FN', 'FP', 'LocA', 'AssA', 'AssRe', 'AssPr']}
    if data['num_tracker_dets'] == 0:
        r['FN'] = data['num_gt_dets'] * np.ones(k); r['LocA'] = np.ones(k); return r
    if data['num_gt_dets'] == 0:
        r['FP'] = data['num_tracker_dets'] * np.ones(k); r['LocA'] = np.ones(k); return r
    ng, nt = data['num_gt_ids'], data['num_tracker_ids']
    pot = np.zeros((ng, nt)); gc = np.zeros((ng, 1)); tc = np.zeros((1, nt))
    for g, t, sim in zip(data['gt_ids'], data['tr_ids'], data['sim']):
        den = sim.sum(0)[None, :] + sim.sum(1)[:, None] - sim
        s = np.zeros_like(sim); m = den > 0 + EPS; s[m] = sim[m] / den[m]
        pot[g[:, None], t[None, :]] += s; gc[g] += 1; tc[0, t] += 1
    ga = pot / (gc + tc - pot)
    mc = [np.zeros_like(pot) for _ in ALPHAS]
    for g, t, sim in zip(data['gt_ids'], data['tr_ids'], data['sim']):
        if len(g) == 0:
            r['FP'] += len(t); continue
        if len(t) == 0:
            r['FN'] += len(g); continue
        score = ga[g[:, None], t[None, :]] * sim
        rows, cols = linear_sum_assignment(-score)
        for a, alpha in enumerate(ALPHAS):
            ok = sim[rows, cols] >= alpha - EPS
            ar, ac = rows[ok], cols[ok]
            r['TP'][a] += len(ar); r['FN'][a] += len(g) - len(ar); r['FP'][a] += len(t) - len(ar)
            if len(ar):
                r['LocA'][a] += sum(sim[ar, ac]); mc[a][g[ar], t[ac]] += 1
    for a in range(k):
        m = mc[a]
        r['AssA'][a] = np.sum(m * (m / np.maximum(1, gc + tc - m))) / np.maximum(1, r['TP'][a])
        r['AssRe'][a] = np.sum(m * (m / np.maximum(1, gc))) / np.maximum(1, r['TP'][a])
        r['AssPr'][a] = np.sum(m * (m / np.maximum(1, tc))) / np.maximum(1, r['TP'][a])
    r['LocA'] = np.maximum(1e-10, r['LocA']) / np.maximum(1e-10, r['TP'])
    return r


def hota_final(r):
    r['DetRe'] = r['TP'] / np.maximum(1, r['TP'] + r['FN']); r['DetPr'] = r['TP'] / np.maximum(1, r['TP'] + r['FP'])
    r['DetA'] = r['TP'] / np.maximum(1, r['TP'] + r['FN'] + r['FP'])
    r['HOTA'] = np.sqrt(r['DetA'] * r['AssA']); r['OWTA'] = np.sqrt(r['DetRe'] * r['AssA'])
    return r


def evaluate(gt_path, tr_path):
    data = prepare(read(gt_path, True), read(tr_path, False))
    c, computed = clear(data)
    if computed or data['num_tracker_dets'] == 0:
        c = clear_final(c)
    d = identity_final(identity(data))
    h = hota_final(hota(data))
    out = {k: float(v) for k, v in {**c, **d}.items()}
    for f in ['HOTA', 'DetA', 'AssA', 'LocA', 'DetRe', 'DetPr', 'AssRe', 'AssPr', 'OWTA']:
        out[f] = float(np.mean(h[f]))
    out['HOTA(0)'] = float(h['HOTA'][0]); out['LocA(0)'] = float(h['LocA'][0])
    out['HOTA_TP'] = h['TP'].tolist()
    return out


if __name__ == '__main__':
    print(json.dumps(evaluate(sys.argv[1], sys.argv[2]), indent=1))
