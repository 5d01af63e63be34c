# SPDX-License-Identifier: MIT
"""For the record in bench/infer: PyTorch's and OpenCV DNN's CPU forward pass of the
bundled network, 2 threads, median of 50 after 5 warm-up passes.

    /usr/bin/python3 bench/infer/torch_forward.py samples/models/tabletop-yolov8.pt CUT.onnx
"""
import os
import statistics
import sys
import time

import cv2
import torch

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../tools/models"))
import train_detector as td  # noqa: E402


def median_ms(fn, runs=50, warmup=5):
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t) * 1000)
    return statistics.median(times)


def main(weights, cut):
    torch.set_num_threads(2)
    cv2.setNumThreads(2)
    net = td.make_net()
    net.load_state_dict(torch.load(weights))
    net.eval()
    net.model[22].mode = "raw"  # the same tensors the cut graph ends with
    x = torch.rand(1, 3, *td.IMGSZ)
    with torch.no_grad():
        torch_ms = median_ms(lambda: net(x))
    cv_net = cv2.dnn.readNetFromONNX(cut)
    names = cv_net.getUnconnectedOutLayersNames()
    blob = x.numpy()

    def cv_forward():
        cv_net.setInput(blob)
        cv_net.forward(names)

    cv_ms = median_ms(cv_forward)
    print(f"forward at {td.IMGSZ[1]}x{td.IMGSZ[0]}, 2 threads, median of 50: PyTorch {torch_ms:.2f} ms, "
          f"OpenCV DNN {cv_ms:.2f} ms")


if __name__ == "__main__":
    main(*sys.argv[1:3])
