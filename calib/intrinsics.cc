// SPDX-License-Identifier: MIT
#include "calib/intrinsics.h"

#include <algorithm>
#include <cmath>

#include <ceres/ceres.h>
#include <fmt/format.h>
#include <opencv2/calib3d.hpp>
#include <tbb/parallel_for.h>

#include "calib/camera_io.h"
#include "calib/pnp.h"
#include "calib/reprojection.h"
#include "calib/solver_util.h"
#include "calib/transform.h"

namespace graspkit::calib {
namespace {

namespace fs = std::filesystem;

struct ViewPoints {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
};

ViewPoints OpenCvPoints(const std::vector<const View*>& views, const std::vector<Eigen::Vector3d>& board) {
  ViewPoints out;
  for (const View* view : views) {
    std::vector<cv::Point3f> object;
    std::vector<cv::Point2f> image;
    for (size_t k = 0; k < view->corners.size(); ++k) {
      const Eigen::Vector3d& p = board[view->corners.ids[k]];
      object.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
      image.emplace_back(static_cast<float>(view->corners.pixels[k].x()), static_cast<float>(view->corners.pixels[k].y()));
    }
    out.object.push_back(std::move(object));
    out.image.push_back(std::move(image));
  }
  return out;
}

IntrinsicsFreedom Freedom(const IntrinsicsOptions& options) {
  IntrinsicsFreedom freedom;
  freedom.fix_principal_point = options.fix_principal_point;
  freedom.fix_aspect_ratio = options.fix_aspect_ratio;
  freedom.zero_tangent = options.zero_tangent;
  freedom.fix_k3 = options.fix_k3;
  return freedom;
}

template <int N>
void AddResiduals(ceres::Problem& problem, const Camera& camera, const std::vector<const View*>& views,
                  const std::vector<Eigen::Vector3d>& board, double fy_over_fx, double* intrinsics,
                  std::vector<std::array<double, 6>>& poses) {
  for (size_t v = 0; v < views.size(); ++v) {
    for (size_t k = 0; k < views[v]->corners.size(); ++k) {
      auto* cost = new ceres::AutoDiffCostFunction<BoardCornerResidual<N>, 2, N, 6>(new BoardCornerResidual<N>(
          camera.model, board[views[v]->corners.ids[k]], views[v]->corners.pixels[k], fy_over_fx));
      problem.AddResidualBlock(cost, nullptr, intrinsics, poses[v].data());
    }
  }
}

}  // namespace

Status IntrinsicsOptions::Validate() const {
  if (!(outlier_factor > 1))
    return Fail(fmt::format("outlier_factor is {}; it must be greater than 1", outlier_factor));
  if (min_views < 3) return Fail(fmt::format("min_views is {}; it must be at least 3", min_views));
  if (model == CameraModel::kFisheye && (zero_tangent || fix_k3))
    return Fail("zero_tangent and fix_k3 apply to the pinhole model only (fisheye has k1..k4)");
  return {};
}

int IntrinsicsOptions::OpenCvFlags() const {
  if (model == CameraModel::kFisheye) {
    int flags = cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW;
    if (fix_principal_point) flags |= cv::fisheye::CALIB_FIX_PRINCIPAL_POINT;
    return flags;
  }
  int flags = 0;
  if (fix_principal_point) flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
  if (fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (zero_tangent) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (fix_k3) flags |= cv::CALIB_FIX_K3;
  return flags;
}

Result<IntrinsicsResult> CalibrateIntrinsics(const Views& views, const BoardSpec& board,
                                             const IntrinsicsOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  IntrinsicsResult result;
  std::vector<const View*> used;
  for (const View& view : views.views) {
    if (view.corners.empty()) {
      result.not_found.push_back(view.name);
    } else {
      used.push_back(&view);
    }
  }
  if (static_cast<int>(used.size()) < options.min_views)
    return Fail(fmt::format("board {} found in {} of {} images; intrinsics need at least {}", board.text, used.size(),
                            views.views.size(), options.min_views),
                options.images);
  const std::vector<Eigen::Vector3d> points = BoardPoints(board);
  const ViewPoints cv_points = OpenCvPoints(used, points);
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F), d;
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    if (options.model == CameraModel::kPinhole) {
      result.opencv_rms_px = cv::calibrateCamera(cv_points.object, cv_points.image, views.image_size, k, d, rvecs,
                                                 tvecs, options.OpenCvFlags());
    } else {
      std::vector<std::vector<cv::Point3d>> object(cv_points.object.size());
      std::vector<std::vector<cv::Point2d>> image(cv_points.image.size());
      for (size_t v = 0; v < object.size(); ++v) {
        object[v].assign(cv_points.object[v].begin(), cv_points.object[v].end());
        image[v].assign(cv_points.image[v].begin(), cv_points.image[v].end());
      }
      result.opencv_rms_px = cv::fisheye::calibrate(object, image, views.image_size, k, d, rvecs, tvecs,
                                                    options.OpenCvFlags());
    }
  } catch (const cv::Exception& e) {
    return Fail(fmt::format("OpenCV could not find a starting calibration: {}", e.err), options.images);
  }

  Camera& camera = result.camera;
  camera.model = options.model;
  camera.width = views.image_size.width;
  camera.height = views.image_size.height;
  camera.fx = k.at<double>(0, 0);
  camera.fy = k.at<double>(1, 1);
  camera.cx = k.at<double>(0, 2);
  camera.cy = k.at<double>(1, 2);
  camera.distortion.assign(d.begin<double>(), d.end<double>());
  camera.distortion.resize(DistortionCount(options.model), 0.0);

  std::vector<double> intrinsics = CameraParameters(camera);
  std::vector<double> held_out_per_view;  // per used view, leave-one-out RMS
  std::vector<std::array<double, 6>> poses(used.size());
  for (size_t v = 0; v < used.size(); ++v)
    for (int j = 0; j < 3; ++j) {
      poses[v][j] = rvecs[v].at<double>(j);
      poses[v][3 + j] = tvecs[v].at<double>(j);
    }
  const double fy_over_fx = options.fix_aspect_ratio ? camera.fy / camera.fx : 0.0;
  ceres::Problem problem;
  if (camera.model == CameraModel::kPinhole) {
    AddResiduals<9>(problem, camera, used, points, fy_over_fx, intrinsics.data(), poses);
  } else {
    AddResiduals<8>(problem, camera, used, points, fy_over_fx, intrinsics.data(), poses);
  }
  const std::vector<int> fixed = FixedIntrinsics(camera.model, Freedom(options));
  if (!fixed.empty())
    problem.SetManifold(intrinsics.data(), new ceres::SubsetManifold(static_cast<int>(intrinsics.size()), fixed));
  ceres::Solver::Summary summary = Solve(problem, ceres::DENSE_SCHUR);
  if (!summary.IsSolutionUsable())
    return Fail("the intrinsics refinement failed: " + summary.message, options.images);
  if (fy_over_fx > 0) intrinsics[1] = intrinsics[0] * fy_over_fx;
  SetCameraParameters(intrinsics, camera);

  const int corner_count = problem.NumResiduals() / 2;
  result.rms_px = std::sqrt(2.0 * summary.final_cost / corner_count);
  const double variance = ResidualVariance(summary.final_cost, problem.NumResiduals(),
                                           static_cast<int>(intrinsics.size() - fixed.size() + 6 * used.size()));
  result.std_dev = StandardDeviations(problem, intrinsics.data(), static_cast<int>(intrinsics.size()), variance);
  if (fy_over_fx > 0 && result.std_dev.size() > 1) result.std_dev[1] = result.std_dev[0] * fy_over_fx;

  if (options.held_out && used.size() >= 4) {
    // Leave-one-out, warm-started from the full solution: solve without view v, then
    // pose view v by PnP with those intrinsics and measure its corners.
    std::vector<double> held_px(used.size(), -1), focal_change(used.size(), -1);
    std::vector<std::vector<double>> errors(used.size());
    tbb::parallel_for(size_t{0}, used.size(), [&](size_t v) {
      std::vector<const View*> others;
      std::vector<std::array<double, 6>> other_poses;
      for (size_t j = 0; j < used.size(); ++j)
        if (j != v) others.push_back(used[j]), other_poses.push_back(poses[j]);
      std::vector<double> without = intrinsics;
      ceres::Problem sub;
      if (camera.model == CameraModel::kPinhole) {
        AddResiduals<9>(sub, camera, others, points, fy_over_fx, without.data(), other_poses);
      } else {
        AddResiduals<8>(sub, camera, others, points, fy_over_fx, without.data(), other_poses);
      }
      if (!fixed.empty())
        sub.SetManifold(without.data(), new ceres::SubsetManifold(static_cast<int>(without.size()), fixed));
      if (!Solve(sub, ceres::DENSE_SCHUR).IsSolutionUsable()) return;
      if (fy_over_fx > 0) without[1] = without[0] * fy_over_fx;
      Camera held = camera;
      SetCameraParameters(without, held);
      const std::optional<Rigid> pose = EstimateBoardPose(held, points, used[v]->corners);
      if (!pose) return;
      errors[v] = ReprojectionErrors(held, points, used[v]->corners, *pose);
      double sum = 0;
      for (double e : errors[v]) sum += e * e;
      held_px[v] = std::sqrt(sum / errors[v].size());
      focal_change[v] = std::max(std::abs(held.fx - camera.fx), std::abs(held.fy - camera.fy));
    });
    if (std::all_of(held_px.begin(), held_px.end(), [](double e) { return e >= 0; })) {
      double sum = 0;
      size_t n = 0;
      for (const std::vector<double>& e : errors)
        for (double x : e) sum += x * x, ++n;
      result.held_out_rms_px = std::sqrt(sum / n);
      result.held_out_max_focal_change_px = *std::max_element(focal_change.begin(), focal_change.end());
    }
    for (size_t v = 0; v < used.size(); ++v) held_out_per_view.push_back(held_px[v]);
  }
  for (size_t v = 0; v < used.size(); ++v) {
    const Rigid camera_from_board =
        FromRvecTvec(cv::Vec3d(poses[v][0], poses[v][1], poses[v][2]), cv::Vec3d(poses[v][3], poses[v][4], poses[v][5]));
    std::vector<Eigen::Vector3d> p_in_camera;
    for (int id : used[v]->corners.ids) p_in_camera.push_back(camera_from_board * points[id]);
    const std::vector<Eigen::Vector2d> projected = camera.Project(p_in_camera);
    double sum = 0;
    for (size_t k = 0; k < projected.size(); ++k) sum += (projected[k] - used[v]->corners.pixels[k]).squaredNorm();
    ImageError error{used[v]->name, static_cast<int>(projected.size()), std::sqrt(sum / projected.size())};
    error.outlier = error.rms_px > options.outlier_factor * result.rms_px;
    if (v < held_out_per_view.size()) error.held_out_px = held_out_per_view[v];
    result.images.push_back(error);
  }
  return result;
}

}  // namespace graspkit::calib
