// SPDX-License-Identifier: MIT
#include "calib/points.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <ceres/ceres.h>
#include <Eigen/Geometry>
#include <fmt/format.h>

#include "calib/output.h"
#include "calib/solver_util.h"
#include "calib/transform_io.h"

namespace graspkit::calib {
namespace {

struct PointCost {
  Eigen::Vector3d camera, base;
  template <typename T>
  bool operator()(const T* q, const T* t, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rotation(q);
    const Eigen::Matrix<T, 3, 1> p = rotation * camera.cast<T>() + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(t);
    for (int k = 0; k < 3; ++k) residual[k] = p[k] - base[k];
    return true;
  }
};

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

Rigid Umeyama(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
  Eigen::Matrix3Xd a(3, from.size()), b(3, to.size());
  for (size_t k = 0; k < from.size(); ++k) {
    a.col(k) = from[k];
    b.col(k) = to[k];
  }
  return Rigid(Eigen::umeyama(a, b, /*with_scaling=*/false));
}

struct Fit {
  Rigid transform;
  std::optional<Eigen::Matrix<double, 6, 6>> covariance;
};

// Robust refinement of `start`; `scale_m` is the loss scale in metres.
Fit Refine(const std::vector<Eigen::Vector3d>& camera, const std::vector<Eigen::Vector3d>& base, const Rigid& start,
           Loss loss, double scale_m, bool covariance) {
  Eigen::Quaterniond q(start.rotation());
  Eigen::Vector3d t = start.translation();
  ceres::Problem problem;
  for (size_t k = 0; k < camera.size(); ++k) {
    ceres::LossFunction* rho = loss == Loss::kHuber    ? static_cast<ceres::LossFunction*>(new ceres::HuberLoss(scale_m))
                               : loss == Loss::kCauchy ? new ceres::CauchyLoss(scale_m)
                                                       : nullptr;
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointCost, 3, 4, 3>(new PointCost{camera[k], base[k]}), rho,
                             q.coeffs().data(), t.data());
  }
  problem.SetManifold(q.coeffs().data(), new ceres::EigenQuaternionManifold);
  const ceres::Solver::Summary summary = Solve(problem, ceres::DENSE_QR, 50);
  Fit fit{MakeRigid(q, t), std::nullopt};
  if (covariance) {
    const double variance = ResidualVariance(summary.final_cost, problem.NumResiduals(), 6);
    const Eigen::MatrixXd c = TangentCovariance(problem, {q.coeffs().data(), t.data()}, variance);
    if (c.rows() == 6) {
      Eigen::Matrix<double, 6, 6> to_rotation_vector = Eigen::Matrix<double, 6, 6>::Identity();
      to_rotation_vector.topLeftCorner<3, 3>() *= 2.0;  // Ceres' quaternion tangent is half the angle
      fit.covariance = to_rotation_vector * c * to_rotation_vector;
    }
  }
  return fit;
}

std::vector<double> Residuals(const Rigid& t, const std::vector<Eigen::Vector3d>& camera,
                              const std::vector<Eigen::Vector3d>& base) {
  std::vector<double> out;
  for (size_t k = 0; k < camera.size(); ++k) out.push_back((t * camera[k] - base[k]).norm());
  return out;
}

// The loss scale (metres) for a set of residuals, or the user's.
double LossScale(const PointsOptions& options, const std::vector<double>& residuals) {
  if (options.loss_scale_mm > 0) return options.loss_scale_mm * 1e-3;
  return std::max(1e-6, 2.796 / 1.538 * Median(residuals));
}

Fit FitAll(const std::vector<Eigen::Vector3d>& camera, const std::vector<Eigen::Vector3d>& base,
           const PointsOptions& options, bool covariance) {
  const Rigid start = Umeyama(camera, base);
  Fit fit = Refine(camera, base, start, options.loss, LossScale(options, Residuals(start, camera, base)), false);
  // A second round with the scale of the refined residuals (the start's may be inflated).
  return Refine(camera, base, fit.transform, options.loss, LossScale(options, Residuals(fit.transform, camera, base)),
                covariance);
}

double Rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? 0 : std::sqrt(s / v.size());
}

}  // namespace

Status PointsOptions::Validate() const {
  if (!(loss_scale_mm >= 0)) return Fail(fmt::format("loss_scale_mm is {}; it must be at least 0 (0: automatic)", loss_scale_mm));
  if (!(outlier_factor > 1)) return Fail(fmt::format("outlier_factor is {}; it must be greater than 1", outlier_factor));
  if (!(outlier_min_mm >= 0)) return Fail(fmt::format("outlier_min_mm is {}; it must be at least 0", outlier_min_mm));
  return {};
}

Result<PointsResult> RegisterPoints(const std::vector<Eigen::Vector3d>& camera, const std::vector<Eigen::Vector3d>& base,
                                    const std::vector<std::string>& names, const PointsOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  GRASPKIT_CHECK(camera.size() == base.size() && names.size() == camera.size(), "point lists differ in length");
  if (camera.size() < 3) return Fail(fmt::format("{} point pairs; a rigid transform needs at least 3", camera.size()));
  // Spread of the camera points: singular values of the centred cloud.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : camera) mean += p / static_cast<double>(camera.size());
  Eigen::Matrix3Xd centred(3, camera.size());
  for (size_t k = 0; k < camera.size(); ++k) centred.col(k) = camera[k] - mean;
  const Eigen::Vector3d spread = Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues() / std::sqrt(camera.size());
  if (spread(1) < 1e-3 * std::max(spread(0), 1e-12))
    return Fail(fmt::format("the points lie on a line (spread {:.3g} mm across it): the rotation about it is "
                            "unobservable; add points off the line",
                            spread(1) * 1000));
  PointsResult result;
  if (spread(1) < 0.05 * spread(0))
    result.warnings.push_back(fmt::format("the points are nearly on a line (spread {:.1f} mm across it, {:.1f} mm along): "
                                          "the rotation about that line is weakly determined",
                                          spread(1) * 1000, spread(0) * 1000));
  result.closed_form_rms_mm = Rms(Residuals(Umeyama(camera, base), camera, base)) * 1000;
  Fit fit = FitAll(camera, base, options, /*covariance=*/true);
  std::vector<double> residuals = Residuals(fit.transform, camera, base);
  const double limit = std::max(options.outlier_factor * Median(residuals), options.outlier_min_mm * 1e-3);
  std::vector<Eigen::Vector3d> inlier_camera, inlier_base;
  for (size_t k = 0; k < camera.size(); ++k) {
    PointResidual r{names[k], residuals[k] * 1000, 0, residuals[k] > limit};
    result.points.push_back(r);
    if (!r.outlier) {
      inlier_camera.push_back(camera[k]);
      inlier_base.push_back(base[k]);
    }
  }
  if (inlier_camera.size() < camera.size() && inlier_camera.size() >= 3) {
    fit = FitAll(inlier_camera, inlier_base, options, /*covariance=*/true);
    residuals = Residuals(fit.transform, camera, base);
    for (size_t k = 0; k < camera.size(); ++k) result.points[k].residual_mm = residuals[k] * 1000;
  }
  result.base_from_camera = fit.transform;
  result.rms_mm = Rms(Residuals(fit.transform, inlier_camera, inlier_base)) * 1000;
  if (fit.covariance) {
    result.std_rotation_deg = Eigen::Vector3d(fit.covariance->diagonal().head<3>().cwiseSqrt() * 180 / M_PI);
    result.std_translation_mm = Eigen::Vector3d(fit.covariance->diagonal().tail<3>().cwiseSqrt() * 1000);
  }
  // Leave-one-out: each point predicted by the fit of the others (outliers left out).
  std::vector<double> loo;
  if (camera.size() >= 4) {
    for (size_t k = 0; k < camera.size(); ++k) {
      std::vector<Eigen::Vector3d> c, b;
      for (size_t j = 0; j < camera.size(); ++j)
        if (j != k && !result.points[j].outlier) {
          c.push_back(camera[j]);
          b.push_back(base[j]);
        }
      if (c.size() < 3) continue;
      const Rigid without = FitAll(c, b, options, false).transform;
      result.points[k].leave_one_out_mm = (without * camera[k] - base[k]).norm() * 1000;
      if (!result.points[k].outlier) loo.push_back(result.points[k].leave_one_out_mm);
    }
    result.leave_one_out_rms_mm = Rms(loo);
  } else {
    result.warnings.push_back("only 3 points: no leave-one-out estimate (a fit of 3 points always looks good)");
  }
  for (const PointResidual& p : result.points)
    if (p.outlier)
      result.warnings.push_back(fmt::format("point {}: outlier, {:.2f} mm from its match (dropped from the fit)",
                                            p.name, p.residual_mm));
  return result;
}

Result<Report> RunPoints(const PointsOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  GRASPKIT_TRY(const PointSet camera, ReadPoints(options.camera_points, options.unit));
  GRASPKIT_TRY(const PointSet base, ReadPoints(options.base_points, options.unit));
  std::vector<Eigen::Vector3d> c, b;
  std::vector<std::string> names;
  if (camera.named && base.named) {
    std::map<std::string, size_t> index;
    for (size_t k = 0; k < base.names.size(); ++k) index[base.names[k]] = k;
    for (size_t k = 0; k < camera.names.size(); ++k) {
      const auto it = index.find(camera.names[k]);
      if (it == index.end())
        return Fail(fmt::format("point '{}' has no match of the same name in {}", camera.names[k],
                                options.base_points.string()),
                    options.camera_points);
      c.push_back(camera.points_m[k]);
      b.push_back(base.points_m[it->second]);
      names.push_back(camera.names[k]);
    }
    if (c.size() != base.points_m.size())
      return Fail(fmt::format("{} points, {} has {}; every point needs its match", base.points_m.size(),
                              options.camera_points.string(), c.size()),
                  options.base_points);
  } else {
    if (camera.points_m.size() != base.points_m.size())
      return Fail(fmt::format("mismatched point counts: {} in {}, {} in {} (unnamed points are matched by order)",
                              camera.points_m.size(), options.camera_points.string(), base.points_m.size(),
                              options.base_points.string()),
                  options.camera_points);
    c = camera.points_m;
    b = base.points_m;
    for (size_t k = 0; k < c.size(); ++k) names.push_back(camera.names[k].empty() ? std::to_string(k) : camera.names[k]);
  }
  GRASPKIT_TRY(const PointsResult r, RegisterPoints(c, b, names, options));
  const std::string name = options.base_frame + "_from_" + options.camera_frame;
  Report report;
  auto& f = report.figures();
  f["transform"] = name;
  f[name] = TransformJson(r.base_from_camera, options.base_frame, options.camera_frame);
  f["points"] = c.size();
  f["rms_mm"] = r.rms_mm;
  f["closed_form_rms_mm"] = r.closed_form_rms_mm;
  f["leave_one_out_rms_mm"] = r.leave_one_out_rms_mm >= 0 ? nlohmann::ordered_json(r.leave_one_out_rms_mm) : nullptr;
  if (r.std_translation_mm) {
    f["std_translation_mm"] = {r.std_translation_mm->x(), r.std_translation_mm->y(), r.std_translation_mm->z()};
    f["std_rotation_deg"] = {r.std_rotation_deg->x(), r.std_rotation_deg->y(), r.std_rotation_deg->z()};
  }
  f["per_point"] = nlohmann::ordered_json::array();
  f["outliers"] = nlohmann::ordered_json::array();
  for (const PointResidual& p : r.points) {
    f["per_point"].push_back(
        {{"name", p.name}, {"residual_mm", p.residual_mm}, {"leave_one_out_mm", p.leave_one_out_mm}, {"outlier", p.outlier}});
    if (p.outlier) f["outliers"].push_back(p.name);
  }
  f["static_transform_publisher"] = StaticTransformPublisher(r.base_from_camera, options.base_frame, options.camera_frame);
  for (const std::string& w : r.warnings) report.Warn(w);
  nlohmann::ordered_json file;
  for (const char* key : {"transform"}) file[key] = f[key];
  file[name] = f[name];
  for (const char* key : {"rms_mm", "leave_one_out_rms_mm", "points", "static_transform_publisher"}) file[key] = f[key];
  GRASPKIT_RETURN_IF_ERROR(WriteTextOutputs({{options.output, JsonToYaml(file)}}, options.overwrite));

  const Eigen::Vector3d t = r.base_from_camera.translation() * 1000;
  const Eigen::Quaterniond q = CanonicalQuaternion(r.base_from_camera.rotation());
  std::string& text = report.text();
  text += fmt::format("{} from {} point pairs (p_in_{} = {} * p_in_{}):\n", name, c.size(), options.base_frame, name,
                      options.camera_frame);
  text += fmt::format("  translation mm   {:10.3f} {:10.3f} {:10.3f}\n", t.x(), t.y(), t.z());
  text += fmt::format("  quaternion xyzw  {:10.6f} {:10.6f} {:10.6f} {:10.6f}\n", q.x(), q.y(), q.z(), q.w());
  text += fmt::format("RMS residual {:.3f} mm (closed form {:.3f} mm); leave-one-out RMS {} (the honest error)\n",
                      r.rms_mm, r.closed_form_rms_mm,
                      r.leave_one_out_rms_mm >= 0 ? fmt::format("{:.3f} mm", r.leave_one_out_rms_mm) : "n/a");
  for (const PointResidual& p : r.points)
    text += fmt::format("  {:<12} {:8.3f} mm  leave-one-out {:8.3f} mm{}\n", p.name, p.residual_mm, p.leave_one_out_mm,
                        p.outlier ? "  outlier" : "");
  text += f["static_transform_publisher"].get<std::string>() + "\n";
  return report;
}

Result<Report> RunApply(const ApplyOptions& options) {
  if (options.points.empty() == !options.point.has_value()) return Fail("give either points or point (exactly one)");
  GRASPKIT_TRY(NamedTransform transform, ReadTransform(options.transform));
  if (options.inverse) transform.parent_from_child = transform.parent_from_child.inverse();
  PointSet in;
  if (options.point) {
    in.names = {"point"};
    in.points_m = {*options.point * (options.unit == LengthUnit::kMillimetre ? 1e-3 : 1.0)};
  } else {
    GRASPKIT_TRY(in, ReadPoints(options.points, options.unit));
  }
  PointSet out = in;
  for (Eigen::Vector3d& p : out.points_m) p = transform.parent_from_child * p;
  const std::string csv = PointsCsv(out, options.unit);
  GRASPKIT_RETURN_IF_ERROR(WriteTextOutputs({{options.output, csv}}, options.overwrite));
  Report report;
  std::string applied = transform.name.empty() ? "the transform" : transform.name;
  if (options.inverse && !transform.name.empty()) {
    const size_t from = transform.name.find("_from_");
    if (from != std::string::npos)
      applied = transform.name.substr(from + 6) + "_from_" + transform.name.substr(0, from);
  }
  report.figures()["transform"] = applied;
  report.figures()["unit"] = options.unit == LengthUnit::kMillimetre ? "mm" : "m";
  report.figures()["points"] = nlohmann::ordered_json::array();
  const double scale = options.unit == LengthUnit::kMillimetre ? 1e3 : 1.0;
  for (size_t k = 0; k < out.points_m.size(); ++k) {
    const Eigen::Vector3d p = out.points_m[k] * scale;
    report.figures()["points"].push_back({{"name", out.names[k].empty() ? std::to_string(k) : out.names[k]},
                                          {"xyz", {p.x(), p.y(), p.z()}}});
  }
  report.text() = fmt::format("applied {} to {} point(s) ({}):\n", applied, out.points_m.size(),
                              options.unit == LengthUnit::kMillimetre ? "mm" : "m") +
                  csv;
  return report;
}

}  // namespace graspkit::calib
