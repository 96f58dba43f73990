// Script nodes with ECMAScript (scene/script_runtime.h): fields of each access type, the
// functions the runtime calls and their order, the SF and MF objects, SFNode fields read and
// set, the Browser object, the encodings' ways of writing code, and the sandbox (the
// instruction budget, the memory cap, deep recursion, no host access). No device needed.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/animation.h"
#include "test_support.h"
#include "x3d/nodes_grouping.h"
#include "x3d/parser.h"
#include "x3d/script_node.h"

using namespace scene;

namespace {

std::string wrap(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<X3D version='4.0'>\n<Scene>\n" + body + "\n</Scene>\n</X3D>\n";
}

std::string all(const x3d::Diagnostics& d) { return testing_support::allDiagnostics(d); }
std::string all(const std::vector<x3d::Diagnostic>& items) {
  x3d::Diagnostics d;
  d.items = items;
  return all(d);
}

struct Loaded {
  x3d::ParseResult parsed;
  Animation animation;
  std::string printed;
  template <class T>
  T& def(const std::string& name) {
    auto it = parsed.scene.defs.find(name);
    EXPECT_NE(it, parsed.scene.defs.end()) << name;
    return dynamic_cast<T&>(*it->second);
  }
};

std::unique_ptr<Loaded> loadText(const std::string& text, const std::string& name = "scripts.x3d") {
  auto l = std::make_unique<Loaded>();
  l->parsed = x3d::parseString(text, name);
  EXPECT_TRUE(l->parsed.diagnostics.items.empty()) << all(l->parsed.diagnostics);
  x3d::Diagnostics d;
  l->animation = prepareAnimation(l->parsed.scene, d);
  EXPECT_TRUE(d.items.empty()) << all(d);
  if (l->animation.scripts) l->animation.scripts->printed = [p = l.get()](const std::string& s) { p->printed += s; };
  return l;
}
std::unique_ptr<Loaded> load(const std::string& body) { return loadText(wrap(body)); }

// A TimeSensor 'clock' (1 s, looping), `more` on one line, then a Script with `fields` on one
// line and `code` from line 7 of the file on.
std::string scripted(const std::string& fields, const std::string& code, const std::string& more = "") {
  return "<TimeSensor DEF='clock' cycleInterval='1' loop='true'/>\n" + more + "\n<Script DEF='S'>\n" + fields +
         "<![CDATA[\n" + code + "\n]]></Script>\n";
}

const x3d::ScriptField& field(x3d::Script& s, const std::string& name) {
  for (const x3d::ScriptField& f : s.fields)
    if (f.name == name) return f;
  ADD_FAILURE() << name;
  return s.fields.front();
}

}  // namespace

TEST(Scripts, ParsesFieldsOfEveryAccessTypeAndMakesTheSceneStepped) {
  auto l = load(scripted(
      "<field name='in' type='SFFloat' accessType='inputOnly'/>"
      "<field name='out' type='SFVec3f' accessType='outputOnly'/>"
      "<field name='both' type='MFInt32' accessType='inputOutput' value='1 2 3'/>"
      "<field name='init' type='SFColor' accessType='initializeOnly' value='0.5 0.25 1'/>\n",
      "function in(v) {}"));
  auto& s = l->def<x3d::Script>("S");
  ASSERT_EQ(s.fields.size(), 4u);
  EXPECT_EQ(std::get<std::vector<int32_t>>(field(s, "both").value), (std::vector<int32_t>{1, 2, 3}));
  EXPECT_EQ(std::get<glm::vec3>(field(s, "init").value), glm::vec3(0.5f, 0.25f, 1.0f));
  EXPECT_EQ(field(s, "init").type, x3d::FieldType::SFColor);
  EXPECT_TRUE(l->animation.stepped);
  EXPECT_NE(l->animation.steppedBecause.find("a <Script>"), std::string::npos) << l->animation.steppedBecause;
  // ROUTEs find the declared fields, set_ and _changed included.
  EXPECT_NE(x3d::findField(*s.type, "set_both"), nullptr);
  EXPECT_NE(x3d::findField(*s.type, "both_changed"), nullptr);
  EXPECT_EQ(x3d::findField(*s.type, "set_out"), nullptr);
}

TEST(Scripts, InputFunctionsGetValueAndTimestampAndOutputsGoOutOnRoutes) {
  auto l = load(scripted(
      "<field name='set_fraction' type='SFFloat' accessType='inputOnly'/>"
      "<field name='position' type='SFVec3f' accessType='outputOnly'/>"
      "<field name='stamp' type='SFTime' accessType='outputOnly'/>\n",
      "function set_fraction(f, t) { position = new SFVec3f(f, 2 * f, 3); stamp = t; }",
      "<Transform DEF='T'/>"
      "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='S' toField='set_fraction'/>"
      "<ROUTE fromNode='S' fromField='position' toNode='T' toField='set_translation'/>"));
  animate(l->animation, 0.5);
  auto& t = l->def<x3d::Transform>("T");
  EXPECT_NEAR(t.translation.x, 0.5f, 1e-6f);
  EXPECT_NEAR(t.translation.y, 1.0f, 1e-6f);
  EXPECT_FLOAT_EQ(t.translation.z, 3.0f);
  EXPECT_DOUBLE_EQ(std::get<double>(field(l->def<x3d::Script>("S"), "stamp").value), 0.5);
}

TEST(Scripts, InitializePrepareEventsInputAndEventsProcessedRunInTheirOrder) {
  auto l = load(scripted(
      "<field name='set_fraction' type='SFFloat' accessType='inputOnly'/>\n",
      "var log = [];\n"
      "function initialize() { log.push('i'); }\n"
      "function prepareEvents() { log.push('p'); }\n"
      "function set_fraction(f) { log.push('f'); }\n"
      "function eventsProcessed() { log.push('e'); Browser.println(log.join('')); log = []; }",
      "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='S' toField='set_fraction'/>"));
  animate(l->animation, 1.0 / 60.0);
  // Two timestamps (0 and 1/60): initialize once, then prepareEvents, the event, eventsProcessed.
  EXPECT_EQ(l->printed, "ipfe\npfe\n");
}

TEST(Scripts, AnInputOutputFieldCallsItsSetFunctionAndSendsWhatIsAssigned) {
  auto l = load(scripted(
      "<field name='level' type='SFFloat' accessType='inputOutput' value='0'/>"
      "<field name='set_fraction' type='SFFloat' accessType='inputOnly'/>\n",
      "function set_fraction(f) { level = f * 10; }\n"
      "function set_level(v) { Browser.print('level ' + v + ' '); }",
      "<ScalarInterpolator DEF='I' key='0 10' keyValue='0 100'/>"
      "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='S' toField='set_fraction'/>"
      "<ROUTE fromNode='S' fromField='level_changed' toNode='I' toField='set_fraction'/>"));
  animate(l->animation, 0.25);
  EXPECT_NEAR(l->def<x3d::ScalarInterpolator>("I").value_changed, 25.0f, 1e-4f);
  EXPECT_EQ(l->printed, "");  // set_level is for events into the field, not the script's own writes
}

TEST(Scripts, AnSFNodeFieldReadsAndSetsTheNodeAsEventsAndInPlaceChangesCount) {
  auto l = load(scripted(
      "<field name='t' type='SFNode' accessType='initializeOnly'><Transform USE='T'/></field>"
      "<field name='m' type='SFNode' accessType='initializeOnly'><Material USE='M'/></field>"
      "<field name='set_fraction' type='SFFloat' accessType='inputOnly'/>\n",
      "function set_fraction(f) {\n"
      "  t.translation.x = 4; t.translation.y = t.translation.x + 1;\n"
      "  m.diffuseColor = new SFColor(f, 0, 0);\n"
      "  Browser.println(t.getTypeName(), t.getNodeName(), t.children.length, t.scale);\n"
      "}",
      "<Transform DEF='T'><Group/><Group/></Transform><Shape><Appearance><Material DEF='M'/></Appearance></Shape>"
      "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='S' toField='set_fraction'/>"));
  AnimateResult r = animate(l->animation, 0.5);
  EXPECT_EQ(l->def<x3d::Transform>("T").translation, glm::vec3(4, 5, 0));
  EXPECT_NEAR(l->def<x3d::Material>("M").diffuseColor.r, 0.5f, 1e-6f);
  EXPECT_TRUE(r.changed.count(&l->def<x3d::Material>("M")));
  EXPECT_NE(l->printed.find("Transform T 2 1 1 1\n"), std::string::npos) << l->printed;
  // Back in time: from the file's state, the nodes' fields put back first.
  animate(l->animation, 0.0);
  EXPECT_NEAR(l->def<x3d::Material>("M").diffuseColor.r, 0.0f, 1e-6f);
}

TEST(Scripts, NewSfNodeMakesTheFirstNodeOfItsTextInEitherEncoding) {
  auto l = load(scripted(
      "<field name='g' type='SFNode' accessType='initializeOnly'><Group USE='G'/></field>\n",
      "function initialize() {\n"
      "  var a = new SFNode('Transform { translation 1 2 3 }');\n"
      "  var b = new SFNode(\"<Shape><Box size='2 2 2'/></Shape>\");\n"
      "  Browser.println(a.getTypeName(), a.translation.y, b.getTypeName(), a instanceof SFNode, g instanceof SFNode);\n"
      "  g.children = new MFNode(a, b);\n"
      "  try { new SFNode(''); } catch (e) { Browser.println(e.message); }\n"
      "}",
      "<Group DEF='G'/>"));
  animate(l->animation, 0.0);
  EXPECT_NE(l->printed.find("Transform 2 Shape true true\n"), std::string::npos) << l->printed;
  EXPECT_NE(l->printed.find("new SFNode: the text holds no node\n"), std::string::npos) << l->printed;
  EXPECT_EQ(l->def<x3d::Group>("G").children.size(), 2u);
}

TEST(Scripts, TheCurrentSceneGivesItsRootNodesNamedNodesAndXml) {
  auto l = load(scripted("",
      "function initialize() {\n"
      "  var s = Browser.currentScene;\n"
      "  Browser.println(s.rootNodes.length, s.rootNodes[1].getTypeName(), s.getNamedNode('G').getNodeName());\n"
      "  Browser.println(s.getNamedNode('G').toXMLString());\n"
      "  Browser.println(s.toXMLString().indexOf(\"<Group DEF='G'>\") > 0, /scripts.x3d$/.test(s.worldURL));\n"
      "  try { s.getNamedNode('nobody'); } catch (e) { Browser.println(e.message); }\n"
      "}",
      "<Group DEF='G'><Shape><Box size='1 2 3'/></Shape></Group>"));
  animate(l->animation, 0.0);
  // The roots: the clock, G, the Script.
  EXPECT_NE(l->printed.find("3 Group G\n"), std::string::npos) << l->printed;
  EXPECT_NE(l->printed.find("<Group DEF='G'>\n  <Shape>\n    <Box size='1 2 3'/>\n  </Shape>\n</Group>\n"),
            std::string::npos) << l->printed;
  EXPECT_NE(l->printed.find("true true\n"), std::string::npos) << l->printed;
  EXPECT_NE(l->printed.find("getNamedNode: no node is named 'nobody'\n"), std::string::npos) << l->printed;
}

TEST(Scripts, MatricesComposeAndTakeApartTransformsAndImagesHoldTheirPixels) {
  auto l = load(scripted("",
      "function r(v) { return Math.round(v * 1e5) / 1e5; }\n"
      "function initialize() {\n"
      "  var m = new SFMatrix4f();\n"
      "  m.setTransform(new SFVec3f(1, 2, 3), new SFRotation(0, 0, 1, Math.PI / 2), new SFVec3f(2, 2, 2));\n"
      "  var p = m.multVecMatrix(new SFVec3f(1, 0, 0)), d = m.multDirMatrix(new SFVec3f(1, 0, 0));\n"
      "  Browser.println('point', r(p.x), r(p.y), r(p.z), 'dir', r(d.x), r(d.y), r(d.z));\n"
      "  var t = new SFVec3f(), q = new SFRotation(), s = new SFVec3f();\n"
      "  m.getTransform(t, q, s);\n"
      "  Browser.println('parts', t, r(q.z), r(q.angle), s);\n"
      "  var i = m.multRight(m.inverse());\n"
      "  Browser.println('identity', i.m.map(r).join(' '), m[12], m.row(3)[1], m.transpose()[3]);\n"
      "  var two = new SFMatrix3f(1, 0, 0, 0, 1, 0, 5, 6, 1), v = two.multVecMatrix(new SFVec2f(1, 1));\n"
      "  Browser.println('2d', v.x, v.y, new SFMatrix4f().equals(new SFMatrix4f()));\n"
      "  var img = new SFImage(2, 1, 3, new MFInt32(0xFF0000, 0x00FF00));\n"
      "  var mf = new MFMatrix4f(); mf[1][5] = 7;\n"
      "  Browser.println('image', img, img.array.length, 'mf', mf.length, mf[0][5], mf[1][5]);\n"
      "  try { new SFMatrix3f(0, 0, 0, 0, 0, 0, 0, 0, 0).inverse(); } catch (e) { Browser.println(e.message); }\n"
      "}"));
  animate(l->animation, 0.0);
  for (const char* line : {"point 1 4 3 dir 0 2 0\n", "parts 1 2 3 1 1.5708 2 2 2\n",
                           "identity 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 1 2 1\n", "2d 6 7 true\n",
                           "image 2 1 3 16711680 65280 2 mf 2 1 7\n", "the matrix has no inverse\n"})
    EXPECT_NE(l->printed.find(line), std::string::npos) << line << " in:\n" << l->printed;
}

TEST(Scripts, TheSfAndMfObjectsHaveTheirMethods) {
  auto l = load(scripted(
      "<field name='out' type='MFFloat' accessType='outputOnly'/>\n",
      "function initialize() {\n"
      "  var a = new SFVec3f(1, 2, 3), b = new SFVec3f(4, 5, 6);\n"
      "  var r = new SFRotation(new SFVec3f(0, 0, 1), Math.PI / 2);\n"
      "  var v = r.multVec(new SFVec3f(1, 0, 0));\n"
      "  var c = new SFColor(0, 0, 0); c.setHSV(Math.PI * 2 / 3, 1, 1);\n"
      "  var hsv = new SFColor(0, 0, 1).getHSV();\n"
      "  var turn = new SFRotation(new SFVec3f(1, 0, 0), new SFVec3f(0, 1, 0));\n"
      "  var m = new MFVec3f(a, b);\n"
      "  out = [a.dot(b), a.cross(b).z, b.subtract(a).length(), a.normalize().norm(), v.x, v.y, c.r, c.g, c.b,\n"
      "         hsv[0], turn.angle, turn.z, m.length, m[1].y, a[2], r.multiply(r).angle, r.inverse().angle,\n"
      "         r.slerp(new SFRotation(0, 0, 1, Math.PI), 0.5).angle];\n"
      "}"));
  animate(l->animation, 0.0);
  auto out = std::get<std::vector<float>>(field(l->def<x3d::Script>("S"), "out").value);
  std::vector<float> expected = {32, -3, std::sqrt(27.0f), 1, 0, 1, 0, 1, 0, 4.18879f /*240 deg*/, float(M_PI / 2), 1, 2, 5, 3,
                                 float(M_PI), -float(M_PI / 2), float(3 * M_PI / 4)};
  expected[9] = 0;  // blue: h of 0 0 1 is 240 degrees
  expected[9] = 4.18879f;
  ASSERT_EQ(out.size(), expected.size());
  for (size_t i = 0; i < out.size(); ++i) EXPECT_NEAR(out[i], expected[i], 1e-4f) << i;
}

TEST(Scripts, BrowserGivesTimeFrameRateNameAndVersion) {
  auto l = load(scripted("",
                         "function prepareEvents() { Browser.println(Browser.getCurrentTime(), Browser.getCurrentFrameRate(), "
                         "Browser.getName(), typeof Browser.getVersion()); }\n"
                         "function initialize() { print('print'); console.log('console', 1); }"));
  animate(l->animation, 0.5);
  EXPECT_TRUE(l->printed.starts_with("print\nconsole 1\n")) << l->printed;
  EXPECT_TRUE(l->printed.ends_with("\n0.5 60 vkx3d string\n")) << l->printed;
}

TEST(Scripts, SteppingIsDeterministicAndGoingBackStartsAgain) {
  auto l = load(scripted(
      "<field name='set_fraction' type='SFFloat' accessType='inputOnly'/>"
      "<field name='total' type='SFFloat' accessType='outputOnly'/>\n",
      "var sum = 0; function set_fraction(f) { sum += f; total = sum; }",
      "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='S' toField='set_fraction'/>"));
  auto total = [&] { return std::get<float>(field(l->def<x3d::Script>("S"), "total").value); };
  animate(l->animation, 2.0);
  float atTwo = total();
  animate(l->animation, 0.7);  // between steps, then back
  animate(l->animation, 2.0);
  EXPECT_EQ(total(), atTwo);
  auto again = load(scripted(
      "<field name='set_fraction' type='SFFloat' accessType='inputOnly'/>"
      "<field name='total' type='SFFloat' accessType='outputOnly'/>\n",
      "var sum = 0; function set_fraction(f) { sum += f; total = sum; }",
      "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='S' toField='set_fraction'/>"));
  animate(again->animation, 2.0);
  EXPECT_EQ(std::get<float>(field(again->def<x3d::Script>("S"), "total").value), atTwo);
}

TEST(Scripts, ErrorsAreWarningsWithTheScriptsLineAndTheScriptGoesOn) {
  auto l = load(scripted(
      "<field name='set_fraction' type='SFFloat' accessType='inputOnly'/>"
      "<field name='n' type='SFInt32' accessType='outputOnly'/>\n",
      "var calls = 0;\n"
      "function set_fraction(f) {\n"
      "  calls++; n = calls;\n"
      "  if (f > 0.5)\n"
      "    throw new RangeError('past a half');\n"
      "}",
      "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='S' toField='set_fraction'/>"));
  AnimateResult r = animate(l->animation, 0.75);
  ASSERT_EQ(r.messages.size(), 1u) << all(r.messages);  // once, though it failed at 15 steps
  // The CDATA starts on line 8 of the file (its first line is empty): the code's line 6 is
  // the file's line 13.
  EXPECT_EQ(r.messages[0].loc.line, 13) << all(r.messages);
  EXPECT_NE(r.messages[0].message.find("<Script> 'S' set_fraction(): RangeError: past a half"), std::string::npos) << all(r.messages);
  EXPECT_EQ(std::get<int32_t>(field(l->def<x3d::Script>("S"), "n").value), 46);  // every step still ran
}

TEST(Scripts, AnEndlessLoopIsStoppedAndTheScriptRunsNoMore) {
  auto l = load(scripted(
      "<field name='set_fraction' type='SFFloat' accessType='inputOnly'/>"
      "<field name='n' type='SFInt32' accessType='outputOnly'/>\n",
      "var calls = 0;\nfunction set_fraction(f) {\n  n = ++calls;\n  if (calls == 3) while (true) {}\n}",
      "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='S' toField='set_fraction'/>"));
  AnimateResult r = animate(l->animation, 1.0);
  ASSERT_EQ(r.messages.size(), 1u) << all(r.messages);
  EXPECT_NE(r.messages[0].message.find("stopped after 26,214,400 instructions"), std::string::npos) << all(r.messages);
  EXPECT_EQ(std::get<int32_t>(field(l->def<x3d::Script>("S"), "n").value), 2);  // the stopped call sent nothing
}

TEST(Scripts, DeepRecursionIsARangeErrorAndTheScriptGoesOn) {
  auto l = load(scripted("<field name='n' type='SFInt32' accessType='outputOnly'/>\n",
                         "function f(k) { return f(k + 1) + 1; }\n"
                         "function initialize() { try { f(0); } catch (e) { n = 1; } f(0); }"));
  AnimateResult r = animate(l->animation, 0.0);
  ASSERT_EQ(r.messages.size(), 1u) << all(r.messages);
  EXPECT_NE(r.messages[0].message.find("RangeError"), std::string::npos) << all(r.messages);
}

TEST(Scripts, MemoryPastTheCapStopsTheScript) {
  auto l = load(scripted("", "function initialize() { var a = []; while (true) a.push(new ArrayBuffer(1 << 24)); }"));
  // A smaller cap and a longer time limit than the defaults: filling 256 MiB takes more than
  // the 1 s time limit under ThreadSanitizer, and this test is about the cap.
  // (tests/bad/script_memory.x3d runs the defaults.)
  l->animation.scripts->limits.bytes = size_t(48) << 20;
  l->animation.scripts->limits.seconds = 60;
  AnimateResult r = animate(l->animation, 0.0);
  ASSERT_EQ(r.messages.size(), 1u) << all(r.messages);
  EXPECT_NE(r.messages[0].message.find("more than its 48 MiB"), std::string::npos) << all(r.messages);
}

TEST(Scripts, NativeWorkThatRunsFewInstructionsIsStoppedByTime) {
  // The same string each time: memory does not grow, and each round of the loop is a few
  // instructions of bytecode and milliseconds of native work.
  auto l = load(scripted("", "function initialize() { var a = []; while (true) a.push(new Array(1 << 20).join('x')); }"));
  AnimateResult r = animate(l->animation, 0.0);
  ASSERT_EQ(r.messages.size(), 1u) << all(r.messages);
  EXPECT_NE(r.messages[0].message.find("stopped after 1 s, the time limit of one call"), std::string::npos) << all(r.messages);
}

TEST(Scripts, TheSandboxOffersNoHostAccess) {
  auto l = load(scripted("<field name='found' type='MFString' accessType='outputOnly'/>\n",
                         "function initialize() { var f = [];\n"
                         "  ['require', 'process', 'module', 'exports', 'XMLHttpRequest', 'fetch', 'setTimeout', 'load', 'readFile']\n"
                         "    .forEach(function (n) { if (typeof this[n] !== 'undefined') f.push(n); }, this);\n"
                         "  found = f; }"));
  AnimateResult r = animate(l->animation, 0.0);
  EXPECT_TRUE(r.messages.empty()) << all(r.messages);
  EXPECT_TRUE(std::get<std::vector<std::string>>(field(l->def<x3d::Script>("S"), "found").value).empty());
}

TEST(Scripts, ASyntaxErrorNamesItsLine) {
  auto l = load(scripted("", "function initialize() {\n  var x = ;\n}"));
  AnimateResult r = animate(l->animation, 0.0);
  ASSERT_EQ(r.messages.size(), 1u) << all(r.messages);
  EXPECT_EQ(r.messages[0].loc.line, 9) << all(r.messages);  // the CDATA's line 7, and code line 3
  EXPECT_NE(r.messages[0].message.find("SyntaxError"), std::string::npos) << all(r.messages);
}

TEST(Scripts, ClassicVrmlAndJsonWriteTheSameScript) {
  auto classic = loadText(
      "#X3D V4.0 utf8\n"
      "DEF T Transform {}\n"
      "DEF S Script {\n"
      "  initializeOnly SFNode t USE T\n"
      "  url \"ecmascript: function initialize() { t.translation = new SFVec3f(1, 2, 3); }\"\n"
      "}\n",
      "scripts.x3dv");
  animate(classic->animation, 0.0);
  EXPECT_EQ(classic->def<x3d::Transform>("T").translation, glm::vec3(1, 2, 3));
  auto json = loadText(R"({"X3D": {"@version": "4.0", "Scene": {"-children": [
      {"Transform": {"@DEF": "T"}},
      {"Script": {"@DEF": "S",
        "field": [{"@name": "t", "@type": "SFNode", "@accessType": "initializeOnly", "-children": [{"Transform": {"@USE": "T"}}]}],
        "#sourceCode": ["ecmascript:", "function initialize() {", "  t.translation = new SFVec3f(1, 2, 3);", "}"]}}]}}})",
                       "scripts.x3dj");
  animate(json->animation, 0.0);
  EXPECT_EQ(json->def<x3d::Transform>("T").translation, glm::vec3(1, 2, 3));
}

TEST(Scripts, AScriptWithoutCodeIsAWarningAndSendsNothing) {
  auto parsed = x3d::parseString(wrap("<Script DEF='S' url='\"http://example.com/a.js\" \"Missing.class\"'/>"), "s.x3d");
  std::string text = all(parsed.diagnostics);
  EXPECT_NE(text.find("<Script> has no code vkx3d can run: http://example.com/a.js"), std::string::npos) << text;
}

TEST(Scripts, BrowserAddRouteAndDeleteRouteJoinTheNodesOfSfNodeFields) {
  auto l = load(scripted(
      "<field name='clock' type='SFNode' accessType='initializeOnly'><TimeSensor USE='clock'/></field>"
      "<field name='mover' type='SFNode' accessType='initializeOnly'><PositionInterpolator USE='P'/></field>"
      "<field name='t' type='SFNode' accessType='initializeOnly'><Transform USE='T'/></field>"
      "<field name='set_fraction' type='SFFloat' accessType='inputOnly'/>\n",
      "function initialize() {\n"
      "  Browser.addRoute(clock, 'fraction_changed', mover, 'set_fraction');\n"
      "  Browser.addRoute(mover, 'value_changed', t, 'set_translation');\n"
      "}\n"
      "function set_fraction(f) { if (f > 0.5) Browser.deleteRoute(mover, 'value_changed', t, 'translation'); }",
      "<PositionInterpolator DEF='P' key='0 1' keyValue='0 0 0 10 0 0'/><Transform DEF='T'/>"
      "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='S' toField='set_fraction'/>"));
  auto& t = l->def<x3d::Transform>("T");
  AnimateResult r = animate(l->animation, 0.25);
  EXPECT_TRUE(r.messages.empty()) << all(r.messages);
  EXPECT_NEAR(t.translation.x, 2.5f, 1e-5f);
  EXPECT_TRUE(r.changed.count(&t));
  animate(l->animation, 0.75);  // deleted once past a half: the Transform stays where it was
  EXPECT_LT(t.translation.x, 5.2f);
  EXPECT_GT(t.translation.x, 4.9f);
  animate(l->animation, 0.0);  // back to the start: the added ROUTEs are gone, and made again
  EXPECT_EQ(l->animation.routes.size(), l->animation.fileRoutes + 2);
  EXPECT_FLOAT_EQ(t.translation.x, 0.0f);
}

// An SFNode of a prototype instance has the prototype's fields (Connectors.x3d of X_ITE's
// tests reads, routes and sets them): each reaches the body fields it is IS-connected to.
TEST(Scripts, AnSfNodeOfAPrototypeInstanceReadsSetsAndRoutesItsInterfaceFields) {
  auto l = load(
      "<ProtoDeclare name='Box'><ProtoInterface>"
      "<field name='place' type='SFVec3f' accessType='inputOutput' value='1 2 3'/>"
      "<field name='size' type='SFVec3f' accessType='inputOutput' value='1 1 1'/>"
      "<field name='scale' type='SFVec3f' accessType='inputOutput' value='1 1 1'/></ProtoInterface>"
      "<ProtoBody><Transform><IS><connect nodeField='translation' protoField='place'/>"
      "<connect nodeField='scale' protoField='scale'/></IS>"
      "<Shape><Box><IS><connect nodeField='size' protoField='size'/></IS></Box></Shape></Transform></ProtoBody></ProtoDeclare>\n" +
      scripted("<field name='box' type='SFNode' accessType='initializeOnly'><ProtoInstance USE='B' name='Box'/></field>"
               "<field name='self' type='SFNode' accessType='initializeOnly'><Script USE='S'/></field>"
               "<field name='set_place' type='SFVec3f' accessType='inputOnly'/>"
               "<field name='seen' type='SFVec3f' accessType='outputOnly'/>\n",
               "function initialize() {\n"
               "  seen = new SFVec3f(box.place.y, 1, 1);\n"
               "  box.size = new SFVec3f(4, 5, 6);\n"
               "  box.scale = new SFVec3f(box.scale.x + 1, 1, 1);\n"
               "  Browser.addRoute(box, 'place_changed', self, 'set_place');\n"
               "}\n"
               "function set_place(p) { seen = new SFVec3f(p.x, 1, 1); }",
               "<ProtoInstance DEF='B' name='Box'/><Transform DEF='seen'/>"
               "<PositionInterpolator DEF='P' key='0 1' keyValue='0 0 0 10 0 0'/>"
               "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='P' toField='set_fraction'/>"
               "<ROUTE fromNode='P' fromField='value_changed' toNode='B' toField='set_place'/>"
               "<ROUTE fromNode='S' fromField='seen' toNode='seen' toField='set_scale'/>"));
  auto& moved = l->def<x3d::Transform>("B");
  auto* box = dynamic_cast<x3d::Box*>(as<x3d::Shape>(*moved.children.at(0)).geometry.get());
  ASSERT_NE(box, nullptr);
  auto& seen = l->def<x3d::Transform>("seen");
  AnimateResult r = animate(l->animation, 0.0);
  EXPECT_TRUE(r.messages.empty()) << all(r.messages);
  EXPECT_FLOAT_EQ(seen.scale.x, 2.0f) << "box.place read the Transform's translation";
  EXPECT_EQ(box->size, glm::vec3(4, 5, 6)) << "box.size set the Box's size";
  EXPECT_EQ(moved.scale, glm::vec3(2, 1, 1)) << "a field of the same name as the body node's is that field";
  r = animate(l->animation, 0.5);  // the interpolator moves the instance; its place_changed goes on the script's ROUTE
  EXPECT_TRUE(r.messages.empty()) << all(r.messages);
  EXPECT_FLOAT_EQ(moved.translation.x, 5.0f);
  EXPECT_FLOAT_EQ(seen.scale.x, 5.0f) << "box.place_changed reached set_place";
}

TEST(Scripts, ABadRouteFromAScriptIsAWarning) {
  auto l = load(scripted(
      "<field name='t' type='SFNode' accessType='initializeOnly'><Transform USE='T'/></field>\n",
      "function initialize() { Browser.addRoute(t, 'translation_changed', t, 'set_scale'); Browser.addRoute(t, 'nothing', t, 'scale'); }",
      "<Transform DEF='T'/>"));
  AnimateResult r = animate(l->animation, 0.0);
  ASSERT_EQ(r.messages.size(), 1u) << all(r.messages);
  // The first is fine (same type); the second names the field.
  EXPECT_NE(r.messages[0].message.find("Browser.addRoute: <Transform> has no field 'nothing' that sends events"), std::string::npos)
      << all(r.messages);
}

TEST(Scripts, FieldsOfTheScriptOnlyTypesHoldTheirValues) {
  auto l = load(scripted(
      "<field name='c' type='SFColorRGBA' accessType='inputOutput' value='0.1 0.2 0.3 0.4'/>"
      "<field name='d' type='SFDouble' accessType='initializeOnly' value='2.5'/>"
      "<field name='v' type='SFVec3d' accessType='outputOnly'/>"
      "<field name='w' type='MFVec4f' accessType='outputOnly'/>\n",
      "function initialize() { v = new SFVec3d(d, c.a, c.r); w = new MFVec4f(new SFVec4f(1, 2, 3, 4)); c.a = 1; }"));
  animate(l->animation, 0.0);
  auto& s = l->def<x3d::Script>("S");
  EXPECT_EQ(std::get<glm::vec3>(field(s, "v").value), glm::vec3(2.5f, 0.4f, 0.1f));
  EXPECT_EQ(std::get<std::vector<glm::vec4>>(field(s, "w").value), (std::vector<glm::vec4>{{1, 2, 3, 4}}));
  EXPECT_FLOAT_EQ(std::get<glm::vec4>(field(s, "c").value).w, 1.0f);
}

TEST(Scripts, MfArraysGrowWithDefaultElements) {
  auto l = load(scripted("<field name='out' type='MFVec3f' accessType='outputOnly'/>\n",
                         "function initialize() { var a = new MFVec3f(); a[2][1] = 5; a[3] = new SFVec3f(1, 1, 1); out = a; }"));
  animate(l->animation, 0.0);
  EXPECT_EQ(std::get<std::vector<glm::vec3>>(field(l->def<x3d::Script>("S"), "out").value),
            (std::vector<glm::vec3>{{0, 0, 0}, {0, 0, 0}, {0, 5, 0}, {1, 1, 1}}));
}

TEST(Scripts, NodeFieldsAreSetAndAddChildrenRemoveChildrenChangeTheGraph) {
  auto l = load(scripted(
      "<field name='g' type='SFNode' accessType='initializeOnly'><Group USE='G'/></field>"
      "<field name='spare' type='SFNode' accessType='initializeOnly'><Shape DEF='spareShape'><Box/></Shape></field>\n",
      "function initialize() {\n"
      "  var made = Browser.createX3DFromString(\"<Transform DEF='made' translation='1 2 3'><Shape><Sphere/></Shape></Transform>\");\n"
      "  g.addChildren = made.rootNodes;\n"
      "  g.addChildren = new MFNode(spare);\n"
      "  g.removeChildren = new MFNode(g.children[0]);\n"
      "  var vrml = Browser.createVrmlFromString('Group { children Shape { geometry Cone {} } }');\n"
      "  g.children[0].children = vrml;\n"
      "}",
      "<Group DEF='G'><Shape><Box/></Shape></Group>"));
  AnimateResult r = animate(l->animation, 0.0);
  EXPECT_TRUE(r.messages.empty()) << all(r.messages);
  auto& g = l->def<x3d::Group>("G");
  ASSERT_EQ(g.children.size(), 2u);  // the Box removed; the Transform and the spare Shape added
  EXPECT_EQ(g.children[0]->typeName, "Transform");
  auto& made = static_cast<x3d::Transform&>(*g.children[0]);
  EXPECT_EQ(made.translation, glm::vec3(1, 2, 3));
  ASSERT_EQ(made.children.size(), 1u);  // its Shape replaced by the VRML Group
  EXPECT_EQ(made.children[0]->typeName, "Group");
  EXPECT_EQ(g.children[1]->typeName, "Shape");
  EXPECT_TRUE(r.changed.count(&g));
  animate(l->animation, 1.0 / 60.0);  // on from there: initialize does not run again
  EXPECT_EQ(g.children.size(), 2u);
}

TEST(Scripts, ANodeFieldThatWouldMakeACycleOrTheWrongTypeIsRefused) {
  auto l = load(scripted(
      "<field name='g' type='SFNode' accessType='initializeOnly'><Group USE='G'/></field>"
      "<field name='m' type='SFNode' accessType='initializeOnly'><Material USE='M'/></field>\n",
      "function initialize() {\n"
      "  try { g.children = new MFNode(g); } catch (e) { Browser.println(e.message); }\n"
      "  try { g.children[0].appearance = m; } catch (e) { Browser.println(e.message); }\n"
      "}",
      "<Group DEF='G'><Shape><Appearance><Material DEF='M'/></Appearance><Box/></Shape></Group>"));
  AnimateResult r = animate(l->animation, 0.0);
  EXPECT_TRUE(r.messages.empty()) << all(r.messages);
  EXPECT_EQ(l->printed,
            "field 'children' of <Group>: a node cannot hold itself (a cycle)\n"
            "field 'appearance' of <Shape> cannot hold a <Material>\n");
  EXPECT_EQ(l->def<x3d::Group>("G").children.size(), 1u);
}

TEST(Scripts, AGraphMadeDeeperThanTheParsersLimitIsPutBack) {
  auto l = load(scripted("<field name='g' type='SFNode' accessType='initializeOnly'><Group USE='G'/></field>\n",
                         "function initialize() {\n"
                         "  var text = 'Group {}';\n"
                         "  for (var k = 0; k < 29; ++k) text = 'Group { children ' + text + ' }';\n"
                         "  var at = g;\n"
                         "  for (var i = 0; i < 40; ++i) {  // 40 chains of 30 Groups, each hung below the last\n"
                         "    var chain = Browser.createVrmlFromString(text)[0];\n"
                         "    at.children = new MFNode(chain);\n"
                         "    for (at = chain; at.children.length; at = at.children[0]) {}\n"
                         "  }\n"
                         "}",
                         "<Group DEF='G'/>"));
  l->animation.scripts->limits.seconds = 60;  // about the depth, not the time (ThreadSanitizer is slow)
  AnimateResult r = animate(l->animation, 0.0);
  ASSERT_EQ(r.messages.size(), 1u) << all(r.messages);
  EXPECT_NE(r.messages[0].message.find("deeper than 1000 levels; they are put back"), std::string::npos) << all(r.messages);
  EXPECT_TRUE(l->def<x3d::Group>("G").children.empty());
}

TEST(Scripts, AScriptInsideTheNodeItMovesHoldsItWithoutACycle) {
  // The Transform holds the Script, the Script's field holds the Transform (and itself): the
  // file is valid, and the graph must free (ASan's leak check) and draw as any other.
  auto l = load("<Transform DEF='T'><Shape><Box/></Shape>\n<Script DEF='S'>"
                "<field name='t' type='SFNode' accessType='initializeOnly'><Transform USE='T'/></field>"
                "<field name='self' type='SFNode' accessType='initializeOnly'><Script USE='S'/></field>\n"
                "<![CDATA[\nfunction initialize() { t.translation = new SFVec3f(1, 2, 3); Browser.println(t.children.length, self.getNodeName()); }\n]]>"
                "</Script></Transform>");
  AnimateResult r = animate(l->animation, 0.0);
  EXPECT_TRUE(r.messages.empty()) << all(r.messages);
  EXPECT_EQ(l->def<x3d::Transform>("T").translation, glm::vec3(1, 2, 3));
  EXPECT_EQ(l->printed, "2 S\n");
}
