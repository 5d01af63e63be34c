// SPDX-License-Identifier: MIT
#include "infer/plot_canvas.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace graspkit::infer {
namespace {

std::string Css(Rgb c) { return fmt::format("rgb({},{},{})", c.r, c.g, c.b); }
cv::Scalar Bgr(Rgb c) { return cv::Scalar(c.b, c.g, c.r); }
cv::Point Px(Point p) { return cv::Point(int(std::lround(p.x)), int(std::lround(p.y))); }

std::string Escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else out += ch;
  }
  return out;
}

}  // namespace

void PlotCanvas::Line(Point a, Point b, Rgb colour, double thickness) {
  items_.push_back(Item{Item::kLine, {a, b}, colour, {}, thickness, {}, {}});
}
void PlotCanvas::Polyline(std::vector<Point> points, Rgb colour, double thickness) {
  items_.push_back(Item{Item::kPolyline, std::move(points), colour, {}, thickness, {}, {}});
}
void PlotCanvas::Rect(Point top_left, Point bottom_right, Rgb fill, Rgb stroke) {
  items_.push_back(Item{Item::kRect, {top_left, bottom_right}, stroke, fill, 1, {}, {}});
}
void PlotCanvas::Text(Point at, std::string text, double size, const char* anchor, Rgb colour) {
  items_.push_back(Item{Item::kText, {at}, colour, {}, size, std::move(text), anchor});
}

double PlotCanvas::TextWidth(const std::string& text, double size) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, size / 22.0, 1, &baseline).width;
}

std::string PlotCanvas::ToSvg() const {
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
      width_, height_);
  for (const Item& it : items_) {
    switch (it.kind) {
      case Item::kLine:
        svg += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" stroke-width=\"{}\"/>\n",
                           it.points[0].x, it.points[0].y, it.points[1].x, it.points[1].y, Css(it.colour), it.size);
        break;
      case Item::kPolyline: {
        std::string pts;
        for (const Point& p : it.points) pts += fmt::format("{:.2f},{:.2f} ", p.x, p.y);
        svg += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"/>\n", pts,
                           Css(it.colour), it.size);
        break;
      }
      case Item::kRect:
        svg += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\" stroke=\"{}\"/>\n",
                           it.points[0].x, it.points[0].y, it.points[1].x - it.points[0].x,
                           it.points[1].y - it.points[0].y, Css(it.fill), Css(it.colour));
        break;
      case Item::kText:
        svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"{}\" text-anchor=\"{}\" fill=\"{}\">{}</text>\n",
                           it.points[0].x, it.points[0].y, it.size, it.anchor, Css(it.colour), Escape(it.text));
        break;
    }
  }
  return svg + "</svg>\n";
}

cv::Mat PlotCanvas::ToImage() const {
  cv::Mat image(height_, width_, CV_8UC3, cv::Scalar(255, 255, 255));
  for (const Item& it : items_) {
    switch (it.kind) {
      case Item::kLine:
        cv::line(image, Px(it.points[0]), Px(it.points[1]), Bgr(it.colour), std::max(1, int(it.size)), cv::LINE_AA);
        break;
      case Item::kPolyline: {
        std::vector<cv::Point> pts;
        for (const Point& p : it.points) pts.push_back(Px(p));
        cv::polylines(image, pts, /*isClosed=*/false, Bgr(it.colour), std::max(1, int(it.size)), cv::LINE_AA);
        break;
      }
      case Item::kRect:
        cv::rectangle(image, Px(it.points[0]), Px(it.points[1]), Bgr(it.fill), cv::FILLED);
        cv::rectangle(image, Px(it.points[0]), Px(it.points[1]), Bgr(it.colour), 1);
        break;
      case Item::kText: {
        // Hershey simplex is about 22 px tall at scale 1.
        const double scale = it.size / 22.0;
        const double width = TextWidth(it.text, it.size);
        double x = it.points[0].x;
        if (it.anchor == "middle") x -= width / 2.0;
        if (it.anchor == "end") x -= width;
        cv::putText(image, it.text, Px(Point(x, it.points[0].y)), cv::FONT_HERSHEY_SIMPLEX, scale, Bgr(it.colour), 1,
                    cv::LINE_AA);
        break;
      }
    }
  }
  return image;
}

}  // namespace graspkit::infer
