// SPDX-License-Identifier: MIT
#include "augment/sequence.h"

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "augment/mask_noise.h"
#include "augment/warp.h"

namespace graspkit::augment {

Result<SequenceMaker> SequenceMaker::Create(const std::vector<Cutout>& cutouts, SequenceConfig config) {
  GRASPKIT_RETURN_IF_ERROR(config.Validate());
  if (cutouts.empty()) return Fail("no source objects to set moving");
  SequenceMaker maker(cutouts, std::move(config));
  for (const Cutout& cut : cutouts) maker.grasps_.push_back(GraspFromMask(cut.mask)->grasp);
  return maker;
}

size_t SequenceMaker::SampleBytes() const {
  return static_cast<size_t>(config_.frames) * config_.size.width * config_.size.height;
}

SequenceSample SequenceMaker::Make(uint64_t index, uint8_t* frames, Report& report) const {
  const SequenceConfig& c = config_;
  RandomStream rng(c.seed, "sequence", index);
  SequenceSample sample;
  sample.motion = DrawMotion(c.platform, c.size, rng);
  std::vector<double> times;
  for (int t = 0; t < c.frames; ++t) times.push_back(c.FrameTime(t));

  const int n = static_cast<int>(rng.UniformInt(static_cast<int64_t>(c.objects.lo), static_cast<int64_t>(c.objects.hi)));
  std::vector<size_t> which(n);
  std::vector<Homography> start_from_cutout(n);
  for (int i = 0; i < n; ++i) {
    which[i] = static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(cutouts_->size()) - 1));
    const Cutout& cut = (*cutouts_)[which[i]];
    const double scale = rng.Uniform(c.object_scale.lo, c.object_scale.hi);
    const double angle = rng.Uniform(c.rotation_deg.lo, c.rotation_deg.hi) * std::numbers::pi / 180;
    const double sx = rng.Bernoulli(c.hflip_p) ? -scale : scale;
    Point start;
    if (!DrawStart(c.platform, sample.motion, c.size, times, c.margin_px, rng, start)) sample.left_view = true;
    start_from_cutout[i] = Translation(start.x, start.y) * Rotation(angle, {0, 0}) * Scaling(sx, scale, {0, 0}) *
                           Translation(-cut.centroid.x, -cut.centroid.y);
    SequenceObject object;
    object.id = i + 1;
    object.class_name = cut.class_name;
    object.source = cut.key;
    for (int t = 0; t < c.frames; ++t)
      object.frames.push_back(WarpGrasp(grasps_[which[i]], sample.motion.At(c.FrameTime(t)) * start_from_cutout[i]));
    for (int k = 1; k <= c.horizon; ++k)
      object.future.push_back(WarpGrasp(grasps_[which[i]], sample.motion.At(c.StepTime(k)) * start_from_cutout[i]));
    sample.objects.push_back(std::move(object));
  }
  if (sample.left_view) report.Count("samples with an object near or beyond the view's border in an input frame");

  const size_t frame_bytes = static_cast<size_t>(c.size.area());
  for (int t = 0; t < c.frames; ++t) {
    cv::Mat frame(c.size, CV_8U, frames + t * frame_bytes);
    frame.setTo(0);
    const Homography shake =
        c.frame_jitter_px > 0 ? Translation(rng.Normal(0, c.frame_jitter_px), rng.Normal(0, c.frame_jitter_px)) : Identity();
    for (int i = 0; i < n; ++i) {
      const Homography pose = shake * sample.motion.At(c.FrameTime(t)) * start_from_cutout[i];
      cv::Mat bits = WarpImage((*cutouts_)[which[i]].mask, Warp::Make(pose, c.size), Interpolation::kNearest, Border{});
      DisturbMask(bits, c.noise, rng);
      frame.setTo(i + 1, bits);
    }
  }
  return sample;
}

}  // namespace graspkit::augment
