// SPDX-License-Identifier: MIT
#include "calib/camera_io.h"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <opencv2/calib3d.hpp>
#include <yaml-cpp/yaml.h>

#include "calib/opencv_storage.h"
#include "core/files.h"
#include "core/json_text.h"

namespace graspkit::calib {
namespace {

namespace fs = std::filesystem;

// Checks the numbers and brings the distortion vector to the model's length.
Result<Camera> Finish(Camera camera, const fs::path& path) {
  for (double v : {camera.fx, camera.fy, camera.cx, camera.cy})
    if (!std::isfinite(v)) return Fail("camera matrix has a value that is not a finite number", path);
  if (camera.fx <= 0 || camera.fy <= 0)
    return Fail(fmt::format("focal lengths must be positive (fx {}, fy {})", camera.fx, camera.fy), path);
  for (double v : camera.distortion)
    if (!std::isfinite(v)) return Fail("distortion coefficient is not a finite number", path);
  const size_t n = static_cast<size_t>(DistortionCount(camera.model));
  std::vector<double>& d = camera.distortion;
  if (camera.model == CameraModel::kPinhole && (d.empty() || d.size() == 4)) d.resize(5, 0.0);
  if (d.size() > n) {
    for (size_t k = n; k < d.size(); ++k)
      if (d[k] != 0)
        return Fail(fmt::format("{} distortion coefficients given; the {} model has {} (extra ones must be 0)",
                                d.size(), CameraModelName(camera.model), n),
                    path);
    d.resize(n);
  }
  if (d.size() != n)
    return Fail(fmt::format("{} distortion coefficients given; the {} model has {}", d.size(),
                            CameraModelName(camera.model), n),
                path);
  return camera;
}

// An opencv-matrix of the tree (calib/opencv_storage.h): its values, row by row; empty when
// `name` is absent. Rows and cols are checked against the values given.
Result<std::vector<double>> MatrixValues(const nlohmann::json& tree, const char* name, int& rows, int& cols,
                                         const fs::path& path) {
  rows = cols = 0;
  if (!tree.contains(name)) return std::vector<double>{};
  const nlohmann::json& m = tree[name];
  if (!m.is_object() || !m.contains("rows") || !m.contains("cols") || !m.contains("data") || !m["rows"].is_number() ||
      !m["cols"].is_number() || !m["data"].is_array())
    return Fail(fmt::format("{} must be an opencv-matrix with whole numbers rows and cols and a data list", name), path);
  const double r = m["rows"].get<double>(), c = m["cols"].get<double>();
  if (r != std::floor(r) || c != std::floor(c) || r < 0 || c < 0 || r > 64 || c > 64 || m["data"].size() != size_t(r * c))
    return Fail(fmt::format("{} is {:.0f} x {:.0f} with {} values", name, r, c, m["data"].size()), path);
  std::vector<double> values;
  for (const auto& v : m["data"]) {
    if (!v.is_number()) return Fail(fmt::format("{}: {} is not a number", name, JsonText(v)), path);
    values.push_back(v.get<double>());
  }
  rows = int(r);
  cols = int(c);
  return values;
}

Result<Camera> ReadOpenCv(const std::string& text, const fs::path& path) {
  GRASPKIT_TRY(const nlohmann::json tree, ReadOpenCvStorage(text, path));
  if (!tree.is_object()) return Fail("expected a map of camera parameters", path);
  Camera camera;
  int rows = 0, cols = 0;
  GRASPKIT_TRY(const std::vector<double> k, MatrixValues(tree, "camera_matrix", rows, cols, path));
  if (k.empty()) return Fail("missing camera_matrix", path);
  if (rows != 3 || cols != 3) return Fail(fmt::format("camera_matrix is {} x {}, not 3 x 3", rows, cols), path);
  GRASPKIT_TRY(camera.distortion, MatrixValues(tree, "distortion_coefficients", rows, cols, path));
  const nlohmann::json model = tree.value("camera_model", nlohmann::json("pinhole"));
  if (model == "fisheye") {
    camera.model = CameraModel::kFisheye;
  } else if (model != "pinhole") {
    return Fail(fmt::format("unknown camera_model '{}' (pinhole or fisheye)",
                            model.is_string() ? model.get<std::string>() : JsonText(model)),
                path);
  }
  for (const auto& [key, size] : {std::pair<const char*, int*>{"image_width", &camera.width}, {"image_height", &camera.height}}) {
    if (!tree.contains(key)) continue;
    const nlohmann::json& v = tree[key];
    if (!v.is_number() || v.get<double>() != std::floor(v.get<double>()) || v.get<double>() < 0 || v.get<double>() > 1e6)
      return Fail(fmt::format("{} must be a whole number of pixels, got {}", key, JsonText(v)), path);
    *size = int(v.get<double>());
  }
  camera.fx = k[0];
  camera.fy = k[4];
  camera.cx = k[2];
  camera.cy = k[5];
  return Finish(camera, path);
}

Result<std::vector<double>> Numbers(const YAML::Node& node, const std::string& key, const fs::path& path) {
  if (!node.IsSequence()) return Fail("expected a list of numbers", path, key);
  std::vector<double> out;
  for (size_t k = 0; k < node.size(); ++k) {
    try {
      out.push_back(node[k].as<double>());
    } catch (const YAML::Exception&) {
      return Fail(fmt::format("'{}' is not a number", node[k].Scalar()), path, fmt::format("{}[{}]", key, k));
    }
  }
  return out;
}

Result<double> Number(const YAML::Node& map, const std::string& key, const std::string& where, const fs::path& path) {
  if (!map[key]) return Fail(fmt::format("missing key '{}'", key), path, where);
  try {
    return map[key].as<double>();
  } catch (const YAML::Exception&) {
    return Fail(fmt::format("'{}' is not a number", map[key].Scalar()), path, where.empty() ? key : where + "." + key);
  }
}

Result<Camera> ReadYaml(const std::string& text, const fs::path& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return Fail(e.msg, path, fmt::format("line {}", e.mark.line + 1));
  }
  if (!root.IsMap()) return Fail("expected a map of camera parameters", path);
  Camera camera;
  if (root["image_width"]) camera.width = root["image_width"].as<int>(0);
  if (root["image_height"]) camera.height = root["image_height"].as<int>(0);
  if (root["camera_matrix"]) {  // ROS camera_info
    GRASPKIT_TRY(const std::vector<double> k, Numbers(root["camera_matrix"]["data"], "camera_matrix.data", path));
    if (k.size() != 9) return Fail(fmt::format("{} values, expected 9", k.size()), path, "camera_matrix.data");
    camera.fx = k[0];
    camera.fy = k[4];
    camera.cx = k[2];
    camera.cy = k[5];
    if (root["distortion_model"] && !root["distortion_model"].IsScalar())
      return Fail("distortion_model must be text", path, "distortion_model");
    const std::string model = root["distortion_model"] ? root["distortion_model"].Scalar() : "plumb_bob";
    if (model == "equidistant") {
      camera.model = CameraModel::kFisheye;
    } else if (model != "plumb_bob" && model != "rational_polynomial") {
      return Fail(fmt::format("unsupported distortion_model '{}' (plumb_bob, rational_polynomial with zero "
                              "k4..k6, or equidistant)",
                              model),
                  path, "distortion_model");
    }
    if (root["distortion_coefficients"]) {
      GRASPKIT_TRY(camera.distortion,
                   Numbers(root["distortion_coefficients"]["data"], "distortion_coefficients.data", path));
    } else {
      camera.distortion.clear();
    }
    return Finish(camera, path);
  }
  const YAML::Node plain = root["intrinsics"] ? root["intrinsics"] : root;
  const std::string where = root["intrinsics"] ? "intrinsics" : "";
  if (!plain.IsMap() || !plain["fx"])
    return Fail("no camera_matrix (OpenCV or ROS camera_info) and no fx/fy/cx/cy keys", path);
  GRASPKIT_TRY(camera.fx, Number(plain, "fx", where, path));
  GRASPKIT_TRY(camera.fy, Number(plain, "fy", where, path));
  GRASPKIT_TRY(camera.cx, Number(plain, "cx", where, path));
  GRASPKIT_TRY(camera.cy, Number(plain, "cy", where, path));
  camera.distortion.clear();
  if (plain["distortion"]) {
    GRASPKIT_TRY(camera.distortion, Numbers(plain["distortion"], "distortion", path));
  }
  if (plain["camera_model"] && plain["camera_model"].Scalar() == "fisheye") camera.model = CameraModel::kFisheye;
  return Finish(camera, path);
}

}  // namespace

Result<Camera> ReadCamera(const fs::path& path) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  const bool opencv = text.rfind("%YAML", 0) == 0 || text.find("opencv-matrix") != std::string::npos ||
                      text.rfind("<?xml", 0) == 0 || LowerExtension(path) == ".json";
  if (opencv) return ReadOpenCv(text, path);
  try {
    return ReadYaml(text, path);
  } catch (const YAML::Exception& e) {  // a map where a scalar is due: camera_matrix: 3 (found by fuzz/calib_files)
    return Fail(fmt::format("unexpected structure: {}", e.msg), path, fmt::format("line {}", e.mark.line + 1));
  }
}

std::string OpenCvCameraYaml(const Camera& camera, double rms_px) {
  cv::FileStorage storage(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  storage << "image_width" << camera.width << "image_height" << camera.height;
  storage << "camera_model" << CameraModelName(camera.model);
  storage << "camera_matrix" << cv::Mat(camera.K());
  storage << "distortion_coefficients" << camera.Distortion();
  if (rms_px >= 0) storage << "rms_reprojection_px" << rms_px;
  return storage.releaseAndGetString();
}

std::string RosCameraInfoYaml(const Camera& camera, const std::string& camera_name) {
  const cv::Size size(camera.width, camera.height);
  cv::Matx33d p;
  if (camera.model == CameraModel::kPinhole) {
    p = cv::getOptimalNewCameraMatrix(camera.K(), camera.Distortion(), size, 0.0);
  } else {
    cv::Mat out;
    cv::fisheye::estimateNewCameraMatrixForUndistortRectify(camera.K(), camera.Distortion(), size,
                                                            cv::Matx33d::eye(), out, 0.0);
    p = cv::Matx33d(out);
  }
  auto row = [](std::vector<double> v) { return fmt::format("[{}]", fmt::join(v, ", ")); };
  std::string out;
  out += fmt::format("image_width: {}\nimage_height: {}\ncamera_name: {}\n", camera.width, camera.height, camera_name);
  out += fmt::format("camera_matrix:\n  rows: 3\n  cols: 3\n  data: {}\n",
                     row({camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1}));
  out += fmt::format("distortion_model: {}\n", camera.model == CameraModel::kPinhole ? "plumb_bob" : "equidistant");
  out += fmt::format("distortion_coefficients:\n  rows: 1\n  cols: {}\n  data: {}\n", camera.distortion.size(),
                     row(camera.distortion));
  out += "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n";
  out += fmt::format("projection_matrix:\n  rows: 3\n  cols: 4\n  data: {}\n",
                     row({p(0, 0), 0, p(0, 2), 0, 0, p(1, 1), p(1, 2), 0, 0, 0, 1, 0}));
  return out;
}

}  // namespace graspkit::calib
