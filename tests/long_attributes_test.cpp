// Lifting long attribute values out of tinyxml2's way (long_attributes.h) must leave the document
// exactly as tinyxml2 makes it of the whole file: the same elements, attributes, values and
// line numbers.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <string>

#include "x3d/long_attributes.h"
#include "x3d/parser.h"
#include "test_support.h"

using namespace x3d::detail;

namespace {

// Every element as "line name a=value ..." in document order; values left in the file are read
// from there.
std::string describe(const tinyxml2::XMLNode* node, const LiftedXml& lifted) {
  std::string out;
  for (const tinyxml2::XMLNode* n = node->FirstChild(); n; n = n->NextSibling()) {
    if (const tinyxml2::XMLElement* e = n->ToElement()) {
      out += std::to_string(e->GetLineNum()) + " " + e->Name();
      for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
        out += " " + std::string(a->Name()) + "@" + std::to_string(a->GetLineNum()) + "=" +
               std::string(attributeValue(lifted, *a));
      out += "\n" + describe(e, lifted);
    } else if (const tinyxml2::XMLText* t = n->ToText()) {
      out += std::string("text:") + t->Value() + "\n";
    }
  }
  return out;
}

// Values in the file, placeholders in the document: the ones in <Coordinate>.
bool keepCoordinates(const tinyxml2::XMLElement& e, const char*) {
  return std::string_view(e.Name()) == "Coordinate";
}

// Placeholders left in the document.
int placeholders(const tinyxml2::XMLNode* node) {
  int count = 0;
  for (const tinyxml2::XMLElement* e = node->FirstChildElement(); e; e = e->NextSiblingElement()) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
      count += a->Value()[0] == kPlaceholder;
    count += placeholders(e);
  }
  return count;
}

// The document from tinyxml2 alone, and the one made with lifting, every value restored or the
// Coordinate ones left in the file: describe() of each, whether anything was lifted, and how
// many placeholders the second kept.
struct Both {
  std::string plain, lifted, kept;
  bool anyLifted = false;
  int keptPlaceholders = 0;
};

Both parseBoth(const std::string& xml) {
  Both both;
  tinyxml2::XMLDocument direct;
  EXPECT_EQ(direct.Parse(xml.data(), xml.size()), tinyxml2::XML_SUCCESS);
  both.plain = describe(&direct, LiftedXml{});
  for (KeepLifted keep : {KeepLifted(nullptr), KeepLifted(keepCoordinates)}) {
    std::string text = xml;
    LiftedXml lifted = liftLongAttributes(text);
    both.anyLifted = lifted.lifted();
    const std::string& parsed = lifted.lifted() ? lifted.text : text;
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.Parse(parsed.data(), parsed.size()), tinyxml2::XML_SUCCESS);
    restoreLongAttributes(doc, lifted, keep);
    (keep ? both.kept : both.lifted) = describe(&doc, lifted);
    if (keep) both.keptPlaceholders = placeholders(&doc);
    else EXPECT_EQ(placeholders(&doc), 0) << "every value restored";
  }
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
  EXPECT_EQ(both.kept, both.plain);
  EXPECT_EQ(both.keptPlaceholders, 1) << "the Coordinate's point stayed in the file";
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
    EXPECT_EQ(both.kept, both.plain);
    EXPECT_EQ(both.keptPlaceholders, 1);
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

// The parser leaves the long values of node fields in the file and reads them from there; long
// values it reads by name (prototype values, DEF names) come back into the document.
TEST(LongAttributes, LongValuesReachTheSceneWhereverTheParserReadsThem) {
  const int points = 2000;  // 2000 points, over 4096 characters in each list
  std::string coords, index;
  for (int i = 0; i < points; ++i) {
    coords += std::to_string(i % 40) + " " + std::to_string(i / 40) + " 0 ";
    if (i % 40 < 39 && i / 40 < points / 40 - 1)
      index += std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 41) + " -1 ";
  }
  const std::string name(5000, 'n');
  const std::string body =
      "<ProtoDeclare name='Sheet'><ProtoInterface>"
      "<field name='where' type='MFVec3f' accessType='inputOutput'/></ProtoInterface><ProtoBody>"
      "<Shape><IndexedFaceSet coordIndex='" + index + "'>"
      "<Coordinate><IS><connect nodeField='point' protoField='where'/></IS></Coordinate>"
      "</IndexedFaceSet></Shape></ProtoBody></ProtoDeclare>\n"
      "<ProtoInstance name='Sheet'><fieldValue name='where' value='" + coords + "'/></ProtoInstance>\n"
      "<Transform translation='100 0 0'><Shape DEF='" + name + "'><IndexedFaceSet coordIndex='" + index +
      "'><Coordinate point='" + coords + "'/></IndexedFaceSet></Shape></Transform>\n"
      "<Transform translation='200 0 0'><Shape USE='" + name + "'/></Transform>\n";
  testing_support::Flattened f = testing_support::flattenXml(body);
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << testing_support::allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 3u) << "the instance, the DEF and its USE";
  for (const auto& draw : f.list.draws) {
    const auto& mesh = f.list.meshes[draw.mesh];
    EXPECT_EQ(mesh.primitiveCount(), 39u * 49u) << "every triangle of the long index";
    EXPECT_EQ(mesh.bounds.max, glm::vec3(39, 49, 0)) << "every point of the long list";
  }
}
