// SPDX-License-Identifier: MIT
// Geometric transforms: each draws one matrix from the current canvas to the next.
// Angles in configurations are degrees, positive = clockwise on screen; positions and
// shifts are fractions of the current canvas.
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "augment/registry.h"
#include "core/geometry_ops.h"

namespace graspkit::augment {

namespace {

double Radians(double degrees) { return degrees * std::numbers::pi / 180; }

Point Centre(cv::Size size) { return {size.width / 2.0, size.height / 2.0}; }

// Sampling and fill shared by the transforms that resample.
struct WarpStyle {
  Interpolation interpolation = Interpolation::kLinear;
  Border border;

  void Describe(ParamList& list) {
    list.Enum("interpolation", &interpolation,
              {{"nearest", Interpolation::kNearest}, {"linear", Interpolation::kLinear},
               {"cubic", Interpolation::kCubic}, {"area", Interpolation::kArea}},
              "how pixels are sampled");
    list.Enum("border", &border.mode,
              {{"constant", BorderMode::kConstant}, {"reflect", BorderMode::kReflect},
               {"replicate", BorderMode::kReplicate}, {"wrap", BorderMode::kWrap}},
              "what fills pixels that come from outside the image");
    list.Colour("fill", &border.fill, "colour of constant borders (one value or [b, g, r])");
  }
  GeometricStep Step(std::string what, const Homography& h, cv::Size size) const {
    return {std::move(what), h, size, interpolation, border};
  }
};

class Flip : public Transform {
 public:
  explicit Flip(bool horizontal) : horizontal_(horizontal) {}
  std::string type() const override { return horizontal_ ? "hflip" : "vflip"; }
  void Describe(ParamList&) override {}
  void Draw(RandomStream&, PlanContext& context) const override {
    const cv::Size size = context.size();
    context.Add(GeometricStep{type(), horizontal_ ? HorizontalFlip(size.width) : VerticalFlip(size.height), size,
                              Interpolation::kNearest, Border{}});
  }

 private:
  bool horizontal_;
};

class Rotate : public Transform {
 public:
  std::string type() const override { return "rotate"; }
  void Describe(ParamList& list) override {
    list.Interval("degrees", &degrees_, -360, 360, "angle range, degrees, positive = clockwise on screen");
    list.Flag("random_sign", &random_sign_, "negate the drawn angle half of the time (degrees: [1, 5] gives +-1..5)");
    list.Flag("expand", &expand_, "grow the canvas to hold the whole rotated image");
    list.OptionalPoint("center", &center_, -10, 10, "rotation centre as fractions of width and height (default the middle)");
    style_.Describe(list);
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    double deg = rng.Uniform(degrees_.lo, degrees_.hi);
    if (random_sign_ && rng.Bernoulli(0.5)) deg = -deg;
    const cv::Size size = context.size();
    const Point about = center_ ? Point{center_->x * size.width, center_->y * size.height} : Centre(size);
    Homography h = Rotation(Radians(deg), about);
    cv::Size out = size;
    if (expand_) {
      const Box box = BoundingBox(Apply(h, CanvasRegion(size)));
      out = cv::Size(static_cast<int>(std::ceil(box.Width() - 1e-9)), static_cast<int>(std::ceil(box.Height() - 1e-9)));
      h = Translation((out.width - box.Width()) / 2 - box.x0, (out.height - box.Height()) / 2 - box.y0) * h;
    }
    context.Add(style_.Step(fmt::format("rotate {:.2f} deg", deg), h, out));
  }

 private:
  Range degrees_{-10, 10};
  bool random_sign_ = false;
  bool expand_ = false;
  std::optional<Point> center_;
  WarpStyle style_;
};

class Scale : public Transform {
 public:
  std::string type() const override { return "scale"; }
  void Describe(ParamList& list) override {
    list.Interval("factor", &factor_, 0.01, 100, "scale factor range (x and y when keep_aspect)");
    list.Flag("keep_aspect", &keep_aspect_, "one factor for both axes");
    list.Interval("factor_y", &factor_y_, 0.01, 100, "y factor range when keep_aspect is false");
    list.OptionalPoint("center", &center_, -10, 10, "fixed point as fractions of width and height (default the middle)");
    style_.Describe(list);
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const double sx = rng.Uniform(factor_.lo, factor_.hi);
    const double sy = keep_aspect_ ? sx : rng.Uniform(factor_y_.lo, factor_y_.hi);
    const cv::Size size = context.size();
    const Point about = center_ ? Point{center_->x * size.width, center_->y * size.height} : Centre(size);
    context.Add(style_.Step(fmt::format("scale {:.3f} x {:.3f}", sx, sy), Scaling(sx, sy, about), size));
  }

 private:
  Range factor_{0.9, 1.1};
  bool keep_aspect_ = true;
  Range factor_y_{0.9, 1.1};
  std::optional<Point> center_;
  WarpStyle style_;
};

class Translate : public Transform {
 public:
  std::string type() const override { return "translate"; }
  void Describe(ParamList& list) override {
    list.Interval("x", &x_, -1, 1, "shift range as a fraction of the width, positive = right");
    list.Interval("y", &y_, -1, 1, "shift range as a fraction of the height, positive = down");
    style_.Describe(list);
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const cv::Size size = context.size();
    const double dx = rng.Uniform(x_.lo, x_.hi) * size.width, dy = rng.Uniform(y_.lo, y_.hi) * size.height;
    context.Add(style_.Step(fmt::format("translate {:.1f}, {:.1f} px", dx, dy), Translation(dx, dy), size));
  }

 private:
  Range x_{-0.1, 0.1}, y_{-0.1, 0.1};
  WarpStyle style_;
};

class ShearTransform : public Transform {
 public:
  std::string type() const override { return "shear"; }
  void Describe(ParamList& list) override {
    list.Interval("x_degrees", &x_, -80, 80, "shear angle range along x, degrees");
    list.Interval("y_degrees", &y_, -80, 80, "shear angle range along y, degrees");
    style_.Describe(list);
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const double ax = rng.Uniform(x_.lo, x_.hi), ay = rng.Uniform(y_.lo, y_.hi);
    const cv::Size size = context.size();
    context.Add(style_.Step(fmt::format("shear {:.2f}, {:.2f} deg", ax, ay), Shear(Radians(ax), Radians(ay), Centre(size)), size));
  }

 private:
  Range x_{-10, 10}, y_{0, 0};
  WarpStyle style_;
};

class Perspective : public Transform {
 public:
  std::string type() const override { return "perspective"; }
  void Describe(ParamList& list) override {
    list.Interval("scale", &scale_, 0, 0.4, "corner shift range, as a fraction of width and height");
    style_.Describe(list);
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const cv::Size size = context.size();
    const double s = rng.Uniform(scale_.lo, scale_.hi);
    const ConvexRegion from = CanvasRegion(size);
    std::vector<Point> to;
    for (const Point& corner : from)
      to.push_back({corner.x + rng.Uniform(-s, s) * size.width, corner.y + rng.Uniform(-s, s) * size.height});
    context.Add(style_.Step(fmt::format("perspective {:.3f}", s), FromFourPoints(from, to), size));
  }

 private:
  Range scale_{0.02, 0.08};
  WarpStyle style_;
};

class Crop : public Transform {
 public:
  std::string type() const override { return "crop"; }
  void Describe(ParamList& list) override {
    list.Size("size", &size_, 0, 100000, "window [width, height] in pixels; [0, 0] = use scale");
    list.Interval("scale", &scale_, 0.01, 1, "window side range as a fraction of each image side (when size is [0, 0])");
    list.Number("min_visibility", &min_visibility_, 0, 1,
                "a window must keep at least this share of every object in view (0 = any window)");
    list.Integer("attempts", &attempts_, 1, 1000, "windows tried for min_visibility before the crop is skipped");
  }
  Status Check(const std::string& where) const override {
    if ((size_.width == 0) != (size_.height == 0))
      return FailAt(where + ".size", fmt::format("must be [0, 0] (use scale) or both sides positive, got [{}, {}]", size_.width, size_.height));
    return {};
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const cv::Size canvas = context.size();
    for (int attempt = 0; attempt < attempts_; ++attempt) {
      cv::Size window = size_;
      if (window.width == 0) {
        const double s = rng.Uniform(scale_.lo, scale_.hi);
        window = cv::Size(std::max(1, static_cast<int>(std::lround(s * canvas.width))),
                          std::max(1, static_cast<int>(std::lround(s * canvas.height))));
      }
      window.width = std::min(window.width, canvas.width);
      window.height = std::min(window.height, canvas.height);
      const int x = static_cast<int>(rng.UniformInt(0, canvas.width - window.width));
      const int y = static_cast<int>(rng.UniformInt(0, canvas.height - window.height));
      const cv::Rect rect(x, y, window.width, window.height);
      if (min_visibility_ > 0 && context.WorstVisibilityIn(rect) < min_visibility_) continue;
      context.Add(GeometricStep{fmt::format("crop {}x{} at {}, {}", rect.width, rect.height, x, y), Translation(-x, -y),
                                window, Interpolation::kNearest, Border{}});
      return;
    }
    context.report().Count("crops skipped (no window kept every object)");
  }

 private:
  cv::Size size_{0, 0};
  Range scale_{0.5, 1.0};
  double min_visibility_ = 0;
  int attempts_ = 10;
};

class Resize : public Transform {
 public:
  explicit Resize(bool letterbox) : letterbox_(letterbox) {
    if (letterbox_) style_.border.fill = cv::Scalar::all(114);
  }
  std::string type() const override { return letterbox_ ? "letterbox" : "resize"; }
  void Describe(ParamList& list) override {
    list.Size("size", &size_, 1, 100000, "output [width, height] in pixels");
    list.Enum("interpolation", &style_.interpolation,
              {{"nearest", Interpolation::kNearest}, {"linear", Interpolation::kLinear},
               {"cubic", Interpolation::kCubic}, {"area", Interpolation::kArea}},
              "how pixels are sampled");
    if (letterbox_) list.Colour("fill", &style_.border.fill, "colour of the padding bars");
  }
  void Draw(RandomStream&, PlanContext& context) const override {
    const cv::Size in = context.size();
    if (!letterbox_) {
      const Homography h = Scaling(double(size_.width) / in.width, double(size_.height) / in.height, {0, 0});
      context.Add(style_.Step(fmt::format("resize to {}x{}", size_.width, size_.height), h, size_));
      return;
    }
    // Keep the aspect ratio; scale so the image fits, to whole pixels, and centre it.
    const double s = std::min(double(size_.width) / in.width, double(size_.height) / in.height);
    const int w = std::max(1, static_cast<int>(std::lround(in.width * s)));
    const int h = std::max(1, static_cast<int>(std::lround(in.height * s)));
    const Homography m = Translation((size_.width - w) / 2, (size_.height - h) / 2) *
                         Scaling(double(w) / in.width, double(h) / in.height, {0, 0});
    context.Add(style_.Step(fmt::format("letterbox to {}x{}", size_.width, size_.height), m, size_));
  }

 private:
  bool letterbox_;
  cv::Size size_{640, 640};
  WarpStyle style_;
};

}  // namespace

TransformTable GeometricTransforms() {
  return {{"hflip", FactoryOf<Flip>(true)},       {"vflip", FactoryOf<Flip>(false)},
          {"rotate", FactoryOf<Rotate>()},        {"scale", FactoryOf<Scale>()},
          {"translate", FactoryOf<Translate>()},  {"shear", FactoryOf<ShearTransform>()},
          {"perspective", FactoryOf<Perspective>()}, {"crop", FactoryOf<Crop>()},
          {"resize", FactoryOf<Resize>(false)},   {"letterbox", FactoryOf<Resize>(true)}};
}

}  // namespace graspkit::augment
