// SPDX-License-Identifier: MIT
#include "report/html_page.h"

#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit::report {
namespace {

using nlohmann::ordered_json;

TEST(HtmlPage, EscapesTextAndAttributes) {
  EXPECT_EQ(EscapeHtml("<b a=\"1\">Tom's & Jerry</b>"), "&lt;b a=&quot;1&quot;&gt;Tom&#39;s &amp; Jerry&lt;/b&gt;");
  HtmlPage page("<script>", "a & b");
  page.Section("</h2><script>", "x\"y");
  page.Paragraph("<img src=x onerror=alert(1)>");
  const std::string html = page.Html();
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;"), std::string::npos);
}

TEST(HtmlPage, ShowsRoundedValuesAndKeepsTheExactOnes) {
  EXPECT_EQ(ShownValue(ordered_json(0.6432422581923439)), "0.6432");
  EXPECT_EQ(ShownValue(ordered_json(42)), "42");
  EXPECT_EQ(ShownValue(ordered_json(123456.789)), "123457");
  EXPECT_EQ(ShownValue(ordered_json()), "-");
  HtmlPage page("t", "s");
  page.Tiles({{"AP", "stats.AP", ordered_json(0.6432422581923439), "note"}});
  const std::string html = page.Html();
  EXPECT_NE(html.find("data-figure=\"stats.AP\" data-value=\"0.6432422581923439\">0.6432<"), std::string::npos) << html;
}

TEST(HtmlPage, FigureTablesNameEveryValueByItsJsonPath) {
  const ordered_json figures = ordered_json::parse(R"({
    "metric": "coco", "mAP": 0.5, "stats": {"AP": 0.25, "AR1": 0.125},
    "classes": [{"name": "cup", "AP": 0.75}, {"name": "box", "AP": 0.5, "extra": 3}],
    "stats_array": [0.25, 0.125]})");
  HtmlPage page("t", "s");
  page.FigureTables(figures, "");
  const std::string html = page.Html();
  for (const char* path : {"metric", "mAP", "stats.AP", "stats.AR1", "classes[0].AP", "classes[1].AP", "classes[1].extra",
                           "stats_array"})
    EXPECT_NE(html.find(std::string("data-figure=\"") + path + "\""), std::string::npos) << path;
  EXPECT_NE(html.find("data-figure=\"stats_array\" data-value=\"[0.25,0.125]\""), std::string::npos);
  EXPECT_NE(html.find("<td>cup</td>"), std::string::npos);  // names are text, not figures

  ordered_json many = {{"images", ordered_json::array()}};
  for (int i = 0; i < 120; ++i) many["images"].push_back({{"image", std::to_string(i)}, {"missed", i}});
  HtmlPage long_page("t", "s");
  long_page.FigureTables(many, "");
  const std::string long_html = long_page.Html();
  EXPECT_NE(long_html.find("images[49].missed"), std::string::npos);
  EXPECT_EQ(long_html.find("images[50].missed"), std::string::npos);
  EXPECT_NE(long_html.find("the first 50 of 120 rows"), std::string::npos);
}

TEST(HtmlPage, PicturesAreEmbeddedAndThePageNeedsNothingElse) {
  HtmlPage page("t", "s");
  page.Pictures({{std::string("\xff\xd8\xff\xe0", 4), "a <b>", "p-0", 4, 3}});
  page.Svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"4\" height=\"3\"></svg>", "caption", "plot-a");
  const std::string html = page.Html();
  EXPECT_NE(html.find("<img src=\"data:image/jpeg;base64,/9j/4A==\" width=\"4\" height=\"3\" alt=\"a &lt;b&gt;\">"),
            std::string::npos) << html;
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
}

TEST(HtmlPage, IsWrittenAtomicallyAndAnExistingPageIsKept) {
  testing::TempDir dir;
  HtmlPage page("first", "s");
  ASSERT_TRUE(page.Write(dir / "r.html", Overwrite::kNo));
  const auto again = HtmlPage("second", "s").Write(dir / "r.html", Overwrite::kNo);
  ASSERT_FALSE(again);
  EXPECT_NE(testing::ReadText(dir / "r.html").find("<title>first</title>"), std::string::npos);
  ASSERT_TRUE(HtmlPage("second", "s").Write(dir / "r.html", Overwrite::kYes));
  EXPECT_NE(testing::ReadText(dir / "r.html").find("<title>second</title>"), std::string::npos);
  EXPECT_EQ(testing::TreeOf(dir.path()).size(), 1u);  // nothing staged is left
}

}  // namespace
}  // namespace graspkit::report
