// SPDX-License-Identifier: MIT
#include "augment/composite.h"

#include <cmath>
#include <map>
#include <numbers>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "augment/photometric.h"
#include "core/rle.h"

namespace graspkit::augment {

namespace {

constexpr double kDegree = std::numbers::pi / 180;

// A point drawn uniformly from the region (rejection sampling in its extent); the
// extent's centre when the region is too thin to hit.
Point DrawInRegion(const Background& background, RandomStream& rng) {
  const Box& box = background.region_box;
  for (int i = 0; i < 1000; ++i) {
    const Point p{rng.Uniform(box.x0, box.x1), rng.Uniform(box.y0, box.y1)};
    for (const auto& ring : background.regions) {
      std::vector<cv::Point2f> contour(ring.begin(), ring.end());
      if (cv::pointPolygonTest(contour, cv::Point2f(p), false) >= 0) return p;
    }
  }
  return {(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2};
}

cv::Mat Jitter(const cv::Mat& image, const ObjectJitter& jitter, RandomStream& rng) {
  if (!rng.Bernoulli(jitter.p)) return image;
  const double brightness = rng.Uniform(jitter.brightness.lo, jitter.brightness.hi);
  const double contrast = rng.Uniform(jitter.contrast.lo, jitter.contrast.hi);
  const double hue = rng.Uniform(jitter.hue_deg.lo, jitter.hue_deg.hi);
  const double saturation = rng.Uniform(jitter.saturation.lo, jitter.saturation.hi);
  const double value = rng.Uniform(jitter.value.lo, jitter.value.hi);
  cv::Mat out = image.clone();
  if (brightness != 0 || contrast != 1) AdjustBrightnessContrast(out, brightness, contrast);
  if (hue != 0 || saturation != 1 || value != 1) JitterHsv(out, hue, saturation, value);
  return out;
}

}  // namespace

SceneMaker::SceneMaker(const std::vector<Cutout>& cutouts, const BackgroundSet& backgrounds, CompositeConfig config)
    : cutouts_(&cutouts), backgrounds_(&backgrounds), config_(std::move(config)) {}

Result<SceneMaker> SceneMaker::Create(const std::vector<Cutout>& cutouts, const BackgroundSet& backgrounds,
                                      CompositeConfig config) {
  GRASPKIT_RETURN_IF_ERROR(config.Validate());
  if (cutouts.empty()) return Fail("no source objects to paste");
  if (backgrounds.size() == 0) return Fail("no background images");
  for (const Cutout& cut : cutouts)
    if (cut.image.empty()) return Fail("source object '" + cut.key + "' has no pixels (cut out with masks only)");

  SceneMaker maker(cutouts, backgrounds, std::move(config));
  std::map<std::string, std::vector<size_t>> classes;
  for (size_t i = 0; i < cutouts.size(); ++i) classes[cutouts[i].class_name].push_back(i);
  std::string known;
  for (const auto& [name, list] : classes) known += (known.empty() ? "" : ", ") + name;
  for (const auto& [name, weight] : maker.config_.class_weights) {
    if (!classes.count(name))
      return FailAt("class_weights." + name, fmt::format("no source object has class '{}' (classes: {})", name, known));
  }
  for (const auto& [name, list] : classes) {
    const auto it = maker.config_.class_weights.find(name);
    maker.by_class_.push_back(list);
    maker.class_weights_.push_back(it == maker.config_.class_weights.end() ? 1.0 : it->second);
  }

  // Every object must fit on every background at the smallest scale.
  const double s = maker.config_.scale.lo;
  for (size_t b = 0; b < backgrounds.size(); ++b) {
    const cv::Size out = backgrounds.OutputSize(b);
    for (const Cutout& cut : cutouts) {
      const cv::Rect extent = cv::boundingRect(cut.mask);
      const double w = extent.width * s, h = extent.height * s;
      if (w > out.width || h > out.height) {
        return Fail(fmt::format("background '{}' ({}x{} px) is smaller than object '{}' at the smallest scale {} "
                                "({:.0f}x{:.0f} px): lower scale or use larger backgrounds",
                                backgrounds.name(b), out.width, out.height, cut.key, s, w, h));
      }
    }
  }
  return maker;
}

const Cutout& SceneMaker::DrawCutout(RandomStream& rng) const {
  double total = 0;
  for (double w : class_weights_) total += w;
  double pick = rng.Uniform(0, total);
  size_t c = 0;
  while (c + 1 < class_weights_.size() && (class_weights_[c] <= 0 || pick >= class_weights_[c])) {
    pick -= class_weights_[c];
    ++c;
  }
  const std::vector<size_t>& list = by_class_[c];
  return (*cutouts_)[list[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(list.size()) - 1))]];
}

void SceneMaker::AddObject(SceneStack& stack, const Background& background, RandomStream& rng, Report& report) const {
  const Cutout& cut = DrawCutout(rng);
  const double scale = rng.Uniform(config_.scale.lo, config_.scale.hi);
  const double angle = rng.Uniform(config_.rotation_deg.lo, config_.rotation_deg.hi) * kDegree;
  const double sx = rng.Bernoulli(config_.hflip_p) ? -scale : scale;
  const double sy = rng.Bernoulli(config_.vflip_p) ? -scale : scale;
  const cv::Mat colours = Jitter(cut.image, config_.photometric, rng);
  // Turned and scaled about its centroid, which lands on the drawn position.
  const Homography pose = Rotation(angle, {0, 0}) * Scaling(sx, sy, {0, 0}) * Translation(-cut.centroid.x, -cut.centroid.y);
  for (int attempt = 0; attempt < config_.placement_tries; ++attempt) {
    const Point at = DrawInRegion(background, rng);
    Placement placement = stack.Place(cut, Translation(at.x, at.y) * pose, report);
    if (placement.empty()) continue;
    if (config_.placement == PlacementRule::kWhole &&
        (placement.canvas_px < placement.area_px - 0.5 ||
         rle::IntersectionArea(placement.pixels, background.region_mask) < placement.canvas_px))
      continue;
    if (config_.overlap != OverlapPolicy::kAllow) {
      const double limit = config_.overlap == OverlapPolicy::kForbid ? 0 : config_.max_overlap;
      if (stack.MaxOverlap(placement) > limit) continue;
    }
    stack.Paste(std::move(placement), colours);
    return;
  }
  report.Count("objects left out (no position met the placement and overlap rules)");
}

Result<Scene> SceneMaker::Make(uint64_t index, std::string& background_name, Report& report) const {
  RandomStream rng(config_.seed, "composite", index);
  const size_t b = static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(backgrounds_->size()) - 1));
  GRASPKIT_TRY(const Background background, backgrounds_->Get(b));
  background_name = background.name;
  SceneStack stack(background.image, {config_.edge, config_.feather_px, config_.blur_sigma_px});
  const int64_t n = rng.UniformInt(static_cast<int64_t>(config_.objects.lo), static_cast<int64_t>(config_.objects.hi));
  for (int64_t k = 0; k < n; ++k) AddObject(stack, background, rng, report);
  return stack.Finish({config_.min_visible_fraction, config_.occluded, config_.label_geometry}, report);
}

}  // namespace graspkit::augment
