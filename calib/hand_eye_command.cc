// SPDX-License-Identifier: MIT
#include "calib/hand_eye_command.h"

#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "calib/camera_io.h"
#include "calib/corners_io.h"
#include "calib/output.h"
#include "calib/transform_io.h"
#include "calib/views.h"

namespace graspkit::calib {
namespace {

namespace fs = std::filesystem;

// Pairs each image (or target pose) with its robot pose: by name when every pose is
// named, otherwise by order (then the counts must agree).
template <typename Item, typename NameOf>
Result<std::vector<std::pair<const NamedPose*, const Item*>>> Match(const PoseSet& poses, const fs::path& pose_path,
                                                                   const std::vector<Item>& items, const fs::path& item_path,
                                                                   const std::string& what, NameOf name_of,
                                                                   bool items_named) {
  std::vector<std::pair<const NamedPose*, const Item*>> out;
  if (poses.named && items_named) {
    std::map<std::string, const NamedPose*> by_name;
    for (const NamedPose& p : poses.poses) {
      if (!by_name.emplace(p.name, &p).second) return Fail(fmt::format("two poses are named '{}'", p.name), pose_path);
    }
    std::set<std::string> matched;
    for (const Item& item : items) {
      const auto it = by_name.find(name_of(item));
      if (it == by_name.end())
        return Fail(fmt::format("{} '{}' has no robot pose of the same name in {}", what, name_of(item), pose_path.string()),
                    item_path);
      matched.insert(it->first);
      out.emplace_back(it->second, &item);
    }
    for (const NamedPose& p : poses.poses)
      if (!matched.count(p.name))
        return Fail(fmt::format("robot pose '{}' has no {} of the same name in {}", p.name, what, item_path.string()),
                    pose_path);
    return out;
  }
  if (poses.poses.size() != items.size())
    return Fail(fmt::format("mismatched pose/{} counts: {} robot poses in {}, {} {}s in {} (unnamed poses are matched "
                            "by order)",
                            what, poses.poses.size(), pose_path.string(), items.size(), what, item_path.string()),
                pose_path);
  for (size_t k = 0; k < items.size(); ++k) out.emplace_back(&poses.poses[k], &items[k]);
  return out;
}

nlohmann::ordered_json CameraJson(const Camera& c) {
  return {{"model", CameraModelName(c.model)}, {"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx}, {"cy", c.cy},
          {"distortion", c.distortion}};
}

}  // namespace

Status HandEyeOptions::Validate() const {
  GRASPKIT_RETURN_IF_ERROR(solve.Validate());
  if (poses.empty()) return Fail("poses is empty; give the robot pose file or folder");
  if (!images.empty() + !corners.empty() + !target_poses.empty() != 1)
    return Fail("give exactly one of images, corners and target_poses");
  if (!images.empty() && board.empty()) return Fail("board is empty; images need a board spec");
  if (target_poses.empty() && intrinsics.empty()) return Fail("intrinsics is empty; images and corners need a camera file");
  for (const std::string* f : {&base_frame, &gripper_frame, &camera_frame, &target_frame})
    if (f->empty() || f->find(' ') != std::string::npos) return Fail(fmt::format("frame name '{}' is empty or has a space", *f));
  return {};
}

Result<HandEyeProblem> LoadHandEyeProblem(const HandEyeOptions& options, std::vector<std::string>& warnings) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  HandEyeProblem problem;
  problem.setup = options.setup;
  GRASPKIT_TRY(const PoseSet robot, ReadPoses(options.poses, options.pose_format));
  warnings.insert(warnings.end(), robot.warnings.begin(), robot.warnings.end());
  if (!options.target_poses.empty()) {
    GRASPKIT_TRY(const PoseSet targets, ReadPoses(options.target_poses, options.target_format));
    warnings.insert(warnings.end(), targets.warnings.begin(), targets.warnings.end());
    GRASPKIT_TRY(const auto pairs, Match(robot, options.poses, targets.poses, options.target_poses, "target pose",
                                         [](const NamedPose& p) { return p.name; }, targets.named));
    for (const auto& [pose, target] : pairs)
      problem.views.push_back({pose->name.empty() ? target->name : pose->name, pose->parent_from_child, {},
                               target->parent_from_child});
    return problem;
  }
  GRASPKIT_TRY(problem.camera, ReadCamera(options.intrinsics));
  BoardSpec board;
  Views views;
  fs::path source = options.images;
  if (!options.corners.empty()) {
    GRASPKIT_TRY(CornerFile file, ReadCorners(options.corners));
    if (!options.board.empty() && options.board != file.board.text)
      return Fail(fmt::format("the file's board {} differs from the board given, {}", file.board.text, options.board),
                  options.corners);
    board = file.board;
    views = std::move(file.views);
    source = options.corners;
  } else {
    GRASPKIT_TRY(board, ParseBoardSpec(options.board));
    GRASPKIT_TRY(views, DetectViews(options.images, board, options.glob));
  }
  if (problem.camera.width > 0 && views.image_size.width > 0 &&
      (problem.camera.width != views.image_size.width || problem.camera.height != views.image_size.height))
    return Fail(fmt::format("the camera file is for {} x {} images; the photos in {} are {} x {}", problem.camera.width,
                            problem.camera.height, source.string(), views.image_size.width, views.image_size.height),
                options.intrinsics);
  problem.board = BoardPoints(board);
  const char* what = options.corners.empty() ? "image" : "view";
  GRASPKIT_TRY(const auto pairs, Match(robot, options.poses, views.views, source, what,
                                       [](const View& v) { return v.name; }, true));
  std::vector<std::string> missing;
  for (const auto& [pose, view] : pairs) {
    if (view->corners.empty()) {
      missing.push_back(options.corners.empty() ? view->image.filename().string() : view->name);
      warnings.push_back(fmt::format("{} {}: board not found; pose skipped", what, missing.back()));
      continue;
    }
    problem.views.push_back({view->name, pose->parent_from_child, view->corners, std::nullopt});
  }
  if (problem.views.size() < 3) {
    if (missing.size() > 8) missing.resize(8), missing.push_back("...");
    return Fail(fmt::format("board {} found in {} of {} {}s; hand-eye calibration needs at least 3{}", board.text,
                            problem.views.size(), views.views.size(), what,
                            missing.empty() ? "" : fmt::format(" (not found in {})", fmt::join(missing, ", "))),
                source);
  }
  return problem;
}

Result<Report> RunHandEye(const HandEyeOptions& options) {
  std::vector<std::string> warnings;
  GRASPKIT_TRY(const HandEyeProblem problem, LoadHandEyeProblem(options, warnings));
  GRASPKIT_TRY(const HandEyeSolution s, SolveHandEye(problem, options.solve));
  const bool in_hand = options.setup == Setup::kEyeInHand;
  const std::string& parent = in_hand ? options.gripper_frame : options.base_frame;
  const std::string& other = in_hand ? options.base_frame : options.gripper_frame;
  const std::string x_name = parent + "_from_" + options.camera_frame;
  const std::string b_name = other + "_from_" + options.target_frame;

  Report report;
  auto& f = report.figures();
  f["setup"] = SetupName(options.setup);
  f["poses"] = problem.views.size();
  f["poses_used"] = s.poses_used;
  f["transform"] = x_name;
  f[x_name] = TransformJson(s.x, parent, options.camera_frame);
  f[b_name] = TransformJson(s.b, other, options.target_frame);
  if (s.std_translation_mm) {
    f["std_translation_mm"] = {s.std_translation_mm->x(), s.std_translation_mm->y(), s.std_translation_mm->z()};
    f["std_rotation_deg"] = {s.std_rotation_deg->x(), s.std_rotation_deg->y(), s.std_rotation_deg->z()};
  } else {
    f["std_translation_mm"] = nullptr;
    f["std_rotation_deg"] = nullptr;
  }
  f["std_frame"] = fmt::format("along / about the {} axes", parent);
  auto vector_or_null = [](const std::optional<Eigen::Vector3d>& v) {
    return v ? nlohmann::ordered_json{v->x(), v->y(), v->z()} : nlohmann::ordered_json(nullptr);
  };
  f["uncertainty"] = {{"stated", "per axis, the larger of the covariance's and the bootstrap's"},
                      {"covariance_std_translation_mm", vector_or_null(s.covariance_std_translation_mm)},
                      {"covariance_std_rotation_deg", vector_or_null(s.covariance_std_rotation_deg)},
                      {"bootstrap_std_translation_mm", vector_or_null(s.bootstrap_std_translation_mm)},
                      {"bootstrap_std_rotation_deg", vector_or_null(s.bootstrap_std_rotation_deg)},
                      {"bootstrap_resamples", s.bootstrap_resamples}};
  auto held_out_json = [&](const HeldOutFigures& h) {
    if (!h.computed) return nlohmann::ordered_json(nullptr);
    nlohmann::ordered_json j;
    j["rms_reprojection_px"] = h.rms_px >= 0 ? nlohmann::ordered_json(h.rms_px) : nlohmann::ordered_json(nullptr);
    j["pnp_consistency"] = {{"mean_mm", h.pnp_mean_mm}, {"mean_deg", h.pnp_mean_deg}, {"max_mm", h.pnp_max_mm},
                            {"max_deg", h.pnp_max_deg}};
    j["method"] = "leave-one-out over the poses, warm-started from the full solution";
    return j;
  };
  f["held_out"] = held_out_json(s.held_out);
  nlohmann::ordered_json selection = {{"model", s.noise_model}, {"selected_by_held_out", s.noise_selected},
                                      {"reason", s.noise_reason}};
  selection["candidates"] = nlohmann::ordered_json::array();
  for (const NoiseCandidate& c : s.noise_candidates) {
    const Eigen::Vector3d ct = c.x.translation() * 1000;
    const Eigen::Quaterniond cq = CanonicalQuaternion(c.x.rotation());
    selection["candidates"].push_back({{"model", c.model},
                                       {"held_out_score_deg", c.score_deg},
                                       {"held_out_score_mm", c.score_mm},
                                       {"held_out_score_px", c.score_px},
                                       {"held_out", held_out_json(c.held_out)},
                                       {"rms_reprojection_px", c.rms_px},
                                       {"translation_mm", {ct.x(), ct.y(), ct.z()}},
                                       {"quaternion_xyzw", {cq.x(), cq.y(), cq.z(), cq.w()}},
                                       {"std_translation_mm", vector_or_null(c.std_translation_mm)},
                                       {"std_rotation_deg", vector_or_null(c.std_rotation_deg)}});
  }
  f["noise_selection"] = selection;
  if (s.board_scale > 0) {
    nlohmann::ordered_json scale = {{"estimate", s.board_scale},
                                    {"std", s.board_scale_std ? nlohmann::ordered_json(*s.board_scale_std) : nullptr},
                                    {"refined", s.before_board_scale.has_value()},
                                    {"applied", s.board_scale_applied}};
    if (s.before_board_scale) {
      const HandEyeSolution::BeforeScale& b = *s.before_board_scale;
      scale["before"] = {{"rms_reprojection_px", b.rms_px},
                         {"held_out_rms_reprojection_px", b.held_out_rms_px},
                         {"held_out_pnp_mean_mm", b.held_out_pnp_mean_mm},
                         {"held_out_pnp_mean_deg", b.held_out_pnp_mean_deg},
                         {"translation_change_mm", TranslationErrorMm(b.x, s.x)},
                         {"rotation_change_deg", RotationErrorDeg(b.x, s.x)}};
    }
    f["board_scale"] = scale;
  }
  if (s.corners_used) {
    f["rms_reprojection_px"] = s.rms_px;
    f["rms_reprojection_all_poses_px"] = s.rms_all_px;
  } else {
    f["rms_pose_mm"] = s.rms_pose_mm;
    f["rms_pose_deg"] = s.rms_pose_deg;
  }
  f["pnp_consistency"] = {{"mean_mm", s.pnp_mean_mm}, {"mean_deg", s.pnp_mean_deg}, {"max_mm", s.pnp_max_mm},
                          {"max_deg", s.pnp_max_deg}};
  f["loss"] = {{"kind", LossName(options.solve.loss)}, {"scale", s.loss_scale},
               {"automatic_scale", options.solve.loss_scale <= 0}, {"unit", s.corners_used ? "px" : "sigma"}};
  f["noise"] = {{"model", s.robot_rot_deg > 0 ? "robot-noise" : "reprojection"},
                {"pixel_px", s.pixel_noise_px},
                {"robot_rot_deg", s.robot_rot_deg},
                {"robot_trans_mm", s.robot_trans_mm},
                {"camera_rot_deg", s.camera_rot_deg},
                {"camera_trans_mm", s.camera_trans_mm}};
  f["start"] = {{"method", s.start_method}, {"median_error", s.start_median_error}};
  f["closed_form_starts"] = nlohmann::ordered_json::array();
  for (const HandEyeStart& start : s.starts) {
    nlohmann::ordered_json item = {{"method", start.method}, {"valid", start.valid}};
    if (start.valid) {
      item["median_error"] = start.median_error;
      item["rms_error"] = start.rms_error;
    }
    f["closed_form_starts"].push_back(item);
  }
  f["per_pose"] = nlohmann::ordered_json::array();
  f["outliers"] = nlohmann::ordered_json::array();
  for (const PoseError& e : s.per_pose) {
    nlohmann::ordered_json item = {{"name", e.name}};
    if (s.corners_used) {
      item["corners"] = e.corners;
      item["rms_px"] = e.rms_px;
    }
    item["pnp_mm"] = e.pnp_mm;
    item["pnp_deg"] = e.pnp_deg;
    item["outlier"] = e.outlier;
    item["used"] = e.used;
    if (e.held_out_mm >= 0) {
      if (s.corners_used) item["held_out_px"] = e.held_out_px;
      item["held_out_mm"] = e.held_out_mm;
      item["held_out_deg"] = e.held_out_deg;
    }
    if (s.corners_used) {  // u, v, du, dv to 0.001 px: for pictures (graspkit report calib)
      item["residuals_px"] = nlohmann::ordered_json::array();
      for (const Eigen::Vector4d& r : e.residuals_px)
        item["residuals_px"].push_back({std::round(r[0] * 1000) / 1000, std::round(r[1] * 1000) / 1000,
                                        std::round(r[2] * 1000) / 1000, std::round(r[3] * 1000) / 1000});
    }
    f["per_pose"].push_back(item);
    if (e.outlier) f["outliers"].push_back(e.name);
  }
  f["motion_check"] = {{"max_rotation_deg", s.motion.max_rotation_deg},
                       {"pairs_above_min_rotation", s.motion.pairs_above_min},
                       {"axis_spread", s.motion.axis_spread},
                       {"dominant_axis", {s.motion.dominant_axis.x(), s.motion.dominant_axis.y(), s.motion.dominant_axis.z()}},
                       {"axis_frame", parent}};
  if (s.fixed_camera_rms_px) {
    f["refined_intrinsics"] = {{"camera", CameraJson(s.camera)},
                               {"fixed_camera_rms_reprojection_px", *s.fixed_camera_rms_px},
                               {"rms_reprojection_px", s.rms_px},
                               {"fixed_camera_pnp_mean_mm", *s.fixed_camera_pnp_mean_mm},
                               {"fixed_camera_pnp_mean_deg", *s.fixed_camera_pnp_mean_deg}};
  }
  f["static_transform_publisher"] = StaticTransformPublisher(s.x, parent, options.camera_frame);
  for (std::string& w : warnings) report.Warn(std::move(w));
  for (const std::string& w : s.warnings) report.Warn(w);

  nlohmann::ordered_json file;
  for (const char* key : {"setup", "transform"}) file[key] = f[key];
  file[x_name] = f[x_name];
  file[b_name] = f[b_name];
  for (const char* key : {"std_translation_mm", "std_rotation_deg", "std_frame"}) file[key] = f[key];
  if (s.corners_used) file["rms_reprojection_px"] = s.rms_px;
  file["pnp_consistency"] = f["pnp_consistency"];
  file["poses_used"] = f["poses_used"];
  file["noise_model"] = s.noise_model;
  file["held_out"] = f["held_out"];
  if (f.contains("board_scale")) file["board_scale"] = f["board_scale"];
  file["static_transform_publisher"] = f["static_transform_publisher"];
  GRASPKIT_RETURN_IF_ERROR(WriteTextOutputs(
      {{options.output, JsonToYaml(file)}, {options.json_output, report.ToJson().dump(2) + "\n"}}, options.overwrite));

  std::string& text = report.text();
  const Eigen::Vector3d t = s.x.translation() * 1000;
  const Eigen::Quaterniond q = CanonicalQuaternion(s.x.rotation());
  text += fmt::format("{}: {} of {} poses used, start {} (median {:.3g}{})\n", SetupName(options.setup),
                      s.poses_used, problem.views.size(), s.start_method, s.start_median_error,
                      s.corners_used ? " px" : " sigma");
  text += fmt::format("{} (p_in_{} = {} * p_in_{}):\n", x_name, parent, x_name, options.camera_frame);
  text += fmt::format("  translation mm   {:10.3f} {:10.3f} {:10.3f}\n", t.x(), t.y(), t.z());
  text += fmt::format("  quaternion xyzw  {:10.6f} {:10.6f} {:10.6f} {:10.6f}\n", q.x(), q.y(), q.z(), q.w());
  if (s.std_translation_mm)
    text += fmt::format("  std mm {:.3f} {:.3f} {:.3f}, std deg {:.4f} {:.4f} {:.4f} ({} axes)\n",
                        s.std_translation_mm->x(), s.std_translation_mm->y(), s.std_translation_mm->z(),
                        s.std_rotation_deg->x(), s.std_rotation_deg->y(), s.std_rotation_deg->z(), parent);
  if (s.corners_used)
    text += fmt::format("RMS reprojection error {:.3f} px over the poses used ({:.3f} px over all)\n", s.rms_px,
                        s.rms_all_px);
  text += fmt::format("PnP consistency: mean {:.2f} mm {:.3f} deg, max {:.2f} mm {:.3f} deg\n", s.pnp_mean_mm,
                      s.pnp_mean_deg, s.pnp_max_mm, s.pnp_max_deg);
  if (s.held_out.computed) {
    text += "held out (leave-one-out, each pose predicted without it; the honest figures):";
    if (s.corners_used) text += fmt::format(" RMS {:.3f} px,", s.held_out.rms_px);
    text += fmt::format(" PnP consistency mean {:.2f} mm {:.3f} deg, max {:.2f} mm {:.3f} deg\n", s.held_out.pnp_mean_mm,
                        s.held_out.pnp_mean_deg, s.held_out.pnp_max_mm, s.held_out.pnp_max_deg);
  }
  if (s.bootstrap_std_translation_mm && s.covariance_std_translation_mm)
    text += fmt::format("  std from the covariance mm {:.3f} {:.3f} {:.3f} deg {:.4f} {:.4f} {:.4f}; from the bootstrap "
                        "over poses ({} resamples) mm {:.3f} {:.3f} {:.3f} deg {:.4f} {:.4f} {:.4f}; the larger is stated\n",
                        s.covariance_std_translation_mm->x(), s.covariance_std_translation_mm->y(),
                        s.covariance_std_translation_mm->z(), s.covariance_std_rotation_deg->x(),
                        s.covariance_std_rotation_deg->y(), s.covariance_std_rotation_deg->z(), s.bootstrap_resamples,
                        s.bootstrap_std_translation_mm->x(), s.bootstrap_std_translation_mm->y(),
                        s.bootstrap_std_translation_mm->z(), s.bootstrap_std_rotation_deg->x(),
                        s.bootstrap_std_rotation_deg->y(), s.bootstrap_std_rotation_deg->z());
  if (s.board_scale > 0)
    text += fmt::format("board scale the data want: {:.4f}{} of the spec{}\n", s.board_scale,
                        s.board_scale_std ? fmt::format(" +- {:.4f}", *s.board_scale_std) : "",
                        s.before_board_scale ? fmt::format(" (applied {:.4f})", s.board_scale_applied) : "");
  if (s.before_board_scale) {
    const HandEyeSolution::BeforeScale& b = *s.before_board_scale;
    text += fmt::format("  board refinement: RMS {:.3f} -> {:.3f} px, held out {:.3f} -> {:.3f} px, {:.2f} -> {:.2f} mm, "
                        "{:.3f} -> {:.3f} deg; the result moved {:.2f} mm {:.3f} deg\n",
                        b.rms_px, s.rms_px, b.held_out_rms_px, s.held_out.rms_px, b.held_out_pnp_mean_mm,
                        s.held_out.pnp_mean_mm, b.held_out_pnp_mean_deg, s.held_out.pnp_mean_deg,
                        TranslationErrorMm(b.x, s.x), RotationErrorDeg(b.x, s.x));
  }
  text += fmt::format("noise model: {}{}\n", s.noise_model, s.noise_reason.empty() ? "" : ": " + s.noise_reason);
  for (const NoiseCandidate& c : s.noise_candidates) {
    const Eigen::Vector3d ct = c.x.translation() * 1000;
    text += fmt::format("  {:<5} held out {:.3f} deg {:.2f} mm {:.3f} px, fit {:.3f} px, translation mm {:.3f} {:.3f} "
                        "{:.3f}{}\n",
                        c.model, c.score_deg, c.score_mm, c.score_px, c.rms_px, ct.x(), ct.y(), ct.z(),
                        c.model == s.noise_model ? "  (chosen)" : "");
  }
  if (s.fixed_camera_rms_px)
    text += fmt::format("refined intrinsics: RMS {:.3f} px -> {:.3f} px, PnP {:.2f} mm {:.3f} deg -> {:.2f} mm {:.3f} deg\n",
                        *s.fixed_camera_rms_px, s.rms_px, *s.fixed_camera_pnp_mean_mm, *s.fixed_camera_pnp_mean_deg,
                        s.pnp_mean_mm, s.pnp_mean_deg);
  text += s.held_out.computed ? "per pose (fit; held out):\n" : "per pose:\n";
  for (const PoseError& e : s.per_pose) {
    const std::string held = e.held_out_mm < 0 ? ""
                             : s.corners_used
                                 ? fmt::format(";  {:8.3f} px {:8.2f} mm {:7.3f} deg", e.held_out_px, e.held_out_mm, e.held_out_deg)
                                 : fmt::format(";  {:8.2f} mm {:7.3f} deg", e.held_out_mm, e.held_out_deg);
    text += fmt::format("  {:<12} {:>4} corners {:8.3f} px {:8.2f} mm {:7.3f} deg{}{}\n", e.name, e.corners, e.rms_px,
                        e.pnp_mm, e.pnp_deg, held, e.outlier ? (e.used ? "  outlier (kept)" : "  outlier (dropped)") : "");
  }
  text += f["static_transform_publisher"].get<std::string>() + "\n";
  return report;
}

}  // namespace graspkit::calib
