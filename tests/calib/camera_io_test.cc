// SPDX-License-Identifier: MIT
#include "calib/camera_io.h"

#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit::calib {
namespace {

Camera SomeCamera(CameraModel model) {
  Camera c;
  c.model = model;
  c.width = 1280;
  c.height = 960;
  c.fx = 901.25;
  c.fy = 899.5;
  c.cx = 641.125;
  c.cy = 478.75;
  c.distortion = model == CameraModel::kPinhole ? std::vector<double>{-0.21, 0.05, 0.001, -0.0005, 0.01}
                                                : std::vector<double>{0.02, -0.01, 0.003, -0.001};
  return c;
}

void ExpectSame(const Camera& a, const Camera& b) {
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_DOUBLE_EQ(a.fx, b.fx);
  EXPECT_DOUBLE_EQ(a.fy, b.fy);
  EXPECT_DOUBLE_EQ(a.cx, b.cx);
  EXPECT_DOUBLE_EQ(a.cy, b.cy);
  ASSERT_EQ(a.distortion.size(), b.distortion.size());
  for (size_t k = 0; k < a.distortion.size(); ++k) EXPECT_DOUBLE_EQ(a.distortion[k], b.distortion[k]);
}

class CameraFiles : public ::testing::TestWithParam<CameraModel> {};

TEST_P(CameraFiles, OpenCvAndRosFilesRoundTrip) {
  testing::TempDir tmp;
  const Camera camera = SomeCamera(GetParam());
  testing::WriteText(tmp / "opencv.yaml", OpenCvCameraYaml(camera, 0.25));
  testing::WriteText(tmp / "ros.yaml", RosCameraInfoYaml(camera, "wrist"));
  for (const char* name : {"opencv.yaml", "ros.yaml"}) {
    const Result<Camera> back = ReadCamera(tmp / name);
    ASSERT_TRUE(back) << back.error().ToString();
    ExpectSame(camera, *back);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, CameraFiles, ::testing::Values(CameraModel::kPinhole, CameraModel::kFisheye));

TEST(CameraFiles, RosFileHasTheStandardKeys) {
  const std::string text = RosCameraInfoYaml(SomeCamera(CameraModel::kPinhole), "wrist");
  EXPECT_NE(text.find("camera_name: wrist\n"), std::string::npos);
  EXPECT_NE(text.find("distortion_model: plumb_bob\n"), std::string::npos);
  EXPECT_NE(text.find("camera_matrix:\n  rows: 3\n  cols: 3\n  data: [901.25, 0, 641.125, 0, 899.5, 478.75, 0, 0, 1]\n"),
            std::string::npos);
  EXPECT_NE(text.find("projection_matrix:\n  rows: 3\n  cols: 4\n"), std::string::npos);
}

TEST(CameraFiles, ReadsIndustrialCalibrationIntrinsics) {
  testing::TempDir tmp;
  testing::WriteText(tmp / "cal.yaml", "intrinsics:\n  fx: 1352.02747\n  fy: 1356.14287\n  cx: 789.67065\n  cy: 627.2995\n");
  const Result<Camera> camera = ReadCamera(tmp / "cal.yaml");
  ASSERT_TRUE(camera) << camera.error().ToString();
  EXPECT_DOUBLE_EQ(camera->fx, 1352.02747);
  EXPECT_EQ(camera->distortion, std::vector<double>(5, 0.0));
}

TEST(CameraFiles, OpenCvFileWithoutDistortionHasNone) {
  // Found by fuzz/calib_files: the missing coefficients were read through an empty Mat's
  // iterators, which divide by zero.
  testing::TempDir tmp;
  testing::WriteText(tmp / "c.json", R"({"camera_matrix": {"type_id": "opencv-matrix", "rows": 3, "cols": 3, "dt": "d",
                                        "data": [500, 0, 320, 0, 500, 240, 0, 0, 1]}})");
  const Result<Camera> camera = ReadCamera(tmp / "c.json");
  ASSERT_TRUE(camera) << camera.error().ToString();
  EXPECT_DOUBLE_EQ(camera->cx, 320);
  EXPECT_EQ(camera->distortion, std::vector<double>(5, 0.0));
}

TEST(CameraFiles, BadFilesNameTheFileAndTheProblem) {
  testing::TempDir tmp;
  auto error = [&](const std::string& text) {
    testing::WriteText(tmp / "c.yaml", text);
    const Result<Camera> camera = ReadCamera(tmp / "c.yaml");
    return camera ? std::string("no error") : camera.error().ToString();
  };
  const std::string path = (tmp / "c.yaml").string();
  EXPECT_EQ(error("fx: [1\n"), path + ":line 2: end of sequence flow not found");
  EXPECT_EQ(error("width: 3\n"), path + ": no camera_matrix (OpenCV or ROS camera_info) and no fx/fy/cx/cy keys");
  EXPECT_EQ(error("fx: 500\nfy: 500\ncx: 320\n"), path + ": missing key 'cy'");
  EXPECT_EQ(error("fx: abc\nfy: 500\ncx: 320\ncy: 240\n"), path + ":fx: 'abc' is not a number");
  EXPECT_EQ(error("fx: -5\nfy: 500\ncx: 320\ncy: 240\n"), path + ": focal lengths must be positive (fx -5, fy 500)");
  EXPECT_EQ(error("camera_matrix:\n  data: [1, 0, 0]\n"), path + ":camera_matrix.data: 3 values, expected 9");
  EXPECT_EQ(error("fx: 500\nfy: 500\ncx: 320\ncy: 240\ndistortion: [0.1, 0.2, 0, 0, 0, 0.3]\n"),
            path + ": 6 distortion coefficients given; the pinhole model has 5 (extra ones must be 0)");
  EXPECT_EQ(error("%YAML:1.0\n---\nimage_width: 3\n"), path + ": missing camera_matrix");
  // Found by fuzz/calib_files: OpenCV's FileStorage parser threw std::length_error on one
  // file and crashed on a garbled XML one (in CI's fuzz smoke run), so graspkit reads
  // OpenCV's files with yaml-cpp, tinyxml2 and nlohmann instead (each fuzz input is a choice
  // byte, then the file).
  const std::filesystem::path inputs = testing::SourceDir() / "tests/fuzz/calib_files";
  EXPECT_EQ(error(testing::ReadText(inputs / "crash-opencv-length-error").substr(1)).rfind(path + ":line ", 0), 0u);
  EXPECT_EQ(error(testing::ReadText(inputs / "crash-opencv-xml-segv").substr(1)).rfind(path + ":line 1: not well-formed XML", 0),
            0u)
      << error(testing::ReadText(inputs / "crash-opencv-xml-segv").substr(1));
  EXPECT_EQ(error("<?xml version=\"1.0\"?>\n<storage><fx>1</fx></storage>\n"),
            path + ": an OpenCV XML file has <opencv_storage> as its root");
  // Found by fuzz/calib_files: yaml-cpp throws on a subscript of a scalar.
  EXPECT_EQ(error("camera_matrix: 3\n"), path + ":line 1: unexpected structure: operator[] call on a scalar (key: \"data\")");
  // Found by fuzz/calib_files: OpenCV sized the matrix from a garbled "cols" before reading
  // it; the sizes are checked against the values given.
  EXPECT_EQ(error("%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: three\n   dt: d\n"
                  "   data: [ 1000., 0., 639.5, 0., 1000., 511.5, 0., 0., 1. ]\n"),
            path + ": camera_matrix must be an opencv-matrix with whole numbers rows and cols and a data list");
  EXPECT_EQ(error("%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 300000000\n   dt: d\n"
                  "   data: [ 1000., 0., 639.5, 0., 1000., 511.5, 0., 0., 1. ]\n"),
            path + ": camera_matrix is 3 x 300000000 with 9 values");
  EXPECT_EQ(error("camera_matrix:\n  data: [500, 0, 320, 0, 500, 240, 0, 0, 1]\ndistortion_model: [plumb_bob]\n"),
            path + ":distortion_model: distortion_model must be text");
  EXPECT_EQ(error("fx: 500\nfy: 500\ncx: 320\ncy: 240\ncamera_model: {fisheye: 1}\n"), "no error");
  EXPECT_EQ(ReadCamera(tmp / "absent.yaml").error().ToString(), (tmp / "absent.yaml").string() + ": file not found");
}

}  // namespace
}  // namespace graspkit::calib
