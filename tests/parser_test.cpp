#include <gtest/gtest.h>

#include "x3d/front_end.h"
#include "x3d/node_types.h"
#include "x3d/nodes_animation.h"
#include "x3d/parser.h"

using namespace x3d;

namespace {

std::string wrap(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<X3D>\n<Scene>\n" + body + "\n</Scene>\n</X3D>\n";
}

template <class T>
std::shared_ptr<T> as(const NodePtr& node) {
  auto typed = std::dynamic_pointer_cast<T>(node);
  EXPECT_TRUE(typed) << "node is a " << (node ? node->typeName : "null");
  return typed;
}

bool hasMessage(const Diagnostics& d, int line, Severity severity, const std::string& part) {
  for (const auto& item : d.items)
    if (item.loc.line == line && item.severity == severity &&
        item.message.find(part) != std::string::npos)
      return true;
  return false;
}

std::string all(const Diagnostics& d) {
  std::string s;
  for (const auto& item : d.items) s += item.format() + "\n";
  return s;
}

}  // namespace

TEST(Parser, SpecDefaults) {
  auto r = parseString(wrap("<Shape><Appearance><Material/></Appearance><Box/></Shape>"
                            "<Transform/><Viewpoint/><DirectionalLight/><PointLight/>"));
  ASSERT_TRUE(r.ok()) << all(r.diagnostics);
  EXPECT_TRUE(r.diagnostics.items.empty()) << all(r.diagnostics);
  ASSERT_EQ(r.scene.roots.size(), 5u);
  auto shape = as<Shape>(r.scene.roots[0]);
  const auto& m = dynamic_cast<const Material&>(*shape->appearance->material);
  EXPECT_EQ(m.diffuseColor, glm::vec3(0.8f));
  EXPECT_FLOAT_EQ(m.ambientIntensity, 0.2f);
  EXPECT_FLOAT_EQ(m.shininess, 0.2f);
  EXPECT_EQ(m.specularColor, glm::vec3(0.0f));
  EXPECT_EQ(as<Box>(shape->geometry)->size, glm::vec3(2.0f));
  EXPECT_TRUE(shape->geometry->solid);
  auto t = as<Transform>(r.scene.roots[1]);
  EXPECT_EQ(t->scale, glm::vec3(1.0f));
  EXPECT_EQ(t->rotation, glm::vec4(0, 0, 1, 0));
  auto v = as<Viewpoint>(r.scene.roots[2]);
  EXPECT_EQ(v->position, glm::vec3(0, 0, 10));
  EXPECT_NEAR(v->fieldOfView, 0.785398f, 1e-6f);
  auto d = as<DirectionalLight>(r.scene.roots[3]);
  EXPECT_EQ(d->direction, glm::vec3(0, 0, -1));
  EXPECT_FALSE(d->global);
  EXPECT_TRUE(as<PointLight>(r.scene.roots[4])->global) << "Point/Spot default global TRUE";
}

TEST(Parser, FieldsAreRead) {
  auto r = parseString(wrap(R"(<Transform translation="1 2 3" rotation="0,1,0,1.5" scale='2 2 2'>
      <Shape><IndexedFaceSet coordIndex="0 1 2 -1" creaseAngle="1.2" ccw="false" solid="FALSE">
        <Coordinate point="0 0 0, 1 0 0, 0 1 0"/></IndexedFaceSet></Shape></Transform>)"));
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.diagnostics.items.empty()) << all(r.diagnostics);
  auto t = as<Transform>(r.scene.roots.at(0));
  EXPECT_EQ(t->translation, glm::vec3(1, 2, 3));
  EXPECT_EQ(t->rotation, glm::vec4(0, 1, 0, 1.5f));
  auto ifs = as<IndexedFaceSet>(as<Shape>(t->children.at(0))->geometry);
  EXPECT_EQ(ifs->coordIndex, (std::vector<int32_t>{0, 1, 2, -1}));
  EXPECT_FLOAT_EQ(ifs->creaseAngle, 1.2f);
  EXPECT_FALSE(ifs->ccw);
  EXPECT_FALSE(ifs->solid);
  ASSERT_TRUE(ifs->coord);
  EXPECT_EQ(ifs->coord->point.size(), 3u);
}

TEST(Parser, DefUseSharesTheNode) {
  auto r = parseString(wrap(R"(<Shape><Appearance DEF="look"><Material DEF="red" diffuseColor="1 0 0"/></Appearance><Box/></Shape>
<Shape><Appearance USE="look"/><Sphere/></Shape>
<Transform DEF="t"/><Group><Transform USE="t"/></Group>)"));
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.diagnostics.items.empty()) << all(r.diagnostics);
  auto a = as<Shape>(r.scene.roots[0]), b = as<Shape>(r.scene.roots[1]);
  EXPECT_EQ(a->appearance.get(), b->appearance.get());
  EXPECT_EQ(a->appearance->defName, "look");
  EXPECT_EQ(as<Group>(r.scene.roots[3])->children.at(0).get(), r.scene.roots[2].get());
}

TEST(Parser, UseOfAnAncestorIsRefused) {
  auto r = parseString(wrap("<Group DEF='g'>\n<Group USE='g'/>\n</Group>"));
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(hasMessage(r.diagnostics, 5, Severity::Warning, "cycle")) << all(r.diagnostics);
  EXPECT_TRUE(as<Group>(r.scene.roots.at(0))->children.empty());
}

TEST(Parser, UnknownUseIsAWarning) {
  auto r = parseString(wrap("<Shape>\n<Appearance USE='nothing'/></Shape>"));
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(hasMessage(r.diagnostics, 5, Severity::Warning, "'nothing'")) << all(r.diagnostics);
}

TEST(Parser, UnknownNodeIsOneWarningAndTheRestIsKept) {
  auto r = parseString(wrap("<Shape><Box/></Shape>\n<Fancy a='1'><Shape><Box/></Shape></Fancy>\n"
                            "<Shape><Sphere/></Shape>"),
                       "scene.x3d");
  EXPECT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.items.size(), 1u) << all(r.diagnostics);
  EXPECT_EQ(r.diagnostics.items[0].format(),
            "scene.x3d:5: warning: unknown node <Fancy>; it and its children are ignored");
  EXPECT_EQ(r.scene.roots.size(), 2u);
}

TEST(Parser, UnknownFieldIsOneWarning) {
  auto r = parseString(wrap("<Transform\n  wobble='3' translation='1 0 0'/>"), "s.x3d");
  ASSERT_EQ(r.diagnostics.items.size(), 1u) << all(r.diagnostics);
  EXPECT_EQ(r.diagnostics.items[0].format(),
            "s.x3d:4: warning: unknown field 'wobble' of <Transform>; ignored");
  EXPECT_EQ(as<Transform>(r.scene.roots.at(0))->translation, glm::vec3(1, 0, 0));
}

TEST(Parser, BadValueKeepsTheDefaultWithAWarning) {
  auto r = parseString(wrap("\n<Material diffuseColor='1 zero 0'/>"), "s.x3d");
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(hasMessage(r.diagnostics, 5, Severity::Warning, "'zero'")) << all(r.diagnostics);
}

TEST(Parser, WrongChildTypeIsAWarning) {
  auto r = parseString(wrap("<Shape>\n<Material/>\n</Shape>"));
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(hasMessage(r.diagnostics, 5, Severity::Warning, "no field 'material'"))
      << all(r.diagnostics);
}

TEST(Parser, MalformedXmlIsAnErrorWithItsLine) {
  auto r = parseString("<X3D>\n<Scene>\n<Shape>\n<Box/>\n</Scene>\n</X3D>\n", "broken.x3d");
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.items.size(), 1u);
  const Diagnostic& d = r.diagnostics.items[0];
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_EQ(d.loc.file, "broken.x3d");
  EXPECT_GE(d.loc.line, 3) << d.format();
  EXPECT_LE(d.loc.line, 5) << d.format();
  EXPECT_EQ(d.format().rfind("broken.x3d:" + std::to_string(d.loc.line) + ": error: ", 0), 0u)
      << d.format();
}

TEST(Parser, NotAnX3dDocumentIsAnError) {
  auto r = parseString("<html>\n</html>", "page.html");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasMessage(r.diagnostics, 1, Severity::Error, "<X3D>")) << all(r.diagnostics);
  auto noScene = parseString("<X3D>\n<head/>\n</X3D>", "empty.x3d");
  EXPECT_FALSE(noScene.ok());
}

TEST(Parser, MissingFileIsAnError) {
  auto r = parseFile("/nonexistent/scene.x3d");
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.items.size(), 1u);
  EXPECT_EQ(r.diagnostics.items[0].format(),
            "/nonexistent/scene.x3d:0: error: cannot open file: No such file or directory");
}

TEST(Parser, RoutesAreKept) {
  auto r = parseString(wrap("<ROUTE fromNode='a' fromField='b' toNode='c' toField='d'/>"));
  ASSERT_EQ(r.scene.routes.size(), 1u);
  EXPECT_EQ(r.scene.routes[0].toField, "d");
}

TEST(Parser, ColorAndColorRgbaBothGiveRgba) {
  auto r = parseString(wrap(R"(<Shape><TriangleSet><Color color="1 0 0, 0 1 0"/></TriangleSet></Shape>
<Shape><TriangleSet><ColorRGBA color="1 0 0 0.5"/></TriangleSet></Shape>)"));
  auto a = as<TriangleSet>(as<Shape>(r.scene.roots[0])->geometry);
  auto b = as<TriangleSet>(as<Shape>(r.scene.roots[1])->geometry);
  EXPECT_EQ(a->color->color, (std::vector<glm::vec4>{{1, 0, 0, 1}, {0, 1, 0, 1}}));
  EXPECT_EQ(b->color->color, (std::vector<glm::vec4>{{1, 0, 0, 0.5f}}));
}

TEST(Parser, WorldInfoIsAcceptedSilently) {
  auto r = parseString(wrap(R"(<WorldInfo title="t" info='"a" "b"'/><Shape><Box/></Shape>)"));
  EXPECT_TRUE(r.diagnostics.items.empty()) << all(r.diagnostics);
  EXPECT_EQ(r.scene.roots.size(), 2u);
}

TEST(Parser, SceneKeepsItsDefMap) {
  auto r = parseString(wrap("<Transform DEF='T'><Shape><Box DEF='B'/></Shape></Transform>"
                            "<Group DEF='T'/>"));
  ASSERT_EQ(r.scene.defs.size(), 2u);
  EXPECT_EQ(r.scene.defs.at("B")->typeName, "Box");
  EXPECT_EQ(r.scene.defs.at("T")->typeName, "Group") << "a redefined name names the last DEF";
}

TEST(Parser, RoutesInsideNodesAreKeptInDocumentOrder) {
  auto r = parseString(wrap("<Transform DEF='T'>\n<ROUTE fromNode='a' fromField='b' toNode='c' "
                            "toField='d'/>\n</Transform>\n<ROUTE fromNode='e' fromField='f' "
                            "toNode='g' toField='h'/>"));
  EXPECT_TRUE(r.diagnostics.items.empty()) << all(r.diagnostics);
  ASSERT_EQ(r.scene.routes.size(), 2u);
  EXPECT_EQ(r.scene.routes[0].fromNode, "a");
  EXPECT_EQ(r.scene.routes[0].loc.line, 5);
  EXPECT_EQ(r.scene.routes[1].fromNode, "e");
}

TEST(Parser, EventFieldsCannotBeSetFromXml) {
  auto r = parseString(wrap("<ScalarInterpolator key='0 1' keyValue='0 1' set_fraction='0.5' "
                            "value_changed='1'/><TimeSensor cycleInterval='2.5' loop='true'/>"));
  EXPECT_TRUE(hasMessage(r.diagnostics, 4, Severity::Warning, "'set_fraction' of <ScalarInterpolator> is inputOnly"))
      << all(r.diagnostics);
  EXPECT_TRUE(hasMessage(r.diagnostics, 4, Severity::Warning, "'value_changed' of <ScalarInterpolator> is outputOnly"))
      << all(r.diagnostics);
  auto s = as<TimeSensor>(r.scene.roots[1]);
  EXPECT_DOUBLE_EQ(s->cycleInterval, 2.5);
  EXPECT_TRUE(s->loop);
}

TEST(Parser, FieldsByNameWithTypesAndSetChangedNames) {
  const NodeType* t = findNodeType("Transform");
  ASSERT_TRUE(t);
  const FieldBinding* set = findField(*t, "set_translation");
  const FieldBinding* changed = findField(*t, "translation_changed");
  ASSERT_TRUE(set && changed);
  EXPECT_EQ(set, changed);
  EXPECT_EQ(set->type, FieldType::SFVec3f);
  Transform node;
  set->set(node, glm::vec3(1, 2, 3));
  EXPECT_EQ(std::get<glm::vec3>(set->get(node)), glm::vec3(1, 2, 3));
  EXPECT_EQ(findField(*findNodeType("Material"), "diffuseColor")->type, FieldType::SFColor);
  const NodeType* ts = findNodeType("TimeSensor");
  EXPECT_EQ(findField(*ts, "fraction_changed")->access, Access::OutputOnly);
  EXPECT_EQ(findField(*ts, "set_fraction_changed"), nullptr) << "set_ only names inputOutput fields";
  EXPECT_EQ(findField(*findNodeType("Color"), "color")->type, FieldType::MFColor);
}

// UNIT statements are not applied: one warning each for those that would change a value.
// UNIT statements are applied (encodings_test.cpp, Units): only one that cannot be is named.
TEST(Parser, UnitStatementsAreAppliedAndOnlyBadOnesWarn) {
  auto r = parseString(
      "<X3D version='4.0'>\n<head>\n<unit category='length' name='km' conversionFactor='1000'/>\n"
      "<unit category='angle' name='radian' conversionFactor='1'/>\n"
      "<unit category='mass' name='g' conversionFactor='0.001'/>\n"
      "<unit category='volume' name='l' conversionFactor='0.001'/>\n</head>\n<Scene/>\n</X3D>\n");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.items.size(), 1u) << all(r.diagnostics);
  EXPECT_TRUE(hasMessage(r.diagnostics, 6, Severity::Warning,
                         "UNIT category 'volume' is not one of angle, force, length, mass; ignored"))
      << all(r.diagnostics);
}

TEST(FrontEnd, TheEncodingIsFoundFromTheBytes) {
  using x3d::detail::Encoding;
  using x3d::detail::encodingOf;
  EXPECT_EQ(encodingOf("<?xml version='1.0'?><X3D/>"), Encoding::Xml);
  EXPECT_EQ(encodingOf("\xEF\xBB\xBF\n  <X3D/>"), Encoding::Xml) << "a byte order mark and blanks first";
  EXPECT_EQ(encodingOf("#X3D V4.0 utf8\n"), Encoding::ClassicVrml);
  EXPECT_EQ(encodingOf("#VRML V2.0 utf8\n"), Encoding::Vrml97);
  EXPECT_EQ(encodingOf("#VRML V1.0 ascii\n"), Encoding::Vrml1);
  EXPECT_EQ(encodingOf(" {\"X3D\": {}}"), Encoding::Json);
  EXPECT_EQ(encodingOf("\x1f\x8b\x08"), Encoding::Gzip);
  EXPECT_EQ(encodingOf("glTF\x02\0\0\0"), Encoding::Glb);
  EXPECT_EQ(encodingOf("hello"), Encoding::Unknown);
  EXPECT_EQ(encodingOf(""), Encoding::Unknown);
}

// XML forbids "--" in a comment; browsers refuse such a file, vkx3d reads it and says so once.
TEST(FrontEnd, ACommentWithTwoHyphensIsReadAndNamed) {
  auto r = parseString("<X3D>\n<!-- fine -->\n<Scene>\n<!-- run with --time 3 -->\n<!-- and -- again -->\n</Scene>\n</X3D>\n");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.items.size(), 1u) << all(r.diagnostics);
  EXPECT_TRUE(hasMessage(r.diagnostics, 4, Severity::Warning, "this XML comment holds \"--\", which XML forbids"))
      << all(r.diagnostics);
  auto cdata = parseString("<X3D><Scene><Script><![CDATA[ecmascript: // <!-- x -- y --> ]]></Script>"
                           "<!-- <![CDATA[ -->\n</Scene></X3D>");
  for (const auto& d : cdata.diagnostics.items)
    EXPECT_EQ(d.message.find("XML comment"), std::string::npos) << d.format();
}

TEST(FrontEnd, AStringIsReadByItsBytesToo) {
  for (const char* text : {"#X3D V3.3 utf8\nShape { geometry Box {} }", "#VRML V2.0 utf8\nShape { geometry Box {} }",
                           "\xEF\xBB\xBF#X3D V4.0 utf8\nShape { geometry Box {} }",
                           R"({"X3D": {"Scene": {"-children": [{"Shape": {"-geometry": {"Box": {}}}}]}}})"}) {
    x3d::ParseResult r = x3d::parseString(text, "named.x3d");
    EXPECT_TRUE(r.ok()) << (r.diagnostics.items.empty() ? "" : r.diagnostics.items[0].format());
    EXPECT_EQ(r.scene.roots.size(), 1u) << text;
  }
  x3d::ParseResult vrml1 = x3d::parseString("#VRML V1.0 ascii\nCube {}", "old.wrl");
  ASSERT_FALSE(vrml1.ok());
  EXPECT_EQ(vrml1.diagnostics.items[0].format(), "old.wrl:1: error: this file is VRML 1.0, which neither X3D nor vkx3d reads");
}
