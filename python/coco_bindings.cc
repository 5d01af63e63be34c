// SPDX-License-Identifier: MIT
// graspkit.COCOeval's engine: the ground truth and the results as COCO JSON text (what
// graspkit.COCO holds, serialised), evaluated by infer/coco_eval.h, the evaluator
// `graspkit eval --metric coco` runs, returning accumulate()'s arrays.
#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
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

struct Settings {
  infer::IouType type = infer::IouType::kBbox;
  std::vector<double> sigmas;  // keypoints
  infer::CocoParams params;
  size_t areas = 4, limits = 3;  // the caller's area ranges and maxDets, of the evaluator's four and three
  size_t thresholds = 10, recall_points = 101;  // the caller's, of the evaluator's ten and 101
  int threads = 0;
  bool matches = false;  // also evaluateImg's records (COCOeval.evalImgs)
};

// Up to four area ranges (the evaluator's slots beyond them hold an empty range, which no
// object is in) and up to three ascending maxDets (the first repeated in front: a limit
// twice gives the same curves twice); up to ten IoU thresholds and 101 ascending recall
// points (empty: COCO's; the last repeated in the slots beyond them).
Settings SettingsOf(const std::string& iou_type, const std::vector<std::array<double, 2>>& area_ranges,
                    const std::vector<int>& max_dets, const std::vector<double>& sigmas, int threads,
                    const std::vector<double>& iou_thresholds, const std::vector<double>& recall_points) {
  if (area_ranges.empty() || area_ranges.size() > 4 || max_dets.empty() || max_dets.size() > 3)
    throw py::value_error("graspkit.COCOeval evaluates one to four areaRng and one to three maxDets");
  if (!std::is_sorted(max_dets.begin(), max_dets.end())) throw py::value_error("maxDets must be ascending");
  if (iou_thresholds.size() > infer::kCocoIouThresholds || recall_points.size() > infer::kCocoRecallPoints)
    throw py::value_error("the engine takes up to 10 iouThrs and 101 recThrs at a time");
  if (!std::is_sorted(recall_points.begin(), recall_points.end())) throw py::value_error("recThrs must be ascending");
  Settings s;
  if (iou_type == "bbox") s.type = infer::IouType::kBbox;
  else if (iou_type == "segm") s.type = infer::IouType::kSegm;
  else if (iou_type == "keypoints") s.type = infer::IouType::kKeypoints;
  else throw py::value_error("iouType '" + iou_type + "': graspkit.COCOeval evaluates 'bbox', 'segm' and 'keypoints'");
  s.sigmas = sigmas;
  s.areas = area_ranges.size(), s.limits = max_dets.size();
  for (size_t a = 0; a < 4; ++a) s.params.ranges[a] = a < s.areas ? area_ranges[a] : std::array<double, 2>{1, 0};
  for (size_t m = 0; m < 3; ++m) s.params.max_dets[m] = max_dets[m + s.limits < 3 ? 0 : m + s.limits - 3];
  if (!iou_thresholds.empty()) {
    s.thresholds = iou_thresholds.size();
    for (size_t t = 0; t < infer::kCocoIouThresholds; ++t)
      s.params.iou_thresholds[t] = iou_thresholds[std::min(t, s.thresholds - 1)];
  }
  if (!recall_points.empty()) {
    s.recall_points = recall_points.size();
    for (size_t r = 0; r < infer::kCocoRecallPoints; ++r)
      s.params.recall_points[r] = recall_points[std::min(r, s.recall_points - 1)];
  }
  s.params.keep_curves = true;
  s.threads = threads;
  return s;
}

// What COCOeval.evalImgs is rebuilt from in Python: per detection its image, class and
// place in the input; per truth its image, class and, per area range, whether evaluateImg
// ignores it (crowd, outside the range, no labelled keypoints).
struct MatchRecords {
  std::vector<int> det_image, det_category, det_input, gt_image, gt_category, gt_ignore;
  std::vector<double> det_score;
  std::vector<int64_t> image_ids;
};

MatchRecords Records(const infer::EvalSet& set, const infer::IouModel& model, const infer::CocoParams& params) {
  MatchRecords r;
  for (const infer::EvalObject& d : set.detections)
    r.det_image.push_back(d.image), r.det_category.push_back(d.category), r.det_input.push_back(d.input),
        r.det_score.push_back(d.score);
  for (size_t g = 0; g < set.truths.size(); ++g) {
    const infer::EvalObject& t = set.truths[g];
    r.gt_image.push_back(t.image), r.gt_category.push_back(t.category);
    const double area = model.TruthArea(static_cast<int>(g));
    for (const auto& range : params.ranges)
      r.gt_ignore.push_back(t.object->iscrowd || model.TruthIgnored(static_cast<int>(g)) || area < range[0] ||
                            area > range[1]);
  }
  for (const Sample* sample : set.images) r.image_ids.push_back(sample->source_id.value_or(-1));
  return r;
}

// The evaluation of `table` (read against `truth`), with the interpreter released by the
// caller; accumulate()'s arrays as numpy. A table of plain boxes is freed once the set holds
// them (nothing points into it), so that the two never peak together.
py::dict Run(const Dataset& truth, formats::DetectionTable table, const Settings& s) {
  infer::CocoEvaluation evaluation;
  std::vector<int> class_ids;
  MatchRecords records;
  {
    py::gil_scoped_release free;
    std::optional<tbb::global_control> limit;
    if (s.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(s.threads));
    Report report;
    infer::EvalSetOptions options;
    options.detections_path = "cocoDt";
    options.any_finite_score = true;  // pycocotools only sorts scores (logits, > 1, < 0 are fine)
    const infer::EvalSet set = OrRaise(infer::BuildEvalSet(truth, table, options, report));
    if (table.shape.empty()) table = formats::DetectionTable{};
    const std::unique_ptr<infer::IouModel> model = OrRaise(infer::MakeIouModel(set, s.type, s.sigmas));
    infer::CocoParams params = s.params;
    params.keep_matches = s.matches;
    evaluation = infer::EvaluateCoco(set, *model, params);
    class_ids = set.class_ids;
    if (s.matches) records = Records(set, *model, params);
  }
  // The caller's cells of the evaluator's [10, 101, K, 4, 3]: the first thresholds, recall
  // points and areas, the last limits.
  constexpr py::ssize_t kR = infer::kCocoRecallPoints;
  const py::ssize_t T = static_cast<py::ssize_t>(s.thresholds), R = static_cast<py::ssize_t>(s.recall_points);
  const py::ssize_t K = static_cast<py::ssize_t>(class_ids.size());
  const py::ssize_t A = static_cast<py::ssize_t>(s.areas), M = static_cast<py::ssize_t>(s.limits);
  auto cut = [&](const std::vector<double>& full, bool per_recall_point) {
    const py::ssize_t rows = per_recall_point ? R : 1, full_rows = per_recall_point ? kR : 1;
    py::array_t<double> out(per_recall_point ? std::vector<py::ssize_t>{T, R, K, A, M} : std::vector<py::ssize_t>{T, K, A, M});
    double* o = out.mutable_data();
    for (py::ssize_t t = 0; t < T; ++t)
      for (py::ssize_t r = 0; r < rows; ++r)
        for (py::ssize_t k = 0; k < K; ++k)
          for (py::ssize_t a = 0; a < A; ++a)
            for (py::ssize_t m = 0; m < M; ++m) *o++ = full[(((t * full_rows + r) * K + k) * 4 + a) * 3 + (3 - M) + m];
    return out;
  };
  py::dict out;
  out["precision"] = cut(evaluation.precision, true);
  out["recall"] = cut(evaluation.recall, false);
  out["scores"] = cut(evaluation.scores, true);
  out["cat_ids"] = class_ids;
  if (s.matches) {
    auto ints = [](const std::vector<int>& v, std::vector<py::ssize_t> shape) {
      py::array_t<int64_t> a(shape);
      std::copy(v.begin(), v.end(), a.mutable_data());
      return a;
    };
    const py::ssize_t N = static_cast<py::ssize_t>(records.det_image.size());
    const py::ssize_t G = static_cast<py::ssize_t>(records.gt_image.size());
    out["det_image"] = ints(records.det_image, {N});
    out["det_category"] = ints(records.det_category, {N});
    out["det_input"] = ints(records.det_input, {N});
    out["det_rank"] = ints(evaluation.ranks, {N});
    out["det_score"] = py::array_t<double>(N, records.det_score.data());
    std::vector<int> flags(evaluation.flags.begin(), evaluation.flags.end());
    out["det_flags"] = ints(flags, {N, 4});
    out["det_match"] = ints(evaluation.matches, {N, 4, static_cast<py::ssize_t>(infer::kCocoIouThresholds)});
    out["gt_image"] = ints(records.gt_image, {G});
    out["gt_category"] = ints(records.gt_category, {G});
    out["gt_ignore"] = ints(records.gt_ignore, {G, 4});
    out["image_ids"] = records.image_ids;
  }
  return out;
}

Dataset ParseTruth(const std::string& gt_json) {
  py::gil_scoped_release free;
  Report report;
  return OrRaise(formats::ParseCoco(gt_json, "cocoGt", formats::ReadOptions{}, report));
}

// `first_has_bbox`: whether the results' first entry had a bbox before loadRes filled in
// the others' (pycocotools then takes every result's area from its bbox).
py::dict Evaluate(const std::string& gt_json, const std::string& dt_json, bool first_has_bbox, const std::string& iou_type,
                  const std::vector<std::array<double, 2>>& area_ranges, const std::vector<int>& max_dets,
                  const std::vector<double>& sigmas, int threads, bool matches,
                  const std::vector<double>& iou_thresholds, const std::vector<double>& recall_points) {
  Settings settings = SettingsOf(iou_type, area_ranges, max_dets, sigmas, threads, iou_thresholds, recall_points);
  settings.matches = matches;
  const Dataset truth = ParseTruth(gt_json);
  formats::DetectionTable table;
  {
    py::gil_scoped_release free;
    Report report;
    table = OrRaise(formats::ParseCocoDetections(dt_json, "cocoDt", truth, formats::ReadOptions{}, report));
  }
  table.first_has_bbox = first_has_bbox;
  return Run(truth, std::move(table), settings);
}

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ints = py::array_t<int64_t, py::array::c_style | py::array::forcecast>;

// Box results held as columns (COCO.loadRes' fast path): image ids, category ids, scores
// and n x 4 boxes; every result's area its box's.
py::dict EvaluateBoxes(const std::string& gt_json, const Ints& image_ids, const Ints& category_ids, const Doubles& scores,
                       const Doubles& boxes, const std::string& iou_type, const std::vector<std::array<double, 2>>& area_ranges,
                       const std::vector<int>& max_dets, int threads, bool matches,
                       const std::vector<double>& iou_thresholds, const std::vector<double>& recall_points) {
  Settings settings = SettingsOf(iou_type, area_ranges, max_dets, {}, threads, iou_thresholds, recall_points);
  settings.matches = matches;
  const size_t n = static_cast<size_t>(image_ids.size());
  if (static_cast<size_t>(category_ids.size()) != n || static_cast<size_t>(scores.size()) != n ||
      boxes.ndim() != 2 || static_cast<size_t>(boxes.shape(0)) != n || boxes.shape(1) != 4)
    throw py::value_error("results: image ids, category ids, scores and n x 4 boxes of one length");
  const Dataset truth = ParseTruth(gt_json);
  formats::DetectionTable table;
  {
    py::gil_scoped_release free;
    std::unordered_map<int64_t, uint32_t> sample_of;
    const std::vector<int64_t> ids = formats::CocoImageIds(truth);
    for (size_t i = 0; i < ids.size(); ++i) sample_of.emplace(ids[i], static_cast<uint32_t>(i));
    table.Reserve(n);
    const int64_t* image = image_ids.data();
    const int64_t* category = category_ids.data();
    const double* score = scores.data();
    const double* box = boxes.data();
    for (size_t d = 0; d < n; ++d) {
      const auto sample = sample_of.find(image[d]);
      if (sample == sample_of.end())
        throw std::invalid_argument("result " + std::to_string(d + 1) + ": image_id " + std::to_string(image[d]) +
                                    " is not in the ground truth");
      const double* b = box + 4 * d;
      table.Add(sample->second, static_cast<int>(category[d]), score[d], Box{b[0], b[1], b[0] + b[2], b[1] + b[3]});
    }
    table.first_has_bbox = true;
  }
  return Run(truth, std::move(table), settings);
}

// loadRes' pass over box results, in place as pycocotools makes it (area w * h, id 1..n,
// iscrowd 0, the box's outline as segmentation when there is none), returning the columns
// EvaluateBoxes takes. Fails on a result without image_id, category_id, score or a
// 4-number bbox (naming it).
py::tuple PrepareBoxResults(const py::list& results) {
  // The CPython API directly: this runs once per result (500,000 at val2017 scale), and
  // pybind11's wrappers cost several times the work itself.
  const size_t n = results.size();
  Ints image_ids(static_cast<py::ssize_t>(n)), category_ids(static_cast<py::ssize_t>(n));
  Doubles scores(static_cast<py::ssize_t>(n)), boxes({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  int64_t* image = image_ids.mutable_data();
  int64_t* category = category_ids.mutable_data();
  double* score = scores.mutable_data();
  double* box = boxes.mutable_data();
  const py::str k_image("image_id"), k_category("category_id"), k_score("score"), k_bbox("bbox"), k_area("area"),
      k_id("id"), k_iscrowd("iscrowd"), k_segmentation("segmentation");
  const py::int_ zero(0);
  // Two new lists per result would run the cyclic collector over the whole heap again and
  // again (most of the time, measured); nothing made here can form a cycle.
  struct CollectorPaused {
    int was_enabled = PyGC_Disable();
    ~CollectorPaused() {
      if (was_enabled) PyGC_Enable();
    }
  } paused;
  auto fail = [](size_t d, const std::string& what) {
    PyErr_Clear();
    throw py::value_error("result " + std::to_string(d + 1) + ": " + what);
  };
  auto number = [&](PyObject* value, size_t d, const char* name) {
    const double v = value ? PyFloat_AsDouble(value) : -1.0;
    if (!value || (v == -1.0 && PyErr_Occurred())) fail(d, std::string("no number ") + name);
    return v;
  };
  for (size_t d = 0; d < n; ++d) {
    PyObject* ann = PyList_GET_ITEM(results.ptr(), static_cast<py::ssize_t>(d));
    if (!PyDict_Check(ann)) fail(d, "not a dict");
    PyObject* id = PyDict_GetItem(ann, k_image.ptr());
    PyObject* cat = PyDict_GetItem(ann, k_category.ptr());
    if (!id || !cat) fail(d, "no image_id or category_id");
    image[d] = PyLong_AsLongLong(id);
    category[d] = PyLong_AsLongLong(cat);
    if (PyErr_Occurred()) fail(d, "image_id and category_id must be integers");
    score[d] = number(PyDict_GetItem(ann, k_score.ptr()), d, "score");
    PyObject* bb = PyDict_GetItem(ann, k_bbox.ptr());
    // Any sequence (a list from JSON, a tuple, an array); a list is used as it is.
    py::object items = bb ? py::reinterpret_steal<py::object>(PySequence_Fast(bb, "bbox")) : py::object();
    if (!items || PySequence_Fast_GET_SIZE(items.ptr()) != 4) fail(d, "bbox is not [x, y, w, h]");
    PyObject* const* v = PySequence_Fast_ITEMS(items.ptr());
    double* b = box + 4 * d;
    for (int j = 0; j < 4; ++j) b[j] = number(v[j], d, "in bbox");
    // As loadRes computes them, with Python's arithmetic on the bbox's own numbers (so an
    // integer box keeps an integer area), x1 and y1 being the bbox's objects themselves.
    py::object x2 = py::reinterpret_steal<py::object>(PyNumber_Add(v[0], v[2]));
    py::object y2 = py::reinterpret_steal<py::object>(PyNumber_Add(v[1], v[3]));
    py::object area = py::reinterpret_steal<py::object>(PyNumber_Multiply(v[2], v[3]));
    if (!x2 || !y2 || !area) fail(d, "bbox is not numbers");
    if (!PyDict_Contains(ann, k_segmentation.ptr())) {
      PyObject* const ring_values[8] = {v[0], v[1], v[0], y2.ptr(), x2.ptr(), y2.ptr(), x2.ptr(), v[1]};
      PyObject* ring = PyList_New(8);
      for (int j = 0; j < 8; ++j) {
        Py_INCREF(ring_values[j]);
        PyList_SET_ITEM(ring, j, ring_values[j]);
      }
      PyObject* segmentation = PyList_New(1);
      PyList_SET_ITEM(segmentation, 0, ring);
      PyDict_SetItem(ann, k_segmentation.ptr(), segmentation);
      Py_DECREF(segmentation);
    }
    PyObject* number_id = PyLong_FromSize_t(d + 1);
    PyDict_SetItem(ann, k_area.ptr(), area.ptr());
    PyDict_SetItem(ann, k_id.ptr(), number_id);
    PyDict_SetItem(ann, k_iscrowd.ptr(), zero.ptr());
    Py_DECREF(number_id);
  }
  return py::make_tuple(image_ids, category_ids, scores, boxes);
}

// COCO.createIndex over `annotations`: anns[id] = ann, imgToAnns[image_id] += [ann],
// catToImgs[category_id] += [image_id] (when `by_category`), into the dicts given (a
// defaultdict's entries are made here as plain lists, as its factory would).
void IndexAnnotations(const py::list& annotations, const py::dict& anns, const py::dict& img_to_anns,
                      const py::dict& cat_to_imgs, bool by_category) {
  const py::str k_id("id"), k_image("image_id"), k_category("category_id");
  auto append = [](PyObject* dict, PyObject* key, PyObject* value) {
    PyObject* list = PyDict_GetItem(dict, key);
    if (!list) {
      py::object made = py::reinterpret_steal<py::object>(PyList_New(0));
      PyDict_SetItem(dict, key, made.ptr());
      list = made.ptr();
    }
    PyList_Append(list, value);
  };
  const size_t n = annotations.size();
  for (size_t i = 0; i < n; ++i) {
    PyObject* ann = PyList_GET_ITEM(annotations.ptr(), static_cast<py::ssize_t>(i));
    if (!PyDict_Check(ann)) throw py::type_error("annotation " + std::to_string(i + 1) + " is not a dict");
    PyObject* id = PyDict_GetItem(ann, k_id.ptr());
    PyObject* image = PyDict_GetItem(ann, k_image.ptr());
    if (!id || !image) throw py::key_error(!id ? "id" : "image_id");
    append(img_to_anns.ptr(), image, ann);
    PyDict_SetItem(anns.ptr(), id, ann);
  }
  for (size_t i = 0; i < n && by_category; ++i) {
    PyObject* ann = PyList_GET_ITEM(annotations.ptr(), static_cast<py::ssize_t>(i));
    PyObject* category = PyDict_GetItem(ann, k_category.ptr());
    if (!category) throw py::key_error("category_id");
    append(cat_to_imgs.ptr(), category, PyDict_GetItem(ann, k_image.ptr()));
  }
}

}  // namespace

void BindCoco(py::module_& m) {
  m.def("coco_evaluate", &Evaluate, py::arg("gt_json"), py::arg("dt_json"), py::arg("first_has_bbox"),
        py::arg("iou_type"), py::arg("area_ranges"), py::arg("max_dets"), py::arg("sigmas") = std::vector<double>{},
        py::arg("threads") = 0, py::arg("matches") = false, py::arg("iou_thresholds") = std::vector<double>{},
        py::arg("recall_points") = std::vector<double>{},
        "COCOeval's evaluate and accumulate: precision, recall and scores arrays (and, with matches, the records "
        "evalImgs is rebuilt from)");
  m.def("coco_evaluate_boxes", &EvaluateBoxes, py::arg("gt_json"), py::arg("image_ids"), py::arg("category_ids"),
        py::arg("scores"), py::arg("boxes"), py::arg("iou_type"), py::arg("area_ranges"), py::arg("max_dets"),
        py::arg("threads") = 0, py::arg("matches") = false, py::arg("iou_thresholds") = std::vector<double>{},
        py::arg("recall_points") = std::vector<double>{}, "coco_evaluate for box results held as columns");
  m.def("coco_prepare_box_results", &PrepareBoxResults, py::arg("results"),
        "loadRes' pass over box results (in place), returning their columns");
  m.def("coco_index_annotations", &IndexAnnotations, py::arg("annotations"), py::arg("anns"), py::arg("img_to_anns"),
        py::arg("cat_to_imgs"), py::arg("by_category"), "createIndex's pass over the annotations");
}

}  // namespace graspkit::python
