// Prototypes (fieldValue, IS, defaults, SFNode values, nested, ExternProtoDeclare, ROUTEs
// through the interface) and the warning policy for nodes vkx3d does not draw.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "scene/animation.h"
#include "scene/flatten.h"
#include "test_support.h"
#include "x3d/parser.h"

namespace {

using testing_support::allDiagnostics;
using testing_support::Flattened;
using testing_support::flattenXml;
using testing_support::x3dDocument;

namespace fs = std::filesystem;

// A Transform holding a Box, its translation and the Material's colour on the interface.
const std::string kPost =
    "<ProtoDeclare name='Post'><ProtoInterface>"
    "<field name='where' type='SFVec3f' accessType='inputOutput' value='0 0 0'/>"
    "<field name='tint' type='SFColor' accessType='inputOutput' value='0.5 0.5 0.5'/>"
    "<field name='size' type='SFVec3f' accessType='initializeOnly'/>"
    "</ProtoInterface><ProtoBody>"
    "<Transform><IS><connect nodeField='translation' protoField='where'/></IS>"
    "<Shape><Appearance><Material><IS><connect nodeField='diffuseColor' protoField='tint'/></IS></Material></Appearance>"
    "<Box size='3 3 3'><IS><connect nodeField='size' protoField='size'/></IS></Box></Shape></Transform>"
    "</ProtoBody></ProtoDeclare>\n";

TEST(Prototypes, FieldValuesAndDefaultsReachTheBodyThroughIs) {
  Flattened f = flattenXml(kPost +
                      "<ProtoInstance name='Post'><fieldValue name='where' value='1 2 3'/>"
                      "<fieldValue name='tint' value='1 0 0'/><fieldValue name='size' value='1 1 1'/></ProtoInstance>"
                      "<ProtoInstance name='Post'/>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 2u);
  EXPECT_EQ(glm::vec3(f.list.draws[0].worldFromLocal[3]), glm::vec3(1, 2, 3));
  EXPECT_EQ(f.list.draws[0].material->diffuseColor, glm::vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(f.list.meshes[f.list.draws[0].mesh].bounds.max.x, 0.5f);
  // Defaults: the interface's value, or the body's own where the interface gives none.
  EXPECT_EQ(glm::vec3(f.list.draws[1].worldFromLocal[3]), glm::vec3(0));
  EXPECT_EQ(f.list.draws[1].material->diffuseColor, glm::vec3(0.5f));
  EXPECT_FLOAT_EQ(f.list.meshes[f.list.draws[1].mesh].bounds.max.x, 1.5f);
  EXPECT_NE(f.list.draws[0].mesh, f.list.draws[1].mesh) << "each instance has its own nodes";
}

TEST(Prototypes, NodeValuedFieldsTakeFieldValueChildrenAndDefaultToNull) {
  const std::string decl =
      "<ProtoDeclare name='Look'><ProtoInterface>"
      "<field name='m' type='SFNode' accessType='inputOutput'/>"
      "<field name='kids' type='MFNode' accessType='inputOutput'><Shape><Sphere/></Shape></field>"
      "</ProtoInterface><ProtoBody><Group><IS><connect nodeField='children' protoField='kids'/></IS></Group>"
      "<Shape><Appearance><Material diffuseColor='0 1 0'/><IS><connect nodeField='material' protoField='m'/></IS></Appearance><Box/></Shape>"
      "</ProtoBody></ProtoDeclare>\n";
  Flattened f = flattenXml(decl + "<ProtoInstance name='Look'><fieldValue name='kids'><Shape><Box/></Shape><Shape><Cone/></Shape></fieldValue></ProtoInstance>"
                             "<ProtoInstance name='Look'/>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 3u) << "two given children, then the default one";
  EXPECT_EQ(f.list.origins[0].nodeType, "Box");
  EXPECT_EQ(f.list.origins[1].nodeType, "Cone");
  EXPECT_EQ(f.list.origins[2].nodeType, "Sphere");
  // Only the first body node is drawn; the second (with the NULL material) is kept undrawn.
  EXPECT_EQ(f.parsed.scene.undrawn.size(), 2u);
}

TEST(Prototypes, TheFirstBodyNodeDecidesWhereAnInstanceFits) {
  const std::string decls =
      "<ProtoDeclare name='Ball'><ProtoBody><Sphere radius='2'/></ProtoBody></ProtoDeclare>"
      "<ProtoDeclare name='Red'><ProtoBody><Material diffuseColor='1 0 0'/></ProtoBody></ProtoDeclare>\n";
  Flattened f = flattenXml(decls +
                      "<Shape><Appearance><ProtoInstance name='Red' containerField='material'/></Appearance>"
                      "<ProtoInstance name='Ball' containerField='geometry'/></Shape>\n"
                      "<Shape><ProtoInstance name='Red' containerField='geometry'/></Shape>");
  ASSERT_EQ(f.list.draws.size(), 1u);
  EXPECT_EQ(f.list.draws[0].material->diffuseColor, glm::vec3(1, 0, 0));
  EXPECT_EQ(f.list.origins[0].nodeType, "Sphere");
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.parsed.diagnostics.items[0].loc.line, 6);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("cannot hold a <ProtoInstance>"), std::string::npos);
}

TEST(Prototypes, NestedPrototypesHandTheirFieldsOn) {
  Flattened f = flattenXml(kPost +
                      "<ProtoDeclare name='Pair'><ProtoInterface>"
                      "<field name='tint' type='SFColor' accessType='inputOutput' value='0 0 1'/></ProtoInterface>"
                      "<ProtoBody><Group>"
                      "<ProtoInstance name='Post'><fieldValue name='where' value='-1 0 0'/><IS><connect nodeField='tint' protoField='tint'/></IS></ProtoInstance>"
                      "<ProtoInstance name='Post'><fieldValue name='where' value='1 0 0'/><IS><connect nodeField='tint' protoField='tint'/></IS></ProtoInstance>"
                      "</Group></ProtoBody></ProtoDeclare>"
                      "<ProtoInstance name='Pair'><fieldValue name='tint' value='0 1 0'/></ProtoInstance><ProtoInstance name='Pair'/>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 4u);
  EXPECT_EQ(f.list.draws[1].material->diffuseColor, glm::vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(f.list.draws[1].worldFromLocal[3].x, 1.0f);
  EXPECT_EQ(f.list.draws[3].material->diffuseColor, glm::vec3(0, 0, 1));
}

TEST(Prototypes, RoutesThroughTheInterfaceAnimateTheBody) {
  // The clock and the interpolator are in the body, after the drawn Transform; the outer file
  // routes to the instance's interface field too.
  const std::string xml = x3dDocument(
      "<ProtoDeclare name='Spinner'><ProtoInterface>"
      "<field name='period' type='SFTime' accessType='inputOutput' value='2'/>"
      "<field name='set_where' type='SFVec3f' accessType='inputOnly'/>"
      "<field name='where_changed' type='SFVec3f' accessType='outputOnly'/>"
      "</ProtoInterface><ProtoBody>"
      "<Transform DEF='t'><IS><connect nodeField='translation' protoField='set_where'/><connect nodeField='translation' protoField='where_changed'/></IS><Shape><Box/></Shape></Transform>"
      "<TimeSensor DEF='clock' loop='true'><IS><connect nodeField='cycleInterval' protoField='period'/></IS></TimeSensor>"
      "<PositionInterpolator DEF='pi' key='0 1' keyValue='0 0 0 0 8 0'/>"
      "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='pi' toField='set_fraction'/>"
      "<ROUTE fromNode='pi' fromField='value_changed' toNode='t' toField='translation'/>"
      "</ProtoBody></ProtoDeclare>\n"
      "<ProtoInstance DEF='a' name='Spinner'><fieldValue name='period' value='4'/></ProtoInstance>\n"
      "<ProtoInstance DEF='b' name='Spinner'/>\n"
      "<TimeSensor DEF='outer' loop='true'/>\n"
      "<PositionInterpolator DEF='opi' key='0 1' keyValue='0 0 0 10 0 0'/>\n"
      "<Transform DEF='follower'><Shape><Sphere/></Shape></Transform>\n"
      "<ROUTE fromNode='outer' fromField='fraction_changed' toNode='opi' toField='set_fraction'/>\n"
      "<ROUTE fromNode='opi' fromField='value_changed' toNode='b' toField='set_where'/>\n"
      "<ROUTE fromNode='a' fromField='where_changed' toNode='follower' toField='set_translation'/>");
  x3d::ParseResult parsed = x3d::parseString(xml, "test.x3d");
  EXPECT_TRUE(parsed.diagnostics.items.empty()) << allDiagnostics(parsed.diagnostics);
  x3d::Diagnostics d;
  scene::Animation a = scene::prepareAnimation(parsed.scene, d);
  EXPECT_TRUE(d.items.empty()) << allDiagnostics(d);
  scene::animate(a, 1.0);
  auto list = scene::flatten(parsed.scene, {}, d);
  ASSERT_EQ(list.draws.size(), 3u);
  EXPECT_FLOAT_EQ(list.draws[0].worldFromLocal[3].y, 2.0f) << "a: period 4 from fieldValue";
  // The outer ROUTE into b's inputOnly set_where reaches its Transform (at t = 1 the outer
  // 1 s loop ends a cycle: fraction 1, x 10; b's own clock then sets y, the later event).
  EXPECT_NE(glm::vec3(list.draws[1].worldFromLocal[3]), glm::vec3(0));
  EXPECT_FLOAT_EQ(list.draws[2].worldFromLocal[3].y, 2.0f) << "the follower gets a's output";
}

TEST(Prototypes, DeclarationComesBeforeUse) {
  Flattened f = flattenXml("<ProtoInstance name='Later'/>\n"
                      "<ProtoDeclare name='Later'><ProtoBody><Shape><Box/></Shape></ProtoBody></ProtoDeclare>");
  EXPECT_TRUE(f.list.draws.empty());
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.parsed.diagnostics.items[0].loc.line, 4);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("requires declaration before use"), std::string::npos);
}

TEST(Prototypes, BadConnectsAndFieldValuesWarnWithTheirLines) {
  Flattened f = flattenXml(kPost +
                      "<ProtoDeclare name='Bad'><ProtoBody><Shape><Box><IS>\n"
                      "<connect nodeField='size' protoField='nothing'/>\n"
                      "</IS></Box></Shape></ProtoBody></ProtoDeclare>\n"
                      "<ProtoInstance name='Bad'/>\n"
                      "<ProtoInstance name='Post'><fieldValue name='colour' value='1 0 0'/></ProtoInstance>\n"
                      "<Shape><Box><IS><connect nodeField='size' protoField='x'/></IS></Box></Shape>");
  EXPECT_EQ(f.list.draws.size(), 3u);
  std::string text = allDiagnostics(f.parsed.diagnostics);
  EXPECT_NE(text.find("test.x3d:6: warning: prototype 'Bad' has no field 'nothing'"), std::string::npos) << text;
  EXPECT_NE(text.find("test.x3d:9: warning: prototype 'Post' has no field 'colour'"), std::string::npos) << text;
  EXPECT_NE(text.find("test.x3d:10: warning: <IS> outside a ProtoBody"), std::string::npos) << text;
}

TEST(Prototypes, ExternProtoDeclareResolvesFromAnX3dFileOrWarnsOnce) {
  fs::path dir = testing_support::testTempDir("extern_proto");
  std::ofstream(dir / "lib.x3d") << x3dDocument(kPost);
  std::ofstream(dir / "main.x3d")
      << x3dDocument("<ExternProtoDeclare name='P' url='\"missing.x3d#Post\" \"lib.x3d#Post\"'>"
              "<field name='where' type='SFVec3f' accessType='inputOutput'/></ExternProtoDeclare>\n"
              "<ExternProtoDeclare name='Gone' url='\"https://x.org/lib.x3d#Gone\" \"lib.x3d#Gone\"'/>\n"
              "<ProtoInstance name='P'><fieldValue name='where' value='5 0 0'/></ProtoInstance>\n"
              "<ProtoInstance name='Gone'/><ProtoInstance name='Gone'/>");
  x3d::ParseResult parsed = x3d::parseFile((dir / "main.x3d").string());
  auto list = scene::flatten(parsed.scene, {}, parsed.diagnostics);
  ASSERT_EQ(list.draws.size(), 1u);
  EXPECT_FLOAT_EQ(list.draws[0].worldFromLocal[3].x, 5.0f);
  ASSERT_EQ(parsed.diagnostics.items.size(), 1u) << allDiagnostics(parsed.diagnostics);
  EXPECT_EQ(parsed.diagnostics.items[0].loc.line, 5);
  EXPECT_NE(parsed.diagnostics.items[0].message.find("ExternProtoDeclare 'Gone'"), std::string::npos);
}

TEST(Prototypes, AnInstanceOfAnUnresolvedExternProtoTakesItsRoutesSilently) {
  // The one warning is the ExternProtoDeclare's; its DEFed instance and the ROUTEs to it add none.
  Flattened f = flattenXml("<ExternProtoDeclare name='Rotor' url='\"https://x.org/Rotor.x3d\"'/>\n"
                      "<ProtoInstance name='Rotor' DEF='r'/><TimeSensor DEF='c'/>"
                      "<ROUTE fromNode='c' fromField='time' toNode='r' toField='set_startTime'/>"
                      "<Transform DEF='t'/><ROUTE fromNode='r' fromField='rotation_changed' toNode='t' toField='rotation'/>");
  scene::prepareAnimation(f.parsed.scene, f.parsed.diagnostics);
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.parsed.diagnostics.items[0].loc.line, 4);
}

TEST(WarningPolicy, OneWarningPerScriptWithoutCodeAndOnePerUnknownType) {
  Flattened f = flattenXml("<Script DEF='s1'><field name='x' type='SFBool' accessType='inputOutput'/></Script>\n"
                      "<Script DEF='s2'/>\n"
                      "<HAnimHumanoid/><Group><HAnimHumanoid/><HAnimHumanoid/><ParticleSystem/></Group>\n"
                      "<Shape><Box/></Shape>\n"
                      "<TimeSensor DEF='c'/>\n"
                      "<ROUTE fromNode='c' fromField='isActive' toNode='s1' toField='x'/>\n"
                      "<ROUTE fromNode='s2' fromField='y' toNode='c' toField='enabled'/>");
  EXPECT_EQ(f.list.draws.size(), 1u) << "the rest still renders";
  x3d::Diagnostics& d = f.parsed.diagnostics;
  scene::Animation a = scene::prepareAnimation(f.parsed.scene, d);
  ASSERT_EQ(d.items.size(), 5u) << allDiagnostics(d);
  EXPECT_EQ(d.items[0].format(), "test.x3d:4: warning: <Script> has no code vkx3d can run (no url and nothing inside it); it sends no events");
  EXPECT_EQ(d.items[1].format(), "test.x3d:5: warning: <Script> has no code vkx3d can run (no url and nothing inside it); it sends no events");
  EXPECT_EQ(d.items[2].format(), "test.x3d:6: warning: unknown node <HAnimHumanoid> (3 in this file); they and their children are ignored");
  EXPECT_EQ(d.items[3].format(), "test.x3d:6: warning: unknown node <ParticleSystem>; it and its children are ignored");
  // s1's field x exists (the ROUTE to it is kept); s2 declares no field y.
  EXPECT_EQ(d.items[4].format(), "test.x3d:10: warning: ROUTE: <Script> 's2' has no field 'y'; ROUTE ignored");
}

TEST(WarningPolicy, NodesWithNoPictureAreAcceptedSilently) {
  Flattened f = flattenXml(
      "<WorldInfo title='t' info='\"i\"'><MetadataString name='a' value='\"b\"'/></WorldInfo>"
      "<Group bboxCenter='0 0 0' bboxSize='1 1 1'><MetadataSet name='s'><MetadataInteger name='i' value='1' containerField='value'/></MetadataSet>"
      "<TouchSensor DEF='touch' description='x'/><ProximitySensor size='1 1 1'/><VisibilitySensor/>"
      "<KeySensor/><StringSensor/><PlaneSensor/><SphereSensor/><CylinderSensor/><TransformSensor/>"
      "<Sound><AudioClip url='\"a.wav\"'/></Sound>"
      "<Shape><MetadataDouble name='d' value='1'/><Box><MetadataBoolean name='b' value='true'/></Box></Shape></Group>"
      "<TimeSensor DEF='c'/><ROUTE fromNode='touch' fromField='touchTime' toNode='c' toField='startTime'/>");
  x3d::Diagnostics& d = f.parsed.diagnostics;
  scene::prepareAnimation(f.parsed.scene, d);
  EXPECT_TRUE(d.items.empty()) << allDiagnostics(d);
  EXPECT_EQ(f.list.draws.size(), 1u);
}

}  // namespace

namespace {

TEST(RealWorld, FilesRenderWithoutWarnings) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(VKX3D_SOURCE_DIR "/tests/realworld")) {
    if (entry.path().extension() != ".x3d") continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    x3d::ParseResult parsed = x3d::parseFile(entry.path().string());
    scene::Animation a = scene::prepareAnimation(parsed.scene, parsed.diagnostics);
    scene::animate(a, 1.0);
    auto list = scene::flatten(parsed.scene, {}, parsed.diagnostics);
    EXPECT_TRUE(parsed.diagnostics.items.empty()) << allDiagnostics(parsed.diagnostics);
    EXPECT_FALSE(list.draws.empty());
  }
  EXPECT_GE(files, 4);
}

}  // namespace

namespace {

TEST(Prototypes, InstancesOfInstancesStopAtALimit) {
  // P0 is a Shape; P(k) instances P(k-1) twice: 2^24 Shapes from 24 declarations.
  std::string xml = "<ProtoDeclare name='P0'><ProtoBody><Shape><Box/></Shape></ProtoBody></ProtoDeclare>";
  for (int k = 1; k <= 24; ++k) {
    std::string prev = "<ProtoInstance name='P" + std::to_string(k - 1) + "'/>";
    xml += "<ProtoDeclare name='P" + std::to_string(k) + "'><ProtoBody><Group>" + prev + prev +
           "</Group></ProtoBody></ProtoDeclare>";
  }
  xml += "\n<ProtoInstance name='P24'/>";
  auto start = std::chrono::steady_clock::now();
  x3d::ParseResult parsed = x3d::parseString(x3dDocument(xml), "test.x3d");
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 20.0);
  std::string text = allDiagnostics(parsed.diagnostics);
  EXPECT_NE(text.find("this and later instances are ignored"), std::string::npos) << text;
  EXPECT_EQ(parsed.diagnostics.items.size(), 1u) << "one warning, not one per instance";
}

}  // namespace
