// SPDX-License-Identifier: MIT
// graspkit.read / write / detect / convert / evaluate: formats' Read and Write, Convert,
// and infer's Evaluate (every metric preset), the calls the command line makes.
#include <filesystem>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "core/report.h"
#include "formats/convert.h"
#include "formats/format.h"
#include "formats/io.h"
#include "infer/evaluate.h"
#include "python/bindings.h"
#include "python/objects.h"

namespace graspkit::python {

namespace py = pybind11;

namespace {

formats::Format FormatOf(const std::string& name) {
  Result<formats::Format> format = formats::ParseFormat(name);
  if (!format) Raise(format.error());
  return *format;
}

formats::ImageMode ImagesOf(const std::string& name) {
  Result<formats::ImageMode> mode = formats::ParseImageMode(name);
  if (!mode) Raise(mode.error());
  return *mode;
}

py::dict Read(const std::string& path, const std::optional<std::string>& format, bool lenient) {
  formats::ReadOptions options;
  if (format) options.format = FormatOf(*format);
  options.lenient = lenient;
  Result<Dataset> dataset;
  {
    py::gil_scoped_release free;
    Report report;
    dataset = formats::Read(path, options, report);
  }
  if (!dataset) Raise(dataset.error());
  return DatasetToPython(*dataset);
}

void Write(const py::handle& dataset, const std::string& path, const std::string& format, bool overwrite,
           const std::string& images) {
  const Dataset d = DatasetFromPython(dataset);
  formats::WriteOptions options;
  options.format = FormatOf(format);
  options.images = ImagesOf(images);
  options.overwrite = overwrite ? Overwrite::kYes : Overwrite::kNo;
  Status status;
  {
    py::gil_scoped_release free;
    Report report;
    status = formats::Write(d, path, options, report);
  }
  if (!status) Raise(status.error());
}

std::string Detect(const std::string& path) {
  Result<formats::Format> format = formats::Detect(path);
  if (!format) Raise(format.error());
  return formats::FormatName(*format);
}

py::object Convert(const std::string& source, const std::string& destination, const std::string& to, bool overwrite,
                   const std::string& images, bool lenient) {
  formats::ConvertOptions options;
  options.write.format = FormatOf(to);
  options.write.images = ImagesOf(images);
  options.write.overwrite = overwrite ? Overwrite::kYes : Overwrite::kNo;
  options.read.lenient = lenient;
  if (Status ok = options.Validate(); !ok) Raise(ok.error());
  Report report;
  Status status;
  {
    py::gil_scoped_release free;
    status = formats::Convert(source, destination, options, report);
  }
  if (!status) Raise(status.error());
  return JsonToPython(report.ToJson());
}

py::object Evaluate(const std::string& metric, const std::string& gt, const std::string& det, const std::string& iou_type,
                    std::optional<double> iou, double confidence, double beta, double max_angle_deg, double cm_per_px,
                    bool lenient, int threads) {
  infer::EvalOptions options;
  Result<infer::Metric> m = infer::ParseMetric(metric);
  if (!m) Raise(m.error());
  options.metric = *m;
  Result<infer::IouType> type = infer::ParseIouType(iou_type);
  if (!type) Raise(type.error());
  options.iou_type = *type;
  options.truth = gt, options.detections = det, options.iou = iou;
  options.confidence = confidence, options.beta = beta, options.max_angle_deg = max_angle_deg;
  options.cm_per_px = cm_per_px, options.lenient = lenient, options.threads = threads;
  Report report;
  Status status;
  {
    py::gil_scoped_release free;
    status = infer::Evaluate(options, report);
  }
  if (!status) Raise(status.error());
  return ReportToPython(report);
}

}  // namespace

void BindDatasets(py::module_& m) {
  m.def("read", &Read, py::arg("path"), py::arg("format") = py::none(), py::arg("lenient") = false);
  m.def("write", &Write, py::arg("dataset"), py::arg("path"), py::arg("format"), py::arg("overwrite") = false,
        py::arg("images") = "copy");
  m.def("detect", &Detect, py::arg("path"));
  m.def("convert", &Convert, py::arg("source"), py::arg("destination"), py::arg("to"), py::arg("overwrite") = false,
        py::arg("images") = "copy", py::arg("lenient") = false);
  m.def("evaluate", &Evaluate, py::arg("metric"), py::arg("gt"), py::arg("det"), py::arg("iou_type") = "bbox",
        py::arg("iou") = py::none(), py::arg("confidence") = 0.5, py::arg("beta") = 1.0, py::arg("max_angle_deg") = 30.0,
        py::arg("cm_per_px") = 0.0, py::arg("lenient") = false, py::arg("threads") = 0);
}

}  // namespace graspkit::python
