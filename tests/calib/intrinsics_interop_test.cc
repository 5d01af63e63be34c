// SPDX-License-Identifier: MIT
// Intrinsics on OpenCV's own chessboard photos, against OpenCV's calibrateCamera.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/camera_io.h"
#include "calib/intrinsics.h"
#include "tests/kit/test_kit.h"

namespace graspkit::calib {
namespace {

// What OpenCV's calibration sample does: classic detector, 11 x 11 sub-pixel search,
// calibrateCamera with the given flags. Returns the RMS it reports; `recomputed_rms` is
// the RMS of its returned parameters on the exact (double) board, with projectPoints.
double OpenCvSampleRms(const std::filesystem::path& dir, int flags, cv::Mat& k, double& recomputed_rms) {
  std::vector<std::vector<cv::Point3f>> object;  // float, as OpenCV requires
  std::vector<std::vector<cv::Point3d>> exact;   // the same board in double, as graspkit has it
  std::vector<std::vector<cv::Point2f>> image;
  cv::Size size;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("left", 0) != 0) continue;
    const cv::Mat gray = cv::imread(entry.path().string(), cv::IMREAD_GRAYSCALE);
    size = gray.size();
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(gray, cv::Size(9, 6), corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
      continue;
    cv::cornerSubPix(gray, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.0001));
    std::vector<cv::Point3f> points;
    std::vector<cv::Point3d> exact_points;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 9; ++j) {
        points.emplace_back(j * 0.025f, i * 0.025f, 0.0f);
        exact_points.emplace_back(j * 0.025, i * 0.025, 0.0);
      }
    object.push_back(points);
    exact.push_back(exact_points);
    image.push_back(corners);
  }
  cv::Mat d;
  std::vector<cv::Mat> rvecs, tvecs;
  const double rms = cv::calibrateCamera(object, image, size, k, d, rvecs, tvecs, flags);
  double sum = 0;
  size_t count = 0;
  for (size_t v = 0; v < object.size(); ++v) {
    std::vector<cv::Point2d> projected;
    cv::projectPoints(exact[v], rvecs[v], tvecs[v], k, d, projected);
    for (size_t j = 0; j < projected.size(); ++j) {
      const cv::Point2d e = projected[j] - cv::Point2d(image[v][j]);
      sum += e.dot(e);
      ++count;
    }
  }
  recomputed_rms = std::sqrt(sum / count);
  return rms;
}

struct FlagCase {
  bool zero_tangent;
  bool fix_k3;
  bool fix_aspect_ratio;
};

class LeftCamera : public ::testing::TestWithParam<FlagCase> {};

TEST_P(LeftCamera, RmsAtLeastAsGoodAsOpenCvWithTheSameFlags) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  IntrinsicsOptions options;
  options.images = data / "opencv-chessboard";
  options.glob = "left*";
  options.board = "chessboard:9x6:0.025";
  options.zero_tangent = GetParam().zero_tangent;
  options.fix_k3 = GetParam().fix_k3;
  options.fix_aspect_ratio = GetParam().fix_aspect_ratio;
  cv::Mat k;
  double opencv_recomputed_rms = 0;
  const double opencv_rms = OpenCvSampleRms(options.images, options.OpenCvFlags(), k, opencv_recomputed_rms);

  const Result<Report> report = RunIntrinsics(options);
  ASSERT_TRUE(report) << report.error().ToString();
  const auto& f = report->figures();
  EXPECT_EQ(f["images_with_board"], 13);
  // OpenCV only takes float board points; their rounding (~1e-9 m) moves its reported RMS
  // by ~1e-7 px. So: at least as good as the reported figure to 1e-6 px, and strictly at
  // least as good as OpenCV's parameters on the same (exact) board.
  EXPECT_LE(f["rms_reprojection_px"].get<double>(), opencv_rms + 1e-6);
  EXPECT_LE(f["rms_reprojection_px"].get<double>(), opencv_recomputed_rms + 1e-12);
  EXPECT_LT(f["rms_reprojection_px"].get<double>(), 0.5);
  EXPECT_NEAR(f["camera"]["fx"].get<double>(), k.at<double>(0, 0), 1.0);
  EXPECT_NEAR(f["camera"]["cy"].get<double>(), k.at<double>(1, 2), 1.0);
  EXPECT_GT(f["std_dev"]["fx"].get<double>(), 0.0);
  EXPECT_LT(f["std_dev"]["fx"].get<double>(), 10.0);
}

INSTANTIATE_TEST_SUITE_P(Flags, LeftCamera,
                         ::testing::Values(FlagCase{false, false, false}, FlagCase{true, true, false},
                                           FlagCase{false, false, true}));

TEST(IntrinsicsInterop, WrittenFilesReadBack) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  testing::TempDir tmp;
  IntrinsicsOptions options;
  options.images = data / "opencv-chessboard";
  options.glob = "right*";
  options.board = "chessboard:9x6:0.025";
  options.output = tmp / "camera.yaml";
  options.ros_output = tmp / "camera_info.yaml";
  const Result<Report> report = RunIntrinsics(options);
  ASSERT_TRUE(report) << report.error().ToString();
  for (const auto& path : {options.output, options.ros_output}) {
    const Result<Camera> camera = ReadCamera(path);
    ASSERT_TRUE(camera) << camera.error().ToString();
    EXPECT_EQ(camera->width, 640);
    EXPECT_EQ(camera->height, 480);
    EXPECT_DOUBLE_EQ(camera->fx, report->figures()["camera"]["fx"].get<double>());
    EXPECT_DOUBLE_EQ(camera->distortion[4], report->figures()["camera"]["distortion"][4].get<double>());
  }
  // A second run refuses to replace the files.
  const Result<Report> again = RunIntrinsics(options);
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().ToString(), options.output.string() + ": output exists (use --overwrite to replace it)");
}

}  // namespace
}  // namespace graspkit::calib
