// SPDX-License-Identifier: MIT
// The `calib intrinsics` command body: detect, calibrate, write, report.
#include <fmt/format.h>

#include "calib/camera_io.h"
#include "calib/intrinsics.h"
#include "calib/output.h"

namespace graspkit::calib {
namespace {

nlohmann::ordered_json CameraJson(const Camera& camera) {
  nlohmann::ordered_json out;
  out["model"] = CameraModelName(camera.model);
  out["image_width"] = camera.width;
  out["image_height"] = camera.height;
  out["fx"] = camera.fx;
  out["fy"] = camera.fy;
  out["cx"] = camera.cx;
  out["cy"] = camera.cy;
  out["distortion"] = camera.distortion;
  out["camera_matrix"] = {{camera.fx, 0.0, camera.cx}, {0.0, camera.fy, camera.cy}, {0.0, 0.0, 1.0}};
  return out;
}

std::string ParameterLine(const char* name, double value, const std::vector<double>& std_dev, size_t index) {
  if (index < std_dev.size()) return fmt::format("  {:<3} {:>14.6f} +- {:.6f}\n", name, value, std_dev[index]);
  return fmt::format("  {:<3} {:>14.6f}\n", name, value);
}

}  // namespace

Result<Report> RunIntrinsics(const IntrinsicsOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  GRASPKIT_TRY(const BoardSpec board, ParseBoardSpec(options.board));
  GRASPKIT_TRY(const Views views, DetectViews(options.images, board, options.glob));
  GRASPKIT_TRY(const IntrinsicsResult result, CalibrateIntrinsics(views, board, options));
  GRASPKIT_RETURN_IF_ERROR(WriteTextOutputs({{options.output, OpenCvCameraYaml(result.camera, result.rms_px)},
                                             {options.ros_output, RosCameraInfoYaml(result.camera, options.camera_name)}},
                                            options.overwrite));
  Report report;
  auto& f = report.figures();
  f["board"] = board.text;
  f["images"] = views.views.size();
  f["images_with_board"] = result.images.size();
  f["rms_reprojection_px"] = result.rms_px;
  f["opencv_rms_reprojection_px"] = result.opencv_rms_px;
  if (result.held_out_rms_px >= 0) {
    f["held_out"] = {{"rms_reprojection_px", result.held_out_rms_px},
                     {"max_focal_change_px", result.held_out_max_focal_change_px},
                     {"method", "leave-one-out over the views: each view posed by PnP with the intrinsics solved "
                                "without it, warm-started from the full solution"}};
  } else {
    f["held_out"] = nullptr;
  }
  f["camera"] = CameraJson(result.camera);
  nlohmann::ordered_json std_dev;
  if (result.std_dev.size() >= 4) {
    std_dev["fx"] = result.std_dev[0];
    std_dev["fy"] = result.std_dev[1];
    std_dev["cx"] = result.std_dev[2];
    std_dev["cy"] = result.std_dev[3];
    std_dev["distortion"] = std::vector<double>(result.std_dev.begin() + 4, result.std_dev.end());
  } else {
    report.Warn("the parameter covariance could not be computed (the problem is rank deficient)");
  }
  f["std_dev"] = std_dev;
  f["per_image"] = nlohmann::ordered_json::array();
  f["outliers"] = nlohmann::ordered_json::array();
  for (const ImageError& e : result.images) {
    nlohmann::ordered_json item = {{"name", e.name}, {"corners", e.corners}, {"rms_px", e.rms_px}, {"outlier", e.outlier}};
    if (e.held_out_px >= 0) item["held_out_px"] = e.held_out_px;
    f["per_image"].push_back(item);
    if (e.outlier) {
      f["outliers"].push_back(e.name);
      report.Warn(fmt::format("image {}: RMS {:.3f} px is more than {} x the overall {:.3f} px", e.name, e.rms_px,
                              options.outlier_factor, result.rms_px));
    }
  }
  f["not_found"] = result.not_found;
  for (const std::string& name : result.not_found) report.Warn(fmt::format("image {}: board not found", name));
  f["outputs"] = {{"opencv_yaml", options.output.string()}, {"ros_camera_info", options.ros_output.string()}};

  const Camera& c = result.camera;
  std::string& text = report.text();
  text += fmt::format("{} camera, {} x {}, board {} found in {} of {} images\n", CameraModelName(c.model), c.width,
                      c.height, board.text, result.images.size(), views.views.size());
  text += fmt::format("RMS reprojection error {:.4f} px (OpenCV's own solver: {:.4f} px)\n", result.rms_px,
                      result.opencv_rms_px);
  if (result.held_out_rms_px >= 0)
    text += fmt::format("held out (leave-one-out over the views, the honest figure): RMS {:.4f} px; fx, fy move by up "
                        "to {:.3f} px without one view\n",
                        result.held_out_rms_px, result.held_out_max_focal_change_px);
  text += "parameters (value +- standard deviation, pixels):\n";
  text += ParameterLine("fx", c.fx, result.std_dev, 0) + ParameterLine("fy", c.fy, result.std_dev, 1) +
          ParameterLine("cx", c.cx, result.std_dev, 2) + ParameterLine("cy", c.cy, result.std_dev, 3);
  const char* names_pinhole[] = {"k1", "k2", "p1", "p2", "k3"};
  const char* names_fisheye[] = {"k1", "k2", "k3", "k4"};
  for (size_t k = 0; k < c.distortion.size(); ++k)
    text += ParameterLine(c.model == CameraModel::kPinhole ? names_pinhole[k] : names_fisheye[k], c.distortion[k],
                          result.std_dev, 4 + k);
  text += result.held_out_rms_px >= 0 ? "per image (RMS px: fit, held out):\n" : "per image (RMS px):\n";
  for (const ImageError& e : result.images)
    text += fmt::format("  {:<20} {:>3} corners {:>8.4f}{}{}\n", e.name, e.corners, e.rms_px,
                        e.held_out_px >= 0 ? fmt::format(" {:>8.4f}", e.held_out_px) : "", e.outlier ? "  outlier" : "");
  if (!options.output.empty()) text += fmt::format("wrote {}\n", options.output.string());
  if (!options.ros_output.empty()) text += fmt::format("wrote {}\n", options.ros_output.string());
  return report;
}

}  // namespace graspkit::calib
