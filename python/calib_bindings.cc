// SPDX-License-Identifier: MIT
// graspkit.calibrate_intrinsics / calibrate_hand_eye / register_points: the `calib
// intrinsics`, `calib hand-eye` and `calib points` commands' runs (calib/), with their
// main settings as keyword arguments and their --json report as the result.
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "calib/hand_eye_command.h"
#include "calib/intrinsics.h"
#include "calib/points.h"
#include "python/bindings.h"
#include "python/objects.h"

namespace graspkit::python {

namespace py = pybind11;

namespace {

template <typename Options>
py::object Run(const Options& options, Result<Report> (*run)(const Options&)) {
  if (Status ok = options.Validate(); !ok) Raise(ok.error());
  Result<Report> report = Fail("not run");
  {
    py::gil_scoped_release free;
    report = run(options);
  }
  if (!report) Raise(report.error());
  return ReportToPython(*report);
}

calib::Loss LossOf(const std::string& name) {
  if (name == "huber") return calib::Loss::kHuber;
  if (name == "cauchy") return calib::Loss::kCauchy;
  if (name == "none") return calib::Loss::kNone;
  throw py::value_error("loss: '" + name + "' (known: huber, cauchy, none)");
}

std::filesystem::path PathOr(const std::optional<std::string>& path) { return path ? std::filesystem::path(*path) : std::filesystem::path(); }

py::object Intrinsics(const std::string& images, const std::string& board, const std::string& glob, const std::string& model,
                      bool fix_principal_point, bool fix_aspect_ratio, bool zero_tangent, bool fix_k3,
                      double outlier_factor, int min_views, const std::optional<std::string>& output,
                      const std::optional<std::string>& ros_output, bool overwrite) {
  calib::IntrinsicsOptions o;
  o.images = images, o.board = board, o.glob = glob;
  if (model == "pinhole") o.model = calib::CameraModel::kPinhole;
  else if (model == "fisheye") o.model = calib::CameraModel::kFisheye;
  else throw py::value_error("model: '" + model + "' (known: pinhole, fisheye)");
  o.fix_principal_point = fix_principal_point, o.fix_aspect_ratio = fix_aspect_ratio;
  o.zero_tangent = zero_tangent, o.fix_k3 = fix_k3, o.outlier_factor = outlier_factor, o.min_views = min_views;
  o.output = PathOr(output), o.ros_output = PathOr(ros_output);
  o.overwrite = overwrite ? Overwrite::kYes : Overwrite::kNo;
  return Run(o, &calib::RunIntrinsics);
}

// robot_noise: "held-out" (the default, as the command line's: the model with the better
// held-out figure), "none", "auto", or (deg, mm) per axis.
py::object HandEye(const std::string& poses, const std::string& setup, const std::optional<std::string>& images,
                   const std::string& board, const std::optional<std::string>& intrinsics,
                   const std::optional<std::string>& corners, const std::optional<std::string>& target_poses,
                   const py::object& robot_noise, const std::string& loss, double outlier_factor, bool keep_outliers,
                   bool refine_intrinsics, const std::optional<std::string>& output,
                   const std::optional<std::string>& json_output, bool overwrite) {
  calib::HandEyeOptions o;
  o.poses = poses;
  if (setup == "eye-in-hand") o.setup = calib::Setup::kEyeInHand;
  else if (setup == "eye-to-hand") o.setup = calib::Setup::kEyeToHand;
  else throw py::value_error("setup: '" + setup + "' (known: eye-in-hand, eye-to-hand)");
  o.images = PathOr(images), o.board = board, o.intrinsics = PathOr(intrinsics), o.corners = PathOr(corners);
  o.target_poses = PathOr(target_poses);
  if (py::isinstance<py::str>(robot_noise)) {
    const std::string noise = robot_noise.cast<std::string>();
    if (noise == "held-out") o.solve.robot_noise = calib::RobotNoise::kSelect;
    else if (noise == "none") o.solve.robot_noise = calib::RobotNoise::kNone;
    else if (noise == "auto") o.solve.robot_noise = calib::RobotNoise::kEstimate;
    else throw py::value_error("robot_noise: '" + noise + "' (held-out, none, auto or (deg, mm))");
  } else {
    const auto given = robot_noise.cast<std::pair<double, double>>();
    o.solve.robot_noise = calib::RobotNoise::kGiven;
    o.solve.robot_rot_deg = given.first, o.solve.robot_trans_mm = given.second;
  }
  o.solve.loss = LossOf(loss), o.solve.outlier_factor = outlier_factor, o.solve.keep_outliers = keep_outliers;
  o.solve.refine_intrinsics = refine_intrinsics;
  o.output = PathOr(output), o.json_output = PathOr(json_output);
  o.overwrite = overwrite ? Overwrite::kYes : Overwrite::kNo;
  return Run(o, &calib::RunHandEye);
}

py::object Points(const std::string& camera_points, const std::string& base_points, const std::string& unit,
                  const std::string& loss, double outlier_factor, const std::optional<std::string>& output, bool overwrite) {
  calib::PointsOptions o;
  o.camera_points = camera_points, o.base_points = base_points;
  Result<calib::LengthUnit> length = calib::ParseLengthUnit(unit);
  if (!length) Raise(length.error());
  o.unit = *length, o.loss = LossOf(loss), o.outlier_factor = outlier_factor;
  o.output = PathOr(output), o.overwrite = overwrite ? Overwrite::kYes : Overwrite::kNo;
  return Run(o, &calib::RunPoints);
}

}  // namespace

void BindCalib(py::module_& m) {
  m.def("calibrate_intrinsics", &Intrinsics, py::arg("images"), py::arg("board"), py::arg("glob") = "*",
        py::arg("model") = "pinhole", py::arg("fix_principal_point") = false, py::arg("fix_aspect_ratio") = false,
        py::arg("zero_tangent") = false, py::arg("fix_k3") = false, py::arg("outlier_factor") = 2.0,
        py::arg("min_views") = 3, py::arg("output") = py::none(), py::arg("ros_output") = py::none(),
        py::arg("overwrite") = false);
  m.def("calibrate_hand_eye", &HandEye, py::arg("poses"), py::arg("setup") = "eye-in-hand", py::arg("images") = py::none(),
        py::arg("board") = "", py::arg("intrinsics") = py::none(), py::arg("corners") = py::none(),
        py::arg("target_poses") = py::none(), py::arg("robot_noise") = "held-out", py::arg("loss") = "huber",
        py::arg("outlier_factor") = 3.0, py::arg("keep_outliers") = false, py::arg("refine_intrinsics") = false,
        py::arg("output") = py::none(), py::arg("json_output") = py::none(), py::arg("overwrite") = false);
  m.def("register_points", &Points, py::arg("camera_points"), py::arg("base_points"), py::arg("unit") = "m",
        py::arg("loss") = "huber", py::arg("outlier_factor") = 3.0, py::arg("output") = py::none(),
        py::arg("overwrite") = false);
}

}  // namespace graspkit::python
