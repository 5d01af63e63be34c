// SPDX-License-Identifier: MIT
#include "augment/params.h"

#include <fmt/format.h>

namespace graspkit::augment {

namespace {

std::string Number(double v) { return fmt::format("{}", v); }

}  // namespace

void ParamList::Number(std::string key, double* value, double min, double max, std::string doc) {
  params_.push_back({std::move(key), value, min, max, std::move(doc)});
}
void ParamList::Integer(std::string key, int* value, int min, int max, std::string doc) {
  params_.push_back({std::move(key), value, static_cast<double>(min), static_cast<double>(max), std::move(doc)});
}
void ParamList::Unsigned(std::string key, uint64_t* value, std::string doc) {
  params_.push_back({std::move(key), value, 0, 0, std::move(doc)});
}
void ParamList::Flag(std::string key, bool* value, std::string doc) {
  params_.push_back({std::move(key), value, 0, 1, std::move(doc)});
}
void ParamList::Interval(std::string key, Range* value, double min, double max, std::string doc) {
  params_.push_back({std::move(key), value, min, max, std::move(doc)});
}
void ParamList::Size(std::string key, cv::Size* value, int min, int max, std::string doc) {
  params_.push_back({std::move(key), value, static_cast<double>(min), static_cast<double>(max), std::move(doc)});
}
void ParamList::Colour(std::string key, cv::Scalar* value, std::string doc) {
  params_.push_back({std::move(key), value, 0, 255, std::move(doc)});
}
void ParamList::OptionalPoint(std::string key, std::optional<Point>* value, double min, double max, std::string doc) {
  params_.push_back({std::move(key), value, min, max, std::move(doc)});
}

const Param* ParamList::Find(const std::string& key) const {
  for (const Param& p : params_)
    if (p.key == key) return &p;
  return nullptr;
}

Status ParamList::Validate(const std::string& prefix) const {
  for (const Param& p : params_) {
    const std::string bounds = fmt::format("[{}, {}]", augment::Number(p.min), augment::Number(p.max));
    auto out_of = [&](const std::string& what) {
      return FailAt(prefix + p.key, fmt::format("{} must be within {}, got {}", what, bounds, ValueText(p)));
    };
    const bool ok = std::visit(
        Overloaded{
            [&](const double* v) { return *v >= p.min && *v <= p.max; },
            [&](const int* v) { return *v >= p.min && *v <= p.max; },
            [&](const uint64_t*) { return true; },
            [&](const bool*) { return true; },
            [&](const Range* v) { return v->lo >= p.min && v->hi <= p.max && v->lo <= v->hi; },
            [&](const cv::Size* v) {
              return v->width >= p.min && v->width <= p.max && v->height >= p.min && v->height <= p.max;
            },
            [&](const cv::Scalar* v) {
              for (int i = 0; i < 4; ++i)
                if ((*v)[i] < 0 || (*v)[i] > 255) return false;
              return true;
            },
            [&](const std::optional<Point>* v) {
              return !*v || ((*v)->x >= p.min && (*v)->x <= p.max && (*v)->y >= p.min && (*v)->y <= p.max);
            },
            [&](const Choice&) { return true; },
        },
        p.target);
    if (ok) continue;
    if (std::holds_alternative<Range*>(p.target)) {
      const Range& r = *std::get<Range*>(p.target);
      if (r.lo > r.hi) return FailAt(prefix + p.key, fmt::format("range must be [low, high] with low <= high, got {}", ValueText(p)));
      return out_of("both ends");
    }
    if (std::holds_alternative<cv::Size*>(p.target)) return out_of("width and height");
    if (std::holds_alternative<std::optional<Point>*>(p.target)) return out_of("both coordinates");
    if (std::holds_alternative<cv::Scalar*>(p.target)) return out_of("every channel");
    return out_of("value");
  }
  return {};
}

std::string ValueText(const Param& param) {
  return std::visit(Overloaded{
                        [](const double* v) { return Number(*v); },
                        [](const int* v) { return std::to_string(*v); },
                        [](const uint64_t* v) { return std::to_string(*v); },
                        [](const bool* v) { return std::string(*v ? "true" : "false"); },
                        [](const Range* v) { return fmt::format("[{}, {}]", Number(v->lo), Number(v->hi)); },
                        [](const cv::Size* v) { return fmt::format("[{}, {}]", v->width, v->height); },
                        [](const cv::Scalar* v) {
                          if ((*v)[0] == (*v)[1] && (*v)[1] == (*v)[2] && (*v)[2] == (*v)[3]) return Number((*v)[0]);
                          return fmt::format("[{}, {}, {}]", Number((*v)[0]), Number((*v)[1]), Number((*v)[2]));
                        },
                        [](const std::optional<Point>* v) {
                          return *v ? fmt::format("[{}, {}]", Number((*v)->x), Number((*v)->y)) : std::string("null");
                        },
                        [](const Choice& c) { return c.get(); },
                    },
                    param.target);
}

}  // namespace graspkit::augment
