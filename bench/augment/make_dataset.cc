// SPDX-License-Identifier: MIT
// The benchmark's input: N JPEG photos of 640 x 480 (textured background, quality 90,
// about 100 KB: as much detail as real 640 x 480 photos, which come to 65-105 KB)
// with 4 to 6 objects each, half polygons (8 to 12 vertices), half rotated boxes
// (written as their 4-corner polygons, LabelMe having no rotated boxes), drawn into the
// pixels. usage: augment_bench_data N OUT_FOLDER
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <numbers>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/random.h"
#include "formats/format.h"

namespace graspkit {
namespace {

cv::Mat Background(RandomStream& rng) {
  cv::Mat noise(480, 640, CV_8UC3);
  cv::RNG cv_rng(rng.Next());
  cv_rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, {0, 0}, 0.85);
  cv::Mat base(480, 640, CV_8UC3, cv::Scalar(rng.Uniform(60, 160), rng.Uniform(60, 160), rng.Uniform(60, 160)));
  cv::Mat out;
  cv::addWeighted(base, 0.5, noise, 0.5, 0, out);
  return out;
}

std::vector<Point> Star(RandomStream& rng, Point centre, double radius) {
  const int n = static_cast<int>(rng.UniformInt(8, 12));
  std::vector<Point> ring;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n, r = radius * rng.Uniform(0.6, 1.0);
    ring.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
  }
  return ring;
}

int Run(int count, const std::string& out) {
  Dataset dataset;
  dataset.root = out + ".images";
  std::filesystem::create_directories(dataset.root);
  const int part = dataset.AddCategory("part");
  const int box = dataset.AddCategory("box");
  for (int i = 0; i < count; ++i) {
    RandomStream rng(2026, "bench", static_cast<uint64_t>(i));
    cv::Mat image = Background(rng);
    Sample sample;
    sample.image_path = fmt::format("{:06d}.jpg", i);
    sample.width = 640, sample.height = 480;
    const int objects = static_cast<int>(rng.UniformInt(4, 6));
    for (int k = 0; k < objects; ++k) {
      const Point centre{rng.Uniform(60, 580), rng.Uniform(60, 420)};
      Object object;
      std::vector<Point> ring;
      if (k % 2 == 0) {
        ring = Star(rng, centre, rng.Uniform(25, 60));
        object.category_id = part;
      } else {
        const auto corners = Corners(RotatedBox{centre.x, centre.y, rng.Uniform(50, 120), rng.Uniform(25, 50),
                                                rng.Uniform(-1.5, 1.5)});
        ring.assign(corners.begin(), corners.end());
        object.category_id = box;
      }
      object.geometry = Polygon{{ring}};
      std::vector<cv::Point> pixels;
      for (const Point& p : ring) pixels.emplace_back(static_cast<int>(p.x), static_cast<int>(p.y));
      cv::fillPoly(image, std::vector<std::vector<cv::Point>>{pixels},
                   cv::Scalar(rng.Uniform(0, 255), rng.Uniform(0, 255), rng.Uniform(0, 255)), cv::LINE_AA);
      sample.objects.push_back(std::move(object));
    }
    cv::imwrite((dataset.root / sample.image_path).string(), image, {cv::IMWRITE_JPEG_QUALITY, 90});
    dataset.samples.push_back(std::move(sample));
  }
  formats::WriteOptions write;
  write.format = formats::Format::kLabelMe;
  write.overwrite = Overwrite::kYes;
  Report report;
  if (Status s = formats::Write(dataset, out, write, report); !s) {
    std::cerr << s.error().ToString() << "\n";
    return 1;
  }
  std::filesystem::remove_all(dataset.root);
  std::cout << "wrote " << count << " images to " << out << "\n";
  return 0;
}

}  // namespace
}  // namespace graspkit

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: augment_bench_data N OUT_FOLDER\n";
    return 2;
  }
  return graspkit::Run(std::atoi(argv[1]), argv[2]);
}
