// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "formats/json_input.h"

namespace graspkit::formats::json {
namespace {

// Visits `text` with a given window size and returns the elements re-serialised, or the error.
std::string Visit(const std::string& text, size_t window) {
  std::string out;
  const Status status = ForEachArrayElement(
      text, "x.json", "a list",
      [&](const element& value, const Path& path) -> Status {
        out += path.ToString() + "=" + simdjson::minify(value) + " ";
        return {};
      },
      window);
  return status ? out : status.error().ToString();
}

TEST(JsonArrayWindows, EveryWindowSizeGivesTheWholeParse) {
  // Strings and nested values that contain "}," must not be cut.
  const std::string text =
      R"( [{"a": "x},{y"}, {"b": [{"c": 1}, {"d": 2}]} ,{"e": "\"},"}, 7, {"f": {}}, [1, {"g": 3}], {"h": 4}] )";
  const std::string whole = Visit(text, 1 << 20);
  EXPECT_EQ(whole,
            R"($[0]={"a":"x},{y"} $[1]={"b":[{"c":1},{"d":2}]} $[2]={"e":"\"},"} $[3]=7 $[4]={"f":{}} )"
            R"($[5]=[1,{"g":3}] $[6]={"h":4} )");
  for (size_t window = 0; window < text.size() + 2; ++window) EXPECT_EQ(Visit(text, window), whole) << window;
}

TEST(JsonArrayWindows, EmptyArraysAndErrors) {
  EXPECT_EQ(Visit("[]", 1), "");
  EXPECT_EQ(Visit(" [ ] ", 1), "");
  EXPECT_EQ(Visit("[{\"a\": 1},\n{\"b\": 2},]", 1),
            "x.json:line 2, column 10: invalid JSON: syntax error while parsing value - unexpected ']'; expected "
            "'[', '{', or a literal");
  EXPECT_EQ(Visit("[{\"a\": 1}, {\"b\": nan}]", 1),
            "x.json:line 1, column 19: invalid JSON: syntax error while parsing value - invalid literal; last read: "
            "'\"b\": na'");
  EXPECT_EQ(Visit("{\"a\": 1}", 1), "x.json:$: expected a list, got an object");
  EXPECT_EQ(Visit("", 1), "x.json:line 1, column 1: invalid JSON: syntax error while parsing value - unexpected "
                          "end of input; expected '[', '{', or a literal");
}

TEST(JsonArrayWindows, VisitorErrorStops) {
  int visited = 0;
  const Status status = ForEachArrayElement(
      "[1, 2, 3]", "x.json", "a list",
      [&](const element&, const Path& path) -> Status {
        if (++visited == 2) return Fail("stop", std::string("x.json"), path.ToString());
        return {};
      },
      1);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().ToString(), "x.json:$[1]: stop");
  EXPECT_EQ(visited, 2);
}

}  // namespace
}  // namespace graspkit::formats::json
