// SPDX-License-Identifier: MIT
// Small in-memory datasets for the evaluator's tests.
#pragma once

#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "core/dataset.h"
#include "infer/eval_set.h"

namespace graspkit::testing {

// A box object from COCO's x, y, w, h; a detection when `score` is given.
inline Object BoxObject(int category, double x, double y, double w, double h,
                        std::optional<double> score = std::nullopt) {
  Object o;
  o.category_id = category;
  o.geometry = Box{x, y, x + w, y + h};
  o.score = score;
  return o;
}

inline Object CrowdBox(int category, double x, double y, double w, double h) {
  Object o = BoxObject(category, x, y, w, h);
  o.iscrowd = true;
  return o;
}

// A dataset of `images` images named img0.jpg, img1.jpg, ... and classes "a", "b", ...
inline Dataset EmptyDataset(int images, int classes) {
  Dataset d;
  for (int c = 0; c < classes; ++c) d.categories.push_back(Category{c + 1, std::string(1, char('a' + c)), {}, {}});
  for (int i = 0; i < images; ++i) {
    Sample s;
    s.image_path = "img" + std::to_string(i) + ".jpg";
    s.width = 640;
    s.height = 480;
    d.samples.push_back(s);
  }
  return d;
}

// The evaluation set of `truth` and `detections`, failing the test when it cannot be built.
inline infer::EvalSet BuildSet(const Dataset& truth, const Dataset& detections) {
  Report report;
  Result<infer::EvalSet> set = infer::BuildEvalSet(truth, detections, {}, report);
  EXPECT_TRUE(set) << set.error().ToString();
  return set ? std::move(*set) : infer::EvalSet{};
}

}  // namespace graspkit::testing
