#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Tables of bench/motion/run.sh from the --json reports it saved (RESULTS.md).

    summarize.py numbering WORK      the tracking figures of every method on every video set
    summarize.py prediction WORK     per-step errors of every method, scaled to 640 x 480
"""
import glob
import json
import os
import sys

# The moving-object paper's average errors at 640 x 480 (Prediction Network 2, and
# Network 1 on the conveyor), in the order x px, y px, angle degrees.
PAPER = {'conveyor': ('6.0-8.6 (Net1 4.54)', '2.0-2.6 (Net1 2.0)', '4.5-6.3 (Net1 5.3)'),
         'turntable': ('7.5-8.5', '6.5-9.7', '4.2-8.3')}
SX, SY = 640 / 128, 480 / 128  # the 128 x 128 view stretched to the paper's frame


def numbering(work):
    print('| videos | method | HOTA | MOTA | IDF1 | IDSW | Frag | tracks / objects |')
    print('|---|---|---|---|---|---|---|---|')
    for path in sorted(glob.glob(os.path.join(work, 'track-*.json'))):
        name = os.path.basename(path)[6:-5]
        videos, method = name.split('--', 1)
        r = json.load(open(path))['result']
        c = r['scores']['combined']
        print('| %s | %s | %.1f | %.1f | %.1f | %d | %d | %d / %d |' % (
            videos, method.replace('_', ' '), 100 * c['HOTA'], 100 * c['MOTA'], 100 * c['IDF1'], c['IDSW'], c['Frag'],
            r['tracks'], c['gt_ids']))


def rows(path):
    return {(row['class'], row['step']): row for row in json.load(open(path))['result']['rows']}


def prediction(work):
    for platform in ('conveyor', 'turntable'):
        print('\n%s (held out: %s), mean error per step at 640 x 480 (x px, y px, angle deg; the view\'s 128 px '
              'stretched x 5 across and x 3.75 down)\n' % (platform, 'belt speeds 4.5-6 cm/s, val objects'
                                                            if platform == 'conveyor' else
                                                            'radii 8-11 cm, 25-35 deg/s, val objects'))
        print('| method | step 1 | step 2 | step 3 | step 4 | step 5 | average (x, y, angle) |')
        print('|---|---|---|---|---|---|---|')
        for path in sorted(glob.glob(os.path.join(work, 'eval-%s--*.json' % platform))):
            method = os.path.basename(path)[len('eval-%s--' % platform):-5].replace('_', ' ')
            r = rows(path)
            cells = []
            for step in ('1', '2', '3', '4', '5'):
                s = r[('all', step)]
                angle = '%.1f' % s['mean_angle_deg'] if s['angles'] else '-'
                cells.append('%.1f, %.1f, %s' % (SX * s['mean_dx_px'], SY * s['mean_dy_px'], angle))
            a = r[('all', 'all')]
            angle = '%.2f' % a['mean_angle_deg'] if a['angles'] else '-'
            print('| %s | %s | **%.2f, %.2f, %s** |' % (method, ' | '.join(cells), SX * a['mean_dx_px'], SY * a['mean_dy_px'],
                                                       angle))
        print('| the paper | | | | | | %s |' % ', '.join(PAPER[platform]))


if __name__ == '__main__':
    {'numbering': numbering, 'prediction': prediction}[sys.argv[1]](sys.argv[2])
