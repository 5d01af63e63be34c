// SPDX-License-Identifier: MIT
#include "calib/hand_eye_refine.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <memory>

#include "calib/solver_util.h"

namespace graspkit::calib {
namespace {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

// The chain's robot transform P_i from the reported pose and a correction (w, d).
template <typename T>
void CorrectedRobot(Setup setup, const Rigid& reported, const T* correction, Eigen::Quaternion<T>& q, Vec3<T>& t) {
  T w_quaternion[4];  // Ceres order w, x, y, z
  ceres::AngleAxisToQuaternion(correction, w_quaternion);
  const Eigen::Quaternion<T> dq(w_quaternion[0], w_quaternion[1], w_quaternion[2], w_quaternion[3]);
  const Eigen::Quaternion<T> rq = dq * Eigen::Quaternion<T>(reported.rotation().cast<T>());
  const Vec3<T> rt = reported.translation().cast<T>() + Vec3<T>(correction[3], correction[4], correction[5]);
  if (setup == Setup::kEyeToHand) {
    q = rq;
    t = rt;
  } else {
    q = rq.conjugate();
    t = -(q * rt);
  }
}

// camera_from_target corrected by (u, e): [Exp(u) R, t + e].
template <typename T>
void CorrectCamera(const T* correction, Eigen::Quaternion<T>& q, Vec3<T>& t) {
  T w_quaternion[4];  // Ceres order w, x, y, z
  ceres::AngleAxisToQuaternion(correction, w_quaternion);
  q = Eigen::Quaternion<T>(w_quaternion[0], w_quaternion[1], w_quaternion[2], w_quaternion[3]) * q;
  t += Vec3<T>(correction[3], correction[4], correction[5]);
}

// Predicted camera_from_target = X^-1 P B.
template <typename T>
void Chain(const Eigen::Quaternion<T>& qp, const Vec3<T>& tp, const T* xq, const T* xt, const T* bq, const T* bt,
           Eigen::Quaternion<T>& q_out, Vec3<T>& t_out) {
  const Eigen::Map<const Eigen::Quaternion<T>> qx(xq), qb(bq);
  const Eigen::Map<const Vec3<T>> tx(xt), tb(bt);
  q_out = qx.conjugate() * qp * qb;
  t_out = qx.conjugate() * (qp * tb + tp - tx);
}

// Every corner of one view in one residual block, so that the chain (with its robot
// correction) is evaluated once per view rather than once per corner. Residuals are
// whitened by the pixel noise and scaled by per-corner robust weights (IRLS).
struct ViewCorners {
  Setup setup;
  Rigid reported;
  std::vector<Eigen::Vector3d> p_in_board;
  std::vector<Eigen::Vector2d> pixels;
  std::vector<double> scale;  // sqrt(weight) / sigma_px per corner
  CameraModel model;

  template <typename T>
  // `correction`: the robot's (w, d), then the camera's (u, e).
  bool Residuals(const T* xq, const T* xt, const T* bq, const T* bt, const T* intrinsics, const T* correction,
                 const T* board_scale, T* residual) const {
    Eigen::Quaternion<T> qp, q;
    Vec3<T> tp, t;
    CorrectedRobot(setup, reported, correction, qp, tp);
    Chain(qp, tp, xq, xt, bq, bt, q, t);
    CorrectCamera(correction + 6, q, t);
    const Eigen::Matrix<T, 3, 3> r = q.toRotationMatrix();
    for (size_t k = 0; k < pixels.size(); ++k) {
      const Vec3<T> p_in_camera = r * (p_in_board[k].cast<T>() * board_scale[0]) + t;
      T projected[2];
      ProjectModel(model, intrinsics, p_in_camera.data(), projected);
      residual[2 * k] = (projected[0] - pixels[k].x()) * scale[k];
      residual[2 * k + 1] = (projected[1] - pixels[k].y()) * scale[k];
    }
    return true;
  }
};

template <int N>
struct FreeCameraResidual {
  ViewCorners view;
  template <typename T>
  bool operator()(const T* xq, const T* xt, const T* bq, const T* bt, const T* intrinsics, const T* correction,
                  const T* scale, T* residual) const {
    return view.Residuals(xq, xt, bq, bt, intrinsics, correction, scale, residual);
  }
};

struct FixedCameraResidual {
  ViewCorners view;
  std::vector<double> intrinsics;
  template <typename T>
  bool operator()(const T* xq, const T* xt, const T* bq, const T* bt, const T* correction, const T* scale,
                  T* residual) const {
    T camera[9];
    for (size_t k = 0; k < intrinsics.size(); ++k) camera[k] = T(intrinsics[k]);
    return view.Residuals(xq, xt, bq, bt, camera, correction, scale, residual);
  }
};

// The Gaussian prior of one half of a view's correction block (offset 0: robot, 6: camera).
struct PriorResidual {
  int offset;
  double inv_sigma_rad, inv_sigma_m;
  template <typename T>
  bool operator()(const T* correction, T* residual) const {
    for (int k = 0; k < 3; ++k) {
      residual[k] = correction[offset + k] * inv_sigma_rad;
      residual[3 + k] = correction[offset + 3 + k] * inv_sigma_m;
    }
    return true;
  }
};

struct PoseResidual {
  Rigid p;
  Rigid observed;  // camera_from_target
  double inv_sigma_rad, inv_sigma_m;

  template <typename T>
  bool operator()(const T* xq, const T* xt, const T* bq, const T* bt, T* residual) const {
    Eigen::Quaternion<T> q;
    Vec3<T> t;
    Chain(Eigen::Quaternion<T>(p.rotation().cast<T>()), Vec3<T>(p.translation().cast<T>()), xq, xt, bq, bt, q, t);
    Eigen::Quaternion<T> error = Eigen::Quaternion<T>(observed.rotation().cast<T>()).conjugate() * q;
    if (error.w() < T(0)) error.coeffs() = -error.coeffs();
    for (int k = 0; k < 3; ++k) {
      residual[k] = T(2.0 * inv_sigma_rad) * error.vec()[k];
      residual[3 + k] = T(inv_sigma_m) * (t[k] - observed.translation()[k]);
    }
    return true;
  }
};

ceres::LossFunction* MakeLoss(Loss loss, double scale) {
  switch (loss) {
    case Loss::kNone: return nullptr;
    case Loss::kHuber: return new ceres::HuberLoss(scale);
    case Loss::kCauchy: return new ceres::CauchyLoss(scale);
  }
  return nullptr;
}

struct Blocks {
  Eigen::Quaterniond xq, bq;
  Eigen::Vector3d xt, bt;
  std::vector<double> intrinsics;
  std::vector<std::array<double, 12>> corrections;  // per view: robot (w, d), camera (u, e)
  double scale = 1.0;                               // the board's scale (printed size / spec)
};

ViewCorners MakeView(Setup setup, const ChainView& view, const std::vector<Eigen::Vector3d>& board, CameraModel model,
                     const ChainNoise& noise, const std::vector<double>* weights) {
  ViewCorners out{setup, view.base_from_gripper, {}, view.corners->pixels, {}, model};
  for (size_t k = 0; k < view.corners->size(); ++k) {
    out.p_in_board.push_back(board[view.corners->ids[k]]);
    out.scale.push_back(std::sqrt(weights ? (*weights)[k] : 1.0) / noise.pixel_px);
  }
  return out;
}

template <int N>
void AddCorners(ceres::Problem& problem, Setup setup, const std::vector<ChainView>& views,
                const std::vector<Eigen::Vector3d>& board, CameraModel model, const ChainNoise& noise,
                const std::vector<std::vector<double>>* weights, double prior_scale, Loss loss, bool free_camera,
                Blocks& blocks, ceres::ParameterBlockOrdering& ordering) {
  for (size_t v = 0; v < views.size(); ++v) {
    double* correction = blocks.corrections[v].data();
    ViewCorners corners = MakeView(setup, views[v], board, model, noise, weights ? &(*weights)[v] : nullptr);
    const int residuals = 2 * static_cast<int>(corners.pixels.size());
    if (free_camera) {
      auto* cost = new ceres::AutoDiffCostFunction<FreeCameraResidual<N>, ceres::DYNAMIC, 4, 3, 4, 3, N, 12, 1>(
          new FreeCameraResidual<N>{std::move(corners)}, residuals);
      problem.AddResidualBlock(cost, nullptr, blocks.xq.coeffs().data(), blocks.xt.data(), blocks.bq.coeffs().data(),
                               blocks.bt.data(), blocks.intrinsics.data(), correction, &blocks.scale);
    } else {
      auto* cost = new ceres::AutoDiffCostFunction<FixedCameraResidual, ceres::DYNAMIC, 4, 3, 4, 3, 12, 1>(
          new FixedCameraResidual{std::move(corners), blocks.intrinsics}, residuals);
      problem.AddResidualBlock(cost, nullptr, blocks.xq.coeffs().data(), blocks.xt.data(), blocks.bq.coeffs().data(),
                               blocks.bt.data(), correction, &blocks.scale);
    }
    // One 12-D block per view, so that Schur eliminates the corrections view by view.
    if (noise.ModelsRobot())
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorResidual, 6, 12>(
                                   new PriorResidual{0, 1.0 / noise.robot_rot_rad, 1.0 / noise.robot_trans_m}),
                               MakeLoss(loss, prior_scale), correction);
    if (noise.ModelsCamera())
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorResidual, 6, 12>(
                                   new PriorResidual{6, 1.0 / noise.camera_rot_rad, 1.0 / noise.camera_trans_m}),
                               MakeLoss(loss, prior_scale), correction);
    if (!noise.ModelsRobot() && !noise.ModelsCamera()) {
      problem.SetParameterBlockConstant(correction);
    } else if (!noise.ModelsRobot() || !noise.ModelsCamera()) {
      const int first_fixed = noise.ModelsRobot() ? 6 : 0;
      std::vector<int> fixed;
      for (int k = 0; k < 6; ++k) fixed.push_back(first_fixed + k);
      problem.SetManifold(correction, new ceres::SubsetManifold(12, fixed));
    }
    ordering.AddElementToGroup(correction, 0);
  }
}

}  // namespace

ChainRefinement RefineChain(Setup setup, const std::vector<ChainView>& views, const std::vector<Eigen::Vector3d>& board,
                            const Rigid& x, const Rigid& b, const Camera& camera, bool free_camera,
                            const ChainNoise& noise, const std::vector<std::vector<double>>* corner_weights,
                            double pose_scale, double prior_scale, const HandEyeSolveOptions& options,
                            bool want_covariance, bool free_board_scale) {
  Blocks blocks{Eigen::Quaterniond(x.rotation()), Eigen::Quaterniond(b.rotation()), x.translation(), b.translation(),
                CameraParameters(camera), std::vector<std::array<double, 12>>(views.size(), std::array<double, 12>{})};
  ceres::Problem problem;
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  const bool corners = views.front().corners != nullptr;
  if (corners) {
    if (camera.model == CameraModel::kPinhole) {
      AddCorners<9>(problem, setup, views, board, camera.model, noise, corner_weights, prior_scale, options.loss,
                    free_camera, blocks, *ordering);
    } else {
      AddCorners<8>(problem, setup, views, board, camera.model, noise, corner_weights, prior_scale, options.loss,
                    free_camera, blocks, *ordering);
    }
    ordering->AddElementToGroup(&blocks.scale, 1);
    if (!free_board_scale) problem.SetParameterBlockConstant(&blocks.scale);
    if (free_camera) {
      ordering->AddElementToGroup(blocks.intrinsics.data(), 1);
      const std::vector<int> fixed = FixedIntrinsics(camera.model, options.freedom);
      if (!fixed.empty())
        problem.SetManifold(blocks.intrinsics.data(),
                            new ceres::SubsetManifold(static_cast<int>(blocks.intrinsics.size()), fixed));
    }
  } else {
    for (const ChainView& view : views) {
      auto* cost = new ceres::AutoDiffCostFunction<PoseResidual, 6, 4, 3, 4, 3>(
          new PoseResidual{view.p, view.camera_from_target, 1.0 / (options.pose_sigma_deg * M_PI / 180.0),
                           1.0 / (options.pose_sigma_mm * 1e-3)});
      problem.AddResidualBlock(cost, MakeLoss(options.loss, pose_scale), blocks.xq.coeffs().data(), blocks.xt.data(),
                               blocks.bq.coeffs().data(), blocks.bt.data());
    }
  }
  for (double* block : {blocks.xq.coeffs().data(), blocks.xt.data(), blocks.bq.coeffs().data(), blocks.bt.data()})
    ordering->AddElementToGroup(block, 1);
  problem.SetManifold(blocks.xq.coeffs().data(), new ceres::EigenQuaternionManifold);
  problem.SetManifold(blocks.bq.coeffs().data(), new ceres::EigenQuaternionManifold);
  const bool schur = corners && (noise.ModelsRobot() || noise.ModelsCamera());
  const ceres::Solver::Summary summary =
      Solve(problem, schur ? ceres::DENSE_SCHUR : ceres::DENSE_QR, 100, schur ? ordering : nullptr);

  ChainRefinement out;
  out.converged = summary.IsSolutionUsable();
  out.message = summary.BriefReport() + (summary.IsSolutionUsable() ? "" : " (" + summary.message + ")");
  out.x = MakeRigid(blocks.xq, blocks.xt);
  out.b = MakeRigid(blocks.bq, blocks.bt);
  out.camera = camera;
  out.board_scale = blocks.scale;
  SetCameraParameters(blocks.intrinsics, out.camera);
  for (const std::array<double, 12>& c : blocks.corrections) {
    out.corrections.push_back({c[0], c[1], c[2], c[3], c[4], c[5]});
    out.camera_corrections.push_back({c[6], c[7], c[8], c[9], c[10], c[11]});
  }
  if (!out.converged) return out;
  if (corners && !want_covariance) {
    // Corner errors through the corrected chain (what the pixel noise estimate needs).
    for (size_t v = 0; v < views.size(); ++v) {
      Eigen::Quaterniond qp, q;
      Eigen::Vector3d tp, t;
      CorrectedRobot(setup, views[v].base_from_gripper, blocks.corrections[v].data(), qp, tp);
      Chain(qp, tp, blocks.xq.coeffs().data(), blocks.xt.data(), blocks.bq.coeffs().data(), blocks.bt.data(), q, t);
      CorrectCamera(blocks.corrections[v].data() + 6, q, t);
      const Rigid camera_from_target = MakeRigid(q, t);
      std::vector<Eigen::Vector3d> p;
      for (int id : views[v].corners->ids) p.push_back(camera_from_target * (board[id] * blocks.scale));
      const std::vector<Eigen::Vector2d> projected = out.camera.Project(p);
      out.corner_errors_px.emplace_back();
      for (size_t k = 0; k < projected.size(); ++k)
        out.corner_errors_px.back().push_back((projected[k] - views[v].corners->pixels[k]).norm());
    }
  }
  if (!want_covariance) return out;
  // Whitened residuals: unit variance when the noise levels are right. Without a robot
  // model the pixel noise is not estimated separately, so scale by the fit itself.
  int free_parameters = 12 + (noise.ModelsRobot() && corners ? 6 * static_cast<int>(views.size()) : 0) +
                        (noise.ModelsCamera() && corners ? 6 * static_cast<int>(views.size()) : 0);
  if (corners && free_camera)
    free_parameters += static_cast<int>(blocks.intrinsics.size() - FixedIntrinsics(camera.model, options.freedom).size());
  const double variance = schur ? 1.0 : ResidualVariance(summary.final_cost, problem.NumResiduals(), free_parameters);
  Eigen::MatrixXd covariance = TangentCovariance(problem, {blocks.xq.coeffs().data(), blocks.xt.data()}, variance);
  if (covariance.rows() == 6) {
    // Ceres' quaternion tangent is half the rotation vector (Plus = [cos|d|, sin|d| d/|d|] * q).
    Eigen::Matrix<double, 6, 6> to_rotation_vector = Eigen::Matrix<double, 6, 6>::Identity();
    to_rotation_vector.topLeftCorner<3, 3>() *= 2.0;
    out.x_covariance = to_rotation_vector * covariance * to_rotation_vector;
  }
  if (free_board_scale && corners) {
    const Eigen::MatrixXd c = TangentCovariance(problem, {&blocks.scale}, variance);
    if (c.rows() == 1) out.board_scale_std = std::sqrt(c(0, 0));
  }
  return out;
}

}  // namespace graspkit::calib
