#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The baseline of graspkit predict's network-runner target: the same ONNX model run from
python3-opencv over the same sequences, as a lab script would: per object, its masks from
the shard (numpy), its centroids, one forward pass. Prints samples per second.

    /usr/bin/python3 bench/motion/baseline_predict_opencv.py SEQUENCES MODEL.onnx net1|net2
"""
import json
import os
import sys
import time

import cv2
import numpy as np


def main():
    folder, model, layout = sys.argv[1:4]
    net = cv2.dnn.readNetFromONNX(model)
    start = time.time()
    count = 0
    for name in sorted(os.listdir(folder)):
        if not (name.startswith('shard_') and name.endswith('.json')):
            continue
        labels = json.load(open(os.path.join(folder, name)))
        array = np.load(os.path.join(folder, labels['masks']))
        t, h, w = array.shape[1:]
        ys, xs = np.mgrid[0:h, 0:w]
        for s in labels['samples']:
            masks = (array[s['index']] == s['object']).astype(np.float32)
            if masks.reshape(t, -1).sum(1).min() == 0:
                continue
            if layout == 'net2':
                net.setInput(masks[None], 'masks')
            else:
                c = [((xs * m).sum() / m.sum() + 0.5, (ys * m).sum() / m.sum() + 0.5) for m in masks]
                net.setInput((np.array(c, np.float32) / [w, h]).astype(np.float32)[None, None], 'centres')
                net.setInput(masks[None, t - 1:t], 'mask')
            net.forward()
            count += 1
    elapsed = time.time() - start
    print('%d samples in %.3f s: %.0f samples/s' % (count, elapsed, count / elapsed))


if __name__ == '__main__':
    main()
