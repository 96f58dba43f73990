// Lifting long attribute values out of tinyxml2's way (long_attributes.h) must leave the document
// exactly as tinyxml2 makes it of the whole file: the same elements, attributes, values and
// line numbers.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <string>

#include "x3d/long_attributes.h"
#include "x3d/parser.h"

using namespace x3d::detail;

namespace {

// Every element as "line name a=value ..." in document order.
std::string describe(const tinyxml2::XMLNode* node) {
  std::string out;
  for (const tinyxml2::XMLNode* n = node->FirstChild(); n; n = n->NextSibling()) {
    if (const tinyxml2::XMLElement* e = n->ToElement()) {
      out += std::to_string(e->GetLineNum()) + " " + e->Name();
      for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
        out += " " + std::string(a->Name()) + "@" + std::to_string(a->GetLineNum()) + "=" +
               a->Value();
      out += "\n" + describe(e);
    } else if (const tinyxml2::XMLText* t = n->ToText()) {
      out += std::string("text:") + t->Value() + "\n";
    }
  }
  return out;
}

// The document from tinyxml2 alone, and the one made with lifting: describe() of each, and
// whether anything was lifted.
struct Both {
  std::string plain, lifted;
  bool anyLifted = false;
};

Both parseBoth(const std::string& xml) {
  Both both;
  tinyxml2::XMLDocument direct;
  EXPECT_EQ(direct.Parse(xml.data(), xml.size()), tinyxml2::XML_SUCCESS);
  both.plain = describe(&direct);
  std::string text = xml;
  LiftedXml lifted = liftLongAttributes(text);
  both.anyLifted = lifted.lifted();
  const std::string& parsed = lifted.lifted() ? lifted.text : text;
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.Parse(parsed.data(), parsed.size()), tinyxml2::XML_SUCCESS);
  restoreLongAttributes(doc, lifted);
  both.lifted = describe(&doc);
  return both;
}

// A long number list with line breaks inside.
std::string numbers(int count, const char* separator = " ") {
  std::string s;
  for (int i = 0; i < count; ++i)
    s += std::to_string(i % 1000) + (i % 97 == 96 ? "\n" : separator);
  return s;
}

}  // namespace

TEST(LongAttributes, TheDocumentIsTheOneTinyxml2Makes) {
  const std::string list = numbers(3000);
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 3.3//EN\" "
      "\"http://www.web3d.org/specifications/x3d-3.3.dtd\">\n"
      "<X3D>\n<!-- <Coordinate point=\"" + list + "\"/> -->\n<Scene>\n"
      "<IndexedFaceSet coordIndex='" + list + "' solid=\"false\">\n"
      "<Coordinate point=\"" + list + "\"/></IndexedFaceSet>\n"
      "<Script><![CDATA[ var a = \"" + list + "\"; ]]></Script>\n"
      "<Text string='\"a > b\"'/>\n<Box size='1 2 3'/>\n</Scene>\n</X3D>\n";
  Both both = parseBoth(xml);
  EXPECT_TRUE(both.anyLifted);
  EXPECT_EQ(both.lifted, both.plain);
  EXPECT_NE(both.plain.find("Box size@"), std::string::npos) << "the test sees the elements";
}

TEST(LongAttributes, ValuesTinyxml2ChangesAreLeftToIt) {
  const std::string list = numbers(3000);
  // An entity, a carriage return: tinyxml2 rewrites these values, so they are not lifted.
  for (const std::string& odd : {list + "&amp;", list + "\r\n7"}) {
    const std::string xml = "<X3D><Scene><Coordinate point=\"" + odd +
                            "\"/>\n<Coordinate point='" + list + "'/></Scene></X3D>";
    Both both = parseBoth(xml);
    EXPECT_TRUE(both.anyLifted) << "the other value still is";
    EXPECT_EQ(both.lifted, both.plain);
  }
}

TEST(LongAttributes, MarkupItDoesNotFollowLiftsNothing) {
  const std::string list = numbers(3000);
  for (const std::string& xml :
       {"<!DOCTYPE X3D [ <!ENTITY e \"1\"> ]><X3D><Coordinate point='" + list + "'/></X3D>",
        "<X3D><Coordinate point='\x01" "7'/><Coordinate point='" + list + "'/></X3D>",
        "<X3D><Coordinate point='&#1;7'/><Coordinate point='" + list + "'/></X3D>",
        "<X3D><Coordinate point='" + list}) {
    std::string text = xml;
    EXPECT_FALSE(liftLongAttributes(text).lifted()) << xml.substr(0, 60);
    EXPECT_EQ(text, xml) << "nothing lifted, nothing changed";
  }
}

TEST(LongAttributes, LineNumbersAfterALongValueStayRight) {
  const std::string list = numbers(5000);  // 51 line breaks inside
  const std::string xml = "<X3D>\n<Scene>\n<Shape><IndexedFaceSet coordIndex='" + list +
                          "'/></Shape>\n<Material diffuseColor='1 zero 0'/>\n</Scene></X3D>";
  x3d::ParseResult r = x3d::parseString(xml, "s.x3d");
  ASSERT_TRUE(r.ok());
  const int line = 4 + static_cast<int>(std::count(list.begin(), list.end(), '\n'));
  bool found = false;
  for (const auto& d : r.diagnostics.items)
    found |= d.loc.line == line && d.message.find("'zero'") != std::string::npos;
  EXPECT_TRUE(found) << "the bad value is reported at line " << line;
}
