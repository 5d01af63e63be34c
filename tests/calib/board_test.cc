// SPDX-License-Identifier: MIT
#include "calib/board.h"

#include <gtest/gtest.h>
#include <opencv2/aruco/charuco.hpp>

#include "calib/board_render.h"
#include "calib/simulate.h"

#include <opencv2/core.hpp>

namespace graspkit::calib {
namespace {

TEST(BoardSpec, ParsesEveryKind) {
  Result<BoardSpec> chess = ParseBoardSpec("chessboard:9x6:0.025");
  ASSERT_TRUE(chess) << chess.error().ToString();
  EXPECT_EQ(chess->kind, BoardKind::kChessboard);
  EXPECT_EQ(chess->cols, 9);
  EXPECT_EQ(chess->rows, 6);
  EXPECT_DOUBLE_EQ(chess->square_m, 0.025);
  EXPECT_EQ(BoardPoints(*chess).size(), 54u);

  Result<BoardSpec> circles = ParseBoardSpec("circles:4x11:0.02:asymmetric");
  ASSERT_TRUE(circles);
  EXPECT_EQ(circles->kind, BoardKind::kAsymmetricCircles);
  EXPECT_DOUBLE_EQ(BoardPoints(*circles)[4 + 1].x(), 3 * 0.02);  // row 1 is shifted by one spacing

  Result<BoardSpec> charuco = ParseBoardSpec("charuco:5x7:0.036195:0.018256:DICT_6X6_250");
  ASSERT_TRUE(charuco);
  EXPECT_EQ(charuco->kind, BoardKind::kCharuco);
  EXPECT_EQ(charuco->dictionary, "DICT_6X6_250");
  EXPECT_EQ(BoardPoints(*charuco).size(), 24u);
}

TEST(BoardSpec, CharucoCornersMatchOpenCv) {
  const BoardSpec spec = *ParseBoardSpec("charuco:5x7:0.036195:0.018256:DICT_6X6_250");
  const auto board = cv::aruco::CharucoBoard::create(5, 7, 0.036195f, 0.018256f,
                                                     cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250));
  const std::vector<Eigen::Vector3d> points = BoardPoints(spec);
  ASSERT_EQ(points.size(), board->chessboardCorners.size());
  for (size_t k = 0; k < points.size(); ++k) {
    EXPECT_NEAR(points[k].x(), board->chessboardCorners[k].x, 1e-6);
    EXPECT_NEAR(points[k].y(), board->chessboardCorners[k].y, 1e-6);
  }
}

TEST(BoardSpec, BadSpecsSayWhatIsWrong) {
  const std::string forms =
      " (expected chessboard:COLSxROWS:SQUARE_M, circles:COLSxROWS:SPACING_M[:asymmetric], "
      "charuco:SQUARESXxSQUARESY:SQUARE_M:MARKER_M:DICT_NAME or modified-circles:COLSxROWS:SPACING_M)";
  auto message = [](const std::string& spec) { return ParseBoardSpec(spec).error().ToString(); };
  EXPECT_EQ(message("checkers:9x6:0.025"), "board spec 'checkers:9x6:0.025': unknown board kind 'checkers'" + forms);
  EXPECT_EQ(message("chessboard:9x6"), "board spec 'chessboard:9x6': 2 fields, a chessboard spec has 3" + forms);
  EXPECT_EQ(message("chessboard:9by6:0.025"), "board spec 'chessboard:9by6:0.025': size '9by6' is not COLSxROWS" + forms);
  EXPECT_EQ(message("chessboard:9x6:-1"),
            "board spec 'chessboard:9x6:-1': '-1' is not a positive length in metres" + forms);
  EXPECT_EQ(message("chessboard:9x6:25mm"),
            "board spec 'chessboard:9x6:25mm': '25mm' is not a positive length in metres" + forms);
  EXPECT_EQ(message("circles:4x11:0.02:skewed"),
            "board spec 'circles:4x11:0.02:skewed': unknown circles option 'skewed'" + forms);
  EXPECT_EQ(message("charuco:5x7:0.036:0.018:DICT_9X9_1"),
            "board spec 'charuco:5x7:0.036:0.018:DICT_9X9_1': unknown dictionary 'DICT_9X9_1'" + forms);
  EXPECT_EQ(message("charuco:5x7:0.036:0.04:DICT_6X6_250"),
            "board spec 'charuco:5x7:0.036:0.04:DICT_6X6_250': the marker must be smaller than the square" + forms);
  EXPECT_EQ(message("charuco:20x20:0.036:0.018:DICT_4X4_50"),
            "board spec 'charuco:20x20:0.036:0.018:DICT_4X4_50': 20x20 needs 200 markers, DICT_4X4_50 has 50" + forms);
}

// Renders each kind of board at a tilted pose and checks the detector returns every
// corner within a fraction of a pixel of its true projection.
class DetectRendered : public ::testing::TestWithParam<std::string> {};

TEST_P(DetectRendered, FindsEveryCornerWhereItProjects) {
  const BoardSpec spec = *ParseBoardSpec(GetParam());
  Camera camera;
  camera.width = 800;
  camera.height = 600;
  camera.fx = camera.fy = 700;
  camera.cx = 399.5;
  camera.cy = 299.5;
  camera.distortion = {-0.1, 0.02, 0, 0, 0};
  const std::vector<Eigen::Vector3d> points = BoardPoints(spec);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : points) centre += p / points.size();
  const Rigid camera_from_board = MakeRigid(AxisAngle({1, 0.3, 0.1}, 0.35), Eigen::Vector3d(0, 0, 0.45)) *
                                  MakeRigid(Eigen::Matrix3d::Identity(), -centre);
  const BoardTexture texture = DrawBoard(spec, 4000);
  const cv::Mat image = RenderView(texture, camera, camera_from_board);
  const BoardObservation found = DetectBoard(spec, image);
  ASSERT_EQ(found.size(), points.size());
  std::vector<Eigen::Vector3d> p_in_camera;
  for (int id : found.ids) p_in_camera.push_back(camera_from_board * points[id]);
  const std::vector<Eigen::Vector2d> expected = camera.Project(p_in_camera);
  double worst = 0;
  for (size_t k = 0; k < found.size(); ++k) worst = std::max(worst, (found.pixels[k] - expected[k]).norm());
  EXPECT_LT(worst, 0.25) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Kinds, DetectRendered,
                         ::testing::Values("chessboard:9x6:0.025", "circles:7x5:0.03", "circles:4x11:0.015:asymmetric",
                                           "charuco:5x7:0.036195:0.018256:DICT_6X6_250"));

}  // namespace
}  // namespace graspkit::calib

namespace graspkit::calib {
namespace {

// Issue 18: industrial_calibration's modified circle grid. Its ids follow the big dot
// whatever way the board is turned in the image, so the grid's orientation is never
// ambiguous (a plain symmetric grid takes whatever order OpenCV finds).
TEST(ModifiedCircleGrid, IdsFollowTheBigDotInEveryViewWhicheverWayItIsTurned) {
  SimulationOptions o;
  o.board = "modified-circles:10x10:0.0254";
  o.camera.width = 640, o.camera.height = 480, o.camera.fx = o.camera.fy = 550, o.camera.cx = 320, o.camera.cy = 240;
  o.poses = 8;
  o.pixel_noise_px = 0;
  o.rot_noise_deg = o.trans_noise_mm = 0;
  const Simulation sim = *Simulate(o);
  ASSERT_EQ(sim.board.kind, BoardKind::kModifiedCircles);
  EXPECT_TRUE(BoardFacesPlusZ(sim.board.kind));
  const BoardTexture texture = DrawBoard(sim.board, 2.0 * o.camera.fx / 0.4);
  int found = 0;
  for (size_t i = 0; i < sim.problem.views.size(); ++i) {
    const cv::Mat image = RenderView(texture, o.camera, sim.seen_camera_from_target[i]);
    const BoardObservation seen = DetectBoard(sim.board, image);
    if (seen.empty()) continue;
    ++found;
    ASSERT_EQ(seen.size(), 100u);
    const BoardObservation& truth = sim.problem.views[i].corners;
    double worst = 0;
    for (size_t k = 0; k < seen.size(); ++k) worst = std::max(worst, (seen.pixels[k] - truth.pixels[seen.ids[k]]).norm());
    EXPECT_LT(worst, 1.0) << "view " << i;  // a wrong order would be a spacing (20+ px) off
    // Turned half a turn in the image: the ids still start at the big dot.
    cv::Mat turned;
    cv::rotate(image, turned, cv::ROTATE_180);
    const BoardObservation rotated = DetectBoard(sim.board, turned);
    ASSERT_EQ(rotated.size(), 100u) << "view " << i;
    const Eigen::Vector2d expected(o.camera.width - 1 - truth.pixels[0].x(), o.camera.height - 1 - truth.pixels[0].y());
    EXPECT_LT((rotated.pixels[0] - expected).norm(), 1.0) << "view " << i;
  }
  EXPECT_GE(found, 7);
}

TEST(ModifiedCircleGrid, SpecParsesAndPointsStartAtTheOrigin) {
  const Result<BoardSpec> spec = ParseBoardSpec("modified-circles:10x8:0.0254");
  ASSERT_TRUE(spec) << spec.error().ToString();
  EXPECT_EQ(spec->cols, 10);
  EXPECT_EQ(spec->rows, 8);
  const std::vector<Eigen::Vector3d> points = BoardPoints(*spec);
  ASSERT_EQ(points.size(), 80u);
  EXPECT_EQ(points[0], Eigen::Vector3d::Zero());
  EXPECT_NEAR(points[1].x(), 0.0254, 1e-12);   // +x along the big dot's row
  EXPECT_NEAR(points[10].y(), 0.0254, 1e-12);  // +y along its column
  EXPECT_FALSE(ParseBoardSpec("modified-circles:10x10"));
}

}  // namespace
}  // namespace graspkit::calib
