#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""What the binding adds to an augmentation call from a PyTorch-style __getitem__ loop.
The sample photos and their LabelMe objects (graspkit.read, images decoded before the
clock starts), the sorting paper's pipeline; per photo N calls from Python (copies
0..N-1, each result kept until the next call, as a loader would) against the same N calls
of the pipeline from C++ (Augmenter.time_without_python: the same work, results made and
freed, no Python). Alternating, best of three.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/augment_overhead.py [N=300] [--glibc-default]
"""
import os
import sys
import time

import cv2

import graspkit

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..')


class AugmentedSamples:  # what a torch.utils.data.Dataset would hold
    def __init__(self, labels, config, keep_freed_memory):
        self.ds = graspkit.read(labels)
        self.images = [cv2.imread(os.path.join(self.ds['root'], s['image_path'])) for s in self.ds['samples']]
        self.augment = graspkit.Augmenter(config, keep_freed_memory=keep_freed_memory)

    def __len__(self):
        return len(self.ds['samples'])

    def item(self, photo, copy):
        sample = self.ds['samples'][photo]
        return self.augment(self.images[photo], sample['objects'], key=sample['image_path'], copy=copy)


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 and sys.argv[1].isdigit() else 300
    glibc = '--glibc-default' in sys.argv
    data = AugmentedSamples(os.path.join(ROOT, 'samples', 'tabletop', 'labelme'),
                            os.path.join(ROOT, 'samples', 'sorting_paper.yaml'), keep_freed_memory=not glibc)
    best_python, best_cpp = float('inf'), float('inf')
    for _ in range(3):
        start = time.perf_counter()
        for photo in range(len(data)):
            for copy in range(n):
                result = data.item(photo, copy)
        best_python = min(best_python, time.perf_counter() - start)
        del result
        cpp = 0.0
        for photo in range(len(data)):
            sample = data.ds['samples'][photo]
            cpp += data.augment.time_without_python(data.images[photo], sample['objects'], sample['image_path'], n)
        best_cpp = min(best_cpp, cpp)
    calls = n * len(data)
    h, w = data.images[0].shape[:2]
    objects = sum(len(s['objects']) for s in data.ds['samples']) / len(data)
    setting = "Augmenter(config, keep_freed_memory=False), glibc's default" if glibc else 'Augmenter(config)'
    print('%s: %d calls on %d x %d photos (%.1f objects each): from Python %.3f ms per call, the pipeline from C++ '
          '%.3f ms; the binding adds %.3f ms = %.1f %% of the augmentation' %
          (setting, calls, w, h, objects, best_python / calls * 1e3, best_cpp / calls * 1e3,
           (best_python - best_cpp) / calls * 1e3, 100 * (best_python - best_cpp) / best_cpp))


if __name__ == '__main__':
    main()
