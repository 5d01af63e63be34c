// SPDX-License-Identifier: MIT
// A tiny vector canvas that renders the same drawing as SVG text and as a PNG image
// (OpenCV), so the two files of a plot always show the same thing.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/geometry.h"

namespace graspkit::infer {

struct Rgb {
  int r = 0, g = 0, b = 0;
};

class PlotCanvas {
 public:
  PlotCanvas(int width, int height) : width_(width), height_(height) {}
  void Line(Point a, Point b, Rgb colour, double thickness = 1);
  void Polyline(std::vector<Point> points, Rgb colour, double thickness = 2);
  void Rect(Point top_left, Point bottom_right, Rgb fill, Rgb stroke);
  // Text with its left end (anchor "start"), centre ("middle") or right end ("end") at
  // `at`, baseline at at.y; size in pixels.
  void Text(Point at, std::string text, double size = 14, const char* anchor = "start", Rgb colour = {});

  // Width of `text` at `size` as the PNG renders it (SVG fonts are a little narrower):
  // for laying out legends that must hold their text in both.
  static double TextWidth(const std::string& text, double size);

  std::string ToSvg() const;
  cv::Mat ToImage() const;  // CV_8UC3, BGR

 private:
  struct Item {
    enum Kind { kLine, kPolyline, kRect, kText } kind;
    std::vector<Point> points;
    Rgb colour, fill;
    double size = 1;
    std::string text, anchor;
  };
  int width_, height_;
  std::vector<Item> items_;
};

}  // namespace graspkit::infer
