# SPDX-License-Identifier: MIT
"""Writes tests/infer/numpy_argsort.json: numpy's own argsort of arrays full of ties (the
reference NumpyArgsort must reproduce). Run with Debian's numpy (1.24):

    /usr/bin/python3 tests/infer/numpy_argsort_fixture.py tests/infer/numpy_argsort.json
"""
import json
import sys

import numpy as np

rng = np.random.default_rng(3)
cases = []
for n in (1, 2, 5, 16, 17, 40, 100, 333, 1000, 5000):
    for decimals in (1, 2, 3):
        values = -np.round(rng.random(n), decimals)  # voc_eval sorts -confidence
        cases.append({"values": values.tolist(), "order": np.argsort(values).tolist()})
values = -np.full(300, 0.5)  # every value tied
cases.append({"values": values.tolist(), "order": np.argsort(values).tolist()})
with open(sys.argv[1], "w") as f:
    json.dump({"numpy": np.__version__, "cases": cases}, f)
