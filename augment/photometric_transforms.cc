// SPDX-License-Identifier: MIT
// Photometric transforms: draw the parameters of one photometric.h operation.
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "augment/photometric.h"
#include "augment/registry.h"

namespace graspkit::augment {

namespace {

class GaussianBlurTransform : public Transform {
 public:
  std::string type() const override { return "gaussian_blur"; }
  void Describe(ParamList& list) override {
    list.Interval("sigma", &sigma_, 0.05, 50, "standard deviation range, pixels");
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const double sigma = rng.Uniform(sigma_.lo, sigma_.hi);
    context.Add(PhotometricStep{fmt::format("gaussian_blur {:.2f} px", sigma), [=](cv::Mat& m) { GaussianBlur(m, sigma); }});
  }

 private:
  Range sigma_{0.5, 1.5};
};

class MotionBlurTransform : public Transform {
 public:
  std::string type() const override { return "motion_blur"; }
  void Describe(ParamList& list) override {
    list.Interval("length", &length_, 1, 201, "blur length range, pixels (drawn as a whole number)");
    list.Interval("angle", &angle_, -360, 360, "direction range, degrees clockwise from +x");
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const int length = static_cast<int>(rng.UniformInt(static_cast<int64_t>(std::ceil(length_.lo)),
                                                        static_cast<int64_t>(std::floor(length_.hi))));
    const double angle = rng.Uniform(angle_.lo, angle_.hi);
    context.Add(PhotometricStep{fmt::format("motion_blur {} px at {:.1f} deg", length, angle),
                                [=](cv::Mat& m) { MotionBlur(m, length, angle * std::numbers::pi / 180); }});
  }

 private:
  Range length_{3, 9};
  Range angle_{0, 180};
};

class GaussianNoiseTransform : public Transform {
 public:
  std::string type() const override { return "gaussian_noise"; }
  void Describe(ParamList& list) override {
    list.Interval("std", &std_, 0, 255, "noise standard deviation range, intensity units (0..255)");
    list.Flag("per_channel", &per_channel_, "independent noise per colour channel (else the same grey noise)");
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const double stddev = rng.Uniform(std_.lo, std_.hi);
    const uint64_t seed = rng.Next();
    const bool per_channel = per_channel_;
    context.Add(PhotometricStep{fmt::format("gaussian_noise {:.2f}", stddev),
                                [=](cv::Mat& m) { AddGaussianNoise(m, stddev, per_channel, seed); }});
  }

 private:
  Range std_{2, 8};
  bool per_channel_ = true;
};

class BrightnessContrast : public Transform {
 public:
  std::string type() const override { return "brightness_contrast"; }
  void Describe(ParamList& list) override {
    list.Interval("brightness", &brightness_, -1, 1, "added brightness range, as a fraction of full scale");
    list.Interval("contrast", &contrast_, 0, 10, "contrast factor range, about the image's mean");
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const double b = rng.Uniform(brightness_.lo, brightness_.hi), c = rng.Uniform(contrast_.lo, contrast_.hi);
    context.Add(PhotometricStep{fmt::format("brightness {:+.3f} contrast {:.3f}", b, c),
                                [=](cv::Mat& m) { AdjustBrightnessContrast(m, b, c); }});
  }

 private:
  Range brightness_{-0.2, 0.2};
  Range contrast_{0.8, 1.2};
};

class Gamma : public Transform {
 public:
  std::string type() const override { return "gamma"; }
  void Describe(ParamList& list) override { list.Interval("gamma", &gamma_, 0.05, 20, "exponent range"); }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const double g = rng.Uniform(gamma_.lo, gamma_.hi);
    context.Add(PhotometricStep{fmt::format("gamma {:.3f}", g), [=](cv::Mat& m) { AdjustGamma(m, g); }});
  }

 private:
  Range gamma_{0.8, 1.25};
};

class Hsv : public Transform {
 public:
  std::string type() const override { return "hsv"; }
  void Describe(ParamList& list) override {
    list.Interval("hue", &hue_, -180, 180, "hue shift range, degrees");
    list.Interval("saturation", &saturation_, 0, 10, "saturation factor range");
    list.Interval("value", &value_, 0, 10, "value (brightness) factor range");
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const double h = rng.Uniform(hue_.lo, hue_.hi), s = rng.Uniform(saturation_.lo, saturation_.hi),
                 v = rng.Uniform(value_.lo, value_.hi);
    context.Add(PhotometricStep{fmt::format("hsv {:+.1f} deg x{:.3f} x{:.3f}", h, s, v),
                                [=](cv::Mat& m) { JitterHsv(m, h, s, v); }});
  }

 private:
  Range hue_{-10, 10}, saturation_{0.8, 1.2}, value_{0.8, 1.2};
};

class Jpeg : public Transform {
 public:
  std::string type() const override { return "jpeg"; }
  void Describe(ParamList& list) override {
    list.Interval("quality", &quality_, 1, 100, "JPEG quality range (drawn as a whole number)");
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const int q = static_cast<int>(rng.UniformInt(static_cast<int64_t>(std::ceil(quality_.lo)),
                                                   static_cast<int64_t>(std::floor(quality_.hi))));
    context.Add(PhotometricStep{fmt::format("jpeg quality {}", q), [=](cv::Mat& m) { RecompressJpeg(m, q); }});
  }

 private:
  Range quality_{50, 90};
};

class Grayscale : public Transform {
 public:
  std::string type() const override { return "grayscale"; }
  void Describe(ParamList&) override {}
  void Draw(RandomStream&, PlanContext& context) const override {
    context.Add(PhotometricStep{"grayscale", [](cv::Mat& m) { ToGrayscale(m); }});
  }
};

}  // namespace

TransformTable PhotometricTransforms() {
  return {{"gaussian_blur", FactoryOf<GaussianBlurTransform>()},
          {"motion_blur", FactoryOf<MotionBlurTransform>()},
          {"gaussian_noise", FactoryOf<GaussianNoiseTransform>()},
          {"brightness_contrast", FactoryOf<BrightnessContrast>()},
          {"gamma", FactoryOf<Gamma>()},
          {"hsv", FactoryOf<Hsv>()},
          {"jpeg", FactoryOf<Jpeg>()},
          {"grayscale", FactoryOf<Grayscale>()}};
}

}  // namespace graspkit::augment
