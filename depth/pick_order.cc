// SPDX-License-Identifier: MIT
#include "depth/pick_order.h"

#include <cmath>
#include <map>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace graspkit::depth {

std::vector<std::pair<int, int>> FindSupports(const std::vector<PickCandidate>& objects, cv::Size size) {
  constexpr double kStep = 0.005;      // a height difference across the border that counts
  constexpr double kTolerance = 0.015;  // a's low points may sit this far below b's top
  // Only the box around the regions is looked at (the rest of the image holds no object).
  cv::Rect box;
  for (const PickCandidate& o : objects)
    if (o.found && o.pixels && !o.pixels->empty()) box |= cv::boundingRect(*o.pixels);
  box &= cv::Rect(cv::Point(0, 0), size);
  if (box.empty()) return {};
  cv::Mat label(box.size(), CV_32S, cv::Scalar(-1));
  cv::Mat height(box.size(), CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  for (size_t k = 0; k < objects.size(); ++k) {
    if (!objects[k].found || !objects[k].pixels) continue;
    const auto& pixels = *objects[k].pixels;
    for (size_t i = 0; i < pixels.size(); ++i) {
      int& l = label.at<int>(pixels[i] - box.tl());
      if (l >= 0) continue;  // overlapping regions: the first keeps the pixel
      l = static_cast<int>(k);
      height.at<float>(pixels[i] - box.tl()) = (*objects[k].heights)[i];
    }
  }
  std::map<std::pair<int, int>, int> above;  // (a, b) -> border pixel pairs where a is higher
  for (int r = 0; r < box.height; ++r) {
    for (int c = 0; c < box.width; ++c) {
      const int a = label.at<int>(r, c);
      if (a < 0) continue;
      const double ha = height.at<float>(r, c);
      for (const cv::Point step : {cv::Point(1, 0), cv::Point(0, 1)}) {
        const int rr = r + step.y, cc = c + step.x;
        if (rr >= box.height || cc >= box.width) continue;
        const int b = label.at<int>(rr, cc);
        if (b < 0 || b == a) continue;
        const double hb = height.at<float>(rr, cc);
        if (!std::isfinite(ha) || !std::isfinite(hb)) continue;
        if (ha > hb + kStep) ++above[{a, b}];
        else if (hb > ha + kStep) ++above[{b, a}];
      }
    }
  }
  std::vector<std::pair<int, int>> supports;
  for (const auto& [pair, count] : above) {
    const auto [a, b] = pair;
    auto reverse = above.find({b, a});
    const int against = reverse == above.end() ? 0 : reverse->second;
    if (count < 5 || count < 0.6 * (count + against)) continue;
    if (objects[a].low_height_m < objects[b].top_height_m - kTolerance) continue;
    if (objects[a].top_height_m <= objects[b].top_height_m) continue;
    supports.push_back(pair);
  }
  return supports;
}

std::vector<PickDecision> OrderPicks(const std::vector<PickCandidate>& objects,
                                     const std::vector<std::pair<int, int>>& supports, double prior_weight) {
  const size_t n = objects.size();
  std::vector<PickDecision> out(n);
  std::vector<std::vector<int>> carried(n);  // carried[b]: objects resting on b
  for (const auto& [a, b] : supports) carried[b].push_back(a);
  // How reasons and rests_on name an object: its name, or its position here.
  auto id = [&](int i) { return objects[i].name >= 0 ? objects[i].name : i; };
  auto listed = [&](const std::vector<int>& indices) {
    std::string text;
    for (int i : indices) text += (text.empty() ? "#" : ", #") + std::to_string(id(i));
    return text;
  };
  std::vector<std::vector<int>> rests_on(n);
  for (const auto& [a, b] : supports) rests_on[a].push_back(b);
  for (size_t i = 0; i < n; ++i)
    for (int b : rests_on[i]) out[i].rests_on.push_back(id(b));
  std::vector<bool> picked(n, false);
  auto key = [&](size_t i) { return objects[i].mean_height_m - prior_weight * objects[i].prior_sigma_m; };
  int next = 1;
  for (;;) {
    int best = -1;
    bool blocked_any = false;
    for (size_t i = 0; i < n; ++i) {
      if (picked[i] || !objects[i].found) continue;
      bool free = true;
      for (int a : carried[i]) free &= picked[a] || !objects[a].found;
      if (!free) {
        blocked_any = true;
        continue;
      }
      if (best < 0 || key(i) > key(best)) best = static_cast<int>(i);
    }
    if (best < 0) {
      if (!blocked_any) break;
      // A cycle of supports (should not happen): fall back to the key alone.
      for (size_t i = 0; i < n; ++i)
        if (!picked[i] && objects[i].found && (best < 0 || key(i) > key(best))) best = static_cast<int>(i);
      if (best < 0) break;
    }
    picked[best] = true;
    PickDecision& d = out[best];
    d.order = next++;
    std::string why = fmt::format("upper surface {:.1f} mm above the table", objects[best].mean_height_m * 1000);
    if (objects[best].prior_sigma_m > 0)
      why += fmt::format(", class prior sigma {:.1f} mm (key {:.1f} mm)", objects[best].prior_sigma_m * 1000,
                         key(best) * 1000);
    std::string lead = d.order == 1 ? "highest of the objects nothing rests on" : "next highest free object";
    if (!carried[best].empty())
      lead += " once " + listed(carried[best]) + " resting on it " + (carried[best].size() == 1 ? "was" : "were") +
              " taken";
    if (!rests_on[best].empty()) lead += "; rests on " + listed(rests_on[best]);
    d.reason = lead + ": " + why;
  }
  return out;
}

}  // namespace graspkit::depth
