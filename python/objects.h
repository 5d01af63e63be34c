// SPDX-License-Identifier: MIT
// graspkit's annotation model as Python data (docs/python.md "Datasets"): a dataset is a
// dict {'root', 'categories', 'samples'}, a sample a dict {'image_path', 'width', 'height',
// 'split', 'source_id', 'objects'}, an object a dict holding its category_id, one geometry
// key ('box' [x0, y0, x1, y1], 'rbox' [cx, cy, w, h, angle_rad], 'polygon' [n x 2 arrays],
// 'mask' an RLE dict, 'points' n x 2 (+ 'visibility'), 'polyline' n x 2, 'circle'
// [cx, cy, r], 'grasp' [cx, cy, opening, jaw, angle_rad]) and what else it carries.
#pragma once

#include <pybind11/pybind11.h>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::python {

// A pycocotools RLE dict ({'size': [h, w], 'counts': bytes or str, or a list of run
// lengths}) and back (compressed counts as bytes). Raises ValueError / TypeError.
Mask MaskFromPython(const pybind11::handle& rle);
pybind11::dict MaskToPython(const Mask& mask);

pybind11::dict ObjectToPython(const Object& object);
Object ObjectFromPython(const pybind11::handle& object, const std::string& where);
pybind11::dict DatasetToPython(const Dataset& dataset);
Dataset DatasetFromPython(const pybind11::handle& dataset);

// A command's report as its --json has it (a dict, through Python's json), and with
// ReportToPython also its text under "text".
pybind11::object JsonToPython(const nlohmann::ordered_json& json);
pybind11::object ReportToPython(const Report& report);

// A failed Result as a Python ValueError carrying the file and place ("path:where: message").
[[noreturn]] void Raise(const Error& error);

}  // namespace graspkit::python
