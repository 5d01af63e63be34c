// SPDX-License-Identifier: MIT
#include "core/rle.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/random.h"

namespace graspkit {
namespace {

// Counts of a dense mask the slow, obvious way: column by column, top to bottom.
std::vector<uint32_t> DenseCounts(const cv::Mat& m) {
  std::vector<uint32_t> counts{0};
  bool value = false;
  for (int c = 0; c < m.cols; ++c) {
    for (int r = 0; r < m.rows; ++r) {
      const bool v = m.at<uint8_t>(r, c) != 0;
      if (v != value) {
        counts.push_back(0);
        value = v;
      }
      ++counts.back();
    }
  }
  return counts;
}

cv::Mat RandomDense(RandomStream& random, int h, int w, double density) {
  cv::Mat m(h, w, CV_8U);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) m.at<uint8_t>(r, c) = random.Bernoulli(density) ? 1 : 0;
  }
  return m;
}

// Blobs: a few filled rectangles, so runs are long as in real masks.
cv::Mat RandomBlobs(RandomStream& random, int h, int w) {
  cv::Mat m = cv::Mat::zeros(h, w, CV_8U);
  const int n = static_cast<int>(random.UniformInt(0, 4));
  for (int i = 0; i < n; ++i) {
    const int x = static_cast<int>(random.UniformInt(0, w - 1));
    const int y = static_cast<int>(random.UniformInt(0, h - 1));
    cv::rectangle(m, cv::Rect(x, y, static_cast<int>(random.UniformInt(1, w)),
                              static_cast<int>(random.UniformInt(1, h))),
                  cv::Scalar(1), cv::FILLED);
  }
  return m;
}

TEST(RleEncode, IsColumnMajorStartingWithZeros) {
  // 2 rows x 3 columns:  1 0 1
  //                      1 1 0
  const cv::Mat m = (cv::Mat_<uint8_t>(2, 3) << 1, 0, 255, 1, 1, 0);
  const Mask mask = rle::Encode(m);
  EXPECT_EQ(mask.height, 2);
  EXPECT_EQ(mask.width, 3);
  // Column-major: 1 1 | 0 1 | 1 0  ->  0 zeros, 2 ones, 1 zero, 2 ones, 1 zero.
  EXPECT_EQ(mask.counts, (std::vector<uint32_t>{0, 2, 1, 2, 1}));
  EXPECT_EQ(rle::Encode(cv::Mat::zeros(3, 4, CV_8U)).counts, (std::vector<uint32_t>{12}));
  EXPECT_EQ(rle::Encode(cv::Mat::ones(3, 4, CV_8U)).counts, (std::vector<uint32_t>{0, 12}));
  EXPECT_THROW(rle::Encode(cv::Mat::zeros(3, 4, CV_8UC3)), InvalidArgument);
}

TEST(RleEncode, RoundTripsThroughDecode) {
  RandomStream random(5, "rle_encode");
  for (int trial = 0; trial < 200; ++trial) {
    const int h = static_cast<int>(random.UniformInt(1, 12));
    const int w = static_cast<int>(random.UniformInt(1, 12));
    const cv::Mat m = trial % 2 ? RandomDense(random, h, w, 0.4) : RandomBlobs(random, h, w);
    const Mask mask = rle::Encode(m);
    ASSERT_EQ(mask.counts, DenseCounts(m));
    ASSERT_TRUE(rle::Validate(mask));
    const cv::Mat back = rle::Decode(mask);
    ASSERT_EQ(back.type(), CV_8U);
    ASSERT_EQ(cv::countNonZero(back != m), 0);
    EXPECT_EQ(rle::Area(mask), cv::countNonZero(m));
  }
}

TEST(RleCompress, HandEncodedString) {
  // 0 -> '0'; 40 = 8 + 1 * 32 -> 'X' (8 | more bit), '1'; 2 -> '2';
  // 3 - 40 = -37 -> low 5 bits 27 | more -> 'k', then -2 -> 30 -> 'N'.
  const Mask m{9, 5, {0, 40, 2, 3}};
  EXPECT_EQ(rle::Compress(m), "0X12kN");
  const auto back = rle::Decompress("0X12kN", 9, 5);
  ASSERT_TRUE(back) << back.error().ToString();
  EXPECT_EQ(*back, m);
  // Deltas apply from the fourth count on: 5 1 5 1 5 -> "515" then 0, 0.
  EXPECT_EQ(rle::Compress(Mask{17, 1, {5, 1, 5, 1, 5}}), "51500");
}

TEST(RleCompress, RoundTripsRandomMasks) {
  RandomStream random(6, "rle_compress");
  for (int trial = 0; trial < 300; ++trial) {
    const int h = static_cast<int>(random.UniformInt(1, 300));
    const int w = static_cast<int>(random.UniformInt(1, 30));
    const Mask mask = rle::Encode(RandomBlobs(random, h, w));
    const auto back = rle::Decompress(rle::Compress(mask), h, w);
    ASSERT_TRUE(back) << back.error().ToString();
    ASSERT_EQ(*back, mask);
  }
  // Large counts need several characters each.
  const Mask big{60000, 70000, {123456789, 4000000000u - 123456789u, 200000000}};
  const auto back = rle::Decompress(rle::Compress(big), big.height, big.width);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, big);
}

TEST(RleDecompress, RejectsBadStrings) {
  auto err = [](const std::string& s, int h, int w) {
    const auto r = rle::Decompress(s, h, w);
    return r ? std::string("ok") : r.error().message;
  };
  EXPECT_EQ(err("0X1~", 9, 5),
            "RLE counts string has character '~' at 3 (allowed: ASCII 48 '0' to 111 'o')");
  EXPECT_EQ(err("0X", 9, 5), "RLE counts string ends inside the number that starts at character 1");
  EXPECT_EQ(err("0X12", 9, 5), "RLE counts add up to 42, not height x width = 9 x 5 = 45");
  // The third count has no delta to add: -37 stays negative.
  EXPECT_EQ(err("0X1kN", 9, 5), "RLE count -37 (number 2, from character 3) is out of range");
  EXPECT_EQ(err("", 0, 7), "ok");
}

TEST(RleValidate, CountsMustAddUpToTheImage) {
  EXPECT_TRUE(rle::Validate(Mask{2, 3, {1, 5}}));
  const auto bad = rle::Validate(Mask{2, 3, {1, 4}});
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "RLE counts add up to 5, not height x width = 2 x 3 = 6");
  EXPECT_EQ(rle::Validate(Mask{-1, 3, {}}).error().message, "mask size -1 x 3 is negative");
}

TEST(RleBoundingBox, IsThePixelExtentLikeToBbox) {
  RandomStream random(7, "rle_bbox");
  for (int trial = 0; trial < 200; ++trial) {
    const int h = static_cast<int>(random.UniformInt(1, 10));
    const int w = static_cast<int>(random.UniformInt(1, 10));
    const cv::Mat m = RandomDense(random, h, w, 0.1);
    const Box box = rle::BoundingBox(rle::Encode(m));
    if (cv::countNonZero(m) == 0) {
      EXPECT_EQ(box, Box{});
      continue;
    }
    std::vector<cv::Point> on;
    cv::findNonZero(m, on);
    const cv::Rect r = cv::boundingRect(on);  // (boundingRect of the image itself errs in 4.6)
    ASSERT_EQ(box, (Box{double(r.x), double(r.y), double(r.x + r.width), double(r.y + r.height)}));
  }
  // A run wrapping from the bottom of column 0 into the top of column 1.
  EXPECT_EQ(rle::BoundingBox(Mask{4, 2, {3, 2, 3}}), (Box{0, 0, 2, 4}));
}

TEST(RleFromRing, IntegerBoxCoversExactlyItsPixels) {
  const Mask m = rle::FromBox(Box{2, 1, 5, 4}, 6, 7);
  cv::Mat want = cv::Mat::zeros(6, 7, CV_8U);
  want(cv::Rect(2, 1, 3, 3)).setTo(1);
  EXPECT_EQ(m, rle::Encode(want));
  EXPECT_EQ(rle::Area(rle::FromBox(Box{0, 0, 10, 10}, 20, 20)), 100);
  // The whole image.
  EXPECT_EQ(rle::FromBox(Box{0, 0, 7, 6}, 6, 7).counts, (std::vector<uint32_t>{0, 42}));
  // Wide enough for the bucketed sort of boundary points.
  cv::Mat wide = cv::Mat::zeros(120, 300, CV_8U);
  wide(cv::Rect(10, 20, 250, 70)).setTo(1);
  EXPECT_EQ(rle::FromBox(Box{10, 20, 260, 90}, 120, 300), rle::Encode(wide));
}

TEST(RleFromRing, FractionalEdgesFollowThe5xGrid) {
  // x in [0.5, 2.5]: scaled 3..13; columns whose centre-line step 5i+2|5i+3 lies inside:
  // i = 1 (7|8), i = 2 (12|13); column 0 (2|3) is outside. y in [0.3, 1.3]: scaled
  // (int)(1.5 + .5) = 2 and (int)(6.5 + .5) = 7; rows ceil(2.5 / 5 - .5) = 0 to
  // ceil(7.5 / 5 - .5) = 1, i.e. row 0 only.
  const Mask m = rle::FromRing({{0.5, 0.3}, {2.5, 0.3}, {2.5, 1.3}, {0.5, 1.3}}, 3, 4);
  EXPECT_EQ(m.counts, (std::vector<uint32_t>{3, 1, 2, 1, 5}));
  // Vertex order and start do not matter.
  EXPECT_EQ(rle::FromRing({{0.5, 1.3}, {2.5, 1.3}, {2.5, 0.3}, {0.5, 0.3}}, 3, 4), m);
}

TEST(RleFromRing, TriangleByHand) {
  // Right triangle (0,0) (4,0) (0,4) in a 4 x 4 mask. Scaled by 5, the hypotenuse runs
  // (20,0) -> (0,20) with v = 20 - u. Column i is cut at the step u = 5i+3 -> 5i+2, where
  // the smaller v is 17 - 5i: the boundary row is ceil((17 - 5i + .5) / 5 - .5) = 3 - i.
  // So column i has rows [0, 3 - i): pixel centres strictly inside x + y < 4.
  const Mask m = rle::FromRing({{0, 0}, {4, 0}, {0, 4}}, 4, 4);
  const cv::Mat want = (cv::Mat_<uint8_t>(4, 4) << 1, 1, 1, 0,  //
                        1, 1, 0, 0,                             //
                        1, 0, 0, 0,                             //
                        0, 0, 0, 0);
  EXPECT_EQ(m.counts, (std::vector<uint32_t>{0, 3, 1, 2, 2, 1, 7}));
  EXPECT_EQ(m, rle::Encode(want));
}

TEST(RleFromRing, DegenerateAndOutsideRings) {
  EXPECT_EQ(rle::FromRing({}, 3, 4).counts, (std::vector<uint32_t>{12}));
  EXPECT_EQ(rle::FromRing({{1, 1}}, 3, 4).counts, (std::vector<uint32_t>{12}));
  EXPECT_EQ(rle::FromRing({{1, 1}, {2, 2}}, 3, 4).counts, (std::vector<uint32_t>{12}));
  // Far outside on every side, clipped to the image: the whole image.
  EXPECT_EQ(rle::FromRing({{-1e6, -1e6}, {1e6, -1e6}, {1e6, 1e6}, {-1e6, 1e6}}, 3, 4).counts,
            (std::vector<uint32_t>{0, 12}));
  // Entirely left of the image: empty.
  EXPECT_EQ(rle::FromRing({{-50, 0}, {-10, 0}, {-10, 3}}, 3, 4).counts,
            (std::vector<uint32_t>{12}));
  // Repeated vertices change nothing.
  EXPECT_EQ(rle::FromRing({{0, 0}, {0, 0}, {4, 0}, {4, 0}, {0, 4}}, 4, 4),
            rle::FromRing({{0, 0}, {4, 0}, {0, 4}}, 4, 4));
}

TEST(RleFromRing, AreaIsCloseToTheShoelaceArea) {
  RandomStream random(8, "rle_from_ring");
  for (int trial = 0; trial < 100; ++trial) {
    RotatedBox box{random.Uniform(20, 80), random.Uniform(20, 80), random.Uniform(5, 40),
                   random.Uniform(5, 40), random.Uniform(-3, 3)};
    const auto c = Corners(box);
    const Mask m = rle::FromRing({c.begin(), c.end()}, 100, 100);
    ASSERT_TRUE(rle::Validate(m));
    // Rasterisation error is bounded by the perimeter (half a pixel each side).
    EXPECT_NEAR(rle::Area(m), box.w * box.h, (box.w + box.h) * 1.5);
  }
}

TEST(RleFromPolygon, RingsAreUnited) {
  const Polygon p{{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{1, 1}, {3, 1}, {3, 3}, {1, 3}}}};
  const Mask m = rle::FromPolygon(p, 4, 4);
  EXPECT_EQ(rle::Area(m), 7);
  EXPECT_EQ(m, rle::Merge({rle::FromRing(p.rings[0], 4, 4), rle::FromRing(p.rings[1], 4, 4)},
                          rle::MergeOp::kUnion));
  EXPECT_EQ(rle::FromPolygon(Polygon{}, 4, 4).counts, (std::vector<uint32_t>{16}));
}

TEST(RleMerge, MatchesDenseUnionAndIntersection) {
  RandomStream random(9, "rle_merge");
  for (int trial = 0; trial < 200; ++trial) {
    const int h = static_cast<int>(random.UniformInt(1, 15));
    const int w = static_cast<int>(random.UniformInt(1, 15));
    const int n = static_cast<int>(random.UniformInt(2, 4));
    std::vector<cv::Mat> dense;
    std::vector<Mask> masks;
    for (int i = 0; i < n; ++i) {
      dense.push_back(trial % 2 ? RandomDense(random, h, w, 0.5) : RandomBlobs(random, h, w));
      masks.push_back(rle::Encode(dense.back()));
    }
    cv::Mat all = dense[0].clone(), any = dense[0].clone();
    for (int i = 1; i < n; ++i) {
      cv::bitwise_and(all, dense[i], all);
      cv::bitwise_or(any, dense[i], any);
    }
    ASSERT_EQ(rle::Merge(masks, rle::MergeOp::kUnion), rle::Encode(any));
    ASSERT_EQ(rle::Merge(masks, rle::MergeOp::kIntersection), rle::Encode(all));
    if (n == 2) {
      ASSERT_EQ(rle::IntersectionArea(masks[0], masks[1]), cv::countNonZero(all));
    }
  }
  EXPECT_EQ(rle::Merge({}, rle::MergeOp::kUnion), Mask{});
  EXPECT_THROW(rle::Merge({Mask{1, 2, {2}}, Mask{2, 1, {2}}}, rle::MergeOp::kUnion),
               InvalidArgument);
}

TEST(RleIntersectionArea, HandCases) {
  const Mask a{1, 10, {2, 5, 3}};     // pixels 2..6
  const Mask b{1, 10, {0, 3, 3, 4}};  // pixels 0..2 and 6..9
  EXPECT_EQ(rle::IntersectionArea(a, b), 2);
  EXPECT_EQ(rle::IntersectionArea(a, a), 5);
  EXPECT_EQ(rle::IntersectionArea(a, Mask{1, 10, {10}}), 0);
  EXPECT_THROW(rle::IntersectionArea(a, Mask{2, 5, {10}}), InvalidArgument);
}

TEST(RleToPolygon, PixelCornerRingsRasteriseBackToTheMask) {
  // An L, two diagonal neighbours and a single pixel at the image corner.
  const cv::Mat m = (cv::Mat_<uint8_t>(5, 6) << 1, 0, 0, 0, 0, 0,  //
                     1, 0, 0, 1, 0, 0,                             //
                     1, 1, 0, 0, 1, 0,                             //
                     0, 0, 0, 0, 0, 0,                             //
                     0, 0, 0, 0, 0, 1);
  const Mask mask = rle::Encode(m);
  const Polygon p = rle::ToPolygon(mask);
  EXPECT_EQ(p.rings.size(), 3u);
  EXPECT_DOUBLE_EQ(Area(Geometry(p)), 7);
  for (const auto& ring : p.rings) EXPECT_GT(SignedArea(ring), 0);
  EXPECT_EQ(rle::FromPolygon(p, 5, 6), mask);
  // The L comes back as its 6 pixel corners.
  bool found_l = false;
  for (const auto& ring : p.rings) found_l |= ring.size() == 6;
  EXPECT_TRUE(found_l);
}

TEST(RleToPolygon, RandomHoleFreeMasksComeBackExactly) {
  RandomStream random(10, "rle_to_polygon");
  for (int trial = 0; trial < 100; ++trial) {
    // Convex shapes rasterised by frPoly: no holes. Every fourth one is large.
    const double scale = trial % 4 == 0 ? 6 : 1;
    RotatedBox box{scale * random.Uniform(5, 35), scale * random.Uniform(5, 25),
                   scale * random.Uniform(1, 30), scale * random.Uniform(1, 20),
                   random.Uniform(-3, 3)};
    const int h = static_cast<int>(30 * scale), w = static_cast<int>(40 * scale);
    const auto c = Corners(box);
    const Mask mask = rle::FromRing({c.begin(), c.end()}, h, w);
    const Polygon p = rle::ToPolygon(mask);
    ASSERT_DOUBLE_EQ(Area(Geometry(p)), rle::Area(mask));
    ASSERT_EQ(rle::FromPolygon(p, h, w), mask);
  }
}

// ToPolygon as it was before it traced the mask's extent only: the whole image traced.
Polygon WholeImageToPolygon(const cv::Mat& pixels) {
  cv::Mat up;
  cv::resize(pixels, up, cv::Size(), 2, 2, cv::INTER_NEAREST);
  cv::copyMakeBorder(up, up, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(up, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, cv::Point(-1, -1));
  Polygon polygon;
  for (const auto& contour : contours) {
    std::vector<Point> ring;
    for (const cv::Point& p : contour) {
      const Point q((p.x + 1) / 2, (p.y + 1) / 2);
      if (ring.empty() || ring.back() != q) ring.push_back(q);
    }
    while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
    std::vector<Point> simple;
    const size_t n = ring.size();
    for (size_t k = 0; k < n; ++k) {
      const Point &a = ring[(k + n - 1) % n], &b = ring[k], &c = ring[(k + 1) % n];
      if ((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x) != 0 || n < 3) simple.push_back(b);
    }
    if (SignedArea(simple) < 0) std::reverse(simple.begin(), simple.end());
    polygon.rings.push_back(std::move(simple));
  }
  return polygon;
}

// Tracing the mask's extent gives the rings (same order, same first vertex) tracing the
// whole image gave, for blobs of several parts that touch the image edges.
TEST(RleToPolygon, TracingTheExtentEqualsTracingTheWholeImage) {
  RandomStream random(11, "rle_to_polygon_extent");
  for (int trial = 0; trial < 60; ++trial) {
    const int h = 48, w = 64;
    cv::Mat m = cv::Mat::zeros(h, w, CV_8U);
    for (int k = 0; k < 1 + trial % 4; ++k) {
      const cv::Point centre(static_cast<int>(random.Uniform(-5, w)), static_cast<int>(random.Uniform(-5, h)));
      const cv::Size axes(static_cast<int>(random.Uniform(1, 12)), static_cast<int>(random.Uniform(1, 9)));
      cv::ellipse(m, centre, axes, random.Uniform(0, 180), 0, 360, cv::Scalar(1), cv::FILLED);
    }
    const Polygon expected = WholeImageToPolygon(m);
    const Polygon traced = rle::ToPolygon(rle::Encode(m));
    ASSERT_EQ(traced.rings.size(), expected.rings.size()) << trial;
    for (size_t r = 0; r < expected.rings.size(); ++r) EXPECT_EQ(traced.rings[r], expected.rings[r]) << trial << " ring " << r;
  }
}

TEST(RleToPolygon, HolesAreFilled) {
  cv::Mat m = cv::Mat::zeros(6, 6, CV_8U);
  m(cv::Rect(1, 1, 4, 4)).setTo(1);
  m.at<uint8_t>(2, 2) = 0;
  const Polygon p = rle::ToPolygon(rle::Encode(m));
  ASSERT_EQ(p.rings.size(), 1u);
  EXPECT_DOUBLE_EQ(Area(Geometry(p)), 16);
  EXPECT_TRUE(rle::ToPolygon(Mask{3, 3, {9}}).rings.empty());
}

}  // namespace
}  // namespace graspkit
