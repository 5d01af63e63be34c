// SPDX-License-Identifier: MIT
// numpy's default argsort (kind="quicksort": an introsort) as numpy 1.24 computes it for
// float64, reproduced so that graspkit can take tied scores in the order py-faster-rcnn's
// voc_eval and DOTA_devkit get from `np.argsort(-confidence)`. The order among equal
// values is the algorithm's, not the input's; numpy 1.25 and later dispatch to SIMD sorts
// on some processors, whose tie order differs again.
#pragma once

#include <vector>

namespace graspkit::infer {

// The indices that sort `values` ascending, as numpy.argsort(values) gives them (NaN last).
std::vector<int> NumpyArgsort(const std::vector<double>& values);

}  // namespace graspkit::infer
