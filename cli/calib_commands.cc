// SPDX-License-Identifier: MIT
// Commands of the calib library: `graspkit calib intrinsics | hand-eye | points | apply |
// simulate`. Each parses flags into the library's options, runs it, prints its report.
#include <cstdio>
#include <memory>

#include "calib/hand_eye_command.h"
#include "calib/intrinsics.h"
#include "calib/points.h"
#include "calib/simulate.h"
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

// Flags of one pose file's format, checked when the command runs.
struct PoseFormatFlags {
  std::string order = "xyzw";
  std::string units = "m";
  std::string direction;
};

void AddPoseFormat(CLI::App& cmd, PoseFormatFlags& flags, const std::string& prefix, const std::string& what,
                   const std::string& parent_from_child, const std::string& child_from_parent) {
  flags.direction = parent_from_child;
  cmd.add_option("--" + prefix + "quaternion-order", flags.order,
                 "Order of 4 bare quaternion numbers in " + what + " (named keys qx..qw decide themselves)")
      ->check(CLI::IsMember({"xyzw", "wxyz"}))
      ->capture_default_str();
  cmd.add_option("--" + prefix + "units", flags.units, "Translation units of " + what)
      ->check(CLI::IsMember({"m", "mm"}))
      ->capture_default_str();
  cmd.add_option("--" + prefix + "direction", flags.direction, "Direction of the transforms in " + what)
      ->check(CLI::IsMember({parent_from_child, child_from_parent}))
      ->capture_default_str();
}

calib::PoseFormat ToPoseFormat(const PoseFormatFlags& flags, const std::string& parent_from_child) {
  calib::PoseFormat format;
  format.order = OrDie(calib::ParseQuaternionOrder(flags.order));
  format.unit = OrDie(calib::ParseLengthUnit(flags.units));
  format.direction = flags.direction == parent_from_child ? calib::PoseDirection::kParentFromChild
                                                          : calib::PoseDirection::kChildFromParent;
  return format;
}

calib::RobotNoise ParseRobotNoise(const std::string& text, calib::HandEyeSolveOptions& solve) {
  if (text == "none") return calib::RobotNoise::kNone;
  if (text == "auto") return calib::RobotNoise::kEstimate;
  if (text == "held-out") return calib::RobotNoise::kSelect;
  const size_t comma = text.find(',');
  try {
    size_t used_a = 0, used_b = 0;
    if (comma == std::string::npos) throw std::invalid_argument(text);
    solve.robot_rot_deg = std::stod(text.substr(0, comma), &used_a);
    solve.robot_trans_mm = std::stod(text.substr(comma + 1), &used_b);
    if (used_a != comma || used_b != text.size() - comma - 1) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    Die("--robot-noise '" + text + "': expected held-out, none, auto or DEG,MM (for example 0.05,0.5)", 2);
  }
  return calib::RobotNoise::kGiven;
}

void AddHandEye(CLI::App& calib) {
  struct Flags {
    calib::HandEyeOptions options;
    std::string setup;
    PoseFormatFlags robot, target;
    std::string loss = "huber";
    std::string robot_noise = "held-out";
    bool overwrite = false;
    OutputFlags output;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = calib.add_subcommand(
      "hand-eye",
      std::string("Hand-eye (eye-in-hand: camera on the wrist, result gripper_from_camera) or eye-to-hand (camera "
                  "fixed, board on the wrist, result base_from_camera) calibration. Every OpenCV closed form gives a "
                  "start, the best by chain residual is refined with Ceres over every corner's reprojection error "
                  "with a robust loss. A transform a_from_b maps points in frame b to frame a; robot poses are "
                  "base_from_gripper (the controller's TCP pose) unless told otherwise; quaternions are written "
                  "both xyzw and wxyz, labelled; translations in m and mm. ") +
          kPixelConvention);
  cmd->add_option("--setup", flags->setup, "eye-in-hand or eye-to-hand")
      ->check(CLI::IsMember({"eye-in-hand", "eye-to-hand"}))
      ->required();
  cmd->add_option("--poses", flags->options.poses,
                  "Robot poses: a folder of YAML files (x y z qx qy qz qw), one YAML list, CSV or JSON")
      ->required();
  AddPoseFormat(*cmd, flags->robot, "pose-", "--poses", "base-from-gripper", "gripper-from-base");
  cmd->add_option("--images", flags->options.images, "Board photos, matched to poses by file stem (or by order)");
  cmd->add_option("--glob", flags->options.glob, "Only photos whose file name matches")->capture_default_str();
  cmd->add_option("--board", flags->options.board, "Board spec (see calib intrinsics --help)");
  cmd->add_option("--intrinsics", flags->options.intrinsics,
                  "Camera file: OpenCV FileStorage, ROS camera_info, or fx/fy/cx/cy keys");
  cmd->add_option("--corners", flags->options.corners,
                  "Instead of photos: corner observations JSON (as calib simulate writes; board from the file)");
  cmd->add_option("--target-poses", flags->options.target_poses,
                  "Instead of photos: the board pose per robot pose (same layouts as --poses)");
  AddPoseFormat(*cmd, flags->target, "target-", "--target-poses", "camera-from-target", "target-from-camera");
  cmd->add_option("--loss", flags->loss, "Robust loss: huber, cauchy or none")
      ->check(CLI::IsMember({"huber", "cauchy", "none"}))
      ->capture_default_str();
  cmd->add_option("--loss-scale", flags->options.solve.loss_scale,
                  "Where the robust loss starts to down-weight: px of corner error (sigmas with --target-poses); 0 = "
                  "automatic (the 95th percentile of Gaussian inliers, from the median residual)")
      ->capture_default_str();
  cmd->add_option("--robot-noise", flags->robot_noise,
                  "Robot pose error model: held-out (solve with none and with auto, keep the one that predicts "
                  "left-out poses better, and say which and why), none (robot poses exact; minimises the chain's "
                  "pixel RMS), auto (estimate the robot's and the camera's pose errors, taken to be of one size: "
                  "maximum likelihood when pose errors dominate the pixel noise; the chain's pixel RMS rises), or "
                  "DEG,MM (given per-axis standard deviations of the robot poses)")
      ->capture_default_str();
  cmd->add_option("--bootstrap", flags->options.solve.bootstrap,
                  "Re-solves on resampled pose sets (bootstrap over poses) whose spread is reported; the stated "
                  "standard deviation is the larger of it and the covariance's. 0: off")
      ->capture_default_str();
  cmd->add_flag("--refine-board-scale", flags->options.solve.refine_board_scale,
                "Refine the board's scale (a board printed at 98 %): solve, scale the board by the factor the data "
                "want, solve again, and report the effect (the factor is always estimated and a warning given when "
                "it is far from 1)");
  cmd->add_flag("!--no-held-out", flags->options.solve.held_out,
                "Skip the leave-one-out figures (with --robot-noise none, auto or DEG,MM; held-out needs them)");
  cmd->add_option("--outlier-factor", flags->options.solve.outlier_factor,
                  "A pose is an outlier when its reprojection RMS, or the mm or degrees between its chain pose and "
                  "its PnP pose, exceed this many times the median over the poses (and the floors below)")
      ->capture_default_str();
  cmd->add_option("--outlier-min-px", flags->options.solve.outlier_min_px, "Floor of the RMS rule, px")
      ->capture_default_str();
  cmd->add_option("--outlier-min-mm", flags->options.solve.outlier_min_mm, "Floor of the translation rule, mm")
      ->capture_default_str();
  cmd->add_option("--outlier-min-deg", flags->options.solve.outlier_min_deg, "Floor of the rotation rule, degrees")
      ->capture_default_str();
  cmd->add_flag("--keep-outliers", flags->options.solve.keep_outliers,
                "Flag outliers but keep them in the solve (default: drop them and solve again once)");
  cmd->add_option("--pose-sigma-deg", flags->options.solve.pose_sigma_deg,
                  "With --target-poses: rotation noise of a pose, degrees")
      ->capture_default_str();
  cmd->add_option("--pose-sigma-mm", flags->options.solve.pose_sigma_mm,
                  "With --target-poses: translation noise of a pose, mm")
      ->capture_default_str();
  cmd->add_flag("--refine-intrinsics", flags->options.solve.refine_intrinsics,
                "Also refine focal length, centre and distortion, and report how much that lowers the error");
  cmd->add_flag("--fix-principal-point", flags->options.solve.freedom.fix_principal_point,
                "With --refine-intrinsics: keep cx, cy");
  cmd->add_flag("--zero-tangent", flags->options.solve.freedom.zero_tangent, "With --refine-intrinsics: keep p1, p2");
  cmd->add_flag("--fix-k3", flags->options.solve.freedom.fix_k3, "With --refine-intrinsics: keep k3");
  cmd->add_option("--out", flags->options.output, "Write the result as YAML (frames, transform, uncertainty)");
  cmd->add_option("--json-out", flags->options.json_output, "Write the full report as JSON");
  cmd->add_option("--base-frame", flags->options.base_frame, "Name of the robot base frame")->capture_default_str();
  cmd->add_option("--gripper-frame", flags->options.gripper_frame, "Name of the gripper (flange, TCP) frame")
      ->capture_default_str();
  cmd->add_option("--camera-frame", flags->options.camera_frame,
                  "Name of the camera frame (the optical frame: z forward, x right, y down)")
      ->capture_default_str();
  cmd->add_option("--target-frame", flags->options.target_frame, "Name of the board frame")->capture_default_str();
  cmd->add_flag("--overwrite", flags->overwrite, "Replace existing output files");
  AddOutputFlags(*cmd, flags->output);
  cmd->callback([flags] {
    calib::HandEyeOptions& options = flags->options;
    options.setup = flags->setup == "eye-in-hand" ? calib::Setup::kEyeInHand : calib::Setup::kEyeToHand;
    options.pose_format = ToPoseFormat(flags->robot, "base-from-gripper");
    options.target_format = ToPoseFormat(flags->target, "camera-from-target");
    options.solve.loss = flags->loss == "huber"    ? calib::Loss::kHuber
                         : flags->loss == "cauchy" ? calib::Loss::kCauchy
                                                   : calib::Loss::kNone;
    options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    options.solve.robot_noise = ParseRobotNoise(flags->robot_noise, options.solve);
    PrintReport(OrDie(calib::RunHandEye(options)), flags->output);
  });
}

void AddSimulate(CLI::App& calib) {
  struct Flags {
    calib::SimulationOptions options;
    std::string setup;
    std::string camera;
    bool overwrite = false;
    OutputFlags output;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = calib.add_subcommand(
      "simulate",
      "A synthetic hand-eye data set with known truth: robot poses (poses/N.yaml, base_from_gripper, m, xyzw), "
      "board corner observations (corners.json), camera.yaml, truth.yaml, and with --render board images. Noise "
      "is Gaussian per axis: the reported robot pose and the board pose the camera sees each get --rot-noise and "
      "--trans-noise, corners get --pixel-noise; outlier poses get a gross robot error.");
  cmd->add_option("--setup", flags->setup, "eye-in-hand or eye-to-hand")
      ->check(CLI::IsMember({"eye-in-hand", "eye-to-hand"}))
      ->required();
  cmd->add_option("--poses", flags->options.poses, "Number of robot poses (>= 3)")->capture_default_str();
  cmd->add_option("--rot-noise", flags->options.rot_noise_deg, "Rotation noise, degrees per axis")->capture_default_str();
  cmd->add_option("--trans-noise", flags->options.trans_noise_mm, "Translation noise, mm per axis")->capture_default_str();
  cmd->add_option("--pixel-noise", flags->options.pixel_noise_px, "Corner noise, px per axis")->capture_default_str();
  cmd->add_option("--outliers", flags->options.outliers, "Fraction of poses with a gross robot error (0 to 0.5)")
      ->capture_default_str();
  cmd->add_option("--outlier-rot", flags->options.outlier_rot_deg, "Gross rotation error, degrees")->capture_default_str();
  cmd->add_option("--outlier-trans", flags->options.outlier_trans_mm, "Gross translation error, mm")->capture_default_str();
  cmd->add_option("--board", flags->options.board, "Board spec")->capture_default_str();
  cmd->add_option("--seed", flags->options.seed, "Random seed")->capture_default_str();
  cmd->add_option("--board-print-scale", flags->options.board_print_scale,
                  "The printed board's size over the spec's (0.98: printed at 98 %; corners.json names the spec)")
      ->capture_default_str();
  cmd->add_option("--camera", flags->camera,
                  "The camera: W,H,FX,FY,CX,CY (pinhole, no distortion; default 1280,1024,1000,1000,639.5,511.5)")
      ->expected(1);
  cmd->add_flag("--render", flags->options.render, "Also render the board images (images/N.png)");
  cmd->add_option("--out", flags->options.out, "Output folder")->required();
  cmd->add_flag("--overwrite", flags->overwrite, "Replace an existing output folder");
  AddOutputFlags(*cmd, flags->output);
  cmd->callback([flags] {
    flags->options.setup = flags->setup == "eye-in-hand" ? calib::Setup::kEyeInHand : calib::Setup::kEyeToHand;
    flags->options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    if (!flags->camera.empty()) {
      double v[6];
      char tail = 0;
      if (std::sscanf(flags->camera.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                      &tail) != 6 || v[0] < 1 || v[1] < 1 || !(v[2] > 0) || !(v[3] > 0))
        Die("--camera '" + flags->camera + "': expected W,H,FX,FY,CX,CY (for example 640,480,550,550,320,240)", 2);
      calib::Camera& c = flags->options.camera;
      c.width = static_cast<int>(v[0]);
      c.height = static_cast<int>(v[1]);
      c.fx = v[2], c.fy = v[3], c.cx = v[4], c.cy = v[5];
    }
    PrintReport(OrDie(calib::RunSimulate(flags->options)), flags->output);
  });
}

void AddPoints(CLI::App& calib) {
  struct Flags {
    calib::PointsOptions options;
    std::string units = "m";
    std::string loss = "huber";
    bool overwrite = false;
    OutputFlags output;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = calib.add_subcommand(
      "points",
      "base_from_camera from matched 3-D points (camera-frame and base-frame coordinates of the same points): "
      "Umeyama's closed form, then Ceres with a robust loss; RMS, per-point residuals, outliers, and a "
      "leave-one-out error (the honest accuracy: a low fit residual is not accuracy). Files: CSV [name,] x, y, z, "
      "JSON or YAML lists; named points are matched by name, others by order.");
  cmd->add_option("--camera", flags->options.camera_points, "Points in the camera frame")->required();
  cmd->add_option("--base", flags->options.base_points, "The same points in the base frame")->required();
  cmd->add_option("--units", flags->units, "Units of both point files")->check(CLI::IsMember({"m", "mm"}))->capture_default_str();
  cmd->add_option("--loss", flags->loss, "huber, cauchy or none")->check(CLI::IsMember({"huber", "cauchy", "none"}))->capture_default_str();
  cmd->add_option("--loss-scale-mm", flags->options.loss_scale_mm, "Robust loss scale, mm (0 = automatic)")->capture_default_str();
  cmd->add_option("--outlier-factor", flags->options.outlier_factor, "Outlier: residual > factor x median ...")->capture_default_str();
  cmd->add_option("--outlier-min-mm", flags->options.outlier_min_mm, "... and > this many mm")->capture_default_str();
  cmd->add_option("--out", flags->options.output, "Write the result as YAML");
  cmd->add_option("--base-frame", flags->options.base_frame, "Name of the base frame")->capture_default_str();
  cmd->add_option("--camera-frame", flags->options.camera_frame, "Name of the camera frame")->capture_default_str();
  cmd->add_flag("--overwrite", flags->overwrite, "Replace an existing output file");
  AddOutputFlags(*cmd, flags->output);
  cmd->callback([flags] {
    flags->options.unit = OrDie(calib::ParseLengthUnit(flags->units));
    flags->options.loss = flags->loss == "huber" ? calib::Loss::kHuber
                          : flags->loss == "cauchy" ? calib::Loss::kCauchy : calib::Loss::kNone;
    flags->options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    PrintReport(OrDie(calib::RunPoints(flags->options)), flags->output);
  });
}

void AddApply(CLI::App& calib) {
  struct Flags {
    calib::ApplyOptions options;
    std::vector<double> point;
    std::string units = "m";
    bool overwrite = false;
    OutputFlags output;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = calib.add_subcommand(
      "apply",
      "Applies a transform a_from_b to points given in frame b, giving them in frame a (for example an object centre "
      "in the camera frame to the base frame with base_from_camera). Transform files: graspkit's hand-eye or points "
      "results, a 4 x 4 `matrix` (row-major, metres), or x, y, z, qx, qy, qz, qw.");
  cmd->add_option("--transform", flags->options.transform, "Transform file")->required();
  cmd->add_flag("--inverse", flags->options.inverse, "Apply the inverse (b_from_a)");
  cmd->add_option("--points", flags->options.points, "Point file (CSV, JSON or YAML)");
  cmd->add_option("--point", flags->point, "One point: X Y Z")->expected(3);
  cmd->add_option("--units", flags->units, "Units of the points in and out")->check(CLI::IsMember({"m", "mm"}))->capture_default_str();
  cmd->add_option("--out", flags->options.output, "Write the points as CSV (name, x, y, z)");
  cmd->add_flag("--overwrite", flags->overwrite, "Replace an existing output file");
  AddOutputFlags(*cmd, flags->output);
  cmd->callback([flags] {
    if (flags->point.size() == 3) flags->options.point = Eigen::Vector3d(flags->point[0], flags->point[1], flags->point[2]);
    flags->options.unit = OrDie(calib::ParseLengthUnit(flags->units));
    flags->options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    PrintReport(OrDie(calib::RunApply(flags->options)), flags->output);
  });
}

}  // namespace

void RegisterCalibCommands(CLI::App& app) {
  CLI::App* calib = app.add_subcommand("calib", "Calibration: intrinsics, hand-eye, points, apply, simulate");
  calib->require_subcommand(1);
  AddIntrinsics(*calib);
  AddHandEye(*calib);
  AddPoints(*calib);
  AddApply(*calib);
  AddSimulate(*calib);
}

}  // namespace graspkit::cli
