// SPDX-License-Identifier: MIT
// formats::ParseJson: the simdjson fast path gives nlohmann's own tree (values and number
// types), and whatever simdjson rejects gets nlohmann's result and message.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "formats/json_support.h"

namespace graspkit::formats {
namespace {

using nlohmann::json;

// Same values and, unlike json's operator==, the same number type at every node.
bool SameTree(const json& a, const json& b) {
  if (a.type() != b.type()) return false;
  if (a.is_object()) {
    if (a.size() != b.size()) return false;
    for (auto it = a.begin(), jt = b.begin(); it != a.end(); ++it, ++jt)
      if (it.key() != jt.key() || !SameTree(*it, *jt)) return false;
    return true;
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (!SameTree(a[i], b[i])) return false;
    return true;
  }
  if (a.is_number_float()) return std::memcmp(&a.get_ref<const double&>(), &b.get_ref<const double&>(), 8) == 0;
  return a == b;
}

TEST(ParseJson, GivesNlohmannsTreeWithItsNumberTypes) {
  const std::vector<std::string> texts = {
      R"({"version": "5.4.1", "shapes": [{"label": "cup", "points": [[1, 2.5], [-3, 4e2], [0.1, 1E-7]],
          "group_id": null, "flags": {"b": true, "a": false}, "shape_type": "polygon"}],
          "imageHeight": 480, "imageWidth": 640, "big": 18446744073709551615, "neg": -9223372036854775808})",
      R"({"text": "caf\u00e9 \"quoted\" \\ \n tab\t", "utf8": "Bürste ✓", "empty": {}, "list": []})",
      "\xEF\xBB\xBF{\"bom\": 1}",
      R"([0.1, 0.30000000000000004, 1.7976931348623157e308, 5e-324, 123456789012345678, -1.5, 2.0])",
      "  \r\n\t 42 ",
  };
  for (const std::string& text : texts) {
    const Result<json> parsed = ParseJson(text, "x.json");
    ASSERT_TRUE(parsed) << text << ": " << parsed.error().ToString();
    EXPECT_TRUE(SameTree(*parsed, json::parse(text))) << text << "\n" << parsed->dump();
  }
  // simdjson rejects integers past 64 bits; nlohmann reads them as floating point.
  const std::string huge = R"({"id": 123456789012345678901234567890})";
  ASSERT_TRUE(ParseJson(huge, "x.json"));
  EXPECT_TRUE(SameTree(*ParseJson(huge, "x.json"), json::parse(huge)));
}

TEST(ParseJson, RefusesAKeyGivenTwiceNamingItsPath) {
  // nlohmann keeps the last, simdjson's lookups the first: neither is what the writer meant.
  Result<json> parsed = ParseJson(R"({"dup": 1, "dup": 2})", "x.json");
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error().ToString(), "x.json:$.dup: a key given twice in one object");
  parsed = ParseJson(R"({"shapes": [{"label": "a"}, {"label": "b", "points": [], "label": "c"}]})", "x.json");
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error().ToString(), "x.json:$.shapes[1].label: a key given twice in one object");
  // The same key in different objects is fine.
  EXPECT_TRUE(ParseJson(R"({"a": {"k": 1}, "b": {"k": 2}, "k": 3})", "x.json"));
}

TEST(JsonNumbers, AppendedAsNlohmannDumpsThem) {
  for (double v : {0.0, -0.0, 1.0, -2.5, 0.1, 0.30000000000000004, 1e-7, 123456789.0, 1e21, 1e22, 5e-324,
                   1.7976931348623157e308, 640.0, 0.5, 1.0 / 3}) {
    std::string out;
    AppendJsonDouble(out, v);
    EXPECT_EQ(out, json(v).dump()) << v;
  }
  for (double v : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    std::string out;
    AppendJsonDouble(out, v);
    EXPECT_EQ(out, "null");
  }
  for (int64_t v : {int64_t{0}, int64_t{-1}, int64_t{42}, INT64_MIN, INT64_MAX}) {
    std::string out = "x";
    AppendJsonInteger(out, v);
    EXPECT_EQ(out, std::string("x").append(json(v).dump()));
  }
}

TEST(AppendJson, StringsAndValuesAreNlohmannsDump) {
  const json values[] = {"plain", "quote \" and backslash \\", "tab\tnew\nline", "caf\u00e9", "\x7f", "",
                         0,       -7,                          uint64_t{18446744073709551615u}, 0.1 + 0.2,
                         1e300,   true,                        false,   nullptr,     json::array({1, "a"}),
                         json{{"b", 1}, {"a", {{"z", 2.5}}}}};
  for (const json& v : values) {
    std::string out = "x";
    AppendJsonValue(out, v);
    EXPECT_EQ(out, std::string("x").append(v.dump())) << v.dump();
    if (v.is_string()) {
      std::string s = "x";
      AppendJsonString(s, v.get<std::string>());
      EXPECT_EQ(s, std::string("x").append(v.dump()));
    }
  }
  // Text that is not UTF-8 is refused as dump() refuses it.
  std::string out;
  EXPECT_THROW(AppendJsonString(out, "\xff"), json::type_error);
}

TEST(ParseJson, RejectedTextKeepsNlohmannsMessages) {
  const Result<json> syntax = ParseJson("{\n  \"a\": [1, 2,,]\n}", "bad.json");
  ASSERT_FALSE(syntax);
  EXPECT_EQ(syntax.error().path, "bad.json");
  EXPECT_EQ(syntax.error().where, "line 2, column 14");
  EXPECT_EQ(syntax.error().message.rfind("malformed JSON: syntax error", 0), 0u) << syntax.error().message;

  const Result<json> nan = ParseJson(R"({"points": [[NaN, 1]]})", "nan.json");
  ASSERT_FALSE(nan);
  EXPECT_EQ(nan.error().message, "not a finite number: NaN and Infinity are not JSON");

  const Result<json> overflow = ParseJson("{\"x\": 1e999}", "big.json");
  ASSERT_FALSE(overflow);
  EXPECT_EQ(overflow.error().message, "not a finite number: 1e999 is out of range");
  EXPECT_EQ(overflow.error().where, "line 1, column 7");

  EXPECT_FALSE(ParseJson("{\"a\": 1", "cut.json"));
  EXPECT_FALSE(ParseJson("", "empty.json"));
  EXPECT_FALSE(ParseJson("{\"s\": \"\xff\"}", "utf8.json"));
}

}  // namespace
}  // namespace graspkit::formats
