// SPDX-License-Identifier: MIT
#include "core/report.h"

#include <gtest/gtest.h>

namespace graspkit {
namespace {

TEST(Report, TextListsCountsThenWarnings) {
  Report r;
  r.text() = "table";
  r.Count("polygons written as boxes (enclosing)", 31);
  r.Count("circles approximated by 32-gon polygons", 2);
  r.Warn("image a.jpg missing");
  EXPECT_EQ(r.ToText(),
            "table\n2 circles approximated by 32-gon polygons\n31 polygons written as boxes (enclosing)\n"
            "warning: image a.jpg missing\n");
}

TEST(Report, MergeAddsCounts) {
  Report a, b;
  a.Count("x", 2);
  b.Count("x", 3);
  b.figures()["n"] = 4;
  a.Merge(b);
  EXPECT_EQ(a.CountOf("x"), 5);
  EXPECT_EQ(a.ToJson()["result"]["n"], 4);
}

}  // namespace
}  // namespace graspkit
