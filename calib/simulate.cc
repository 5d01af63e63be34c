// SPDX-License-Identifier: MIT
#include "calib/simulate.h"

#include <cmath>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "calib/board_render.h"
#include "calib/camera_io.h"
#include "calib/corners_io.h"
#include "calib/transform_io.h"

#include "core/files.h"
#include "core/image_codecs.h"
#include "core/random.h"

namespace graspkit::calib {
namespace {

Eigen::Vector3d RandomUnit(RandomStream& random) {
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(random.Normal(), random.Normal(), random.Normal());
  } while (v.norm() < 1e-6);
  return v.normalized();
}

// Perturbs by a rotation vector and a translation with N(0, sigma) components.
Rigid Perturb(const Rigid& pose, double rot_deg, double trans_mm, RandomStream& random) {
  const double r = rot_deg * M_PI / 180.0, t = trans_mm * 1e-3;
  const Eigen::Vector3d w(random.Normal(0, r), random.Normal(0, r), random.Normal(0, r));
  const Eigen::Matrix3d dr = w.norm() > 0 ? AxisAngle(w, w.norm()) : Eigen::Matrix3d::Identity();
  return MakeRigid(dr * pose.rotation(), pose.translation() + Eigen::Vector3d(random.Normal(0, t), random.Normal(0, t), random.Normal(0, t)));
}

// A camera pose looking at the board centre (camera_from_target).
Rigid RandomView(const Eigen::Vector3d& centre, RandomStream& random) {
  const double distance = random.Uniform(0.4, 0.7);
  const double tilt = random.Uniform(0.0, 40.0) * M_PI / 180.0;
  const double azimuth = random.Uniform(-M_PI, M_PI);
  const double roll = random.Uniform(-60.0, 60.0) * M_PI / 180.0;
  // OpenCV's board frame has z into the board, so the camera sits on the -z side.
  const Eigen::Vector3d position =
      centre + distance * Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), -std::cos(tilt));
  const Eigen::Vector3d z = (centre - position).normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(z) * z;
  x = AxisAngle(z, roll) * x.normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d target_from_camera_rotation;
  target_from_camera_rotation << x, y, z;
  // Pan and tilt the camera off the board so that the board moves across the image (a
  // board always at the image centre leaves rotation and translation hard to separate).
  const Eigen::Matrix3d off_centre = AxisAngle(Eigen::Vector3d::UnitX(), random.Uniform(-15, 15) * M_PI / 180) *
                                     AxisAngle(Eigen::Vector3d::UnitY(), random.Uniform(-20, 20) * M_PI / 180);
  return MakeRigid(target_from_camera_rotation * off_centre, position).inverse();
}

bool AllInImage(const Camera& camera, const std::vector<Eigen::Vector3d>& board, const Rigid& camera_from_target) {
  std::vector<Eigen::Vector3d> p;
  for (const Eigen::Vector3d& q : board) p.push_back(camera_from_target * q);
  for (const Eigen::Vector3d& q : p)
    if (q.z() <= 0.05) return false;
  const double margin = 20;
  for (const Eigen::Vector2d& px : camera.Project(p))
    if (px.x() < margin || px.y() < margin || px.x() > camera.width - 1 - margin || px.y() > camera.height - 1 - margin)
      return false;
  return true;
}

}  // namespace

Camera SimulationOptions::DefaultCamera() {
  Camera camera;
  camera.width = 1280;
  camera.height = 1024;
  camera.fx = camera.fy = 1000;
  camera.cx = 639.5;
  camera.cy = 511.5;
  return camera;
}

Status SimulationOptions::Validate() const {
  if (poses < 3) return Fail(fmt::format("poses is {}; it must be at least 3", poses));
  for (auto [name, value] : {std::pair{"rot_noise_deg", rot_noise_deg}, {"trans_noise_mm", trans_noise_mm},
                             {"pixel_noise_px", pixel_noise_px}, {"outlier_rot_deg", outlier_rot_deg},
                             {"outlier_trans_mm", outlier_trans_mm}})
    if (!(value >= 0)) return Fail(fmt::format("{} is {}; it must be at least 0", name, value));
  if (!(outliers >= 0 && outliers <= 0.5)) return Fail(fmt::format("outliers is {}; it must be in [0, 0.5]", outliers));
  if (camera.width <= 0 || camera.height <= 0) return Fail("camera has no image size");
  if (!(board_print_scale > 0))
    return Fail(fmt::format("board_print_scale is {}; it must be positive", board_print_scale));
  return {};
}

Result<Simulation> Simulate(const SimulationOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  Simulation sim;
  GRASPKIT_TRY(sim.board, ParseBoardSpec(options.board));
  const std::vector<Eigen::Vector3d> spec_board = BoardPoints(sim.board);
  std::vector<Eigen::Vector3d> board = spec_board;  // as printed
  for (Eigen::Vector3d& p : board) p *= options.board_print_scale;
  // Views are set up in OpenCV's board frame (z into the board); a board whose frame has
  // z out of its face is that frame turned half a turn about x.
  const Rigid flip = BoardFacesPlusZ(sim.board.kind) ? MakeRigid(AxisAngle(Eigen::Vector3d::UnitX(), M_PI),
                                                                 Eigen::Vector3d::Zero())
                                                     : Rigid::Identity();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : board) centre += flip * p / static_cast<double>(board.size());

  RandomStream random(options.seed, "calib-simulate");
  const bool in_hand = options.setup == Setup::kEyeInHand;
  if (in_hand) {
    const Eigen::Vector3d t(random.Uniform(0.05, 0.15), random.Uniform(0.05, 0.15), random.Uniform(0.05, 0.15));
    sim.true_x = MakeRigid(AxisAngle(RandomUnit(random), random.Uniform(10, 50) * M_PI / 180), t);
    // Board flat on the table, 0.6 m in front of the base, its z axis down into the table.
    sim.true_b = MakeRigid(AxisAngle(Eigen::Vector3d::UnitX(), M_PI), Eigen::Vector3d(0.6, -0.1, 0.0)) *
                 MakeRigid(Eigen::Matrix3d::Identity(), -centre);
  } else {
    // Camera 1.2 m up looking down (optical z = -base z), board on the flange 10 cm out.
    sim.true_x = MakeRigid(AxisAngle(Eigen::Vector3d::UnitX(), M_PI) * AxisAngle(RandomUnit(random), random.Uniform(0, 10) * M_PI / 180),
                           Eigen::Vector3d(0.5, random.Uniform(-0.1, 0.1), 1.2));
    sim.true_b = MakeRigid(AxisAngle(RandomUnit(random), random.Uniform(10, 40) * M_PI / 180), Eigen::Vector3d(0.0, 0.02, 0.1)) *
                 MakeRigid(Eigen::Matrix3d::Identity(), -centre);
  }
  sim.true_b = sim.true_b * flip;
  sim.problem.setup = options.setup;
  sim.problem.camera = options.camera;
  sim.problem.board = spec_board;
  const int outlier_count = static_cast<int>(std::lround(options.outliers * options.poses));
  for (int i = 0; i < options.poses; ++i) {
    Rigid camera_from_target;
    for (int attempt = 0;; ++attempt) {
      camera_from_target = RandomView(centre, random) * flip;
      if (AllInImage(options.camera, board, camera_from_target)) break;
      if (attempt > 1000) return Fail("cannot place the board inside the image; use a smaller board");
    }
    // P_i = X C_i B^-1, and base_from_gripper is P_i (eye-to-hand) or its inverse.
    const Rigid p = sim.true_x * camera_from_target * sim.true_b.inverse();
    const Rigid base_from_gripper = in_hand ? p.inverse() : p;
    Rigid reported = Perturb(base_from_gripper, options.rot_noise_deg, options.trans_noise_mm, random);
    const bool outlier = i < outlier_count;
    if (outlier)
      reported = MakeRigid(AxisAngle(RandomUnit(random), options.outlier_rot_deg * M_PI / 180) * reported.rotation(),
                           reported.translation() + RandomUnit(random) * options.outlier_trans_mm * 1e-3);
    const Rigid seen = Perturb(camera_from_target, options.rot_noise_deg, options.trans_noise_mm, random);
    std::vector<Eigen::Vector3d> p_in_camera;
    for (const Eigen::Vector3d& q : board) p_in_camera.push_back(seen * q);
    HandEyeView view;
    view.name = std::to_string(i);
    view.base_from_gripper = reported;
    for (const Eigen::Vector2d& px : options.camera.Project(p_in_camera)) {
      view.corners.ids.push_back(static_cast<int>(view.corners.pixels.size()));
      view.corners.pixels.push_back(px + Eigen::Vector2d(random.Normal(0, options.pixel_noise_px),
                                                         random.Normal(0, options.pixel_noise_px)));
    }
    sim.problem.views.push_back(std::move(view));
    sim.true_base_from_gripper.push_back(base_from_gripper);
    sim.true_camera_from_target.push_back(camera_from_target);
    sim.seen_camera_from_target.push_back(seen);
    sim.outlier.push_back(outlier);
  }
  // Outliers first made them easy to place; shuffle so they are not always poses 0..k.
  for (int i = options.poses - 1; i > 0; --i) {
    const int j = static_cast<int>(random.UniformInt(0, i));
    std::swap(sim.problem.views[i], sim.problem.views[j]);
    std::swap(sim.true_base_from_gripper[i], sim.true_base_from_gripper[j]);
    std::swap(sim.true_camera_from_target[i], sim.true_camera_from_target[j]);
    std::swap(sim.seen_camera_from_target[i], sim.seen_camera_from_target[j]);
    std::vector<bool>::swap(sim.outlier[i], sim.outlier[j]);
  }
  for (int i = 0; i < options.poses; ++i) sim.problem.views[i].name = std::to_string(i);
  return sim;
}

namespace {

std::string PoseYaml(const Rigid& pose) {
  const Eigen::Vector3d t = pose.translation();
  const Eigen::Quaterniond q = CanonicalQuaternion(pose.rotation());
  return fmt::format("x: {}\ny: {}\nz: {}\nqx: {}\nqy: {}\nqz: {}\nqw: {}\n", t.x(), t.y(), t.z(), q.x(), q.y(), q.z(),
                     q.w());
}

}  // namespace

Result<Report> RunSimulate(const SimulationOptions& options) {
  if (options.out.empty()) return Fail("out is empty; give the output folder");
  GRASPKIT_TRY(const Simulation sim, Simulate(options));
  GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(options.out, options.overwrite));
  GRASPKIT_RETURN_IF_ERROR(output.MakeDirectory());
  const std::filesystem::path dir = output.staging();
  Views views;
  views.image_size = cv::Size(options.camera.width, options.camera.height);
  std::vector<std::string> outliers;
  for (size_t i = 0; i < sim.problem.views.size(); ++i) {
    const HandEyeView& view = sim.problem.views[i];
    GRASPKIT_RETURN_IF_ERROR(WriteFile(dir / "poses" / (view.name + ".yaml"), PoseYaml(view.base_from_gripper)));
    views.views.push_back(View{view.name, {}, view.corners});
    if (sim.outlier[i]) outliers.push_back(view.name);
  }
  GRASPKIT_RETURN_IF_ERROR(WriteFile(dir / "corners.json", CornersJson(sim.board, views)));
  GRASPKIT_RETURN_IF_ERROR(WriteFile(dir / "camera.yaml", OpenCvCameraYaml(options.camera)));
  if (options.render) {
    BoardTexture texture = DrawBoard(sim.board, 2.0 * options.camera.fx / 0.4);
    // A board printed at another scale: the texture's pixels cover that much less board.
    texture.texture_from_board = texture.texture_from_board * Eigen::Vector3d(1 / options.board_print_scale,
                                                                              1 / options.board_print_scale, 1)
                                                                  .asDiagonal();
    std::filesystem::create_directories(dir / "images");
    std::vector<bool> written(sim.problem.views.size(), false);
    tbb::parallel_for(size_t{0}, sim.problem.views.size(), [&](size_t i) {
      const cv::Mat image = RenderView(texture, options.camera, sim.seen_camera_from_target[i]);
      written[i] = WriteImage((dir / "images" / (sim.problem.views[i].name + ".png")).string(), image);
    });
    for (size_t i = 0; i < written.size(); ++i)
      if (!written[i]) return Fail("cannot write image", dir / "images" / (sim.problem.views[i].name + ".png"));
  }
  const bool in_hand = options.setup == Setup::kEyeInHand;
  const std::string x_name = in_hand ? "gripper_from_camera" : "base_from_camera";
  const std::string b_name = in_hand ? "base_from_target" : "gripper_from_target";
  nlohmann::ordered_json truth;
  truth["setup"] = SetupName(options.setup);
  truth["board"] = sim.board.text;
  truth["board_print_scale"] = options.board_print_scale;
  truth[x_name] = TransformJson(sim.true_x, in_hand ? "gripper" : "base", "camera");
  truth[b_name] = TransformJson(sim.true_b, in_hand ? "base" : "gripper", "target");
  truth["outlier_poses"] = outliers;
  truth["noise"] = {{"rot_noise_deg", options.rot_noise_deg},     {"trans_noise_mm", options.trans_noise_mm},
                    {"pixel_noise_px", options.pixel_noise_px},   {"outliers", options.outliers},
                    {"outlier_rot_deg", options.outlier_rot_deg}, {"outlier_trans_mm", options.outlier_trans_mm},
                    {"seed", options.seed}};
  GRASPKIT_RETURN_IF_ERROR(WriteFile(dir / "truth.yaml", JsonToYaml(truth)));
  GRASPKIT_RETURN_IF_ERROR(output.Commit());

  Report report;
  report.figures() = truth;
  report.figures()["poses"] = options.poses;
  report.figures()["out"] = options.out.string();
  report.text() = fmt::format(
      "{} poses ({} outliers) of a {} {} set written to {}: poses/ (base_from_gripper, m, xyzw), corners.json, "
      "camera.yaml, truth.yaml{}\n",
      options.poses, outliers.size(), SetupName(options.setup), sim.board.text, options.out.string(),
      options.render ? ", images/" : "");
  return report;
}

}  // namespace graspkit::calib
