// SPDX-License-Identifier: MIT
// The geometry the evaluator and the augmenters call per object: frPoly rasterisation,
// RLE intersection and the exact minimum-area rectangle, each beside the dense OpenCV
// way of getting the same figure (fillPoly + countNonZero, bitwise_and + countNonZero,
// cv::minAreaRect) on the same inputs.
#include <cmath>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/random.h"
#include "core/rle.h"

namespace graspkit {
namespace {

constexpr int kHeight = 480, kWidth = 640;

// Star-shaped 32-gons of radius 20 to 150 px inside a 640 x 480 image: COCO-sized objects.
const std::vector<std::vector<Point>>& Polygons() {
  static const std::vector<std::vector<Point>> polygons = [] {
    RandomStream random(1, "bench_polygons");
    std::vector<std::vector<Point>> out;
    for (int i = 0; i < 256; ++i) {
      const double r = random.Uniform(20, 150);
      const Point c(random.Uniform(r, kWidth - r), random.Uniform(r, kHeight - r));
      std::vector<Point> ring;
      for (int k = 0; k < 32; ++k) {
        const double a = 2 * std::numbers::pi * k / 32;
        const double rk = r * random.Uniform(0.6, 1.0);
        ring.push_back(c + Point(rk * std::cos(a), rk * std::sin(a)));
      }
      out.push_back(std::move(ring));
    }
    return out;
  }();
  return polygons;
}

const std::vector<Mask>& Masks() {
  static const std::vector<Mask> masks = [] {
    std::vector<Mask> out;
    for (const auto& ring : Polygons()) out.push_back(rle::FromRing(ring, kHeight, kWidth));
    return out;
  }();
  return masks;
}

void BM_FromRing(benchmark::State& state) {
  const auto& polygons = Polygons();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rle::FromRing(polygons[i++ % polygons.size()], kHeight, kWidth));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FromRing);

void BM_DenseFillPolyArea(benchmark::State& state) {
  const auto& polygons = Polygons();
  cv::Mat canvas(kHeight, kWidth, CV_8U);
  std::vector<std::vector<cv::Point>> pts(1);
  size_t i = 0;
  for (auto _ : state) {
    const auto& ring = polygons[i++ % polygons.size()];
    pts[0].assign(ring.begin(), ring.end());
    canvas.setTo(0);
    cv::fillPoly(canvas, pts, cv::Scalar(1));
    benchmark::DoNotOptimize(cv::countNonZero(canvas));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DenseFillPolyArea);

void BM_IntersectionArea(benchmark::State& state) {
  const auto& masks = Masks();
  size_t i = 0;
  for (auto _ : state) {
    const Mask& a = masks[i % masks.size()];
    const Mask& b = masks[(i * 7 + 3) % masks.size()];
    ++i;
    benchmark::DoNotOptimize(rle::IntersectionArea(a, b));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IntersectionArea);

void BM_DenseIntersectionArea(benchmark::State& state) {
  std::vector<cv::Mat> dense;
  for (const Mask& m : Masks()) dense.push_back(rle::Decode(m));
  cv::Mat both;
  size_t i = 0;
  for (auto _ : state) {
    cv::bitwise_and(dense[i % dense.size()], dense[(i * 7 + 3) % dense.size()], both);
    ++i;
    benchmark::DoNotOptimize(cv::countNonZero(both));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DenseIntersectionArea);

void BM_MinAreaRect(benchmark::State& state) {
  const auto& polygons = Polygons();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(MinAreaRect(polygons[i++ % polygons.size()]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MinAreaRect);

void BM_OpenCvMinAreaRect(benchmark::State& state) {
  std::vector<std::vector<cv::Point2f>> polygons;
  for (const auto& ring : Polygons()) polygons.emplace_back(ring.begin(), ring.end());
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cv::minAreaRect(polygons[i++ % polygons.size()]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OpenCvMinAreaRect);

}  // namespace
}  // namespace graspkit

BENCHMARK_MAIN();
