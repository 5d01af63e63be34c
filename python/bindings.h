// SPDX-License-Identifier: MIT
// The parts of the _graspkit extension module, each binding one area of the libraries.
#pragma once

#include <pybind11/pybind11.h>

namespace graspkit::python {

void BindMask(pybind11::module_& m);  // mask_bindings.cc: graspkit.mask's kernels
void BindCoco(pybind11::module_& m);  // coco_bindings.cc: graspkit.COCOeval's engine
void BindDatasets(pybind11::module_& m);  // dataset_bindings.cc: read, write, convert, evaluate
void BindAugment(pybind11::module_& m);   // augment_bindings.cc: Augmenter
void BindCalib(pybind11::module_& m);     // calib_bindings.cc: the calibration runs
void BindInfer(pybind11::module_& m);     // infer_bindings.cc: a network over images

}  // namespace graspkit::python
