// SPDX-License-Identifier: MIT
// A transform draws its parameters per image and adds a concrete step to a Plan; the
// pipeline then runs the plan on the pixels and the labels. Drawing first keeps every
// random draw in one place, in one order, from the image's own stream (core/random.h).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "augment/clip.h"
#include "augment/params.h"
#include "augment/warp.h"
#include "core/dataset.h"
#include "core/random.h"
#include "core/report.h"

namespace graspkit::augment {

// A geometric step with its parameters drawn: the map from the current canvas onto the
// next one.
struct GeometricStep {
  std::string what;  // "rotate 7.31 deg", for reports and previews
  Homography dst_from_src = Identity();
  cv::Size size;     // the canvas after the step
  Interpolation interpolation = Interpolation::kLinear;
  Border border;
};

// A photometric step with its parameters drawn; changes pixels only.
struct PhotometricStep {
  std::string what;
  std::function<void(cv::Mat&)> apply;
};

using Step = std::variant<GeometricStep, PhotometricStep>;

struct Plan {
  cv::Size source_size;
  std::vector<Step> steps;
};

// What transforms see while they draw: the current canvas and, for transforms that
// care (random crops keeping objects), where the objects are now.
class PlanContext {
 public:
  PlanContext(cv::Size source_size, const std::vector<Object>& objects, Report& report);

  cv::Size size() const { return size_; }
  void Add(GeometricStep step);
  void Add(PhotometricStep step);
  // The smallest share of any object's area that `window` (a rectangle of the current
  // canvas) keeps; objects already out of view or without area are skipped; 1 when none.
  double WorstVisibilityIn(const cv::Rect& window);
  Report& report() { return report_; }
  Plan Finish() { return std::move(plan_); }

 private:
  void EnsureOutlines();

  cv::Size size_;
  const std::vector<Object>& objects_;
  Report& report_;
  Plan plan_;
  bool have_outlines_ = false;
  std::vector<ConvexRegion> outlines_;  // convex hull of each object, current frame
};

class Transform {
 public:
  virtual ~Transform() = default;
  // The name used in configurations ("rotate").
  virtual std::string type() const = 0;
  // Registers this transform's own keys (besides p and weight).
  virtual void Describe(ParamList& params) = 0;
  // Rules between keys, beyond each key's own bounds; `where` prefixes the key path.
  virtual Status Check(const std::string& /*where*/) const { return {}; }
  // Draws the parameters and adds the step(s) (the p draw has already passed).
  virtual void Draw(RandomStream& rng, PlanContext& context) const = 0;
  // Nested transforms (one_of, some_of); nullptr for leaves.
  virtual std::vector<std::unique_ptr<Transform>>* children() { return nullptr; }
  const std::vector<std::unique_ptr<Transform>>* children() const {
    return const_cast<Transform*>(this)->children();
  }

  // Applied with probability p; as a child of one_of, chosen with relative `weight`.
  double p = 1.0;
  double weight = 1.0;

  // Draws p, then the parameters when it passes.
  void MaybeDraw(RandomStream& rng, PlanContext& context) const {
    if (rng.Bernoulli(p)) Draw(rng, context);
  }
  // Every key: p, weight (children of one_of only, see `in_one_of`), then Describe's.
  ParamList Params(bool in_one_of) const;
  // Checks every key's bounds and Check(), recursively; `where` is this transform's path.
  Status Validate(const std::string& where, bool in_one_of = false) const;
};

}  // namespace graspkit::augment
