// SPDX-License-Identifier: MIT
// graspkit.Augmenter: an augment pipeline (the YAML `graspkit augment --config` reads)
// applied to one image and its objects in memory, for a training loop's __getitem__.
#include <chrono>
#include <cstring>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "augment/config.h"
#include "augment/pipeline.h"
#include "core/memory.h"
#include "core/random.h"
#include "core/report.h"
#include "python/bindings.h"
#include "python/objects.h"

namespace graspkit::python {

namespace py = pybind11;

namespace {

class Augmenter {
 public:
  // `config`: a YAML file's path, or YAML text (what has a newline or a colon).
  // `keep_freed_memory`: the allocator setting of `graspkit augment` (core/memory.h), on
  // by default because a loader holds each result while the next is made, and glibc then
  // maps and faults in every image-sized buffer afresh (half again the augmentation's
  // time, bench/python/RESULTS.md).
  Augmenter(const std::string& config, bool keep_freed_memory) {
    if (keep_freed_memory) KeepFreedMemory();
    const bool text = config.find('\n') != std::string::npos || config.find(':') != std::string::npos;
    Result<augment::PipelineConfig> parsed = text ? augment::ParseConfig(config, "(config)") : augment::ReadConfig(config);
    if (!parsed) Raise(parsed.error());
    Result<augment::Pipeline> pipeline = augment::Pipeline::Create(*std::move(parsed));
    if (!pipeline) Raise(pipeline.error());
    pipeline_.emplace_back(*std::move(pipeline));
  }

  // The image (h x w or h x w x c uint8, not changed) and its objects, augmented with the
  // stream of (seed, key, copy): `key` the image's path in its dataset gives the same draw
  // as `graspkit augment`. Returns (image, objects, applied steps).
  py::tuple Call(const py::array_t<uint8_t, py::array::c_style | py::array::forcecast>& image, const py::list& objects,
                 const std::string& key, int copy) const {
    if (image.ndim() != 2 && image.ndim() != 3) throw py::value_error("image must be h x w or h x w x c uint8");
    const int h = static_cast<int>(image.shape(0)), w = static_cast<int>(image.shape(1));
    const int c = image.ndim() == 3 ? static_cast<int>(image.shape(2)) : 1;
    if (c < 1 || c > 4) throw py::value_error("image must have 1 to 4 channels");
    const cv::Mat in(h, w, CV_8UC(c), const_cast<uint8_t*>(image.data()));
    std::vector<Object> input;
    size_t k = 0;
    for (const py::handle& o : objects) input.push_back(ObjectFromPython(o, "objects[" + std::to_string(k++) + "]"));
    augment::Augmented out;
    {
      py::gil_scoped_release free;
      const augment::Pipeline& pipeline = pipeline_.front();
      RandomStream rng(pipeline.config().seed, key, static_cast<uint64_t>(copy));
      Report report;
      const auto start = std::chrono::steady_clock::now();
      out = pipeline.Apply(in, input, rng, report);
      apply_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    // The pipeline's own image, handed to numpy without a copy (a fresh array per call
    // would be written page by page into newly mapped memory).
    auto* owned = new cv::Mat(out.image.isContinuous() ? out.image : out.image.clone());
    py::capsule owner(owned, [](void* m) { delete static_cast<cv::Mat*>(m); });
    std::vector<py::ssize_t> shape{owned->rows, owned->cols};
    std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(owned->step[0]), static_cast<py::ssize_t>(owned->elemSize())};
    if (image.ndim() == 3) shape.push_back(owned->channels()), strides.push_back(1);
    py::array_t<uint8_t> result(shape, strides, owned->data, owner);
    py::list result_objects;
    for (const Object& o : out.objects) result_objects.append(ObjectToPython(o));
    return py::make_tuple(result, result_objects, out.applied);
  }

  // Seconds spent inside the pipeline over every call.
  double apply_seconds() const { return apply_seconds_; }

  // The augmentation alone, for measuring what the binding adds (bench/python): `n` calls
  // of the pipeline from C++ on this image and these objects with copies 0..n-1 (each
  // result made and freed, as a caller's would be); seconds for all.
  double TimeWithoutPython(const py::array_t<uint8_t, py::array::c_style | py::array::forcecast>& image,
                           const py::list& objects, const std::string& key, int n) const {
    if (image.ndim() != 3) throw py::value_error("image must be h x w x c uint8");
    const cv::Mat in(static_cast<int>(image.shape(0)), static_cast<int>(image.shape(1)),
                     CV_8UC(static_cast<int>(image.shape(2))), const_cast<uint8_t*>(image.data()));
    std::vector<Object> input;
    for (const py::handle& o : objects) input.push_back(ObjectFromPython(o, "objects"));
    py::gil_scoped_release free;
    const augment::Pipeline& pipeline = pipeline_.front();
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      RandomStream rng(pipeline.config().seed, key, static_cast<uint64_t>(i));
      Report report;
      const augment::Augmented out = pipeline.Apply(in, input, rng, report);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

 private:
  std::vector<augment::Pipeline> pipeline_;  // one; a vector because Pipeline has no default constructor
  mutable double apply_seconds_ = 0;
};

}  // namespace

void BindAugment(py::module_& m) {
  m.def("keep_freed_memory", &KeepFreedMemory,
        "What graspkit's image commands do: freed buffers are kept for the next image instead of returned to the "
        "kernel and faulted in again (glibc malloc, process-wide). Augmenter sets it unless made with "
        "keep_freed_memory=False: calls from a loader ran 1.5x faster with it (bench/python/RESULTS.md).");
  py::class_<Augmenter>(m, "Augmenter")
      .def(py::init<const std::string&, bool>(), py::arg("config"), py::arg("keep_freed_memory") = true)
      .def("__call__", &Augmenter::Call, py::arg("image"), py::arg("objects"), py::arg("key") = "", py::arg("copy") = 0)
      .def_property_readonly("apply_seconds", &Augmenter::apply_seconds)
      .def("time_without_python", &Augmenter::TimeWithoutPython, py::arg("image"), py::arg("objects"), py::arg("key"),
           py::arg("n"));
}

}  // namespace graspkit::python
