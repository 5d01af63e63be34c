// SPDX-License-Identifier: MIT
#include "motion/track_draw.h"

#include <cmath>
#include <deque>
#include <map>

#include <opencv2/imgproc.hpp>

#include "core/image_codecs.h"

namespace graspkit::motion {
namespace {

// A colour per id, spread around the hue circle by the golden angle.
cv::Scalar IdColour(int id) {
  const double hue = std::fmod(id * 137.508, 360.0) / 2;  // OpenCV hue: 0..180
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 220, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

}  // namespace

Result<int64_t> DrawTracks(const TrackSequence& tracks, const std::filesystem::path& dir, const TrackDrawOptions& options,
                           Report& report) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Fail("cannot create the folder: " + ec.message(), dir.string());
  std::map<int, std::deque<cv::Point>> trails;
  int64_t written = 0;
  for (int f = 1; f <= tracks.frames && f <= static_cast<int>(tracks.frame_images.size()); ++f) {
    const auto [first, last] = tracks.FrameRows(f);
    for (size_t r = first; r < last; ++r) {
      const Point c = tracks.rows[r].Centre();
      auto& trail = trails[tracks.rows[r].id];
      trail.emplace_back(static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y)));
      while (static_cast<int>(trail.size()) > options.trail_frames + 1) trail.pop_front();
    }
    if ((f - 1) % options.every != 0) continue;
    const std::filesystem::path source = tracks.frame_images[f - 1];
    cv::Mat image = ReadImage(source.string());
    if (image.empty()) {
      report.Count("frames without a readable image (not drawn)");
      continue;
    }
    for (size_t r = first; r < last; ++r) {
      const TrackBox& row = tracks.rows[r];
      const cv::Scalar colour = IdColour(row.id);
      const auto& trail = trails[row.id];
      for (size_t k = 1; k < trail.size(); ++k) cv::line(image, trail[k - 1], trail[k], colour, 1, cv::LINE_AA);
      const cv::Rect box(cv::Point(static_cast<int>(std::lround(row.box.x0)), static_cast<int>(std::lround(row.box.y0))),
                         cv::Point(static_cast<int>(std::lround(row.box.x1)), static_cast<int>(std::lround(row.box.y1))));
      cv::rectangle(image, box, colour, row.source < 0 ? 1 : 2);  // thin: a box filled into a gap
      cv::putText(image, std::to_string(row.id), box.tl() + cv::Point(2, -4), cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1,
                  cv::LINE_AA);
    }
    cv::putText(image, "frame " + std::to_string(f), {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {255, 255, 255}, 1, cv::LINE_AA);
    const std::filesystem::path out = dir / (source.stem().string() + ".jpg");
    if (!WriteImage(out.string(), image)) return Fail("cannot write the picture", out.string());
    ++written;
  }
  return written;
}

}  // namespace graspkit::motion
