// SPDX-License-Identifier: MIT
// Commands of the calib library: `graspkit calib intrinsics | hand-eye | points | apply |
// simulate`. Each parses flags into the library's options, runs it, prints its report.
#include <memory>

#include "calib/intrinsics.h"
#include "cli/cli_util.h"
#include "cli/commands.h"

namespace graspkit::cli {
namespace {

constexpr const char* kPixelConvention =
    "Pixels follow OpenCV/ROS (centre of the top-left pixel at 0,0); lengths in metres.";

void AddIntrinsics(CLI::App& calib) {
  struct Flags {
    calib::IntrinsicsOptions options;
    std::string model = "pinhole";
    bool overwrite = false;
    OutputFlags output;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = calib.add_subcommand(
      "intrinsics",
      std::string("Camera intrinsics from photos of a board. Starts from OpenCV's calibrateCamera (or "
                  "fisheye::calibrate) with the same flags and refines every corner's reprojection error with "
                  "Ceres; reports RMS, per-image errors, outlier images and parameter standard deviations. ") +
          kPixelConvention);
  cmd->add_option("--images", flags->options.images, "Folder of board photos")->required();
  cmd->add_option("--glob", flags->options.glob, "Only photos whose file name matches this wildcard")
      ->capture_default_str();
  cmd->add_option("--board", flags->options.board,
                  "Board spec: chessboard:COLSxROWS:SQUARE_M (inner corners), "
                  "circles:COLSxROWS:SPACING_M[:asymmetric], "
                  "charuco:SQUARESXxSQUARESY:SQUARE_M:MARKER_M:DICT_NAME")
      ->required();
  cmd->add_option("--model", flags->model, "pinhole (k1 k2 p1 p2 k3) or fisheye (k1..k4)")
      ->check(CLI::IsMember({"pinhole", "fisheye"}));
  cmd->add_flag("--fix-principal-point", flags->options.fix_principal_point, "Keep cx, cy at the image centre");
  cmd->add_flag("--fix-aspect-ratio", flags->options.fix_aspect_ratio, "Keep fy = fx");
  cmd->add_flag("--zero-tangent", flags->options.zero_tangent, "Pinhole: p1 = p2 = 0");
  cmd->add_flag("--fix-k3", flags->options.fix_k3, "Pinhole: k3 = 0");
  cmd->add_option("--outlier-factor", flags->options.outlier_factor,
                  "An image whose RMS exceeds this many times the overall RMS is an outlier (> 1)")
      ->capture_default_str();
  cmd->add_option("--out", flags->options.output, "Write OpenCV FileStorage YAML (camera_matrix, ...)");
  cmd->add_option("--ros-out", flags->options.ros_output, "Write a ROS camera_info YAML");
  cmd->add_option("--camera-name", flags->options.camera_name, "camera_name in the ROS file")->capture_default_str();
  cmd->add_flag("--overwrite", flags->overwrite, "Replace existing output files");
  AddOutputFlags(*cmd, flags->output);
  cmd->callback([flags] {
    flags->options.model = flags->model == "fisheye" ? calib::CameraModel::kFisheye : calib::CameraModel::kPinhole;
    flags->options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    PrintReport(OrDie(calib::RunIntrinsics(flags->options)), flags->output);
  });
}

}  // namespace

void RegisterCalibCommands(CLI::App& app) {
  CLI::App* calib = app.add_subcommand("calib", "Calibration: intrinsics, hand-eye, points, apply, simulate");
  calib->require_subcommand(1);
  AddIntrinsics(*calib);
}

}  // namespace graspkit::cli
