// SPDX-License-Identifier: MIT
// The keys of a transform, described once: name, type, valid range. The YAML reader,
// Validate() and the effective-configuration writer all work from this description, so
// a key cannot be read, checked and printed three different ways.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <opencv2/core/types.hpp>

#include "core/error.h"
#include "core/geometry.h"

namespace graspkit::augment {

// std::visit with one lambda per alternative.
template <typename... T>
struct Overloaded : T... {
  using T::operator()...;
};
template <typename... T>
Overloaded(T...) -> Overloaded<T...>;

// A configuration error at key path `where` ("transforms[1].degrees"), no file yet.
inline tl::unexpected<Error> FailAt(std::string where, std::string message) {
  return Fail(Error{std::move(message), "", std::move(where)});
}

// A closed interval [lo, hi] a parameter is drawn from, uniformly; lo == hi fixes it.
struct Range {
  double lo = 0, hi = 0;
  bool operator==(const Range&) const = default;
};

// An enum key: its value as a name, and how to set it from one.
struct Choice {
  std::vector<std::string> names;
  std::function<std::string()> get;
  std::function<void(const std::string&)> set;
};

struct Param {
  using Target = std::variant<double*, int*, uint64_t*, bool*, Range*, cv::Size*, cv::Scalar*, std::optional<Point>*, Choice>;
  std::string key;
  Target target;
  double min = 0, max = 0;  // bounds of numbers, range ends, size sides and point coordinates
  std::string doc;          // one line, for errors and docs
};

class ParamList {
 public:
  void Number(std::string key, double* value, double min, double max, std::string doc);
  void Integer(std::string key, int* value, int min, int max, std::string doc);
  void Unsigned(std::string key, uint64_t* value, std::string doc);  // any 64-bit unsigned value
  void Flag(std::string key, bool* value, std::string doc);
  // [lo, hi] with min <= lo <= hi <= max.
  void Interval(std::string key, Range* value, double min, double max, std::string doc);
  // [width, height], each side in [min, max].
  void Size(std::string key, cv::Size* value, int min, int max, std::string doc);
  // One number (all channels) or a list of 1 to 4 numbers, each in [0, 255].
  void Colour(std::string key, cv::Scalar* value, std::string doc);
  // [x, y] or absent (null), each coordinate in [min, max].
  void OptionalPoint(std::string key, std::optional<Point>* value, double min, double max, std::string doc);
  template <typename E>
  void Enum(std::string key, E* value, std::vector<std::pair<std::string, E>> names, std::string doc) {
    Choice choice;
    for (const auto& [name, e] : names) choice.names.push_back(name);
    choice.get = [value, names] {
      for (const auto& [name, e] : names)
        if (e == *value) return name;
      return std::string();
    };
    choice.set = [value, names](const std::string& wanted) {
      for (const auto& [name, e] : names)
        if (name == wanted) *value = e;
    };
    params_.push_back({std::move(key), std::move(choice), 0, 0, std::move(doc)});
  }

  const std::vector<Param>& params() const { return params_; }
  const Param* Find(const std::string& key) const;

  // Checks every value against its bounds. The error's `where` is `prefix` + the key
  // ("transforms[1].degrees"); its message names the value and the rule.
  Status Validate(const std::string& prefix) const;

 private:
  std::vector<Param> params_;
};

// The value of a key as written in the effective configuration ("[-10, 10]", "true").
std::string ValueText(const Param& param);

}  // namespace graspkit::augment
