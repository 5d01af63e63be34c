// SPDX-License-Identifier: MIT
#include "infer/nms.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace graspkit::infer {
namespace {

// Indices sorted by descending score (ties by position, so the order is reproducible).
std::vector<int> ByScore(const std::vector<Candidate>& c) {
  std::vector<int> order(c.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return c[a].score > c[b].score; });
  if (order.size() > static_cast<size_t>(kMaxNmsCandidates)) order.resize(kMaxNmsCandidates);
  return order;
}

struct Covariance {
  float a, b, c;
};
Covariance CovarianceOf(float w, float h, float angle) {
  const float a = w * w / 12.f, b = h * h / 12.f;
  const float cos = std::cos(angle), sin = std::sin(angle);
  return {a * cos * cos + b * sin * sin, a * sin * sin + b * cos * cos, (a - b) * cos * sin};
}

}  // namespace

std::vector<int> ClassNms(const std::vector<Candidate>& candidates, float iou, bool agnostic, int max_kept) {
  const std::vector<int> order = ByScore(candidates);
  const size_t n = order.size();
  std::vector<float> x0(n), y0(n), x1(n), y1(n), area(n);
  for (size_t k = 0; k < n; ++k) {
    const Candidate& c = candidates[static_cast<size_t>(order[k])];
    const float offset = agnostic ? 0.f : static_cast<float>(c.category) * kClassOffset;
    x0[k] = c.x0 + offset, y0[k] = c.y0 + offset, x1[k] = c.x1 + offset, y1[k] = c.y1 + offset;
    area[k] = (x1[k] - x0[k]) * (y1[k] - y0[k]);
  }
  std::vector<char> suppressed(n, 0);
  std::vector<int> kept;
  for (size_t i = 0; i < n && static_cast<int>(kept.size()) < max_kept; ++i) {
    if (suppressed[i]) continue;
    kept.push_back(order[i]);
    for (size_t j = i + 1; j < n; ++j) {
      if (suppressed[j]) continue;
      const float w = std::max(0.f, std::min(x1[i], x1[j]) - std::max(x0[i], x0[j]));
      const float h = std::max(0.f, std::min(y1[i], y1[j]) - std::max(y0[i], y0[j]));
      const float inter = w * h;
      if (inter / (area[i] + area[j] - inter) > iou) suppressed[j] = 1;
    }
  }
  return kept;
}

float ProbIou(const Candidate& p, const Candidate& q) {
  constexpr float eps = 1e-7f;
  const Covariance c1 = CovarianceOf(p.x1, p.y1, p.angle_rad), c2 = CovarianceOf(q.x1, q.y1, q.angle_rad);
  const float a = c1.a + c2.a, b = c1.b + c2.b, c = c1.c + c2.c;
  const float dx = p.x0 - q.x0, dy = p.y0 - q.y0;
  const float denominator = a * b - c * c + eps;
  const float t1 = (a * dy * dy + b * dx * dx) / denominator * 0.25f;
  const float t2 = (c * (q.x0 - p.x0) * dy) / denominator * 0.5f;
  const float det1 = std::max(0.f, c1.a * c1.b - c1.c * c1.c), det2 = std::max(0.f, c2.a * c2.b - c2.c * c2.c);
  const float t3 = std::log((a * b - c * c) / (4.f * std::sqrt(det1 * det2) + eps) + eps) * 0.5f;
  const float bd = std::clamp(t1 + t2 + t3, eps, 100.f);
  const float hd = std::sqrt(1.f - std::exp(-bd) + eps);
  return 1.f - hd;
}

std::vector<int> RotatedFastNms(const std::vector<Candidate>& candidates, float iou, bool agnostic, int max_kept) {
  const std::vector<int> order = ByScore(candidates);
  std::vector<Candidate> shifted(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    shifted[k] = candidates[static_cast<size_t>(order[k])];
    const float offset = agnostic ? 0.f : static_cast<float>(shifted[k].category) * kClassOffset;
    shifted[k].x0 += offset;
    shifted[k].y0 += offset;
  }
  std::vector<int> kept;
  for (size_t j = 0; j < shifted.size() && static_cast<int>(kept.size()) < max_kept; ++j) {
    bool drop = false;
    for (size_t i = 0; i < j && !drop; ++i) {
      // Boxes of other classes sit 7680 px apart: their probiou is 0 (skip the arithmetic).
      if (!agnostic && shifted[i].category != shifted[j].category) continue;
      drop = ProbIou(shifted[i], shifted[j]) >= iou;
    }
    if (!drop) kept.push_back(order[j]);
  }
  return kept;
}

}  // namespace graspkit::infer
