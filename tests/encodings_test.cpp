// The other encodings' front ends (ClassicVRML, VRML 97, JSON) make the tree the XML one makes
// (syntax.h); UNIT statements and the version rules apply in every encoding. The pictures of
// whole converted scenes are compared in encoding_render_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/flatten.h"
#include "test_support.h"
#include "x3d/classic_front_end.h"
#include "x3d/json_front_end.h"
#include "x3d/parser.h"

using testing_support::allDiagnostics;
using testing_support::x3dDocument;

namespace {

namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

struct Flat {
  x3d::ParseResult parsed;
  scene::DrawList list;
};

Flat flattenText(const std::string& text, const std::string& name) {
  Flat f{x3d::parseString(text, name), {}};
  f.list = scene::flatten(f.parsed.scene, {}, f.parsed.diagnostics);
  return f;
}

// What a picture is made of, in words: enough to tell two encodings of a scene apart.
std::string summary(const scene::DrawList& list) {
  std::ostringstream out;
  out.precision(5);
  auto vec = [&](glm::vec3 v) { out << "(" << v.x << " " << v.y << " " << v.z << ")"; };
  out << list.draws.size() << " draws, " << list.lights.size() << " lights, camera ";
  vec(list.camera.position());
  out << " fov " << list.camera.fieldOfView << " headlight " << list.headlight << "\n";
  for (const scene::Draw& d : list.draws) {
    const scene::Mesh& mesh = list.meshes[d.mesh];
    out << "  " << mesh.indices.size() << " indices, bounds ";
    vec(mesh.bounds.min);
    vec(mesh.bounds.max);
    out << " at ";
    for (int c = 0; c < 4; ++c) vec(glm::vec3(d.worldFromLocal[c]));
    if (d.material) {
      out << " diffuse ";
      vec(d.material->diffuseColor);
      out << " emissive ";
      vec(d.material->emissiveColor);
      out << " transparency " << d.material->transparency;
    }
    out << " solid " << d.solid << " texture " << d.texture << "\n";
  }
  return out.str();
}

std::string warnings(const x3d::Diagnostics& d) { return allDiagnostics(d); }

// One scene in the XML encoding and the same in the classic one: DEF/USE, a PROTO with IS
// (a colour and a node), comments everywhere (inside brackets too), values with and without
// brackets, commas, a string with escapes, a ROUTE, and a statement among a node's fields.
const char* kXml = R"(<?xml version="1.0"?>
<X3D profile="Interchange" version="3.3">
<head><meta name="title" content="the same scene"/></head>
<Scene>
<ProtoDeclare name="Post">
  <ProtoInterface>
    <field name="tint" type="SFColor" accessType="inputOutput" value="0.8 0.8 0.8"/>
    <field name="shape" type="SFNode" accessType="initializeOnly"><Box size="1 2 1"/></field>
  </ProtoInterface>
  <ProtoBody>
    <Shape><Appearance><Material><IS><connect nodeField="diffuseColor" protoField="tint"/></IS></Material></Appearance>
      <IS><connect nodeField="geometry" protoField="shape"/></IS></Shape>
  </ProtoBody>
</ProtoDeclare>
<Viewpoint position="0 1 12" description='a "quoted" view' fieldOfView="0.6"/>
<NavigationInfo headlight="false"/>
<DirectionalLight direction="0 -1 -1"/>
<Transform DEF="left" translation="-3 0 0" rotation="0 1 0 0.5">
  <Shape><Appearance DEF="red"><Material diffuseColor="1 0 0" transparency="0.25"/></Appearance>
    <IndexedFaceSet solid="false" coordIndex="0 1 2 -1 0 2 3 -1"><Coordinate point="0 0 0, 1 0 0, 1 1 0, 0 1 0"/></IndexedFaceSet></Shape>
</Transform>
<Transform translation="3 0 0"><ProtoInstance name="Post"><fieldValue name="tint" value="0 0 1"/></ProtoInstance></Transform>
<Transform translation="0 3 0"><ProtoInstance name="Post"><fieldValue name="shape"><Sphere radius="0.5"/></fieldValue></ProtoInstance></Transform>
<Transform translation="0 -3 0"><Shape><Appearance USE="red"/><Cone bottomRadius="0.5" height="1"/></Shape></Transform>
<TimeSensor DEF="clock" cycleInterval="4" loop="true"/>
<PositionInterpolator DEF="mover" key="0 1" keyValue="-3 0 0, -3 1 0"/>
<ROUTE fromNode="clock" fromField="fraction_changed" toNode="mover" toField="set_fraction"/>
<ROUTE fromNode="mover" fromField="value_changed" toNode="left" toField="set_translation"/>
</Scene>
</X3D>
)";

const char* kClassic = R"(#X3D V3.3 utf8
PROFILE Interchange
META "title" "the same scene"
# A comment line, and one after a value below.
PROTO Post [
  inputOutput SFColor tint 0.8 0.8 0.8
  initializeOnly SFNode shape Box { size 1 2 1 }
] {
  Shape { appearance Appearance { material Material { diffuseColor IS tint } } geometry IS shape }
}
Viewpoint { position 0 1 12 description "a \"quoted\" view" fieldOfView 0.6 }
NavigationInfo { headlight FALSE }
DirectionalLight { direction 0 -1 -1 }
DEF left Transform {
  translation -3 0 0 rotation 0 1 0 0.5  # a comment after a value
  children [
    Shape {
      appearance DEF red Appearance { material Material { diffuseColor 1 0 0 transparency 0.25 } }
      geometry IndexedFaceSet {
        solid FALSE
        coordIndex [ 0 1 2 -1, 0 2 3 -1 ]
        coord Coordinate { point [ 0 0 0, 1 0 0,  # the first two
                                   1 1 0, 0 1 0 ] }
      }
    }
  ]
}
Transform { translation 3 0 0 children Post { tint 0 0 1 } }
Transform { translation 0 3 0 children [ Post { shape Sphere { radius 0.5 } } ] }
Transform { translation 0 -3 0 children Shape { appearance USE red geometry Cone { bottomRadius 0.5 height 1 } } }
DEF clock TimeSensor { cycleInterval 4 loop TRUE ROUTE clock.fraction_changed TO mover.set_fraction }
DEF mover PositionInterpolator { key [ 0 1 ] keyValue [ -3 0 0, -3 1 0 ] }
ROUTE mover.value_changed TO left.set_translation
)";

TEST(ClassicVrml, ReadsLikeTheXmlOfTheSameScene) {
  Flat xml = flattenText(kXml, "scene.x3d");
  Flat classic = flattenText(kClassic, "scene.x3dv");
  ASSERT_TRUE(xml.parsed.ok()) << warnings(xml.parsed.diagnostics);
  ASSERT_TRUE(classic.parsed.ok()) << warnings(classic.parsed.diagnostics);
  EXPECT_TRUE(classic.parsed.diagnostics.items.empty()) << warnings(classic.parsed.diagnostics);
  EXPECT_EQ(summary(classic.list), summary(xml.list));
  EXPECT_EQ(xml.list.draws.size(), 4u);
  EXPECT_EQ(classic.parsed.scene.routes.size(), 2u);
  EXPECT_EQ(classic.parsed.scene.routes.size(), xml.parsed.scene.routes.size());
}

// The tree itself, where no picture shows the difference: an SFString's text is the string
// without its quotes and escapes, an MFString's keeps them (as the XML attribute would), an
// SFImage is its numbers, Script fields become <field> elements, IS a <connect>.
TEST(ClassicVrml, TheTreeHoldsWhatTheXmlAttributesWould) {
  x3d::Diagnostics d;
  auto doc = x3d::detail::readClassic(R"(#X3D V4.0 utf8
COMPONENT Geometry2D:2
UNIT length millimetre 0.001
DEF T Transform { }
Shape { geometry Text { string [ "one \"1\"" "two\\2" ] fontStyle FontStyle { style "BOLD" family "SANS" } } }
Shape { appearance Appearance { texture PixelTexture { image 2 1 3 0xFF0000 0x00FF00 } } }
DEF S Script {
  inputOnly SFTime touched
  initializeOnly SFFloat scale 2.5
  url "ecmascript: function touched(v) { }"
}
DEF I Inline { url [ "a.wrl" "b.x3d" ] }
IMPORT I.Part AS LocalPart
EXPORT T AS Exported
)", "t.x3dv", d, x3d::Severity::Error, false);
  ASSERT_TRUE(doc) << allDiagnostics(d);
  const auto& root = doc->root;
  EXPECT_STREQ(root.attribute("version"), "4.0");
  const auto* head = root.firstChild("head");
  ASSERT_TRUE(head);
  ASSERT_TRUE(head->firstChild("component"));
  EXPECT_STREQ(head->firstChild("component")->attribute("name"), "Geometry2D");
  EXPECT_STREQ(head->firstChild("component")->attribute("level"), "2");
  ASSERT_TRUE(head->firstChild("unit"));
  EXPECT_STREQ(head->firstChild("unit")->attribute("conversionFactor"), "0.001");
  const auto& scene = *root.firstChild("Scene");
  ASSERT_EQ(scene.children.size(), 7u);
  const auto& text = scene.children[1].children[0];
  EXPECT_STREQ(text.name, "Text");
  EXPECT_STREQ(text.attribute("containerField"), "geometry");
  EXPECT_STREQ(text.attribute("string"), R"("one \"1\"" "two\\2" )");
  const auto& style = text.children[0];
  EXPECT_STREQ(style.attribute("style"), "BOLD") << "an SFString without its quotes";
  EXPECT_STREQ(style.attribute("family"), "\"SANS\"") << "an MFString keeps them";
  EXPECT_STREQ(scene.children[2].children[0].children[0].attribute("image"), "2 1 3 0xFF0000 0x00FF00");
  const auto& script = scene.children[3];
  EXPECT_STREQ(script.attribute("DEF"), "S");
  ASSERT_EQ(script.children.size(), 2u);
  EXPECT_STREQ(script.children[0].name, "field");
  EXPECT_STREQ(script.children[0].attribute("accessType"), "inputOnly");
  EXPECT_EQ(script.children[0].attribute("value"), nullptr);
  EXPECT_STREQ(script.children[1].attribute("value"), "2.5");
  EXPECT_STREQ(script.children[1].attribute("type"), "SFFloat");
  EXPECT_STREQ(scene.children[4].attribute("url"), R"("a.wrl" "b.x3d" )");
  EXPECT_STREQ(scene.children[5].name, "IMPORT");
  EXPECT_STREQ(scene.children[5].attribute("inlineDEF"), "I");
  EXPECT_STREQ(scene.children[5].attribute("importedDEF"), "Part");
  EXPECT_STREQ(scene.children[5].attribute("AS"), "LocalPart");
  EXPECT_STREQ(scene.children[6].attribute("localDEF"), "T");
  EXPECT_STREQ(scene.children[6].attribute("AS"), "Exported");
  // Lines are where each node starts.
  EXPECT_EQ(scene.children[3].line, 7);
}

// VRML 97: its access names (exposedField, eventIn...) and the node fields X3D renamed.
TEST(ClassicVrml, Vrml97NamesAreX3dsInTheTree) {
  x3d::Diagnostics d;
  auto doc = x3d::detail::readClassic(R"(#VRML V2.0 utf8
PROTO P [ exposedField SFColor c 1 0 0  field SFFloat f 1  eventIn SFTime t  eventOut SFBool b ] { Group { } }
Switch { whichChoice 0 choice [ Shape { geometry Box { } } ] }
LOD { level [ Group { } ] }
Collision { collide FALSE }
)", "t.wrl", d, x3d::Severity::Error, true);
  ASSERT_TRUE(doc) << allDiagnostics(d);
  const auto& scene = *doc->root.firstChild("Scene");
  EXPECT_STREQ(doc->root.attribute("version"), "2.0");
  const auto* iface = scene.children[0].firstChild("ProtoInterface");
  ASSERT_TRUE(iface);
  std::vector<std::string> access;
  for (const auto* f : iface->each("field")) access.push_back(f->attribute("accessType"));
  EXPECT_EQ(access, (std::vector<std::string>{"inputOutput", "initializeOnly", "inputOnly", "outputOnly"}));
  EXPECT_STREQ(scene.children[1].children[0].attribute("containerField"), "children");
  EXPECT_STREQ(scene.children[2].children[0].attribute("containerField"), "children");
  EXPECT_STREQ(scene.children[3].attribute("enabled"), "FALSE");
  Flat f = flattenText("#VRML V2.0 utf8\nSwitch { whichChoice 1 choice [ Shape { geometry Box { } } "
                       "Shape { geometry Sphere { } } ] }\n", "s.wrl");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << warnings(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 1u) << "the second choice alone";
}

struct ClassicError {
  const char* text;
  const char* message;  // file:line:column: error: ...
};

class ClassicErrors : public testing::TestWithParam<ClassicError> {};

TEST_P(ClassicErrors, SayWhereWithLineAndColumn) {
  x3d::ParseResult r = x3d::parseString(GetParam().text, "bad.x3dv");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics.items.back().format(), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Classic, ClassicErrors,
    testing::Values(
        ClassicError{"#X3D V3.3 utf8\nShape { geometry Box { size [ 1 2 3 }\n",
                     "bad.x3dv:2:37: error: '}' inside a field value (a missing ']'?)"},
        ClassicError{"#X3D V3.3 utf8\nShape {\n  geometry Box { }\n",
                     "bad.x3dv:4:1: error: expected a field name or '}' ending Shape, found the end of the file"},
        ClassicError{"#X3D V3.3 utf8\nGroup { children 3Box { } }\n",
                     "bad.x3dv:2:23: error: expected a field name or '}' ending Group, found '{'"},
        ClassicError{"#X3D V3.3 utf8\nTransform { translation }\n",
                     "bad.x3dv:2:25: error: expected a field value, found '}'"},
        ClassicError{"#X3D V3.3 utf8\nUNIT length metre\n", "bad.x3dv:3:1: error: expected a UNIT conversion factor, found the end of the file"},
        ClassicError{"#X3D V3.3 utf8\nROUTE a.b c.d\n", "bad.x3dv:2:11: error: expected TO, found 'c.d'"},
        ClassicError{"#X3D V3.3 utf8\nPROTO P [ inputOutput SFFloat ] { }\n",
                     "bad.x3dv:2:31: error: expected a field name, found ']'"}));

TEST(ClassicVrml, AProtoUsedBeforeItsDeclarationIsNamed) {
  x3d::ParseResult r = x3d::parseString(
      "#X3D V3.3 utf8\nPost { }\nPROTO Post [ ] { Shape { geometry Box { } } }\nPost { }\n", "p.x3dv");
  ASSERT_TRUE(r.ok());
  const std::string text = warnings(r.diagnostics);
  EXPECT_NE(text.find("p.x3dv:2: warning: 'Post' is used before its prototype is declared (line 3)"),
            std::string::npos) << text;
  EXPECT_NE(text.find("p.x3dv:2: warning: unknown node <Post>"), std::string::npos) << text;
  EXPECT_EQ(r.scene.roots.size(), 1u) << "the instance after the declaration";
}

// JSON (19776-5) of the same scene as kXml reads into the same picture.
const char* kJson = R"({ "X3D": {
  "encoding": "UTF-8", "@profile": "Interchange", "@version": "3.3",
  "head": { "meta": [ { "@name": "title", "@content": "the same scene" } ] },
  "Scene": { "-children": [
    { "#comment": "comments are not content" },
    { "ProtoDeclare": { "@name": "Post",
      "ProtoInterface": { "field": [
        { "@name": "tint", "@type": "SFColor", "@accessType": "inputOutput", "@value": [0.8, 0.8, 0.8] },
        { "@name": "shape", "@type": "SFNode", "@accessType": "initializeOnly", "-children": [ { "Box": { "@size": [1, 2, 1] } } ] } ] },
      "ProtoBody": { "-children": [
        { "Shape": {
          "-appearance": { "Appearance": { "-material": { "Material": {
            "IS": { "connect": [ { "@nodeField": "diffuseColor", "@protoField": "tint" } ] } } } } },
          "IS": { "connect": [ { "@nodeField": "geometry", "@protoField": "shape" } ] } } } ] } } },
    { "Viewpoint": { "@position": [0, 1, 12], "@description": "a \"quoted\" view", "@fieldOfView": 0.6 } },
    { "NavigationInfo": { "@headlight": false } },
    { "DirectionalLight": { "@direction": [0, -1, -1] } },
    { "Transform": { "@DEF": "left", "@translation": [-3, 0, 0], "@rotation": [0, 1, 0, 0.5], "-children": [
      { "Shape": {
        "-appearance": { "Appearance": { "@DEF": "red", "-material": { "Material": { "@diffuseColor": [1, 0, 0], "@transparency": 0.25 } } } },
        "-geometry": { "IndexedFaceSet": { "@solid": false, "@coordIndex": [0, 1, 2, -1, 0, 2, 3, -1],
          "-coord": { "Coordinate": { "@point": [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0] } } } } } } ] } },
    { "Transform": { "@translation": [3, 0, 0], "-children": [
      { "ProtoInstance": { "@name": "Post", "fieldValue": [ { "@name": "tint", "@value": [0, 0, 1] } ] } } ] } },
    { "Transform": { "@translation": [0, 3, 0], "-children": [
      { "ProtoInstance": { "@name": "Post", "fieldValue": [ { "@name": "shape", "-children": [ { "Sphere": { "@radius": 0.5 } } ] } ] } } ] } },
    { "Transform": { "@translation": [0, -3, 0], "-children": [
      { "Shape": { "-appearance": { "Appearance": { "@USE": "red" } }, "-geometry": { "Cone": { "@bottomRadius": 0.5, "@height": 1 } } } } ] } },
    { "TimeSensor": { "@DEF": "clock", "@cycleInterval": 4, "@loop": true } },
    { "PositionInterpolator": { "@DEF": "mover", "@key": [0, 1], "@keyValue": [-3, 0, 0, -3, 1, 0] } },
    { "ROUTE": { "@fromNode": "clock", "@fromField": "fraction_changed", "@toNode": "mover", "@toField": "set_fraction" } },
    { "ROUTE": { "@fromNode": "mover", "@fromField": "value_changed", "@toNode": "left", "@toField": "set_translation" } }
  ] } } }
)";

TEST(Json, ReadsLikeTheXmlOfTheSameScene) {
  Flat xml = flattenText(kXml, "scene.x3d");
  Flat json = flattenText(kJson, "scene.x3dj");
  ASSERT_TRUE(json.parsed.ok()) << warnings(json.parsed.diagnostics);
  EXPECT_TRUE(json.parsed.diagnostics.items.empty()) << warnings(json.parsed.diagnostics);
  EXPECT_EQ(summary(json.list), summary(xml.list));
  EXPECT_EQ(json.parsed.scene.routes.size(), 2u);
}

TEST(Json, ValuesBecomeTheXmlAttributeTextAndElementsKnowTheirLines) {
  x3d::Diagnostics d;
  auto doc = x3d::detail::readJson(R"({ "X3D": { "Scene": { "-children": [
  { "Shape": {
    "-geometry": { "Text": { "@string": ["one \"1\"", "two"], "@solid": true, "@length": [1.5, 2] } } } },
  { "WorldInfo": { "@title": "plain" } }
] } } }
)", "t.x3dj", d, x3d::Severity::Error);
  ASSERT_TRUE(doc) << allDiagnostics(d);
  const auto& scene = *doc->root.firstChild("Scene");
  ASSERT_EQ(scene.children.size(), 2u);
  const auto& text = scene.children[0].children[0];
  EXPECT_STREQ(text.attribute("string"), R"("one \"1\"" "two")");
  EXPECT_STREQ(text.attribute("solid"), "TRUE");
  EXPECT_STREQ(text.attribute("length"), "1.5 2");
  EXPECT_STREQ(text.attribute("containerField"), "geometry");
  EXPECT_STREQ(scene.children[1].attribute("title"), "plain");
  EXPECT_EQ(scene.children[0].line, 2);
  EXPECT_EQ(text.line, 3);
  EXPECT_EQ(scene.children[1].line, 4);
}

TEST(Json, MalformedJsonSaysWhere) {
  x3d::ParseResult r = x3d::parseString("{ \"X3D\": {\n  \"Scene\": [ 1, ]\n} }\n", "bad.x3dj");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics.items.back().format().substr(0, 40), "bad.x3dj:2:17: error: malformed JSON: sy");
}

// UNIT (19775-1, 4.3.6): angles and lengths of the file scaled into radians and metres, in
// the fields they govern only; each file (and each prototype body: its declaring file's) with
// its own units.
TEST(Units, AnglesAndLengthsAreScaledInTheFieldsTheyGovern) {
  auto flattenXml = [](const std::string& head, const std::string& body) {
    return flattenText("<?xml version='1.0'?>\n<X3D version='3.3'><head>" + head + "</head><Scene>" + body +
                           "</Scene></X3D>",
                       "u.x3d");
  };
  const std::string body =
      "<Viewpoint fieldOfView='45'/><Transform translation='1000 0 0' rotation='0 0 1 90'>"
      "<Shape><Appearance><TextureTransform translation='0.5 0'/></Appearance><Box size='2000 2000 2000'/></Shape></Transform>";
  Flat units = flattenXml("<unit category='angle' name='degree' conversionFactor='0.017453292519943295'/>"
                          "<unit category='length' name='millimetre' conversionFactor='0.001'/>",
                          body);
  ASSERT_TRUE(units.parsed.ok());
  EXPECT_TRUE(units.parsed.diagnostics.items.empty()) << warnings(units.parsed.diagnostics);
  Flat plain = flattenXml("", "<Viewpoint fieldOfView='0.785398163'/><Transform translation='1 0 0' rotation='0 0 1 1.5707963267948966'>"
                              "<Shape><Appearance><TextureTransform translation='0.5 0'/></Appearance><Box size='2 2 2'/></Shape></Transform>");
  ASSERT_EQ(units.list.draws.size(), 1u);
  EXPECT_EQ(summary(units.list), summary(plain.list));
  EXPECT_NEAR(units.list.draws[0].worldFromLocal[0].y, 1.0f, 1e-6f) << "turned by 90 degrees, not 90 radians";
  EXPECT_NEAR(units.list.draws[0].textureFromLocalTexCoord[3].x, 0.5f, 1e-6f) << "texture space has no unit";

  // The same UNIT in ClassicVRML, and a prototype body in its file's units.
  Flat classic = flattenText("#X3D V3.3 utf8\nUNIT angle degree 0.017453292519943295\n"
                             "PROTO Turned [ inputOutput SFRotation r 0 0 1 90 ] { Transform { rotation IS r "
                             "children Shape { geometry Box { } } } }\nTurned { }\n",
                             "u.x3dv");
  ASSERT_EQ(classic.list.draws.size(), 1u) << warnings(classic.parsed.diagnostics);
  EXPECT_NEAR(classic.list.draws[0].worldFromLocal[0].y, 1.0f, 1e-6f);

  Flat bad = flattenXml("<unit category='speed' name='knot' conversionFactor='0.5'/>"
                        "<unit category='length' name='none' conversionFactor='-1'/>",
                        "<Transform translation='1 0 0'><Shape><Box/></Shape></Transform>");
  const std::string text = warnings(bad.parsed.diagnostics);
  EXPECT_NE(text.find("UNIT category 'speed' is not one of angle, force, length, mass; ignored"), std::string::npos) << text;
  EXPECT_NE(text.find("UNIT length: conversionFactor '-1' is not a positive number; ignored"), std::string::npos) << text;
  ASSERT_EQ(bad.list.draws.size(), 1u);
  EXPECT_FLOAT_EQ(bad.list.draws[0].worldFromLocal[3].x, 1.0f);
}

// 17.2.2: an RGB texture replaces Material.diffuseColor in VRML 97 and X3D 3, and multiplies
// it in X3D 4 (also when a file names no version at all: the newest rules).
TEST(Versions, AnRgbTextureReplacesDiffuseColorBeforeX3d4AndMultipliesItFrom4) {
  const std::string texture = (fs::path(VKX3D_SOURCE_DIR) / "scenes/textures/checker.png").string();
  const std::string shape = "<Shape><Appearance><Material diffuseColor='1 0 0'/><ImageTexture url='\"" + texture +
                            "\"'/></Appearance><Box/></Shape>";
  auto modulates = [&](const std::string& root) {
    Flat f = flattenText("<?xml version='1.0'?>\n" + root + "<Scene>" + shape + "</Scene></X3D>", "v.x3d");
    EXPECT_EQ(f.list.draws.size(), 1u) << warnings(f.parsed.diagnostics);
    EXPECT_EQ(f.list.textures.at(0).channels, 3u);
    return f.list.draws.at(0).textureModulates;
  };
  EXPECT_FALSE(modulates("<X3D version='3.3'>"));
  EXPECT_FALSE(modulates("<X3D version='3.0'>"));
  EXPECT_TRUE(modulates("<X3D version='4.0'>"));
  EXPECT_TRUE(modulates("<X3D>"));
  // No version attribute: the DOCTYPE's or the schema's number, which the X3D DTDs fix.
  EXPECT_FALSE(modulates("<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 3.0//EN\" "
                         "\"http://www.web3d.org/specifications/x3d-3.0.dtd\">\n<X3D profile='Interchange'>"));
  EXPECT_FALSE(modulates("<X3D xmlns:xsd='http://www.w3.org/2001/XMLSchema-instance' "
                         "xsd:noNamespaceSchemaLocation='http://www.web3d.org/specifications/x3d-3.2.xsd'>"));
  EXPECT_TRUE(modulates("<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 4.0//EN\" "
                        "\"http://www.web3d.org/specifications/x3d-4.0.dtd\">\n<X3D>"));
  EXPECT_FALSE(modulates("<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 4.0//EN\" \"x\">\n<X3D version='3.3'>"));
  Flat vrml = flattenText("#VRML V2.0 utf8\nShape { appearance Appearance { material Material { diffuseColor 1 0 0 } "
                          "texture ImageTexture { url \"" + texture + "\" } } geometry Box { } }\n",
                          "v.wrl");
  ASSERT_EQ(vrml.list.draws.size(), 1u) << warnings(vrml.parsed.diagnostics);
  EXPECT_FALSE(vrml.list.draws[0].textureModulates);
}

// Inline and EXTERNPROTO across encodings: an XML file inlines a .wrl and a JSON file and
// takes a prototype from a .x3dv, which itself inlines an XML file.
TEST(Encodings, IncludedFilesMayBeInAnyEncoding) {
  fs::path dir = testing_support::testTempDir("encodings_inline");
  write(dir / "box.wrl", "#VRML V2.0 utf8\nTransform { translation 1 0 0 children Shape { geometry Box { } } }\n");
  write(dir / "cone.x3dj", R"({"X3D": {"Scene": {"-children": [ {"Transform": {"@translation": [2, 0, 0],
    "-children": [ {"Shape": {"-geometry": {"Cone": {}}}} ] }} ]}}})");
  write(dir / "sphere.x3d", x3dDocument("<Transform translation='3 0 0'><Shape><Sphere/></Shape></Transform>"));
  write(dir / "protos.x3dv", "#X3D V3.3 utf8\nPROTO Ball [ ] { Inline { url \"sphere.x3d\" } }\n");
  write(dir / "main.x3d",
        x3dDocument("<ExternProtoDeclare name='Ball' url='\"protos.x3dv#Ball\"'/>\n"
                    "<Inline url='\"box.wrl\"'/>\n<Inline url='\"cone.x3dj\"'/>\n<ProtoInstance name='Ball'/>"));
  Flat f{x3d::parseFile((dir / "main.x3d").string()), {}};
  f.list = scene::flatten(f.parsed.scene, {}, f.parsed.diagnostics);
  ASSERT_TRUE(f.parsed.ok());
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << warnings(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(f.list.draws[i].worldFromLocal[3].x, float(i + 1));
}

}  // namespace
