#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The baseline of graspkit track's speed target: the moving-object paper's numbering
(each detection to the nearest previous-frame object, nearest pairs first, accepted
under a 20 px gate) as a lab script writes it, with numpy. Same rules and tie order as
graspkit's greedy, so the two outputs are identical (bench/motion/run.sh compares them).

    /usr/bin/python3 bench/motion/baseline_track.py det.txt out.txt [gate_px]
"""
import sys
import time

import numpy as np


def main():
    det_path, out_path = sys.argv[1:3]
    gate = float(sys.argv[3]) if len(sys.argv) > 3 else 20.0
    start = time.time()
    rows = np.loadtxt(det_path, delimiter=',', ndmin=2)
    order = np.argsort(rows[:, 0], kind='stable')
    rows = rows[order]
    frames = rows[:, 0].astype(int)
    centres = np.stack([rows[:, 2] + rows[:, 4] / 2, rows[:, 3] + rows[:, 5] / 2], 1)
    bounds = np.searchsorted(frames, np.arange(1, frames.max() + 2))
    track_ids, track_pos, track_last = [], [], []
    next_id = 1
    ids = np.zeros(len(rows), int)
    for f in range(1, frames.max() + 1):
        keep = [k for k in range(len(track_ids)) if f - track_last[k] - 1 <= 0]
        track_ids = [track_ids[k] for k in keep]
        track_pos = [track_pos[k] for k in keep]
        track_last = [track_last[k] for k in keep]
        lo, hi = bounds[f - 1], bounds[f]
        dets = centres[lo:hi]
        owner = [-1] * len(dets)
        if track_ids and len(dets):
            d = np.linalg.norm(np.array(track_pos)[:, None, :] - dets[None, :, :], axis=2)
            t_idx, d_idx = np.nonzero(d < gate)
            pairs = sorted(zip(d[t_idx, d_idx], t_idx, d_idx))
            taken = set()
            for _, t, k in pairs:
                if t not in taken and owner[k] < 0:
                    taken.add(t)
                    owner[k] = t
        for k in range(len(dets)):
            if owner[k] >= 0:
                t = owner[k]
                track_pos[t] = dets[k]
                track_last[t] = f
                ids[lo + k] = track_ids[t]
            else:
                track_ids.append(next_id)
                track_pos.append(dets[k])
                track_last.append(f)
                ids[lo + k] = next_id
                next_id += 1
    elapsed = time.time() - start
    with open(out_path, 'w') as out:
        for r, i in zip(rows, ids):
            out.write('%d,%d,%.10g,%.10g,%.10g,%.10g\n' % (r[0], i, r[2], r[3], r[4], r[5]))
    print('%.3f' % elapsed)


if __name__ == '__main__':
    main()
