#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The memory any drop-in for pycocotools needs before it evaluates anything: the results
list of dicts (read from dt.json, as a training loop holds them), pycocotools' loadRes
changes to those dicts (area, id, iscrowd, and the box's outline as a new segmentation
list), its createIndex of them, and COCO(gt) as plain dicts. Pure Python with pycocotools'
own statements, graspkit not imported; the resident memory after each step.

    /usr/bin/python3 bench/python/pycocotools_floor.py DIR   (DIR/gt.json, DIR/dt.json)
"""
import gc
import json
import os
import sys
from collections import defaultdict

import numpy  # noqa: F401  pycocotools imports it; counted in the start figure


def resident_mb():
    with open('/proc/self/status') as f:
        for line in f:
            if line.startswith('VmRSS'):
                return int(line.split()[1]) / 1024
    raise RuntimeError('no VmRSS in /proc/self/status')


def main():
    folder = sys.argv[1]
    gc.disable()  # no collection in the middle of a step (what graspkit does too)
    steps = [('python3 + numpy', resident_mb())]
    with open(os.path.join(folder, 'gt.json')) as f:
        gt = json.load(f)
    steps.append(('COCO(gt) as dicts, no index', resident_mb()))
    with open(os.path.join(folder, 'dt.json')) as f:
        anns = json.load(f)
    steps.append(('the results list', resident_mb()))
    for id, ann in enumerate(anns):  # pycocotools loadRes, bbox branch, statement for statement
        bb = ann['bbox']
        x1, x2, y1, y2 = [bb[0], bb[0] + bb[2], bb[1], bb[1] + bb[3]]
        if 'segmentation' not in ann:
            ann['segmentation'] = [[x1, y1, x1, y2, x2, y2, x2, y1]]
        ann['area'] = bb[2] * bb[3]
        ann['id'] = id + 1
        ann['iscrowd'] = 0
    steps.append(("loadRes' changes to the dicts", resident_mb()))
    index, imgToAnns, catToImgs = {}, defaultdict(list), defaultdict(list)
    for ann in anns:  # createIndex of the results
        imgToAnns[ann['image_id']].append(ann)
        index[ann['id']] = ann
    for ann in anns:
        catToImgs[ann['category_id']].append(ann['image_id'])
    steps.append(("createIndex of the results", resident_mb()))
    previous = 0.0
    for name, mb in steps:
        print('%-32s %4.0f MB resident (+%.0f)' % (name, mb, mb - previous))
        previous = mb


if __name__ == '__main__':
    main()
