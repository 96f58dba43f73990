// Nodes and scenes written back as XML (x3d/xml_writer.h, scripts' toXMLString): what is
// written reads back as the same graph, so writing it again gives the same text, on every
// scene of scenes/; and the details (USE, containerField, defaults left out, escaping, a
// Script's fields and code) on small cases. No device needed.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"
#include "x3d/parser.h"
#include "x3d/xml_writer.h"

namespace {

x3d::ParseResult parse(const std::string& body) {
  return x3d::parseString("<X3D version='4.0'><Scene>" + body + "</Scene></X3D>", "writer.x3d");
}

}  // namespace

TEST(XmlWriter, EverySceneReadsBackAsWhatWasWritten) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(VKX3D_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".x3d") continue;
    SCOPED_TRACE(entry.path().string());
    x3d::ParseResult first = x3d::parseFile(entry.path().string());
    ASSERT_TRUE(first.ok());
    const std::string written = x3d::sceneToXml(first.scene);
    // Read from beside the file, so that its Inlines and textures are found again.
    x3d::ParseResult again = x3d::parseString(written, entry.path().string());
    EXPECT_FALSE(again.diagnostics.hasErrors()) << testing_support::allDiagnostics(again.diagnostics);
    EXPECT_EQ(x3d::sceneToXml(again.scene), written);
    ++scenes;
  }
  EXPECT_GE(scenes, 30);
}

TEST(XmlWriter, WritesUseContainerFieldsAndOnlyWhatDiffersFromTheDefaults) {
  x3d::ParseResult p = parse(
      "<Transform DEF='T' translation='1 2 3' scale='1 1 1'><Shape><Appearance><Material DEF='M' diffuseColor='1 0 0'/>"
      "</Appearance><Box/></Shape></Transform><Transform USE='T'/>"
      "<Collision><Shape containerField='proxy'><Sphere/></Shape></Collision>"
      "<Shape><Text string='\"say \\\"hi\\\"\" \"a&amp;b\"'/></Shape>"
      "<ROUTE fromNode='T' fromField='translation_changed' toNode='T' toField='set_translation'/>");
  ASSERT_TRUE(p.ok()) << testing_support::allDiagnostics(p.diagnostics);
  const std::string xml = x3d::sceneToXml(p.scene);
  EXPECT_NE(xml.find("<Transform DEF='T' translation='1 2 3'>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Material DEF='M' diffuseColor='1 0 0'/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Box/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Transform USE='T'/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Shape containerField='proxy'>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("string='\"say \\\"hi\\\"\" \"a&amp;b\"'"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<ROUTE fromNode='T' fromField='translation_changed' toNode='T' toField='set_translation'/>"),
            std::string::npos) << xml;
}

TEST(XmlWriter, AScriptWritesItsFieldsAndItsCodeInCdata) {
  x3d::ParseResult p = parse(
      "<Group DEF='G'/><Script DEF='S' directOutput='true'>"
      "<field name='n' type='SFNode' accessType='initializeOnly'><Group USE='G'/></field>"
      "<field name='f' type='SFFloat' accessType='inputOutput' value='0.5'/>"
      "<field name='e' type='SFTime' accessType='inputOnly'/>"
      "<![CDATA[ecmascript: function e(v) { if (a[b[0]]>1) f = v; } // ]]]]><![CDATA[> ]]></Script>");
  ASSERT_TRUE(p.ok()) << testing_support::allDiagnostics(p.diagnostics);
  const std::string xml = x3d::nodeToXml(*p.scene.defs.at("S"));
  EXPECT_NE(xml.find("<Script DEF='S' directOutput='true'>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<field accessType='initializeOnly' type='SFNode' name='n'>\n    <Group DEF='G'/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<field accessType='inputOutput' type='SFFloat' name='f' value='0.5'/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<field accessType='inputOnly' type='SFTime' name='e'/>"), std::string::npos) << xml;
  // The code's "]]>" is split over two sections, and reads back as it was.
  x3d::ParseResult again = parse(xml);
  ASSERT_TRUE(again.ok()) << xml;
  EXPECT_EQ(x3d::nodeToXml(*again.scene.defs.at("S")), xml);
}
