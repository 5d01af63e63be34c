#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Makes the MOTChallenge fixtures of tests/motion and their expected figures from
tools/mot_reference.py (TrackEval's definitions in numpy/scipy). Run once; the files are
committed:  /usr/bin/python3 tests/motion/data/make_fixtures.py"""
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', '..', 'tools'))
import mot_reference  # noqa: E402


def write(path, rows, truth):
    with open(path, 'w') as f:
        for r in rows:
            if truth:
                f.write('%d,%d,%.3f,%.3f,%.3f,%.3f,%d,1,1\n' % tuple(r))
            else:
                f.write('%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f,-1,-1,-1\n' % tuple(r))


def make(name, seed, objects, frames, miss, fp, switch, jitter, crossing):
    rng = np.random.default_rng(seed)
    gt, tr = [], []
    next_track = 100
    track_of = {}
    for o in range(objects):
        start = int(rng.integers(1, frames // 3)); end = int(rng.integers(2 * frames // 3, frames + 1))
        x0, y0 = rng.uniform(0, 400), rng.uniform(0, 300)
        vx, vy = rng.uniform(-4, 4), rng.uniform(-3, 3)
        if crossing and o < 2:  # two objects meeting head-on halfway
            y0 = 100; x0 = 50 if o == 0 else 350; vx = 5 if o == 0 else -5; vy = 0; start, end = 1, frames
        w, h = rng.uniform(20, 60), rng.uniform(20, 60)
        track_of[o] = next_track; next_track += 1
        for f in range(start, end + 1):
            x, y = x0 + vx * f, y0 + vy * f
            consider = 0 if rng.random() < 0.02 else 1
            gt.append((f, o + 1, x, y, w, h, consider))
            if rng.random() < switch:
                track_of[o] = next_track; next_track += 1
            if rng.random() < miss:
                continue
            j = rng.normal(0, jitter, 4)
            tr.append((f, track_of[o], x + j[0], y + j[1], max(1, w + j[2]), max(1, h + j[3]), rng.uniform(0.3, 1)))
        if crossing and o < 2:
            pass
    for f in range(1, frames + 1):
        if rng.random() < fp:
            tr.append((f, next_track, rng.uniform(0, 400), rng.uniform(0, 300), 30, 30, 0.2)); next_track += 1
    if crossing:  # the two crossing objects swap tracks after they meet
        half = frames // 2
        tr = [(r[0], {track_of[0]: track_of[1], track_of[1]: track_of[0]}.get(r[1], r[1]) if r[0] > half else r[1]) + r[2:]
              for r in tr]
    gt.sort(key=lambda r: r[0]); tr.sort(key=lambda r: r[0])
    write(os.path.join(HERE, name + '_gt.txt'), gt, True)
    write(os.path.join(HERE, name + '_tracks.txt'), tr, False)
    return mot_reference.evaluate(os.path.join(HERE, name + '_gt.txt'), os.path.join(HERE, name + '_tracks.txt'))


expected = {
    'busy': make('busy', 1, 8, 80, 0.08, 0.3, 0.02, 4.0, False),
    'crossing': make('crossing', 2, 4, 60, 0.05, 0.1, 0.0, 2.0, True),
    'loose': make('loose', 3, 5, 50, 0.2, 0.5, 0.05, 9.0, False),
}
with open(os.path.join(HERE, 'expected.json'), 'w') as f:
    json.dump(expected, f, indent=1, sort_keys=True)
print(json.dumps({k: {m: v[m] for m in ['MOTA', 'IDF1', 'HOTA', 'IDSW']} for k, v in expected.items()}))
