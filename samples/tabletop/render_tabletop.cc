// SPDX-License-Identifier: MIT
// Renders the bundled tabletop sample dataset: top-down photos of bottles, cups, mugs,
// flashlights and bowls on wood or cloth, some overlapping, and writes their labels as
// roLabelImg XML, LabelMe JSON and Pascal VOC through graspkit's own writers.
//
// Every label describes the visible pixels of an object (what a person labelling the
// photo would trace): VOC boxes and roLabelImg boxes enclose them (rotated boxes for the
// long objects: minimum-area), LabelMe has a polygon per visible part (parts of one
// object share a group_id) or a circle for round objects nobody covers. Flags: occluded
// when under 85% of the object shows, difficult under 35%, truncated when the image edge
// cuts it. Deterministic: the same seed gives the same files.
//
// usage: render_tabletop OUT_DIR [SEED]   (writes OUT_DIR/{rolabelimg,labelme,voc})
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/rle.h"
#include "formats/format.h"

namespace {

namespace fs = std::filesystem;
using graspkit::Box;
using graspkit::Circle;
using graspkit::Dataset;
using graspkit::Geometry;
using graspkit::Object;
using graspkit::Point;
using graspkit::Polygon;
using graspkit::Sample;

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr int kImages = 10;
const char* const kClasses[] = {"bottle", "cup", "mug", "flashlight", "bowl"};
enum Kind { kBottle = 1, kCup, kMug, kFlashlight, kBowl };

// One object as drawn: its outline pieces (filled polygons and discs) and colours.
struct Item {
  Kind kind;
  std::vector<std::vector<cv::Point>> polygons;
  std::vector<std::pair<cv::Point, int>> discs;  // centre, radius
  cv::Point2d centre;
  double radius = 0;  // round objects
  double angle = 0;
  double length = 0, width = 0;
};

std::vector<cv::Point> Place(const std::vector<cv::Point2d>& local, cv::Point2d c, double angle) {
  std::vector<cv::Point> out;
  const double cs = std::cos(angle), sn = std::sin(angle);
  for (const cv::Point2d& p : local)
    out.emplace_back(static_cast<int>(std::lround(c.x + cs * p.x - sn * p.y)),
                     static_cast<int>(std::lround(c.y + sn * p.x + cs * p.y)));
  return out;
}

Item MakeItem(Kind kind, cv::Point2d c, cv::RNG& rng) {
  Item item{kind, {}, {}, c, 0, rng.uniform(0.0, CV_PI), 0, 0};
  if (kind == kBottle) {
    const double l = rng.uniform(150.0, 200.0), w = rng.uniform(42.0, 56.0);
    item.length = l, item.width = w;
    item.polygons.push_back(Place({{-l / 2, -w / 2}, {0.2 * l, -w / 2}, {0.3 * l, -0.2 * w}, {0.5 * l, -0.2 * w},
                                   {0.5 * l, 0.2 * w}, {0.3 * l, 0.2 * w}, {0.2 * l, w / 2}, {-l / 2, w / 2}},
                                  c, item.angle));
  } else if (kind == kFlashlight) {
    const double l = rng.uniform(130.0, 170.0), w = rng.uniform(30.0, 38.0);
    item.length = l, item.width = w;
    item.polygons.push_back(Place({{-l / 2, -0.35 * w}, {0.25 * l, -0.35 * w}, {0.3 * l, -w / 2}, {0.5 * l, -w / 2},
                                   {0.5 * l, w / 2}, {0.3 * l, w / 2}, {0.25 * l, 0.35 * w}, {-l / 2, 0.35 * w}},
                                  c, item.angle));
  } else {
    const double r = kind == kCup ? rng.uniform(28.0, 36.0) : kind == kMug ? rng.uniform(34.0, 42.0)
                                                                            : rng.uniform(55.0, 72.0);
    item.radius = std::round(r);
    item.discs.push_back({cv::Point(static_cast<int>(c.x), static_cast<int>(c.y)), static_cast<int>(item.radius)});
    item.centre = cv::Point2d(static_cast<int>(c.x), static_cast<int>(c.y));
    if (kind == kMug)
      item.polygons.push_back(Place({{r - 4, -9}, {r + 20, -9}, {r + 20, 9}, {r - 4, 9}}, item.centre, item.angle));
  }
  return item;
}

void Fill(cv::Mat& image, const Item& item, const cv::Scalar& colour, int line_type) {
  for (const auto& polygon : item.polygons) cv::fillPoly(image, std::vector<std::vector<cv::Point>>{polygon}, colour, line_type);
  for (const auto& [centre, radius] : item.discs) cv::circle(image, centre, radius, colour, cv::FILLED, line_type);
}

cv::Mat Background(cv::RNG& rng) {
  cv::Mat low(12, 16, CV_32F);
  rng.fill(low, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::Mat noise;
  cv::resize(low, noise, {kWidth, kHeight}, 0, 0, cv::INTER_CUBIC);
  cv::Mat image(kHeight, kWidth, CV_8UC3);
  const bool wood = rng.uniform(0, 2) == 0;
  const cv::Vec3f base = wood ? cv::Vec3f(70, 120, 175) : cv::Vec3f(150, 140, 120);
  const double frequency = rng.uniform(0.05, 0.09);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const float n = noise.at<float>(y, x);
      float shade;
      if (wood) {
        shade = 0.8f + 0.2f * static_cast<float>(std::sin(frequency * (x + 40 * n) + 2 * std::sin(y * 0.01)));
      } else {
        shade = 0.85f + 0.1f * static_cast<float>(((x / 16 + y / 16) % 2)) + 0.1f * n;
      }
      const cv::Vec3f c = base * shade;
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                                            cv::saturate_cast<uchar>(c[2]));
    }
  }
  cv::Mat grain(kHeight, kWidth, CV_8UC3);
  rng.fill(grain, cv::RNG::NORMAL, 0, 6);
  image += grain;
  return image;
}

void Paint(cv::Mat& image, const Item& item, cv::RNG& rng) {
  // A soft shadow below and right of the object.
  cv::Mat shadow = cv::Mat::zeros(image.size(), CV_8U);
  Item moved = item;
  for (auto& polygon : moved.polygons)
    for (auto& p : polygon) p += cv::Point(6, 8);
  for (auto& disc : moved.discs) disc.first += cv::Point(6, 8);
  Fill(shadow, moved, cv::Scalar(110), cv::LINE_8);
  cv::GaussianBlur(shadow, shadow, {21, 21}, 7);
  std::vector<cv::Mat> channels;
  cv::split(image, channels);
  for (cv::Mat& c : channels) cv::subtract(c, shadow * 0.8, c);
  cv::merge(channels, image);

  static const cv::Scalar kColours[][3] = {
      {{40, 120, 40}, {30, 70, 120}, {140, 90, 40}},   // bottle: green, brown, blue glass
      {{235, 235, 235}, {60, 60, 200}, {200, 160, 60}},  // cup
      {{40, 40, 180}, {220, 220, 220}, {60, 150, 60}},   // mug
      {{30, 30, 30}, {20, 20, 150}, {150, 60, 20}},      // flashlight
      {{200, 210, 220}, {40, 130, 200}, {90, 90, 90}},   // bowl
  };
  const cv::Scalar colour = kColours[item.kind - 1][rng.uniform(0, 3)];
  Fill(image, item, colour, cv::LINE_AA);
  const double cs = std::cos(item.angle), sn = std::sin(item.angle);
  auto at = [&](double u, double v) {
    return cv::Point(static_cast<int>(item.centre.x + cs * u - sn * v), static_cast<int>(item.centre.y + sn * u + cs * v));
  };
  switch (item.kind) {
    case kBottle:  // a highlight along the glass, a cap
      cv::line(image, at(-0.4 * item.length, -0.25 * item.width), at(0.15 * item.length, -0.25 * item.width),
               colour + cv::Scalar(90, 90, 90), 4, cv::LINE_AA);
      cv::line(image, at(0.46 * item.length, -0.2 * item.width), at(0.46 * item.length, 0.2 * item.width),
               cv::Scalar(30, 30, 200), 6, cv::LINE_AA);
      break;
    case kFlashlight:  // the lens and a switch
      cv::line(image, at(0.49 * item.length, -0.4 * item.width), at(0.49 * item.length, 0.4 * item.width),
               cv::Scalar(200, 240, 250), 4, cv::LINE_AA);
      cv::circle(image, at(0.05 * item.length, 0), 4, cv::Scalar(90, 90, 90), cv::FILLED, cv::LINE_AA);
      break;
    case kCup:
    case kMug:  // rim and coffee
      cv::circle(image, item.discs[0].first, static_cast<int>(item.radius) - 5, cv::Scalar(20, 45, 70), cv::FILLED,
                 cv::LINE_AA);
      break;
    case kBowl:  // rim, inner shading
      cv::circle(image, item.discs[0].first, static_cast<int>(item.radius * 0.8), colour * 0.8, cv::FILLED, cv::LINE_AA);
      cv::circle(image, item.discs[0].first, static_cast<int>(item.radius * 0.45), colour * 0.65, cv::FILLED,
                 cv::LINE_AA);
      break;
  }
}

// Slivers of an object peeking out under another (under 30 pixels) are not labelled.
void RemoveSpecks(cv::Mat& visible) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(visible, labels, stats, centroids, 8);
  for (int k = 1; k < n; ++k)
    if (stats.at<int>(k, cv::CC_STAT_AREA) < 30) visible.setTo(0, labels == k);
}

// The visible parts of an object as polygon rings (pixel-centre vertices), largest
// first.
Polygon Outline(const cv::Mat& visible) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(visible.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  std::sort(contours.begin(), contours.end(),
            [](const auto& a, const auto& b) { return cv::contourArea(a) > cv::contourArea(b); });
  Polygon polygon;
  for (const auto& contour : contours) {
    std::vector<cv::Point> simple;
    cv::approxPolyDP(contour, simple, 1.0, /*closed=*/true);
    if (simple.size() < 3) continue;
    std::vector<Point> ring;
    for (const cv::Point& p : simple) ring.emplace_back(p.x + 0.5, p.y + 0.5);
    polygon.rings.push_back(std::move(ring));
  }
  return polygon;
}

struct Labels {
  Dataset rolabelimg, labelme, voc;
};

void AddSample(Labels& labels, const std::string& name, const std::string& split, cv::RNG& rng, const fs::path& images) {
  cv::Mat image = Background(rng);
  cv::Mat ids = cv::Mat::zeros(kHeight, kWidth, CV_16U);
  std::vector<Item> items;
  const int count = rng.uniform(4, 7);
  for (int i = 0; i < count; ++i) {
    const Kind kind = static_cast<Kind>(rng.uniform(1, 6));
    cv::Point2d c(rng.uniform(60.0, kWidth - 60.0), rng.uniform(60.0, kHeight - 60.0));
    if (!items.empty() && rng.uniform(0, 10) < 4) {  // lean on an earlier object
      const Item& other = items[rng.uniform(0, static_cast<int>(items.size()))];
      c = other.centre + cv::Point2d(rng.uniform(-60.0, 60.0), rng.uniform(-50.0, 50.0));
    }
    if (i == 0 && rng.uniform(0, 3) == 0) c.x = rng.uniform(0, 2) ? 10 : kWidth - 10;  // cut by the edge
    items.push_back(MakeItem(kind, c, rng));
    Paint(image, items.back(), rng);
    Fill(ids, items.back(), cv::Scalar(static_cast<double>(i + 1)), cv::LINE_8);
  }
  cv::GaussianBlur(image, image, {3, 3}, 0.6);
  cv::imwrite((images / (name + ".jpg")).string(), image, {cv::IMWRITE_JPEG_QUALITY, 85});

  Sample sample;
  sample.image_path = name + ".jpg";
  sample.width = kWidth;
  sample.height = kHeight;
  sample.channels = 3;
  sample.split = split;
  Sample ro = sample, lm = sample, voc = sample;
  int next_group = 1;
  for (size_t i = 0; i < items.size(); ++i) {
    const Item& item = items[i];
    cv::Mat full = cv::Mat::zeros(kHeight + 400, kWidth + 400, CV_8U);  // the whole object, edges included
    Item shifted = item;
    for (auto& polygon : shifted.polygons)
      for (auto& p : polygon) p += cv::Point(200, 200);
    for (auto& disc : shifted.discs) disc.first += cv::Point(200, 200);
    Fill(full, shifted, cv::Scalar(1), cv::LINE_8);
    const double full_area = cv::countNonZero(full);
    const cv::Mat in_image = full(cv::Rect(200, 200, kWidth, kHeight));
    cv::Mat visible = ids == static_cast<uint16_t>(i + 1);
    RemoveSpecks(visible);
    const double shown = cv::countNonZero(visible);
    if (shown < 0.05 * full_area) continue;  // hidden under the others
    Object object;
    object.category_id = item.kind;
    object.truncated = cv::countNonZero(in_image) < 0.98 * full_area;
    object.occluded = shown < 0.85 * cv::countNonZero(in_image);
    object.difficult = shown < 0.35 * full_area;
    const graspkit::Mask mask = graspkit::rle::Encode(visible);

    Object voc_object = object;
    voc_object.geometry = graspkit::rle::BoundingBox(mask);
    voc.objects.push_back(voc_object);

    Object ro_object = object;
    const bool long_object = item.kind == kBottle || item.kind == kFlashlight;
    if (long_object) {
      ro_object.geometry = graspkit::MinAreaRect(mask);
    } else {
      ro_object.geometry = voc_object.geometry;
    }
    ro.objects.push_back(ro_object);

    Object lm_object = object;
    const bool round = item.kind == kCup || item.kind == kBowl;
    if (round && !object.occluded && !object.truncated) {
      lm_object.geometry = Circle{{item.centre.x + 0.5, item.centre.y + 0.5}, item.radius + 0.5};
    } else {
      Polygon outline = Outline(visible);
      if (outline.rings.empty()) continue;
      if (outline.rings.size() > 1) lm_object.group_id = next_group++;
      lm_object.geometry = std::move(outline);
    }
    lm.objects.push_back(lm_object);
  }
  labels.rolabelimg.samples.push_back(ro);
  labels.labelme.samples.push_back(lm);
  labels.voc.samples.push_back(voc);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: render_tabletop OUT_DIR [SEED]\n");
    return 2;
  }
  const fs::path out = argv[1];
  const uint64_t seed = argc == 3 ? std::stoull(argv[2]) : 20240601;
  cv::RNG rng(seed);
  const fs::path images = fs::temp_directory_path() / fmt::format("graspkit-tabletop-{}", seed);
  fs::remove_all(images);
  fs::create_directories(images);
  Labels labels;
  for (Dataset* d : {&labels.rolabelimg, &labels.labelme, &labels.voc}) {
    d->root = images;
    for (const char* name : kClasses) d->AddCategory(name);
  }
  for (int i = 0; i < kImages; ++i)
    AddSample(labels, fmt::format("tabletop_{:02d}", i + 1), i < 8 ? "train" : "val", rng, images);

  namespace formats = graspkit::formats;
  const std::pair<Dataset*, formats::Format> outputs[] = {{&labels.rolabelimg, formats::Format::kRoLabelImg},
                                                          {&labels.labelme, formats::Format::kLabelMe},
                                                          {&labels.voc, formats::Format::kVoc}};
  for (const auto& [dataset, format] : outputs) {
    formats::WriteOptions options;
    options.format = format;
    options.overwrite = graspkit::Overwrite::kYes;
    graspkit::Report report;
    const graspkit::Status status = formats::Write(*dataset, out / formats::FormatName(format), options, report);
    if (!status) {
      std::fprintf(stderr, "render_tabletop: %s\n", status.error().ToString().c_str());
      return 1;
    }
    std::printf("%s: %zu images, %zu objects\n", formats::FormatName(format), dataset->samples.size(),
                dataset->ObjectCount());
  }
  fs::remove_all(images);
  return 0;
}
