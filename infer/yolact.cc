// SPDX-License-Identifier: MIT
#include "infer/yolact.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "core/rle.h"

namespace graspkit::infer {
namespace {

constexpr int kScales[] = {24, 48, 96, 192, 384};
constexpr float kAspectRatios[] = {1.f, 0.5f, 2.f};

struct NormalisedBox {
  float x0, y0, x1, y1;
};

// YOLACT's sanitize_coordinates: scaled, ordered, widened by `padding`, clamped.
std::pair<float, float> Sanitize(float a, float b, int size, int padding) {
  a *= static_cast<float>(size);
  b *= static_cast<float>(size);
  return {std::max(std::min(a, b) - static_cast<float>(padding), 0.f),
          std::min(std::max(a, b) + static_cast<float>(padding), static_cast<float>(size))};
}

float Iou(const NormalisedBox& a, const NormalisedBox& b) {
  const float w = std::max(std::min(a.x1, b.x1) - std::max(a.x0, b.x0), 0.f);
  const float h = std::max(std::min(a.y1, b.y1) - std::max(a.y0, b.y0), 0.f);
  const float inter = w * h;
  const float area_a = (a.x1 - a.x0) * (a.y1 - a.y0), area_b = (b.x1 - b.x0) * (b.y1 - b.y0);
  return inter / (area_a + area_b - inter);
}

}  // namespace

std::vector<float> YolactPriors(int size) {
  std::vector<int> convs;
  int s = size;
  for (int k = 0; k < 3; ++k) s = (s + 1) / 2;
  convs.push_back(s);
  for (int k = 0; k < 4; ++k) convs.push_back((convs.back() + 1) / 2);
  std::vector<float> priors;
  for (size_t level = 0; level < convs.size(); ++level) {
    const int conv = convs[level];
    const int scale = size == 550 ? kScales[level] : static_cast<int>(kScales[level] / 550.0 * size);
    for (int j = 0; j < conv; ++j) {
      for (int i = 0; i < conv; ++i) {
        // Python floats (double), stored as float32 like YOLACT's prior tensor.
        const double x = (i + 0.5) / conv, y = (j + 0.5) / conv;
        for (float ar : kAspectRatios) {
          const double w = scale * std::sqrt(static_cast<double>(ar)) / size;
          priors.insert(priors.end(), {static_cast<float>(x), static_cast<float>(y), static_cast<float>(w),
                                       static_cast<float>(w)});
        }
      }
    }
  }
  return priors;
}

std::vector<Object> YolactDetect(const HeadLayout& layout, const std::vector<cv::Mat>& outputs,
                                 const std::vector<float>& priors, const YolactSettings& settings, int photo_width,
                                 int photo_height, const std::vector<int>& category_ids) {
  const cv::Mat& loc = outputs[static_cast<size_t>(layout.loc)];
  const cv::Mat& conf = outputs[static_cast<size_t>(layout.conf)];
  const cv::Mat& coefficients = outputs[static_cast<size_t>(layout.mask)];
  const cv::Mat& proto = outputs[static_cast<size_t>(layout.prototypes)];
  const int n = loc.size[1], columns = conf.size[2], nc = layout.classes, nm = layout.extra_channels;
  const float* conf_data = conf.ptr<float>();
  // Candidates: priors whose best class score (background excluded) exceeds conf.
  std::vector<int> candidates;
  std::vector<float> probabilities(static_cast<size_t>(columns));
  std::vector<float> scores;  // [candidate][class]
  for (int p = 0; p < n; ++p) {
    const float* row = conf_data + static_cast<size_t>(p) * columns;
    const float* prob = row;
    if (!layout.conf_softmax) {
      const float top = *std::max_element(row, row + columns);
      float sum = 0;
      for (int c = 0; c < columns; ++c) sum += (probabilities[c] = std::exp(row[c] - top));
      for (int c = 0; c < columns; ++c) probabilities[c] /= sum;
      prob = probabilities.data();
    }
    const float best = *std::max_element(prob + 1, prob + columns);
    if (!(best > settings.conf)) continue;
    candidates.push_back(p);
    scores.insert(scores.end(), prob + 1, prob + columns);
  }
  if (candidates.empty()) return {};
  std::vector<NormalisedBox> boxes(candidates.size());
  const float* l = loc.ptr<float>();
  for (size_t k = 0; k < candidates.size(); ++k) {
    const float* pr = priors.data() + 4 * static_cast<size_t>(candidates[k]);
    const float* d = l + 4 * static_cast<size_t>(candidates[k]);
    const float cx = pr[0] + d[0] * 0.1f * pr[2], cy = pr[1] + d[1] * 0.1f * pr[3];
    const float w = pr[2] * std::exp(d[2] * 0.2f), h = pr[3] * std::exp(d[3] * 0.2f);
    const float x0 = cx - w / 2, y0 = cy - h / 2;
    boxes[k] = {x0, y0, w + x0, h + y0};
  }
  // Fast NMS per class, then the best max_det over all classes (ties in class, then rank order).
  struct Kept {
    int candidate, category;
    float score;
  };
  std::vector<Kept> kept;
  std::vector<int> order(candidates.size());
  for (int c = 0; c < nc; ++c) {
    std::iota(order.begin(), order.end(), 0);
    const auto score = [&](int k) { return scores[static_cast<size_t>(k) * nc + c]; };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score(a) > score(b); });
    const size_t ranked = std::min(order.size(), static_cast<size_t>(settings.top_k));
    for (size_t j = 0; j < ranked; ++j) {
      float worst = 0;
      for (size_t i = 0; i < j; ++i) worst = std::max(worst, Iou(boxes[order[i]], boxes[order[j]]));
      if (worst <= settings.iou) kept.push_back({order[j], c, score(order[j])});
    }
  }
  std::stable_sort(kept.begin(), kept.end(), [](const Kept& a, const Kept& b) { return a.score > b.score; });
  if (kept.size() > static_cast<size_t>(settings.max_det)) kept.resize(static_cast<size_t>(settings.max_det));

  const int mh = proto.size[1], mw = proto.size[2];
  const float* protos = proto.ptr<float>();
  const float* coefficient_data = coefficients.ptr<float>();
  std::vector<Object> objects;
  objects.reserve(kept.size());
  for (const Kept& k : kept) {
    const NormalisedBox& b = boxes[static_cast<size_t>(k.candidate)];
    const float* coef = coefficient_data + static_cast<size_t>(candidates[k.candidate]) * nm;
    const auto [cx0, cx1] = Sanitize(b.x0, b.x1, mw, 1);
    const auto [cy0, cy1] = Sanitize(b.y0, b.y1, mh, 1);
    cv::Mat logits(mh, mw, CV_32F, cv::Scalar(0));
    for (int r = 0; r < mh; ++r) {
      const float row = static_cast<float>(r);
      if (!(row >= cy0 && row < cy1)) continue;
      float* out = logits.ptr<float>(r);
      for (int c = 0; c < mw; ++c) {
        const float col = static_cast<float>(c);
        if (!(col >= cx0 && col < cx1)) continue;
        const float* p = protos + (static_cast<size_t>(r) * mw + c) * nm;
        float sum = 0;
        for (int m = 0; m < nm; ++m) sum += p[m] * coef[m];
        out[c] = 1.f / (1.f + std::exp(-sum));
      }
    }
    cv::Mat photo;
    cv::resize(logits, photo, cv::Size(photo_width, photo_height), 0, 0, cv::INTER_LINEAR);
    const auto [x0, x1] = Sanitize(b.x0, b.x1, photo_width, 0);
    const auto [y0, y1] = Sanitize(b.y0, b.y1, photo_height, 0);
    Object o;
    o.category_id = category_ids[static_cast<size_t>(k.category)];
    o.score = k.score;
    // YOLACT's boxes.long(): truncated to whole pixels (all are >= 0 here).
    o.bbox = Box{std::trunc(x0), std::trunc(y0), std::trunc(x1), std::trunc(y1)};
    o.geometry = rle::Encode(photo > 0.5f);
    objects.push_back(std::move(o));
  }
  return objects;
}

}  // namespace graspkit::infer
