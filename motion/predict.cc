// SPDX-License-Identifier: MIT
#include "motion/predict.h"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <fmt/format.h>

namespace graspkit::motion {
namespace {

constexpr double kPi = std::numbers::pi;

double WrapHalfTurn(double angle) {  // to [-pi/2, pi/2)
  return angle - kPi * std::floor((angle + kPi / 2) / kPi);
}

bool HasAngles(const PredictItem& item) {
  for (const Observation& o : item.observed)
    if (std::isnan(o.angle_rad)) return false;
  return true;
}

// Circular mean of grasp angles (180-degree periodic) after subtracting `rate` * (t - t0).
double MeanAngle(const PredictItem& item, double rate = 0, double t0 = 0) {
  double c = 0, s = 0;
  for (const Observation& o : item.observed) {
    const double phi = 2 * (o.angle_rad - rate * (o.t_s - t0));
    c += std::cos(phi);
    s += std::sin(phi);
  }
  return std::atan2(s, c) / 2;
}

// Least-squares rate of the grasp angle, unwrapped in doubled-angle space.
double AngleRate(const PredictItem& item) {
  const size_t n = item.observed.size();
  if (n < 2) return 0;
  std::vector<double> phi(n);
  phi[0] = 2 * item.observed[0].angle_rad;
  for (size_t i = 1; i < n; ++i)
    phi[i] = phi[i - 1] + std::remainder(2 * item.observed[i].angle_rad - phi[i - 1], 2 * kPi);
  double mt = 0, mp = 0;
  for (size_t i = 0; i < n; ++i) mt += item.observed[i].t_s / n, mp += phi[i] / n;
  double num = 0, den = 0;
  for (size_t i = 0; i < n; ++i) {
    num += (item.observed[i].t_s - mt) * (phi[i] - mp);
    den += (item.observed[i].t_s - mt) * (item.observed[i].t_s - mt);
  }
  return den > 0 ? num / den / 2 : 0;
}

// Least-squares polynomials (degree 1 or 2) of the position against time, in a frame
// turned by `direction`: with a known belt direction the position across the belt is
// fitted as a constant (degree 0) and only the position along it moves.
struct PolyFit {
  Eigen::Vector3d along{0, 0, 0}, across{0, 0, 0};  // coefficients of 1, (t - t0), (t - t0)^2
  double t0 = 0, cs = 1, sn = 0;
  Point At(double t) const {
    const double d = t - t0;
    const double a = along[0] + along[1] * d + along[2] * d * d, c = across[0] + across[1] * d + across[2] * d * d;
    return {cs * a - sn * c, sn * a + cs * c};
  }
};

Eigen::Vector3d FitAxis(const std::vector<double>& dt, const std::vector<double>& v, int degree) {
  const int n = static_cast<int>(v.size());
  degree = std::min(degree, n - 1);
  Eigen::MatrixXd a(n, degree + 1);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k <= degree; ++k) a(i, k) = std::pow(dt[i], k);
    b[i] = v[i];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  Eigen::Vector3d out(0, 0, 0);
  for (int k = 0; k <= degree; ++k) out[k] = c[k];
  return out;
}

PolyFit FitPolynomial(const PredictItem& item, int degree, const std::optional<double>& direction) {
  PolyFit fit;
  fit.t0 = item.observed.back().t_s;
  if (direction) fit.cs = std::cos(*direction), fit.sn = std::sin(*direction);
  std::vector<double> dt, along, across;
  for (const Observation& o : item.observed) {
    dt.push_back(o.t_s - fit.t0);
    along.push_back(fit.cs * o.p.x + fit.sn * o.p.y);
    across.push_back(-fit.sn * o.p.x + fit.cs * o.p.y);
  }
  fit.along = FitAxis(dt, along, degree);
  fit.across = FitAxis(dt, across, direction ? 0 : degree);
  return fit;
}

std::vector<PredictedStep> PredictPolynomial(const PredictItem& item, const PredictOptions& o, int degree) {
  const PolyFit fit = FitPolynomial(item, degree, o.belt_direction_rad);
  const bool angles = HasAngles(item);
  const double rate = angles && degree >= 2 ? AngleRate(item) : 0;
  const double t0 = item.observed.back().t_s;
  const double mean = angles ? MeanAngle(item, rate, t0) : NAN;
  std::vector<PredictedStep> steps;
  for (double t : item.future_t_s) steps.push_back({fit.At(t), angles ? WrapHalfTurn(mean + rate * (t - t0)) : NAN});
  return steps;
}

std::vector<PredictedStep> PredictKalman(const PredictItem& item, const PredictOptions& o) {
  Eigen::Vector4d x(item.observed[0].p.x, item.observed[0].p.y, 0, 0);
  const double r = o.observation_noise_px * o.observation_noise_px;
  Eigen::Matrix4d p = Eigen::Vector4d(r, r, 1e6, 1e6).asDiagonal();
  const double q = o.acceleration_noise * o.acceleration_noise;
  auto predict = [&](double dt) {
    Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
    f(0, 2) = f(1, 3) = dt;
    Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
    for (int a = 0; a < 2; ++a) {
      noise(a, a) = q * dt * dt * dt / 3;
      noise(a, a + 2) = noise(a + 2, a) = q * dt * dt / 2;
      noise(a + 2, a + 2) = q * dt;
    }
    x = f * x;
    p = f * p * f.transpose() + noise;
  };
  for (size_t i = 1; i < item.observed.size(); ++i) {
    predict(item.observed[i].t_s - item.observed[i - 1].t_s);
    const Eigen::Matrix2d s = p.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * r;
    const Eigen::Matrix<double, 4, 2> gain = p.leftCols<2>() * s.inverse();
    x += gain * (Eigen::Vector2d(item.observed[i].p.x, item.observed[i].p.y) - x.head<2>());
    p -= gain * p.topRows<2>();
  }
  if (o.belt_direction_rad) {
    const Eigen::Vector2d d(std::cos(*o.belt_direction_rad), std::sin(*o.belt_direction_rad));
    x.tail<2>() = d * d.dot(x.tail<2>());
  }
  const bool angles = HasAngles(item);
  const double mean = angles ? MeanAngle(item) : NAN;
  std::vector<PredictedStep> steps;
  const double t0 = item.observed.back().t_s;
  for (double t : item.future_t_s) {
    const double dt = t - t0;
    steps.push_back({{x[0] + x[2] * dt, x[1] + x[3] * dt}, angles ? WrapHalfTurn(mean) : NAN});
  }
  return steps;
}

// ---- circle ---------------------------------------------------------------------------

struct Turntable {
  Point centre;
  std::vector<double> radius;  // per item
  bool ok = false;
};

// Concentric circles, one radius per object, one centre. Algebraic: x^2 + y^2 + D x + E y
// + F_j = 0 with D, E shared; each F_j is the object's mean, so subtracting every object's
// means leaves a least-squares problem in D and E alone. Geometric: Gauss-Newton on the
// centre with each radius at its optimum (the mean distance; variable projection), so
// each step is a 2 x 2 solve however many objects share the table.
Turntable FitTurntable(const std::vector<const PredictItem*>& items, const std::optional<Point>& known) {
  Turntable fit;
  const size_t n = items.size();
  size_t rows = 0;
  for (const PredictItem* item : items) rows += item->observed.size();
  if (known) {
    fit.centre = *known;
  } else {
    if (rows < n + 2) return fit;
    Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
    Eigen::Vector2d atb = Eigen::Vector2d::Zero();
    for (const PredictItem* item : items) {
      double mx = 0, my = 0, mz = 0;
      const double m = static_cast<double>(item->observed.size());
      for (const Observation& o : item->observed) mx += o.p.x / m, my += o.p.y / m, mz += (o.p.x * o.p.x + o.p.y * o.p.y) / m;
      for (const Observation& o : item->observed) {
        const Eigen::Vector2d a(o.p.x - mx, o.p.y - my);
        const double b = -((o.p.x * o.p.x + o.p.y * o.p.y) - mz);
        ata += a * a.transpose();
        atb += a * b;
      }
    }
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(ata);
    if (lu.rank() < 2 || std::abs(ata.determinant()) < 1e-9 * (ata.norm() * ata.norm() + 1e-300)) return fit;
    const Eigen::Vector2d de = lu.solve(atb);
    fit.centre = {-de[0] / 2, -de[1] / 2};
  }
  auto radii = [&](const Point& c) {
    std::vector<double> r(n, 0);
    for (size_t j = 0; j < n; ++j) {
      for (const Observation& o : items[j]->observed) r[j] += cv::norm(o.p - c);
      r[j] /= items[j]->observed.size();
    }
    return r;
  };
  if (!known)
    for (int iteration = 0; iteration < 20; ++iteration) {
      Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
      Eigen::Vector2d jtr = Eigen::Vector2d::Zero();
      for (const PredictItem* item : items) {
        // Residual |p - c| - mean |p - c|; its gradient in c is -(u - mean u), u the unit vector.
        std::vector<Eigen::Vector2d> u;
        std::vector<double> d;
        Eigen::Vector2d mu(0, 0);
        double md = 0;
        for (const Observation& o : item->observed) {
          const Eigen::Vector2d v(o.p.x - fit.centre.x, o.p.y - fit.centre.y);
          const double len = std::max(v.norm(), 1e-12);
          u.push_back(v / len);
          d.push_back(len);
          mu += v / len;
          md += len;
        }
        mu /= static_cast<double>(u.size());
        md /= static_cast<double>(u.size());
        for (size_t i = 0; i < u.size(); ++i) {
          const Eigen::Vector2d g = -(u[i] - mu);
          jtj += g * g.transpose();
          jtr += g * (d[i] - md);
        }
      }
      const Eigen::FullPivLU<Eigen::Matrix2d> lu(jtj);
      if (lu.rank() < 2) break;
      const Eigen::Vector2d step = lu.solve(-jtr);
      fit.centre += Point{step[0], step[1]};
      if (step.norm() < 1e-10) break;
    }
  fit.radius = radii(fit.centre);
  fit.ok = std::isfinite(fit.centre.x) && std::isfinite(fit.centre.y);
  for (double r : fit.radius) fit.ok = fit.ok && std::isfinite(r) && r > 0 && r < 1e4;
  return fit;
}

void PredictGroupOnCircle(const std::vector<const PredictItem*>& items, const PredictOptions& o,
                          std::vector<std::vector<PredictedStep>>& out) {
  const Turntable table = FitTurntable(items, o.turntable_centre);
  if (!table.ok) {
    for (const PredictItem* item : items) out.push_back(PredictPolynomial(*item, o, 1));
    return;
  }
  // One angular rate for the platform: least squares over every object's unwrapped angle
  // about the centre, each object with its own mean.
  std::vector<std::vector<double>> alpha(items.size());
  std::vector<double> mean_t(items.size(), 0), mean_a(items.size(), 0);
  double num = 0, den = 0;
  for (size_t j = 0; j < items.size(); ++j) {
    const auto& obs = items[j]->observed;
    for (size_t i = 0; i < obs.size(); ++i) {
      const double a = std::atan2(obs[i].p.y - table.centre.y, obs[i].p.x - table.centre.x);
      alpha[j].push_back(i == 0 ? a : alpha[j][i - 1] + std::remainder(a - alpha[j][i - 1], 2 * kPi));
      mean_t[j] += obs[i].t_s / obs.size();
      mean_a[j] += alpha[j][i] / obs.size();
    }
    for (size_t i = 0; i < obs.size(); ++i) {
      num += (obs[i].t_s - mean_t[j]) * (alpha[j][i] - mean_a[j]);
      den += (obs[i].t_s - mean_t[j]) * (obs[i].t_s - mean_t[j]);
    }
  }
  const double omega = den > 0 ? num / den : 0;
  for (size_t j = 0; j < items.size(); ++j) {
    const PredictItem& item = *items[j];
    const bool angles = HasAngles(item);
    const double grasp = angles ? MeanAngle(item, omega, mean_t[j]) : NAN;
    std::vector<PredictedStep> steps;
    for (double t : item.future_t_s) {
      const double a = mean_a[j] + omega * (t - mean_t[j]);
      steps.push_back({table.centre + Point{std::cos(a), std::sin(a)} * table.radius[j],
                       angles ? WrapHalfTurn(grasp + omega * (t - mean_t[j])) : NAN});
    }
    out.push_back(std::move(steps));
  }
}

}  // namespace

Status PredictOptions::Validate() const {
  if (!(observation_noise_px > 0))
    return Fail(fmt::format("observation_noise_px: value must be > 0, got {}", observation_noise_px));
  if (!(acceleration_noise > 0))
    return Fail(fmt::format("acceleration_noise: value must be > 0, got {}", acceleration_noise));
  return {};
}

std::vector<std::vector<PredictedStep>> PredictPhysics(const std::vector<PredictItem>& items, const PredictOptions& o) {
  std::vector<std::vector<PredictedStep>> out;
  out.reserve(items.size());
  if (o.method != PredictMethod::kCircle) {
    for (const PredictItem& item : items) {
      if (o.method == PredictMethod::kKalman) out.push_back(PredictKalman(item, o));
      else out.push_back(PredictPolynomial(item, o, o.method == PredictMethod::kConstantAcceleration ? 2 : 1));
    }
    return out;
  }
  PredictOptions grouped = o;
  if (o.centre_from_all && !o.turntable_centre) {
    std::vector<const PredictItem*> all;
    for (const PredictItem& item : items) all.push_back(&item);
    grouped.turntable_centre = FitTurntableCentre(all);
  }
  for (size_t first = 0; first < items.size();) {
    size_t last = first + 1;
    while (last < items.size() && items[last].group == items[first].group) ++last;
    std::vector<const PredictItem*> group;
    for (size_t k = first; k < last; ++k) group.push_back(&items[k]);
    PredictGroupOnCircle(group, grouped, out);
    first = last;
  }
  return out;
}

std::optional<Point> FitTurntableCentre(const std::vector<const PredictItem*>& items) {
  const Turntable table = FitTurntable(items, std::nullopt);
  if (!table.ok) return std::nullopt;
  return table.centre;
}

const char* PredictMethodName(PredictMethod method) {
  switch (method) {
    case PredictMethod::kConstantVelocity: return "cv";
    case PredictMethod::kConstantAcceleration: return "ca";
    case PredictMethod::kKalman: return "kalman";
    case PredictMethod::kCircle: return "circle";
  }
  return "?";
}

Result<PredictMethod> ParsePredictMethod(const std::string& name) {
  for (PredictMethod m : {PredictMethod::kConstantVelocity, PredictMethod::kConstantAcceleration, PredictMethod::kKalman,
                          PredictMethod::kCircle})
    if (name == PredictMethodName(m)) return m;
  return Fail("unknown prediction method '" + name + "' (known: cv, ca, kalman, circle, model)");
}

}  // namespace graspkit::motion
