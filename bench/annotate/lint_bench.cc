// SPDX-License-Identifier: MIT
// lint speed against its floor: the time to read each image's header and each annotation
// file (the target: lint within 1.5x of that, on 2 cores).
//
// usage: lint_bench DIR [--samples N] [--repeats R] [--threads T]
// DIR is created on first use: a VOC tree of N annotation files (3-6 objects of 5
// classes, about 1% of them reaching past the image) with 640x480 JPEG photos-like
// images, and train/val lists. Then, alternating R times (after one warm-up each):
//   floor: ReadImageHeader(image) + ReadFile(annotation) for every sample, in parallel;
//   floor + parse: the same plus formats::ParseVocXml of each annotation;
//   listing: ListNames (readdir) of the annotation and image folders, both at once;
//   lint:  annotate::Lint(DIR) with default options;
// and once: decoding every image with cv::imread (what lint avoids).
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "annotate/image_header.h"
#include "annotate/lint.h"
#include "core/files.h"
#include "core/random.h"
#include "formats/voc.h"

namespace fs = std::filesystem;
using graspkit::RandomStream;

namespace {

const char* const kClasses[] = {"bottle", "cup", "mug", "flashlight", "bowl"};

std::string Annotation(int index, RandomStream& rng) {
  std::string xml = fmt::format(
      "<annotation>\n\t<folder>JPEGImages</folder>\n\t<filename>{:06}.jpg</filename>\n\t<source>\n"
      "\t\t<database>graspkit bench</database>\n\t</source>\n\t<size>\n\t\t<width>640</width>\n"
      "\t\t<height>480</height>\n\t\t<depth>3</depth>\n\t</size>\n\t<segmented>0</segmented>\n",
      index);
  const int objects = static_cast<int>(rng.UniformInt(3, 6));
  for (int k = 0; k < objects; ++k) {
    const int x0 = static_cast<int>(rng.UniformInt(1, 500)), y0 = static_cast<int>(rng.UniformInt(1, 350));
    int x1 = x0 + static_cast<int>(rng.UniformInt(20, 139)), y1 = y0 + static_cast<int>(rng.UniformInt(20, 129));
    if (rng.Bernoulli(0.01)) x1 = 645;  // reaches past the right edge
    xml += fmt::format(
        "\t<object>\n\t\t<name>{}</name>\n\t\t<pose>Unspecified</pose>\n\t\t<truncated>0</truncated>\n"
        "\t\t<difficult>0</difficult>\n\t\t<bndbox>\n\t\t\t<xmin>{}</xmin>\n\t\t\t<ymin>{}</ymin>\n"
        "\t\t\t<xmax>{}</xmax>\n\t\t\t<ymax>{}</ymax>\n\t\t</bndbox>\n\t</object>\n",
        kClasses[rng.UniformInt(0, 4)], x0, y0, std::min(x1, 640 + (x1 > 640 ? 5 : 0)), std::min(y1, 480));
  }
  return xml + "</annotation>\n";
}

cv::Mat Picture(RandomStream& rng) {
  cv::Mat image(480, 640, CV_8UC3);
  cv::randu(image, cv::Scalar::all(90), cv::Scalar::all(140));
  cv::GaussianBlur(image, image, {0, 0}, 6);
  for (int k = 0; k < 12; ++k)
    cv::ellipse(image, {static_cast<int>(rng.UniformInt(0, 639)), static_cast<int>(rng.UniformInt(0, 479))},
                {static_cast<int>(rng.UniformInt(10, 90)), static_cast<int>(rng.UniformInt(10, 90))},
                rng.Uniform(0, 180), 0, 360,
                cv::Scalar(rng.UniformInt(0, 255), rng.UniformInt(0, 255), rng.UniformInt(0, 255)), cv::FILLED,
                cv::LINE_AA);
  return image;
}

void Generate(const fs::path& dir, int samples) {
  fmt::print("generating {} samples in {} ...\n", samples, dir.string());
  fs::create_directories(dir / "Annotations");
  fs::create_directories(dir / "JPEGImages");
  fs::create_directories(dir / "ImageSets" / "Main");
  tbb::parallel_for(0, samples, [&](int i) {
    RandomStream rng(7, "lint-bench", static_cast<uint64_t>(i));
    (void)graspkit::WriteFile(dir / "Annotations" / fmt::format("{:06}.xml", i), Annotation(i, rng));
    cv::imwrite((dir / "JPEGImages" / fmt::format("{:06}.jpg", i)).string(), Picture(rng), {cv::IMWRITE_JPEG_QUALITY, 90});
  });
  std::string train, val;
  for (int i = 0; i < samples; ++i) (i % 5 == 4 ? val : train) += fmt::format("{:06}\n", i);
  (void)graspkit::WriteFile(dir / "ImageSets" / "Main" / "train.txt", train);
  (void)graspkit::WriteFile(dir / "ImageSets" / "Main" / "val.txt", val);
}

double Seconds(const std::chrono::steady_clock::time_point& start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: lint_bench DIR [--samples N] [--repeats R] [--threads T]\n");
    return 2;
  }
  const fs::path dir = argv[1];
  int samples = 10000, repeats = 5, threads = 2;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const int value = std::stoi(argv[i + 1]);
    if (flag == "--samples") samples = value;
    else if (flag == "--repeats") repeats = value;
    else if (flag == "--threads") threads = value;
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  if (!fs::exists(dir / "Annotations")) Generate(dir, samples);

  std::vector<std::string> stems;
  for (const auto& e : fs::directory_iterator(dir / "Annotations")) stems.push_back(e.path().stem().string());
  std::sort(stems.begin(), stems.end());

  auto floor = [&] {
    std::atomic<int64_t> bytes{0};
    tbb::parallel_for(size_t{0}, stems.size(), [&](size_t i) {
      auto header = graspkit::annotate::ReadImageHeader(dir / "JPEGImages" / (stems[i] + ".jpg"));
      auto text = graspkit::ReadFile(dir / "Annotations" / (stems[i] + ".xml"));
      bytes += (header ? header->width : 0) + (text ? static_cast<int64_t>(text->size()) : 0);
    });
    return bytes.load();
  };
  // The floor plus formats' own parse of each file (formats::ParseVocXml, what lint
  // calls): how fast lint could be with nothing of its own.
  auto parse_floor = [&] {
    std::atomic<int64_t> objects{0};
    tbb::parallel_for(size_t{0}, stems.size(), [&](size_t i) {
      auto header = graspkit::annotate::ReadImageHeader(dir / "JPEGImages" / (stems[i] + ".jpg"));
      const fs::path file = dir / "Annotations" / (stems[i] + ".xml");
      auto text = graspkit::ReadFile(file);
      if (!header || !text) return;
      auto parsed = graspkit::formats::ParseVocXml(*text, file.string(), graspkit::formats::VocOffset::kOneBased, true);
      objects += parsed ? static_cast<int64_t>(parsed->sample.objects.size()) : 0;
    });
    return objects.load();
  };
  // What any lint must do besides reading: list the two folders (lint is given a path, not
  // a list of files), here names only (core's ListNames: readdir), both at once.
  auto list = [&] {
    std::vector<std::string> annotations, images;
    tbb::parallel_invoke([&] { annotations = graspkit::ListNames(dir / "Annotations", {".xml"}).value(); },
                         [&] { images = graspkit::ListNames(dir / "JPEGImages", {".jpg"}).value(); });
    return annotations.size() + images.size();
  };
  int64_t findings = 0;
  auto lint = [&] {
    auto result = graspkit::annotate::Lint(dir, graspkit::annotate::LintOptions{});
    if (!result) {
      std::fprintf(stderr, "lint failed: %s\n", result.error().ToString().c_str());
      std::exit(1);
    }
    findings = static_cast<int64_t>(result->findings.size());
  };

  floor();  // warm the page cache and every code path
  parse_floor();
  lint();
  list();
  std::vector<double> floor_s, parse_s, list_s, lint_s;
  for (int r = 0; r < repeats; ++r) {
    auto t = std::chrono::steady_clock::now();
    floor();
    floor_s.push_back(Seconds(t));
    t = std::chrono::steady_clock::now();
    parse_floor();
    parse_s.push_back(Seconds(t));
    t = std::chrono::steady_clock::now();
    list();
    list_s.push_back(Seconds(t));
    t = std::chrono::steady_clock::now();
    lint();
    lint_s.push_back(Seconds(t));
  }
  auto t = std::chrono::steady_clock::now();
  std::atomic<int64_t> decoded{0};
  tbb::parallel_for(size_t{0}, stems.size(), [&](size_t i) {
    decoded += cv::imread((dir / "JPEGImages" / (stems[i] + ".jpg")).string(), cv::IMREAD_COLOR).cols;
  });
  const double decode_s = Seconds(t);

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double f = Median(floor_s), p = Median(parse_s), ls = Median(list_s), l = Median(lint_s);
  fmt::print("samples {}  threads {}  repeats {}  findings {}\n", stems.size(), threads, repeats, findings);
  fmt::print("| measure | median s | per sample us |\n|---|---|---|\n");
  fmt::print("| floor: header + annotation read | {:.3f} | {:.1f} |\n", f, 1e6 * f / stems.size());
  fmt::print("| floor + formats::ParseVocXml of each file | {:.3f} | {:.1f} |\n", p, 1e6 * p / stems.size());
  fmt::print("| listing the annotation and image folders (ListNames, both at once) | {:.3f} | {:.1f} |\n", ls,
             1e6 * ls / stems.size());
  fmt::print("| graspkit lint | {:.3f} | {:.1f} |\n", l, 1e6 * l / stems.size());
  fmt::print("| decode every image (cv::imread), once | {:.3f} | {:.1f} |\n", decode_s, 1e6 * decode_s / stems.size());
  fmt::print("lint / floor = {:.2f}   (floor + parse) / floor = {:.2f}   (listing + floor + parse) / floor = {:.2f}   "
             "lint / (listing + floor + parse) = {:.2f}   peak RSS {} MB\n",
             l / f, p / f, (ls + p) / f, l / (ls + p), usage.ru_maxrss / 1024);
  return 0;
}
