// SPDX-License-Identifier: MIT
// NumpyArgsort against numpy's own argsort on arrays full of ties
// (tests/infer/numpy_argsort.json, made by numpy_argsort_fixture.py with numpy 1.24).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "infer/numpy_argsort.h"
#include "tests/kit/test_kit.h"

namespace graspkit::infer {
namespace {

TEST(NumpyArgsort, EqualsNumpysOrderAmongTies) {
  const auto fixture =
      nlohmann::json::parse(testing::ReadText(testing::SourceDir() / "tests/infer/numpy_argsort.json"));
  ASSERT_GT(fixture["cases"].size(), 20u);
  for (const auto& c : fixture["cases"]) {
    const auto values = c["values"].get<std::vector<double>>();
    EXPECT_EQ(NumpyArgsort(values), c["order"].get<std::vector<int>>()) << values.size() << " values";
  }
}

TEST(NumpyArgsort, NanSortsLast) {
  EXPECT_EQ(NumpyArgsort({2, NAN, 1}), (std::vector<int>{2, 0, 1}));
}

}  // namespace
}  // namespace graspkit::infer
