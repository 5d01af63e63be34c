// SPDX-License-Identifier: MIT
// The fast XML scanner: the same element tree as tinyxml2 wherever it does not give up,
// and it gives up on what it does not follow and on every malformed input.
#include <stdexcept>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "formats/xml_scan.h"
#include "tests/formats/xml_trees.h"

namespace graspkit::formats {
namespace {

using testing::TinyXmlElements;

const char* const kVoc =
    "<annotation verified=\"yes\">\n"
    "\t<folder>VOC2007</folder>\n"
    "\t<filename>000005.jpg</filename>\n"
    "\t<size><width>500</width><height>375</height><depth>3</depth></size>\n"
    "\t<object>\n"
    "\t\t<name>chair</name>\n"
    "\t\t<bndbox>\n\t\t\t<xmin>263</xmin><ymin>211</ymin><xmax>324</xmax><ymax>339</ymax>\n\t\t</bndbox>\n"
    "\t</object>\n"
    "</annotation>\n";

// A text and the scanner's tree of it (whose views point into the text).
struct Scanned {
  std::unique_ptr<std::string> text;
  XmlElements xml;
};

// Scans `text`, which the scanner must take, and expects tinyxml2's tree.
Scanned ScanAndCompare(const std::string& text) {
  Scanned out{std::make_unique<std::string>(text), {}};
  std::optional<XmlElements> scanned = ScanXml(*out.text);
  if (!scanned) ADD_FAILURE() << "the scanner gave up on:\n" << text;
  const std::unique_ptr<TinyXmlElements> tiny = TinyXmlElements::Parse(text);
  if (!tiny) ADD_FAILURE() << "tinyxml2 rejects:\n" << text;
  if (!scanned || !tiny) throw std::runtime_error("no tree to compare");  // gtest reports it
  EXPECT_EQ(*scanned, tiny->elements) << text;
  out.xml = std::move(*scanned);
  return out;
}

TEST(XmlScan, ReadsAVocFileAsTinyXmlDoes) {
  const Scanned scanned = ScanAndCompare(kVoc);
  const XmlElements& xml = scanned.xml;
  ASSERT_EQ(xml.elements.size(), 14u);
  EXPECT_EQ(xml.Root().name, "annotation");
  ASSERT_EQ(xml.Attributes(xml.Root()).size(), 1u);
  EXPECT_EQ(xml.Attributes(xml.Root())[0].value, "yes");
  const XmlElement* object = xml.Child(xml.Root(), "object");
  ASSERT_TRUE(object);
  EXPECT_EQ(object->line, 5);
  EXPECT_EQ(xml.Child(*object, "name")->text, "chair");
  EXPECT_EQ(xml.Child(*xml.Child(*object, "bndbox"), "ymax")->line, 8);
}

TEST(XmlScan, ReadsDeclarationBomCrlfAndCommentsAsTinyXmlDoes) {
  std::string crlf;
  for (char c : std::string(kVoc)) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  for (const std::string& xml :
       {std::string("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n") + kVoc, std::string("\xEF\xBB\xBF") + kVoc,
        std::string("\xEF\xBB\xBF\n  <?xml version='1.0'?><?xml?>\n") + crlf,
        std::string("<!-- made by hand -->\n") + kVoc + "<!-- the end -->\n", crlf})
    ScanAndCompare(xml);
}

TEST(XmlScan, TextIsWhatGetTextGivesTrimmed) {
  const Scanned scanned = ScanAndCompare(
      "<a>\n"
      "  <b><!-- before -->  cup  </b>\n"                 // comments skipped
      "  <c>  lead <d/> tail</c>\n"                       // text before the first child
      "  <e><f/>tail</e>\n"                                // none: a child comes first
      "  <g><![CDATA[ <x>&amp; ]]>more</g>\n"              // CDATA: no entities
      "  <h>&lt;&gt;&amp;&quot;&apos;&#65;&#x42;&#xe9;&#x1F600;</h>\n"
      "  <i>line one\r\nline two</i>\n"
      "  <j>   </j><k/><l></l>\n"
      "</a>");
  const XmlElements& xml = scanned.xml;
  auto text = [&](const char* name) { return std::string(xml.Child(xml.Root(), name)->text); };
  EXPECT_EQ(text("b"), "cup");
  EXPECT_EQ(text("c"), "lead");
  EXPECT_EQ(text("e"), "");
  EXPECT_EQ(text("g"), "<x>&amp;");
  EXPECT_EQ(text("h"), "<>&\"'AB\xC3\xA9\xF0\x9F\x98\x80");
  EXPECT_EQ(text("i"), "line one\nline two");
  EXPECT_EQ(text("j"), "");
  EXPECT_EQ(text("k"), "");
}

TEST(XmlScan, ReadsAttributesAsTinyXmlDoes) {
  const Scanned scanned = ScanAndCompare(
      "<a one=\"1\" two = 'two' three=\"x&amp;y&#10;z\"\n four=\"\" five=\"a\r\nb\" six='say \"hi\"'>"
      "<b x=\"1\"y=\"2\"/><c a:b=\"ns\" >t</c></a>");
  const XmlElements& xml = scanned.xml;
  const auto root = xml.Attributes(xml.Root());
  ASSERT_EQ(root.size(), 6u);
  EXPECT_EQ(root[2].value, "x&y\nz");
  EXPECT_EQ(root[4].value, "a\nb");
  EXPECT_EQ(root[5].value, "say \"hi\"");
  EXPECT_EQ(xml.Attributes(*xml.Child(xml.Root(), "b")).size(), 2u);
}

TEST(XmlScan, CountsLinesInEveryKindOfNode) {
  const Scanned scanned = ScanAndCompare(
      "<?xml version='1.0'\n?>\n<!-- a\ncomment -->\n<a\n b='x\ny'>\n<![CDATA[\n]]><c>\ntext\n</c\n>\n<d/></a>\n");
  const XmlElements& xml = scanned.xml;
  EXPECT_EQ(xml.Root().line, 5);
  EXPECT_EQ(xml.Child(xml.Root(), "c")->line, 9);
  EXPECT_EQ(xml.Child(xml.Root(), "d")->line, 13);
}

TEST(XmlScan, GivesUpOnWhatItDoesNotFollow) {
  for (const char* xml : {
           "<!DOCTYPE annotation><annotation/>",   // a DOCTYPE
           "<a><?pi x?></a>",                      // a processing instruction
           "<a>&nbsp;</a>",                        // an entity it does not know
           "<a>&#0;</a>",                          // NUL by reference
           "<a>&#X41;</a>",                        // tinyxml2 keeps this one as text
           "<a>&#xD800;</a>",                      // a surrogate
           "<a>x\ry</a>",                          // a lone CR
           "<a>\v</a>",                            // vertical tab
           "<\xC3\xA9/>",                          // a non-ASCII name
           "text<a/>",                             // text before the root
           "<a/><b/>",                             // a second element
           "< a/>",                                // space after '<'
       })
    EXPECT_FALSE(ScanXml(xml)) << xml;
  std::string deep;
  for (int i = 0; i < 70; ++i) deep += "<e>";
  for (int i = 0; i < 70; ++i) deep += "</e>";
  EXPECT_FALSE(ScanXml(deep));
  EXPECT_FALSE(ScanXml(std::string("<a>\0</a>", 8)));
}

TEST(XmlScan, GivesUpOnMalformedXml) {
  for (const char* xml : {
           "",
           "   ",
           "<!-- only a comment -->",
           "<a>",
           "<a></b>",
           "<a><b></a></b>",
           "<a b=1/>",
           "<a b='1' b='2'/>",
           "<a b='1/>",
           "<a/>text",
           "<a><!-- open </a>",
           "<a><![CDATA[ open </a>",
           "<?xml version='1.0'",
           "<!-- c --><?xml version='1.0'?><a/>",
           "<a></ a>",
           "<a></a b>",
       })
    EXPECT_FALSE(ScanXml(xml)) << xml;
}

TEST(XmlScan, GivesUpOnEveryTruncationOfAFile) {
  const std::string xml = std::string("<?xml version=\"1.0\"?>\n") + kVoc;
  const size_t end_of_root = xml.rfind('>') + 1;
  for (size_t n = 0; n < end_of_root; ++n) EXPECT_FALSE(ScanXml(xml.substr(0, n))) << n;
  EXPECT_TRUE(ScanXml(xml.substr(0, end_of_root)));
}

// Random edits of a file with every construct the scanner reads: whatever it takes,
// tinyxml2 takes too and reads as the same tree.
TEST(XmlScan, AgreesWithTinyXmlOnMangledFiles) {
  const std::string base =
      "<?xml version=\"1.0\"?>\n<!-- c -->\n<annotation verified=\"no\">\n <name>a&amp;b</name>\n"
      " <object id='3'><name><![CDATA[cup]]></name><bndbox><xmin>1</xmin><ymin>&#50;</ymin></bndbox>"
      "<part>x<y/>z</part></object>\r\n <e/>\n</annotation>\n";
  const std::string alphabet = "<>/=\"'&;#x!-[]? \n\ra1";
  std::mt19937 random(20261217);
  int taken = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::string xml = base;
    for (int edit = 0; edit < 1 + trial % 3; ++edit) {
      const size_t at = random() % xml.size();
      switch (random() % 3) {
        case 0: xml.erase(at, 1); break;
        case 1: xml.insert(at, 1, alphabet[random() % alphabet.size()]); break;
        default: xml[at] = alphabet[random() % alphabet.size()]; break;
      }
    }
    const std::optional<XmlElements> scanned = ScanXml(xml);
    if (!scanned) continue;
    ++taken;
    const std::unique_ptr<TinyXmlElements> tiny = TinyXmlElements::Parse(xml);
    ASSERT_TRUE(tiny) << "the scanner took what tinyxml2 rejects:\n" << xml;
    ASSERT_EQ(*scanned, tiny->elements) << xml;
  }
  EXPECT_GT(taken, 400);  // the comparison ran on many variants
}

}  // namespace
}  // namespace graspkit::formats
