// Inline: urls relative to the including file and tried in order, load FALSE, cycles, DEF
// namespaces, IMPORT/EXPORT (USE and ROUTE), problems reported with the inlined file's name.
#include <gtest/gtest.h>

#include <fstream>

#include "scene/animation.h"
#include "scene/flatten.h"
#include "test_support.h"
#include "x3d/nodes_grouping.h"
#include "x3d/parser.h"

namespace {

using testing_support::allDiagnostics;
using testing_support::Flattened;
using testing_support::flattenXml;
using testing_support::x3dDocument;

namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

struct Loaded {
  x3d::ParseResult parsed;
  scene::DrawList list;
};

Loaded load(const fs::path& path) {
  Loaded l{x3d::parseFile(path.string()), {}};
  l.list = scene::flatten(l.parsed.scene, {}, l.parsed.diagnostics);
  return l;
}

TEST(Inline, UrlsAreRelativeToTheIncludingFileAndTriedInOrder) {
  fs::path dir = testing_support::testTempDir("inline_relative");
  write(dir / "parts/box.x3d", x3dDocument("<Shape><Box/></Shape>"));
  // parts/nested.x3d includes box.x3d relative to parts/, not to the main file.
  write(dir / "parts/nested.x3d", x3dDocument("<Transform translation='1 0 0'><Inline url='\"box.x3d\"'/></Transform>"));
  write(dir / "main.x3d", x3dDocument("<Inline url='\"parts/none.x3d\" \"https://x.org/a.x3d\" \"parts/nested.x3d\"'/>"));
  Loaded l = load(dir / "main.x3d");
  EXPECT_TRUE(l.parsed.diagnostics.items.empty()) << allDiagnostics(l.parsed.diagnostics);
  ASSERT_EQ(l.list.draws.size(), 1u);
  EXPECT_FLOAT_EQ(l.list.draws[0].worldFromLocal[3].x, 1.0f);
}

TEST(Inline, LoadFalseDrawsNothingAndAMissingFileWarns) {
  fs::path dir = testing_support::testTempDir("inline_load");
  write(dir / "box.x3d", x3dDocument("<Shape><Box/></Shape>"));
  write(dir / "main.x3d", x3dDocument("<Inline load='false' url='\"box.x3d\"'/>\n<Inline url='\"gone.x3d\"'/>"));
  Loaded l = load(dir / "main.x3d");
  EXPECT_TRUE(l.list.draws.empty());
  ASSERT_EQ(l.parsed.diagnostics.items.size(), 1u) << allDiagnostics(l.parsed.diagnostics);
  EXPECT_EQ(l.parsed.diagnostics.items[0].loc.line, 5);
  EXPECT_NE(l.parsed.diagnostics.items[0].message.find("gone.x3d (no such file)"), std::string::npos);
}

TEST(Inline, ACycleIsRefusedWithItsChainNamed) {
  fs::path dir = testing_support::testTempDir("inline_cycle");
  write(dir / "a.x3d", x3dDocument("<Shape><Box/></Shape><Inline url='\"b.x3d\"'/>"));
  write(dir / "b.x3d", x3dDocument("<Shape><Sphere/></Shape><Inline url='\"a.x3d\"'/>"));
  Loaded l = load(dir / "a.x3d");
  EXPECT_TRUE(l.parsed.ok());
  EXPECT_EQ(l.list.draws.size(), 2u) << "a's box and b's sphere; a again is refused";
  ASSERT_EQ(l.parsed.diagnostics.items.size(), 1u) << allDiagnostics(l.parsed.diagnostics);
  const x3d::Diagnostic& d = l.parsed.diagnostics.items[0];
  EXPECT_EQ(d.loc.file, (dir / "b.x3d").string());
  EXPECT_NE(d.message.find("Inline cycle: a.x3d -> b.x3d -> a.x3d"), std::string::npos) << d.message;
  // A file that includes itself directly.
  write(dir / "self.x3d", x3dDocument("<Inline url='\"self.x3d\"'/>"));
  EXPECT_NE(allDiagnostics(load(dir / "self.x3d").parsed.diagnostics).find("self.x3d -> self.x3d"), std::string::npos);
}

TEST(Inline, DefNamesAreItsOwnAndExportImportShareThem) {
  fs::path dir = testing_support::testTempDir("inline_export");
  write(dir / "part.x3d",
        x3dDocument("<Shape><Appearance><Material DEF='m' diffuseColor='1 0 0'/></Appearance><Box DEF='b'/></Shape>"
             "<Transform DEF='t'><Shape><Sphere/></Shape></Transform>"
             "<EXPORT localDEF='m' AS='paint'/><EXPORT localDEF='t'/>"));
  write(dir / "main.x3d",
        x3dDocument("<Inline DEF='I' url='\"part.x3d\"'/>\n"
             "<IMPORT inlineDEF='I' importedDEF='paint' AS='red'/>\n"
             "<IMPORT inlineDEF='I' importedDEF='t'/>\n"
             "<Shape><Appearance><Material USE='red'/></Appearance><Box DEF='b' size='3 3 3'/></Shape>\n"
             "<TimeSensor DEF='clock' loop='true'/>\n"
             "<PositionInterpolator DEF='move' key='0 1' keyValue='0 0 0 4 0 0'/>\n"
             "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='move' toField='set_fraction'/>\n"
             "<ROUTE fromNode='move' fromField='value_changed' toNode='t' toField='set_translation'/>\n"
             "<IMPORT inlineDEF='I' importedDEF='m'/>"));
  Loaded l = load(dir / "main.x3d");
  ASSERT_EQ(l.list.draws.size(), 3u);
  EXPECT_EQ(l.list.draws[2].material->diffuseColor, glm::vec3(1, 0, 0)) << "the IMPORTed Material";
  // The two files' "b" are different boxes.
  EXPECT_NE(l.list.draws[0].mesh, l.list.draws[2].mesh);
  // Only what is EXPORTed can be IMPORTed.
  ASSERT_EQ(l.parsed.diagnostics.items.size(), 1u) << allDiagnostics(l.parsed.diagnostics);
  EXPECT_EQ(l.parsed.diagnostics.items[0].loc.line, 12);
  EXPECT_NE(l.parsed.diagnostics.items[0].message.find("EXPORTs no 'm'"), std::string::npos);
  // A ROUTE in the main file moves the IMPORTed Transform.
  x3d::Diagnostics d;
  scene::Animation a = scene::prepareAnimation(l.parsed.scene, d);
  EXPECT_TRUE(d.items.empty()) << allDiagnostics(d);
  scene::animate(a, 0.5);
  auto list = scene::flatten(l.parsed.scene, {}, d);
  EXPECT_FLOAT_EQ(list.draws[1].worldFromLocal[3].x, 2.0f);
}

TEST(Inline, ProblemsInTheInlinedFileNameThatFileAndLine) {
  fs::path dir = testing_support::testTempDir("inline_errors");
  write(dir / "warn.x3d", x3dDocument("<Shape>\n<Box sise='1 1 1'/>\n</Shape>\n<ROUTE fromNode='a' fromField='b' toNode='c' toField='d'/>"));
  write(dir / "broken.x3d", "<?xml version='1.0'?>\n<X3D>\n<Scene>\n<Shape>\n");
  write(dir / "main.x3d", x3dDocument("<Inline url='\"warn.x3d\"'/>\n<Inline url='\"broken.x3d\"'/>\n<Shape><Sphere/></Shape>"));
  Loaded l = load(dir / "main.x3d");
  EXPECT_TRUE(l.parsed.ok()) << "an unusable Inline is a warning: the rest renders";
  EXPECT_EQ(l.list.draws.size(), 2u);
  std::string text = allDiagnostics(l.parsed.diagnostics);
  const std::string warn = (dir / "warn.x3d").string(), broken = (dir / "broken.x3d").string();
  EXPECT_NE(text.find(warn + ":5: warning: unknown field 'sise' of <Box>"), std::string::npos) << text;
  EXPECT_NE(text.find(warn + ":7: warning: ROUTE fromNode 'a' names no DEF in this file"), std::string::npos) << text;
  EXPECT_NE(text.find(broken + ":"), std::string::npos) << text;
  EXPECT_NE(text.find(": warning: malformed XML"), std::string::npos) << text;
  EXPECT_NE(text.find(":5: warning: Inline: '" + broken + "' is not a scene vkx3d can read"), std::string::npos) << text;
}

TEST(Inline, LimitsHoldAcrossInlines) {
  fs::path dir = testing_support::testTempDir("inline_limits");
  // Each level inlines the one below twice: 2^20 boxes from 21 small files.
  write(dir / "l0.x3d", x3dDocument("<Shape><Box/></Shape>"));
  for (int i = 1; i <= 20; ++i)
    write(dir / ("l" + std::to_string(i) + ".x3d"),
          x3dDocument("<Inline url='\"l" + std::to_string(i - 1) + ".x3d\"'/><Inline url='\"l" + std::to_string(i - 1) + ".x3d\"'/>"));
  x3d::ParseResult parsed = x3d::parseFile((dir / "l20.x3d").string());
  ASSERT_TRUE(parsed.ok()) << "each file is parsed once";
  auto list = scene::flatten(parsed.scene, {.maxTriangles = 1000}, parsed.diagnostics);
  EXPECT_FALSE(parsed.ok());
  EXPECT_NE(allDiagnostics(parsed.diagnostics).find("the limit is --max-triangles"), std::string::npos);
}

}  // namespace

// The acceptance chain, on the bundled pair (its picture is a conformance case): a
// scene Inlines another, whose ProtoInstances hold a Text fed through IS.
TEST(Inline, AnInlinedPrototypeHoldsAText) {
  Loaded l = load(fs::path(VKX3D_SOURCE_DIR) / "scenes/inline_proto.x3d");
  EXPECT_TRUE(l.parsed.diagnostics.items.empty()) << allDiagnostics(l.parsed.diagnostics);
  std::vector<size_t> texts, plates;
  for (size_t i = 0; i < l.list.draws.size(); ++i)
    (l.list.origins[i].nodeType == "Text" ? texts : plates).push_back(i);
  ASSERT_EQ(texts.size(), 2u);
  ASSERT_EQ(plates.size(), 2u);
  // Each instance's tint reached its plate's Material through IS, and its words its Text.
  ASSERT_TRUE(l.list.draws[plates[0]].material && l.list.draws[plates[1]].material);
  EXPECT_FLOAT_EQ(l.list.draws[plates[0]].material->diffuseColor.b, 0.9f);
  EXPECT_FLOAT_EQ(l.list.draws[plates[1]].material->diffuseColor.r, 0.8f);
  const scene::Mesh& inlineWord = l.list.meshes[l.list.draws[texts[0]].mesh];
  const scene::Mesh& protoText = l.list.meshes[l.list.draws[texts[1]].mesh];
  EXPECT_GT(inlineWord.indices.size(), 100u);
  // "Proto Text" (10 characters) is wider than "Inline" (6), both centred by justify MIDDLE.
  float inlineWidth = inlineWord.bounds.max.x - inlineWord.bounds.min.x;
  float protoWidth = protoText.bounds.max.x - protoText.bounds.min.x;
  EXPECT_GT(protoWidth, 1.4f * inlineWidth);
  EXPECT_NEAR(protoText.bounds.center().x, 0.0f, 0.05f);
}

// An inlined file's urls (textures, font files) are relative to that file, not to the main one.
TEST(Inline, TexturesAreRelativeToTheInlinedFile) {
  fs::path dir = testing_support::testTempDir("inline_texture");
  fs::create_directories(dir / "parts");
  fs::copy_file(fs::path(VKX3D_SOURCE_DIR) / "scenes/textures/checker.png", dir / "parts/checker.png",
                fs::copy_options::overwrite_existing);
  write(dir / "parts/tex.x3d",
        x3dDocument("<Shape><Appearance><ImageTexture url='\"checker.png\"'/></Appearance><Box/></Shape>"));
  write(dir / "main.x3d", x3dDocument("<Inline url='\"parts/tex.x3d\"'/>"));
  Loaded l = load(dir / "main.x3d");
  EXPECT_TRUE(l.parsed.diagnostics.items.empty()) << allDiagnostics(l.parsed.diagnostics);
  ASSERT_EQ(l.list.draws.size(), 1u);
  EXPECT_GE(l.list.draws[0].texture, 0);
}

// Messages name an inlined file as the main file was named: relative to the working folder.
TEST(Inline, MessagesNameTheInlinedFileAsTheMainFileIsNamed) {
  fs::path dir = testing_support::testTempDir("inline_names");
  write(dir / "b.x3d", x3dDocument("<Bar/>"));
  write(dir / "a.x3d", x3dDocument("<Inline url='\"b.x3d\"'/>"));
  fs::path cwd = fs::current_path();
  fs::current_path(dir.parent_path());
  x3d::ParseResult relative = x3d::parseFile((dir.filename() / "a.x3d").string());
  fs::current_path(cwd);
  ASSERT_EQ(relative.diagnostics.items.size(), 1u) << allDiagnostics(relative.diagnostics);
  EXPECT_EQ(relative.diagnostics.items[0].loc.file, (dir.filename() / "b.x3d").string());
  x3d::ParseResult absolute = x3d::parseFile((dir / "a.x3d").string());
  ASSERT_EQ(absolute.diagnostics.items.size(), 1u);
  EXPECT_EQ(absolute.diagnostics.items[0].loc.file,
            fs::weakly_canonical(dir / "b.x3d").string());
}

// The front end is picked by the included file's bytes: a gzip-compressed X3D file (here
// named .x3dz, and one named .x3d) inlines like the plain one, its prototypes too; so does a
// ClassicVRML file; a VRML 1.0 file is refused with a warning that names it.
TEST(Inline, TheIncludedFilesBytesPickItsFrontEnd) {
  fs::path dir = testing_support::testTempDir("inline_encodings");
  auto gzip = testing_support::gzipCompressed;
  write(dir / "box.x3dz", gzip(x3dDocument("<Transform translation='2 0 0'><Shape><Box/></Shape></Transform>")));
  write(dir / "protos.x3d",
        gzip(x3dDocument("<ProtoDeclare name='Ball'><ProtoBody><Shape><Sphere/></Shape></ProtoBody></ProtoDeclare>")));
  write(dir / "classic.x3dv", "#X3D V3.3 utf8\nShape { geometry Cone {} }\n");
  write(dir / "old.wrl", "#VRML V1.0 ascii\nCube {}\n");
  write(dir / "main.x3d",
        x3dDocument("<ExternProtoDeclare name='Ball' url='\"protos.x3d#Ball\"'/>\n"
                    "<Inline url='\"box.x3dz\"'/>\n<ProtoInstance name='Ball'/>\n<Inline url='\"classic.x3dv\"'/>\n"
                    "<Inline url='\"old.wrl\"'/>"));
  Loaded l = load(dir / "main.x3d");
  ASSERT_TRUE(l.parsed.ok()) << allDiagnostics(l.parsed.diagnostics);
  ASSERT_EQ(l.list.draws.size(), 3u) << "the box, the ball and the classic file's cone; nothing of VRML 1.0";
  EXPECT_FLOAT_EQ(l.list.draws[0].worldFromLocal[3].x, 2.0f);
  const std::string text = allDiagnostics(l.parsed.diagnostics);
  EXPECT_NE(text.find((dir / "old.wrl").string() + ":1: warning: this file is VRML 1.0, which neither X3D nor vkx3d reads"),
            std::string::npos) << text;
  EXPECT_NE(text.find("Inline: '" + (dir / "old.wrl").string() + "' is not a scene vkx3d can read"),
            std::string::npos) << text;
}
