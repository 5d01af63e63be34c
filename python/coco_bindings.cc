// SPDX-License-Identifier: MIT
// graspkit.COCOeval's engine: the ground truth and the results as COCO JSON text (what
// graspkit.COCO holds, serialised), evaluated by infer/coco_eval.h, the evaluator
// `graspkit eval --metric coco` runs, returning accumulate()'s arrays.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <tbb/global_control.h>

#include "core/report.h"
#include "formats/coco.h"
#include "infer/coco_eval.h"
#include "infer/eval_set.h"
#include "infer/iou_model.h"
#include "python/bindings.h"

namespace graspkit::python {

namespace py = pybind11;

namespace {

template <typename T>
T OrRaise(Result<T> result) {
  if (!result) throw py::value_error(result.error().ToString());
  return *std::move(result);
}

py::array_t<double> Array(const std::vector<double>& values, std::vector<py::ssize_t> shape) {
  py::array_t<double> out(shape);
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

// `first_has_bbox`: whether the results' first entry had a bbox before loadRes filled in
// the others' (pycocotools then takes every result's area from its bbox).
py::dict Evaluate(const std::string& gt_json, const std::string& dt_json, bool first_has_bbox, const std::string& iou_type,
                  const std::vector<std::array<double, 2>>& area_ranges, const std::vector<int>& max_dets, int threads) {
  if (area_ranges.size() != 4 || max_dets.size() != 3)
    throw py::value_error("graspkit.COCOeval evaluates four area ranges and three maxDets (as pycocotools' defaults)");
  infer::IouType type;
  if (iou_type == "bbox") type = infer::IouType::kBbox;
  else if (iou_type == "segm") type = infer::IouType::kSegm;
  else throw py::value_error("iouType '" + iou_type + "': graspkit.COCOeval evaluates 'bbox' and 'segm'");
  infer::CocoParams params;
  for (int a = 0; a < 4; ++a) params.ranges[a] = area_ranges[a];
  for (int m = 0; m < 3; ++m) params.max_dets[m] = max_dets[m];
  params.keep_curves = true;
  infer::CocoEvaluation evaluation;
  std::vector<int> class_ids;
  size_t images = 0;
  {
    py::gil_scoped_release free;
    std::optional<tbb::global_control> limit;
    if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
    Report report;
    const Dataset truth = OrRaise(formats::ParseCoco(gt_json, "cocoGt", formats::ReadOptions{}, report));
    formats::DetectionTable table =
        OrRaise(formats::ParseCocoDetections(dt_json, "cocoDt", truth, formats::ReadOptions{}, report));
    table.first_has_bbox = first_has_bbox;
    infer::EvalSetOptions options;
    options.detections_path = "cocoDt";
    const infer::EvalSet set = OrRaise(infer::BuildEvalSet(truth, table, options, report));
    const std::unique_ptr<infer::IouModel> model = OrRaise(infer::MakeIouModel(set, type));
    evaluation = infer::EvaluateCoco(set, *model, params);
    class_ids = set.class_ids;
    images = set.images.size();
  }
  const py::ssize_t T = infer::kCocoIouThresholds, R = infer::kCocoRecallPoints, K = static_cast<py::ssize_t>(class_ids.size());
  py::dict out;
  out["precision"] = Array(evaluation.precision, {T, R, K, 4, 3});
  out["recall"] = Array(evaluation.recall, {T, K, 4, 3});
  out["scores"] = Array(evaluation.scores, {T, R, K, 4, 3});
  out["cat_ids"] = class_ids;
  out["images"] = images;
  return out;
}

}  // namespace

void BindCoco(py::module_& m) {
  m.def("coco_evaluate", &Evaluate, py::arg("gt_json"), py::arg("dt_json"), py::arg("first_has_bbox"),
        py::arg("iou_type"), py::arg("area_ranges"), py::arg("max_dets"), py::arg("threads") = 0,
        "COCOeval's evaluate and accumulate: precision, recall and scores arrays");
}

}  // namespace graspkit::python
