#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""graspkit.COCOeval from Python at val2017 scale, as a training loop runs it: the results
are a list of dicts in memory (read from dt.json before the clock starts), then COCO(gt),
loadRes(list), evaluate(), accumulate(), summarize(). Prints each phase, the total, the
peak memory of the process and the twelve stats.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/coco_eval_bench.py DIR   (DIR/gt.json, DIR/dt.json)
"""
import contextlib
import io
import json
import os
import resource
import sys
import time

from graspkit import COCO, COCOeval


def main():
    folder = sys.argv[1]
    with open(os.path.join(folder, 'dt.json')) as f:
        results = json.load(f)
    rss_before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    with contextlib.redirect_stdout(io.StringIO()):
        t0 = time.perf_counter()
        gt = COCO(os.path.join(folder, 'gt.json'))
        t1 = time.perf_counter()
        dt = gt.loadRes(results)
        t2 = time.perf_counter()
        E = COCOeval(gt, dt, 'bbox')
        E.evaluate()
        t3 = time.perf_counter()
        E.accumulate()
        E.summarize()
        t4 = time.perf_counter()
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print('COCO(gt) %.2f s, loadRes(list) %.2f s, evaluate %.2f s, accumulate + summarize %.3f s: total %.2f s; '
          'peak memory %.0f MB (%.0f MB before COCO(gt), the results list read)' %
          (t1 - t0, t2 - t1, t3 - t2, t4 - t3, t4 - t0, peak, rss_before))
    print('stats', ' '.join('%.10f' % s for s in E.stats))


if __name__ == '__main__':
    main()
