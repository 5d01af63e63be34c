// SPDX-License-Identifier: MIT
// _graspkit: the compiled half of `import graspkit` (python/graspkit/ is the other half,
// which gives these functions pycocotools' calling conventions; docs/python.md).
#include "python/bindings.h"

PYBIND11_MODULE(_graspkit, m) {
  m.doc() = "graspkit's libraries for Python (use the graspkit package, not this module)";
  graspkit::python::BindMask(m);
  graspkit::python::BindCoco(m);
  graspkit::python::BindDatasets(m);
  graspkit::python::BindAugment(m);
  graspkit::python::BindCalib(m);
  graspkit::python::BindInfer(m);
}
