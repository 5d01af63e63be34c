#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# The binary seeds of the fuzz targets onnx_model and array_files (fuzz/), committed under
# tests/fuzz/: the test models with their weights dropped (the graph's structure is what
# graspkit reads; 700 KB of weights would only slow the fuzzer), small depth images as
# RealSense writes them and a mask-shard .npy as numpy.save writes it. Each file is a
# choice byte (fuzz/fuzz_input.h) and the bytes. Run once from the project root:
#   /usr/bin/python3 tests/fuzz/make_binary_seeds.py
import io

import cv2
import numpy as np
import onnx


def write(target, name, choice, data):
    with open(f"tests/fuzz/{target}/seed-{name}", "wb") as f:
        f.write(bytes([choice]) + data)


for model, choice in [("yolov8-detect", 0), ("yolov8-seg", 1), ("yolov8-obb", 0), ("yolov5-detect", 0),
                      ("odd-outputs", 0), ("detection-output", 0)]:
    graph = onnx.load(f"tests/infer/models/{model}.onnx")
    for tensor in graph.graph.initializer:
        if tensor.raw_data and len(tensor.raw_data) > 64:
            tensor.raw_data = tensor.raw_data[:64]
    write("onnx_model", model, choice, graph.SerializeToString())
net = onnx.load("samples/models/predict-net2.onnx")
for tensor in net.graph.initializer:
    if tensor.raw_data and len(tensor.raw_data) > 64:
        tensor.raw_data = tensor.raw_data[:64]
write("onnx_model", "predict-net2", 1, net.SerializeToString())

rows, cols = np.mgrid[0:12, 0:16]
millimetres = (600 + 10 * rows + cols).astype(np.uint16)
millimetres[3, 4] = 0  # no reading
write("array_files", "depth-png16", 0, cv2.imencode(".png", millimetres)[1].tobytes())
metres = millimetres.astype(np.float32) / 1000
metres[5, 5] = np.nan
write("array_files", "depth-tiff32", 1, cv2.imencode(".tiff", metres)[1].tobytes())
buffer = io.BytesIO()
np.save(buffer, (rows % 3 == 0).astype(np.uint8).reshape(1, 2, 12, 8))
write("array_files", "masks-npy", 2, buffer.getvalue())
