// SPDX-License-Identifier: MIT
// graspkit.infer: `graspkit infer`'s run of an exported network (infer/run_inference.h)
// over a dataset's images, an image folder or a list, returning the detections as a
// dataset (python/objects.h) and the report (timings, throughput) as `--json` has it.
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "infer/model.h"
#include "infer/run_inference.h"
#include "infer/yolo_decode.h"
#include "python/bindings.h"
#include "python/objects.h"

namespace graspkit::python {

namespace py = pybind11;

namespace {

py::tuple Infer(const std::string& model, const std::string& images, const std::string& head,
                const std::vector<std::string>& classes, std::optional<float> conf, std::optional<float> iou,
                std::optional<int> max_det, bool agnostic, int threads, bool lenient) {
  infer::InferOptions o;
  o.model.model = model;
  Result<infer::Head> parsed = infer::ParseHead(head);
  if (!parsed) Raise(parsed.error());
  o.model.head = *parsed, o.model.class_names = classes;
  o.images = images, o.conf = conf, o.iou = iou, o.max_det = max_det, o.agnostic = agnostic;
  o.threads = threads, o.lenient = lenient;
  if (Status ok = o.Validate(); !ok) Raise(ok.error());
  Report report;
  Result<infer::InferRun> run = Fail("not run");
  {
    py::gil_scoped_release free;
    Result<infer::Model> network = infer::Model::Open(o.model, report);
    if (!network) {
      run = Fail(network.error());
    } else if (Result<Dataset> source = infer::ReadImageSource(o, report); !source) {
      run = Fail(source.error());
    } else {
      run = infer::RunInference(o, *network, *source, report);
      if (run) infer::ReportInferRun(*run, *network, report);
    }
  }
  if (!run) Raise(run.error());
  return py::make_tuple(DatasetToPython(run->detections), ReportToPython(report));
}

}  // namespace

void BindInfer(py::module_& m) {
  m.def("infer", &Infer, py::arg("model"), py::arg("images"), py::arg("head") = "auto",
        py::arg("classes") = std::vector<std::string>{}, py::arg("conf") = py::none(), py::arg("iou") = py::none(),
        py::arg("max_det") = py::none(), py::arg("agnostic") = false, py::arg("threads") = 0, py::arg("lenient") = false);
}

}  // namespace graspkit::python
