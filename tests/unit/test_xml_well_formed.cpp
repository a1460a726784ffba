// xml_well_formedness_error: what XML 1.0 forbids and TinyXML2 accepts, each reported with its
// line and a reason; well-formed text passes.
#include <gtest/gtest.h>

#include "case/xml_well_formed.hpp"

using talus::xml_well_formedness_error;

namespace {

std::string doc(const std::string& before_root, const std::string& attr = "a") {
  return "<?xml version=\"1.0\"?>\n" + before_root + "<talus name=\"" + attr + "\">\n  <x/>\n</talus>\n";
}

void expect_error(const std::string& text, long line, const std::string& reason) {
  const auto e = xml_well_formedness_error(text);
  ASSERT_TRUE(e.has_value()) << text;
  EXPECT_EQ(e->line, line) << e->what;
  EXPECT_NE(e->what.find(reason), std::string::npos) << e->what;
  EXPECT_EQ(e->what.find('\n'), std::string::npos);
}

}  // namespace

TEST(XmlWellFormed, AcceptsWellFormedText) {
  EXPECT_FALSE(xml_well_formedness_error(doc("<!-- a comment - with one hyphen -->\n")));
  EXPECT_FALSE(xml_well_formedness_error(doc("", "a &amp; b &lt; c &#233; &#x3b1;")));
  EXPECT_FALSE(xml_well_formedness_error(doc("<!-- \xc2\xb0 UTF-8 -->\n")));
}

TEST(XmlWellFormed, RefusesWhatTinyXml2Accepts) {
  expect_error(doc("<!-- a -- b -->\n"), 2, "\"--\" inside a comment");
  expect_error(doc("<!-- a --->\n"), 2, "\"--\" inside a comment");
  expect_error(doc("", "a&b"), 2, "a bare &");
  expect_error(doc("", "a<b"), 2, "a < inside an attribute value");
  expect_error(doc("", "a&deg;b"), 2, "undefined entity");
  expect_error(doc("<!-- \x07 -->\n"), 2, "a control character");
  expect_error(doc("<!-- \xb0 -->\n"), 2, "bytes that are not UTF-8");
  expect_error(doc("stray\n"), 2, "outside the root element");
  expect_error(doc("<![CDATA[x]]>\n"), 2, "outside the root element");
}

TEST(XmlWellFormed, ReportsTheLineOfTheError) {
  expect_error("<talus>\n\n\n  <x a=\"1&\"/>\n</talus>\n", 4, "a bare &");
  expect_error("<talus>\n</talus>\n<talus/>\n", 3, "junk after document element");
}
