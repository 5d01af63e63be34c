// SPDX-License-Identifier: MIT
#include "core/rle.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/rle_spans.h"

namespace graspkit::rle {
namespace {

uint64_t PixelCount(const Mask& mask) {
  return static_cast<uint64_t>(mask.height) * static_cast<uint64_t>(mask.width);
}

// Appends runs of a value, merging equal neighbours, into counts that start with a 0-run:
// the canonical form pycocotools' merge produces.
class RunWriter {
 public:
  explicit RunWriter(std::vector<uint32_t>& out) : out_(out) { out_.clear(); }
  void Add(bool value, uint32_t n) {
    if (n == 0) return;
    if (value != value_) {
      out_.push_back(run_);
      run_ = 0;
      value_ = value;
    }
    run_ += n;
  }
  void Finish() { out_.push_back(run_); }

 private:
  std::vector<uint32_t>& out_;
  bool value_ = false;
  uint32_t run_ = 0;
};

// Reads a mask's runs one piece at a time.
struct RunReader {
  const std::vector<uint32_t>& counts;
  size_t next = 0;
  uint32_t left = 0;
  bool value = true;  // toggled to false by the first Refill
  bool Refill() {
    while (left == 0) {
      if (next == counts.size()) return false;
      left = counts[next++];
      value = !value;
    }
    return true;
  }
};

void MergeTwo(const Mask& a, const Mask& b, MergeOp op, std::vector<uint32_t>& out) {
  RunReader ra{a.counts}, rb{b.counts};
  RunWriter writer(out);
  while (ra.Refill() && rb.Refill()) {
    const uint32_t n = std::min(ra.left, rb.left);
    writer.Add(op == MergeOp::kUnion ? (ra.value || rb.value) : (ra.value && rb.value), n);
    ra.left -= n;
    rb.left -= n;
  }
  writer.Finish();
}

// pycocotools' frPoly (maskApi.c rleFrPoly), reproduced exactly: the ring is scaled by 5
// and rounded, each edge is walked one upsampled pixel at a time along its major axis,
// and every step between upsampled columns 5i+2 and 5i+3 (the centre line of pixel column
// i) leaves a boundary point at row ceil((min v + .5) / 5 - .5), clamped to [0, h].
// Sorting the points column-major and differencing gives the counts.
//
// Two facts let this skip most of the walk without changing the result: a step's point
// depends only on the two upsampled points it joins (not on the walking direction, since
// both directions compute from the same end), and the step between two edges joins a
// vertex to itself (its u is equal; pycocotools' rounding can differ only at negative u,
// where no column lies). So each edge is handled on its own, and a flat edge visits only
// its steps at u = 5i+2, i within the image.
class PolygonRasteriser {
 public:
  Mask Rasterise(const std::vector<Point>& ring, int height, int width) {
    h_ = height;
    w_ = width;
    boundary_.clear();
    columns_.clear();
    const size_t k = ring.size();
    for (size_t j = 0; j < k; ++j) {
      const Point& a = ring[j];
      const Point& b = ring[j + 1 == k ? 0 : j + 1];
      WalkEdge(Scale(a.x), Scale(a.y), Scale(b.x), Scale(b.y));
    }
    return Encode();
  }

 private:
  static int Scale(double c) {
    // (int)(5 * c + .5) truncates toward zero; the clamp keeps the cast defined.
    constexpr double kLimit = 1 << 29;
    double s = 5.0 * c + 0.5;
    if (!(s >= -kLimit)) s = -kLimit;
    if (s > kLimit) s = kLimit;
    return static_cast<int>(s);
  }

  void WalkEdge(int xs, int ys, int xe, int ye) {
    const int dx = std::abs(xe - xs), dy = std::abs(ys - ye);
    // pycocotools computes from the left end (flat edges) or the top end (steep ones).
    if ((dx >= dy && xs > xe) || (dx < dy && ys > ye)) {
      std::swap(xs, xe);
      std::swap(ys, ye);
    }
    if (dx >= dy) {
      if (dx == 0) return;  // one point, no step
      const double s = static_cast<double>(ye - ys) / dx;
      auto v_at = [&](int t) { return static_cast<int>(ys + s * t + .5); };
      // Steps from u = xs + t to xs + t + 1 with u = 5i + 2 and 0 <= i <= w - 1.
      const int u_lo = std::max(xs, 2), u_hi = std::min(xs + dx - 1, 5 * w_ - 3);
      int u = u_lo + Mod5(2 - u_lo);
      for (; u <= u_hi; u += 5) {
        const int t = u - xs;
        AddPoint((u - 2) / 5, std::min(v_at(t), v_at(t + 1)));
      }
    } else {
      const double s = static_cast<double>(xe - xs) / dy;
      auto u_at = [&](int t) { return static_cast<int>(xs + s * t + .5); };
      const int u_first = u_at(0), u_last = u_at(dy);
      // A step needs both its ends' u in [2, 5w - 2]; u is monotone along the edge.
      if (std::max(u_first, u_last) < 2 || std::min(u_first, u_last) > 5 * w_ - 2) return;
      int u_prev = u_first;
      for (int t = 1; t <= dy; ++t) {
        const int u = u_at(t);
        if (u != u_prev) {
          // Steep steps change u by one: the step is at the smaller u, v = the earlier t.
          const int x = std::min(u, u_prev);
          if (x >= 2 && x <= 5 * w_ - 3 && Mod5(x - 2) == 0) AddPoint((x - 2) / 5, ys + t - 1);
          u_prev = u;
        }
      }
    }
  }

  static int Mod5(int a) {
    const int m = a % 5;
    return m < 0 ? m + 5 : m;
  }

  // Boundary point of column i at the upsampled row v (the smaller v of its step).
  void AddPoint(int column, int v) {
    double yd = (static_cast<double>(v) + .5) / 5 - .5;
    if (yd < 0) {
      yd = 0;
    } else if (yd > h_) {
      yd = h_;
    }
    boundary_.push_back(static_cast<uint32_t>(column * h_ + static_cast<int>(std::ceil(yd))));
    columns_.push_back(column);
  }

  // Column-major order: bucketed by column (O(points + columns)), then an insertion sort
  // fixes the few points that share a column. Faster than std::sort on COCO-sized rings.
  void SortBoundary() {
    const size_t n = boundary_.size();
    if (n < 64) {
      std::sort(boundary_.begin(), boundary_.end());
      return;
    }
    const auto [lo, hi] = std::minmax_element(columns_.begin(), columns_.end());
    const int first = *lo, span = *hi - *lo + 1;
    starts_.assign(span + 1, 0);
    for (int c : columns_) ++starts_[c - first + 1];
    for (int c = 0; c < span; ++c) starts_[c + 1] += starts_[c];
    sorted_.resize(n);
    for (size_t i = 0; i < n; ++i) sorted_[starts_[columns_[i] - first]++] = boundary_[i];
    for (size_t i = 1; i < n; ++i) {
      const uint32_t value = sorted_[i];
      size_t j = i;
      for (; j > 0 && sorted_[j - 1] > value; --j) sorted_[j] = sorted_[j - 1];
      sorted_[j] = value;
    }
    boundary_.swap(sorted_);
  }

  Mask Encode() {
    SortBoundary();
    // The image end closes the last run (no point lies beyond it).
    boundary_.push_back(static_cast<uint32_t>(static_cast<uint64_t>(h_) * w_));
    Mask mask{h_, w_, {}};
    mask.counts.reserve(boundary_.size());
    uint32_t previous = 0;
    bool merge_next = false;
    // Differences; a zero difference (two crossings at one pixel) cancels and joins the
    // next difference to the run before it, as pycocotools does.
    for (size_t j = 0; j < boundary_.size(); ++j) {
      const uint32_t d = boundary_[j] - previous;
      previous = boundary_[j];
      if (merge_next) {
        mask.counts.back() += d;
        merge_next = false;
      } else if (j > 0 && d == 0) {
        merge_next = true;
      } else {
        mask.counts.push_back(d);
      }
    }
    return mask;
  }

  int h_ = 0, w_ = 0;
  std::vector<uint32_t> boundary_, sorted_;  // points as column * h + row
  std::vector<int> columns_, starts_;
};

// Scratch buffers reused across calls on a thread: frPoly runs millions of times in an
// evaluation and should not allocate beyond its result.
thread_local PolygonRasteriser rasteriser;

}  // namespace

Mask Encode(const cv::Mat& binary) {
  GRASPKIT_CHECK(binary.type() == CV_8UC1, "rle::Encode needs a single-channel 8-bit image");
  Mask mask{binary.rows, binary.cols, {}};
  // Transposed, the columns are contiguous rows.
  cv::Mat columns = binary.t();
  RunWriter writer(mask.counts);
  for (int c = 0; c < columns.rows; ++c) {
    const uint8_t* p = columns.ptr<uint8_t>(c);
    int begin = 0;
    while (begin < columns.cols) {
      const bool value = p[begin] != 0;
      int end = begin + 1;
      while (end < columns.cols && (p[end] != 0) == value) ++end;
      writer.Add(value, static_cast<uint32_t>(end - begin));
      begin = end;
    }
  }
  writer.Finish();
  return mask;
}

cv::Mat Decode(const Mask& mask) {
  cv::Mat columns = cv::Mat::zeros(mask.width, mask.height, CV_8U);
  if (columns.empty()) return cv::Mat::zeros(mask.height, mask.width, CV_8U);
  uint8_t* data = columns.ptr<uint8_t>(0);  // continuous: freshly allocated
  const uint64_t total = PixelCount(mask);
  uint64_t pos = 0;
  for (size_t k = 0; k < mask.counts.size() && pos < total; ++k) {
    const uint64_t n = std::min<uint64_t>(mask.counts[k], total - pos);
    if (k % 2 == 1) std::memset(data + pos, 1, n);
    pos += n;
  }
  return columns.t();
}

std::string Compress(const Mask& mask) {
  std::string s;
  s.reserve(mask.counts.size() * 2);
  for (size_t i = 0; i < mask.counts.size(); ++i) {
    int64_t x = mask.counts[i];
    if (i > 2) x -= mask.counts[i - 2];
    bool more = true;
    while (more) {
      char c = static_cast<char>(x & 0x1f);
      x >>= 5;  // arithmetic shift: negative deltas end in a run of 1 bits
      more = (c & 0x10) ? x != -1 : x != 0;
      if (more) c |= 0x20;
      s.push_back(static_cast<char>(c + 48));
    }
  }
  return s;
}

Result<Mask> Decompress(const std::string& counts, int height, int width) {
  Mask mask{height, width, {}};
  size_t p = 0;
  while (p < counts.size()) {
    const size_t start = p;
    int64_t x = 0;
    int shift = 0;
    bool more = true;
    while (more) {
      if (p == counts.size()) {
        return Fail(fmt::format("RLE counts string ends inside the number that starts at "
                                "character {}", start));
      }
      const int c = static_cast<unsigned char>(counts[p]) - 48;
      if (c < 0 || c > 63) {
        return Fail(fmt::format("RLE counts string has character '{}' at {} (allowed: ASCII "
                                "48 '0' to 111 'o')", counts[p], p));
      }
      if (shift >= 60) {
        return Fail(fmt::format("RLE counts string has a number too long at character {}",
                                start));
      }
      x |= static_cast<int64_t>(c & 0x1f) << shift;
      more = (c & 0x20) != 0;
      ++p;
      shift += 5;
      if (!more && (c & 0x10)) x |= static_cast<int64_t>(-1) * (int64_t{1} << shift);
    }
    const size_t m = mask.counts.size();
    if (m > 2) x += mask.counts[m - 2];
    if (x < 0 || x > UINT32_MAX) {
      return Fail(fmt::format("RLE count {} (number {}, from character {}) is out of range",
                              x, m, start));
    }
    mask.counts.push_back(static_cast<uint32_t>(x));
  }
  GRASPKIT_RETURN_IF_ERROR(Validate(mask));
  return mask;
}

Status Validate(const Mask& mask) {
  if (mask.height < 0 || mask.width < 0) {
    return Fail(fmt::format("mask size {} x {} is negative", mask.height, mask.width));
  }
  uint64_t sum = 0;
  for (uint32_t c : mask.counts) sum += c;
  if (sum != PixelCount(mask)) {
    return Fail(fmt::format("RLE counts add up to {}, not height x width = {} x {} = {}", sum,
                            mask.height, mask.width, PixelCount(mask)));
  }
  return {};
}

double Area(const Mask& mask) {
  uint64_t area = 0;
  for (size_t k = 1; k < mask.counts.size(); k += 2) area += mask.counts[k];
  return static_cast<double>(area);
}

Box BoundingBox(const Mask& mask) {
  const uint64_t h = static_cast<uint64_t>(mask.height);
  if (h == 0) return Box{};
  uint64_t x0 = UINT64_MAX, y0 = UINT64_MAX, x1 = 0, y1 = 0, pos = 0;
  for (size_t k = 0; k < mask.counts.size(); ++k) {
    const uint64_t n = mask.counts[k];
    if (k % 2 == 1 && n > 0) {
      const uint64_t first = pos, last = pos + n - 1;
      const uint64_t c0 = first / h, c1 = last / h;
      x0 = std::min(x0, c0);
      x1 = std::max(x1, c1 + 1);
      if (c0 != c1) {  // the run wraps through a column end and a column start
        y0 = 0;
        y1 = h;
      } else {
        y0 = std::min(y0, first % h);
        y1 = std::max(y1, last % h + 1);
      }
    }
    pos += n;
  }
  if (x0 == UINT64_MAX) return Box{};
  return Box{static_cast<double>(x0), static_cast<double>(y0), static_cast<double>(x1),
             static_cast<double>(y1)};
}

Mask FromRing(const std::vector<Point>& ring, int height, int width) {
  GRASPKIT_CHECK(height >= 0 && width >= 0, "mask size must not be negative");
  return rasteriser.Rasterise(ring, height, width);
}

Mask FromPolygon(const Polygon& polygon, int height, int width) {
  if (polygon.rings.empty()) {
    return Mask{height, width, {static_cast<uint32_t>(static_cast<uint64_t>(height) * width)}};
  }
  if (polygon.rings.size() == 1) return FromRing(polygon.rings[0], height, width);
  std::vector<Mask> parts;
  parts.reserve(polygon.rings.size());
  for (const auto& ring : polygon.rings) parts.push_back(FromRing(ring, height, width));
  return Merge(parts, MergeOp::kUnion);
}

Mask FromBox(const Box& box, int height, int width) {
  // pycocotools frBbox's vertex order.
  return FromRing({Point(box.x0, box.y0), Point(box.x0, box.y1), Point(box.x1, box.y1),
                   Point(box.x1, box.y0)},
                  height, width);
}

Mask Merge(const std::vector<Mask>& masks, MergeOp op) {
  if (masks.empty()) return Mask{};
  for (const Mask& m : masks) {
    GRASPKIT_CHECK(m.height == masks[0].height && m.width == masks[0].width,
                   "rle::Merge needs masks of one size");
  }
  if (masks.size() == 1) return masks[0];
  Mask result{masks[0].height, masks[0].width, {}};
  MergeTwo(masks[0], masks[1], op, result.counts);
  Mask scratch{result.height, result.width, {}};
  for (size_t i = 2; i < masks.size(); ++i) {
    MergeTwo(result, masks[i], op, scratch.counts);
    std::swap(result.counts, scratch.counts);
  }
  return result;
}

double IntersectionArea(const Mask& a, const Mask& b) {
  GRASPKIT_CHECK(a.height == b.height && a.width == b.width,
                 "rle::IntersectionArea needs masks of one size");
  // Two cursors over the 1-runs [begin, end) of each mask.
  const auto& ca = a.counts;
  const auto& cb = b.counts;
  const size_t na = ca.size(), nb = cb.size();
  size_t i = 0, j = 0;
  uint64_t a_begin = 0, a_end = 0, b_begin = 0, b_end = 0, a_pos = 0, b_pos = 0;
  auto next_a = [&]() {
    if (i + 1 >= na) return false;
    a_begin = a_pos + ca[i];
    a_end = a_begin + ca[i + 1];
    a_pos = a_end;
    i += 2;
    return true;
  };
  auto next_b = [&]() {
    if (j + 1 >= nb) return false;
    b_begin = b_pos + cb[j];
    b_end = b_begin + cb[j + 1];
    b_pos = b_end;
    j += 2;
    return true;
  };
  uint64_t area = 0;
  bool more = next_a() && next_b();
  while (more) {
    const uint64_t lo = std::max(a_begin, b_begin), hi = std::min(a_end, b_end);
    if (hi > lo) area += hi - lo;
    more = a_end < b_end ? next_a() : next_b();
  }
  return static_cast<double>(area);
}

Polygon ToPolygon(const Mask& mask) {
  Polygon polygon;
  if (mask.height == 0 || mask.width == 0) return polygon;
  // Traced on the mask's extent only: the same contours, shifted, for a fraction of the
  // pixels (a small object in a large image would otherwise decode the whole image).
  int x0 = mask.width, y0 = mask.height, x1 = 0, y1 = 0;
  rle_internal::ForEachColumnSpan(mask, [&](int column, int row_begin, int row_end) {
    x0 = std::min(x0, column), x1 = std::max(x1, column + 1);
    y0 = std::min(y0, row_begin), y1 = std::max(y1, row_end);
  });
  if (x1 <= x0 || y1 <= y0) return polygon;
  cv::Mat extent(y1 - y0, x1 - x0, CV_8UC1, cv::Scalar(0));
  rle_internal::ForEachColumnSpan(mask, [&](int column, int row_begin, int row_end) {
    for (int r = row_begin; r < row_end; ++r) extent.at<uint8_t>(r - y0, column - x0) = 1;
  });
  // Each pixel becomes a 2 x 2 block; the outer boundary pixels of the blocks, mapped by
  // p -> ceil(p / 2), land on pixel corners (diagonal steps at concave corners collapse
  // onto one corner). A 1-pixel zero border keeps OpenCV's tracing off the edge.
  cv::Mat up;
  cv::resize(extent, up, cv::Size(), 2, 2, cv::INTER_NEAREST);
  cv::copyMakeBorder(up, up, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(up, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, cv::Point(-1, -1));
  for (const auto& contour : contours) {
    std::vector<Point> ring;
    auto corner = [](int p, int origin) { return static_cast<double>((p + 1) / 2 + origin); };
    for (const cv::Point& p : contour) {
      const Point q(corner(p.x, x0), corner(p.y, y0));
      if (ring.empty() || ring.back() != q) ring.push_back(q);
    }
    while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
    // Drop vertices in the middle of straight runs.
    std::vector<Point> simple;
    const size_t n = ring.size();
    for (size_t k = 0; k < n; ++k) {
      const Point& a = ring[(k + n - 1) % n];
      const Point& b = ring[k];
      const Point& c = ring[(k + 1) % n];
      if ((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x) != 0 || n < 3) {
        simple.push_back(b);
      }
    }
    if (SignedArea(simple) < 0) std::reverse(simple.begin(), simple.end());
    polygon.rings.push_back(std::move(simple));
  }
  return polygon;
}

}  // namespace graspkit::rle
