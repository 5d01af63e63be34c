// SPDX-License-Identifier: MIT
#include "augment/video.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "augment/mask_grasp.h"
#include "augment/mask_noise.h"
#include "augment/warp.h"

namespace graspkit::augment {
namespace {

struct Alive {
  int id;
  size_t cutout;
  Homography placed;    // cutout frame -> view at the time it was placed
  double placed_s;
  double leave_s;       // turntable: picked off at this time; conveyor: infinity
  double radius_px;     // half the scaled cutout's diagonal
  int visible_frames = 0;
};

double Exponential(RandomStream& rng, double rate) { return -std::log(1 - rng.Uniform()) / rate; }

int Poisson(RandomStream& rng, double mean) {
  if (mean <= 0) return 0;
  const double limit = std::exp(-mean);
  int k = 0;
  for (double p = rng.Uniform(); p > limit; p *= rng.Uniform()) ++k;
  return k;
}

Point Centre(const Homography& h, const Cutout& cut) { return Apply(h, cut.centroid); }

}  // namespace

Result<VideoMaker> VideoMaker::Create(const std::vector<Cutout>& cutouts, VideoConfig config) {
  GRASPKIT_RETURN_IF_ERROR(config.Validate());
  if (cutouts.empty()) return Fail("no source objects to set moving");
  if (config.images)
    for (const Cutout& cut : cutouts)
      if (cut.image.empty()) return Fail("object '" + cut.key + "' has no photo pixels to render");
  VideoMaker maker(cutouts, std::move(config));
  for (const Cutout& cut : cutouts) {
    maker.grasps_.push_back(GraspFromMask(cut.mask)->grasp);
    auto it = std::find(maker.class_names_.begin(), maker.class_names_.end(), cut.class_name);
    if (it == maker.class_names_.end()) it = maker.class_names_.insert(maker.class_names_.end(), cut.class_name);
    maker.category_of_cutout_.push_back(static_cast<int>(it - maker.class_names_.begin()) + 1);
  }
  return maker;
}

Result<VideoSummary> VideoMaker::Make(uint64_t index, const std::function<Status(const VideoFrame&)>& sink,
                                      Report& report) const {
  const VideoConfig& c = config_;
  RandomStream rng(c.seed, "video", index);
  VideoSummary summary;
  summary.motion = DrawMotion(c.platform, c.size, rng);
  const Motion& motion = summary.motion;
  const double w = c.size.width, h = c.size.height;
  const Point view_centre{w / 2, h / 2};
  // Conveyor geometry: travel direction u, the view's extent along u and across it.
  const double speed = cv::norm(motion.velocity_px_s);
  const Point u = speed > 0 ? motion.velocity_px_s * (1 / speed) : Point{1, 0};
  const Point across{-u.y, u.x};
  const double extent_along = std::abs(u.x) * w + std::abs(u.y) * h;
  const double extent_across = std::abs(across.x) * w + std::abs(across.y) * h;

  std::vector<Alive> alive;
  int next_id = 1;
  auto pose_at = [&](const Alive& a, double t) { return motion.At(t - a.placed_s) * a.placed; };
  // Places a new object at time t: conveyor upstream of the view (or anywhere in it at the
  // start), turntable at a radius; refused when it would come within min_gap_px of another.
  auto place = [&](double t, bool at_start) {
    if (static_cast<int>(alive.size()) >= c.max_objects) {
      report.Count("arrivals skipped (max_objects on the platform)");
      return;
    }
    const size_t which = static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(cutouts_->size()) - 1));
    const Cutout& cut = (*cutouts_)[which];
    const double scale = rng.Uniform(c.object_scale.lo, c.object_scale.hi);
    const double angle = rng.Uniform(c.rotation_deg.lo, c.rotation_deg.hi) * std::numbers::pi / 180;
    const double sx = rng.Bernoulli(c.hflip_p) ? -scale : scale;
    const double radius = 0.5 * scale * std::hypot(cut.mask.cols, cut.mask.rows);
    // Up to 20 places are tried before the arrival is given up.
    Point centre;
    bool room = false;
    for (int attempt = 0; attempt < 20 && !room; ++attempt) {
      if (c.platform.kind == PlatformKind::kConveyor) {
        const double lateral = rng.Uniform(-0.5, 0.5) * std::max(0.0, extent_across - 2 * radius);
        const double along = at_start ? rng.Uniform(-0.5, 0.5) * extent_along : -(extent_along / 2 + radius);
        centre = view_centre + u * along + across * lateral;
      } else {
        const double r =
            rng.Uniform(c.platform.turntable.radius_cm.lo, c.platform.turntable.radius_cm.hi) * c.platform.px_per_cm;
        const double a = rng.Uniform(0, 2 * std::numbers::pi);
        centre = motion.centre + Point{r * std::cos(a), r * std::sin(a)};
      }
      room = true;
      for (const Alive& other : alive) {
        const Point p = Centre(pose_at(other, t), (*cutouts_)[other.cutout]);
        if (cv::norm(p - centre) < radius + other.radius_px + c.min_gap_px) room = false;
      }
    }
    if (!room) {
      report.Count("arrivals skipped (no room at the entry)");
      return;
    }
    Alive a;
    a.id = next_id++;
    a.cutout = which;
    a.placed = Translation(centre.x, centre.y) * Rotation(angle, {0, 0}) * Scaling(sx, scale, {0, 0}) *
               Translation(-cut.centroid.x, -cut.centroid.y);
    a.placed_s = t;
    a.leave_s = c.platform.kind == PlatformKind::kTurntable ? t + rng.Uniform(c.dwell_s.lo, c.dwell_s.hi)
                                                            : std::numeric_limits<double>::infinity();
    a.radius_px = radius;
    alive.push_back(a);
    VideoObject object;
    object.id = a.id;
    object.class_name = cut.class_name;
    object.source = cut.key;
    summary.objects.push_back(object);
  };

  const int initial = static_cast<int>(rng.UniformInt(static_cast<int64_t>(c.initial_objects.lo),
                                                      static_cast<int64_t>(c.initial_objects.hi)));
  for (int i = 0; i < initial; ++i) place(0, /*at_start=*/true);
  double next_arrival = c.arrivals_per_s > 0 ? Exponential(rng, c.arrivals_per_s) : std::numeric_limits<double>::infinity();

  // The platform's surface: grey with a fixed grain.
  cv::Mat background;
  if (c.images) {
    background.create(c.size, CV_8UC3);
    cv::Mat grain(c.size, CV_32F);
    for (int y = 0; y < grain.rows; ++y)
      for (int x = 0; x < grain.cols; ++x) grain.at<float>(y, x) = static_cast<float>(rng.Normal(0, c.background_texture));
    cv::GaussianBlur(grain, grain, cv::Size(0, 0), 1.2);
    cv::Mat grey;
    grain.convertTo(grey, CV_8U, 1, c.background_grey);
    cv::cvtColor(grey, background, cv::COLOR_GRAY2BGR);
  }

  VideoFrame frame;
  cv::Mat warped_mask, warped_image;
  for (int f = 1; f <= c.frames; ++f) {
    const double t = (f - 1) / c.fps;
    while (next_arrival <= t) {
      place(next_arrival, /*at_start=*/false);
      next_arrival += Exponential(rng, c.arrivals_per_s);
    }
    // Objects leave: picked off the turntable, or carried past the downstream edge.
    std::erase_if(alive, [&](const Alive& a) {
      if (t >= a.leave_s) return true;
      if (c.platform.kind != PlatformKind::kConveyor) return false;
      const Point p = Centre(pose_at(a, t), (*cutouts_)[a.cutout]) - view_centre;
      return p.dot(u) > extent_along / 2 + a.radius_px;
    });
    frame.frame = f;
    frame.time_s = t;
    frame.truth.clear();
    frame.detections.clear();
    if (c.images) background.copyTo(frame.image);
    frame.ids.create(c.size, CV_16U);  // reused frame to frame
    frame.ids.setTo(0);
    // Draw in order of arrival: a later object lies on top (stacked where they touch).
    struct Drawn {
      const Alive* object;
      cv::Rect roi;
      int whole_px;
      Homography pose;
    };
    std::vector<Drawn> drawn;
    for (const Alive& a : alive) {
      const Cutout& cut = (*cutouts_)[a.cutout];
      const Homography pose = pose_at(a, t);
      const double r = a.radius_px + 2;
      const Point p = Centre(pose, cut);
      const cv::Rect roi = cv::Rect(static_cast<int>(std::floor(p.x - r)), static_cast<int>(std::floor(p.y - r)),
                                    static_cast<int>(2 * r) + 2, static_cast<int>(2 * r) + 2) &
                           cv::Rect(0, 0, c.size.width, c.size.height);
      if (roi.area() == 0) continue;
      const Homography local = Translation(-roi.x, -roi.y) * pose;
      const Warp warp = Warp::Make(local, roi.size());
      warped_mask = WarpImage(cut.mask, warp, Interpolation::kNearest, Border{});
      frame.ids(roi).setTo(a.id, warped_mask);
      if (c.images) {
        warped_image = WarpImage(cut.image, warp, Interpolation::kLinear, Border{});
        warped_image.copyTo(frame.image(roi), warped_mask);
      }
      drawn.push_back({&a, roi, static_cast<int>(std::round(cut.area_px * std::abs(cv::determinant(cv::Matx22d(
                                                      pose(0, 0), pose(0, 1), pose(1, 0), pose(1, 1)))))),
                       pose});
    }
    for (const Drawn& d : drawn) {
      const cv::Mat bits = frame.ids(d.roi) == d.object->id;
      const cv::Moments m = cv::moments(bits, /*binaryImage=*/true);
      if (m.m00 < c.min_visible_px) continue;
      const cv::Rect inside = cv::boundingRect(bits);
      VideoTruth truth;
      truth.id = d.object->id;
      truth.category_id = category_of_cutout_[d.object->cutout];
      truth.box = {static_cast<double>(d.roi.x + inside.x), static_cast<double>(d.roi.y + inside.y),
                   static_cast<double>(d.roi.x + inside.x + inside.width), static_cast<double>(d.roi.y + inside.y + inside.height)};
      truth.centroid = {d.roi.x + m.m10 / m.m00 + 0.5, d.roi.y + m.m01 / m.m00 + 0.5};
      truth.visible_px = static_cast<int>(m.m00);
      truth.visibility = std::min(1.0, m.m00 / std::max(1, d.whole_px));
      truth.grasp = WarpGrasp(grasps_[d.object->cutout], d.pose);
      truth.bits = bits;
      truth.origin = d.roi.tl();
      frame.truth.push_back(truth);
      VideoObject& object = summary.objects[truth.id - 1];
      if (object.first_frame == 0) object.first_frame = f;
      object.last_frame = f;
      // The detector: misses some, sees a disturbed mask, jitters the box.
      if (rng.Bernoulli(c.detector.miss_p)) continue;
      cv::Mat seen = bits.clone();
      seen.setTo(1, seen);
      DisturbMask(seen, c.detector.mask, rng);
      const cv::Rect found = cv::boundingRect(seen);
      if (found.area() == 0) continue;
      const double s = std::max(0.05, 1 + rng.Normal(0, c.detector.size_jitter));
      const double cx = d.roi.x + found.x + found.width / 2.0 + rng.Normal(0, c.detector.centre_jitter_px);
      const double cy = d.roi.y + found.y + found.height / 2.0 + rng.Normal(0, c.detector.centre_jitter_px);
      const double bw = found.width * s, bh = found.height * s;
      frame.detections.push_back({{cx - bw / 2, cy - bh / 2, cx + bw / 2, cy + bh / 2},
                                  rng.Uniform(c.detector.true_score.lo, c.detector.true_score.hi), truth.id, seen,
                                  d.roi.tl()});
    }
    const int false_positives = Poisson(rng, c.detector.false_positive_p * static_cast<double>(frame.truth.size()));
    for (int k = 0; k < false_positives; ++k) {
      double bw = 40, bh = 40;
      if (!frame.truth.empty()) {
        const VideoTruth& like = frame.truth[rng.UniformInt(0, static_cast<int64_t>(frame.truth.size()) - 1)];
        const double s = rng.Uniform(0.5, 1.5);
        bw = like.box.Width() * s;
        bh = like.box.Height() * s;
      }
      const double x = rng.Uniform(0, std::max(1.0, w - bw)), y = rng.Uniform(0, std::max(1.0, h - bh));
      frame.detections.push_back(
          {{x, y, x + bw, y + bh}, rng.Uniform(c.detector.false_score.lo, c.detector.false_score.hi), -1, {}, {}});
    }
    if (c.detector.reorder)
      for (size_t i = frame.detections.size(); i > 1; --i)
        std::swap(frame.detections[i - 1], frame.detections[rng.UniformInt(0, static_cast<int64_t>(i) - 1)]);
    GRASPKIT_RETURN_IF_ERROR(sink(frame));
  }
  return summary;
}

}  // namespace graspkit::augment
