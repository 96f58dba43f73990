// The glTF front end (x3d/gltf_front_end.cpp) on glTF files written here: what each glTF
// object becomes in the scene, and what broken files get (a warning or an error naming the
// JSON path, never a crash). The Khronos sample models against X_ITE's pictures are in
// gltf_conformance_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "base/data_url.h"
#include "image/png.h"
#include "scene/animation.h"
#include "scene/flatten.h"
#include "test_support.h"
#include "x3d/nodes_grouping.h"
#include "x3d/parser.h"

using testing_support::allDiagnostics;

namespace {

namespace fs = std::filesystem;

// Little-endian bytes of `values`, as a glTF buffer holds them.
template <typename T>
std::string bytesOf(const std::vector<T>& values) {
  std::string out(values.size() * sizeof(T), '\0');
  std::memcpy(out.data(), values.data(), out.size());
  return out;
}

std::string dataUri(const std::string& bytes) {
  return base::encodeDataUrl("application/octet-stream", reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

// One triangle (3 float positions, then 3 unsigned short indices and 2 bytes of padding) in
// a data: uri, with `accessors` and `extra` (more top-level JSON) spliced in.
std::string triangleGltf(const std::string& primitive = R"("attributes": {"POSITION": 0}, "indices": 1)",
                         const std::string& accessors = R"(
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})",
                         const std::string& extra = "", const std::string& node = R"("mesh": 0)",
                         const std::string& moreBuffers = "", const std::string& moreViews = "") {
  std::string buffer = bytesOf<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}) + bytesOf<uint16_t>({0, 1, 2, 7});  // 7: padding
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{)" + node + R"(}],
    "meshes": [{"name": "tri", "primitives": [{)" + primitive + R"(}]}],
    "buffers": [{"byteLength": 44, "uri": ")" + dataUri(buffer) + R"("})" + moreBuffers + R"(],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 8})" +
         moreViews + R"(],
    "accessors": [)" + accessors + "]" + extra + "}";
}

struct Flat {
  x3d::ParseResult parsed;
  scene::DrawList list;
};

Flat flattened(const std::string& text, double time = -1) {
  Flat f{x3d::parseString(text, "model.gltf"), {}};
  if (time >= 0) {
    scene::Animation animation = scene::prepareAnimation(f.parsed.scene, f.parsed.diagnostics);
    scene::animate(animation, time);
  }
  f.list = scene::flatten(f.parsed.scene, {}, f.parsed.diagnostics);
  return f;
}

TEST(Gltf, ATriangleBecomesAShapeWithItsPositionsAndIndices) {
  Flat f = flattened(triangleGltf());
  ASSERT_TRUE(f.parsed.ok()) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 1u);
  const scene::Mesh& mesh = f.list.meshes[f.list.draws[0].mesh];
  EXPECT_EQ(mesh.indices.size(), 3u);
  EXPECT_EQ(mesh.bounds.min, glm::vec3(0.0f));
  EXPECT_EQ(mesh.bounds.max, glm::vec3(1.0f, 1.0f, 0.0f));
  // glTF's default material is metallic 1, roughness 1 (glTF 3.9.6), not X_ITE's metallic 0.
  ASSERT_TRUE(f.list.draws[0].material);
  EXPECT_EQ(f.list.draws[0].material->model, scene::MaterialModel::Physical);
  EXPECT_EQ(f.list.draws[0].material->metallic, 1.0f);
  EXPECT_EQ(f.list.draws[0].material->roughness, 1.0f);
}

// `vkx3d model.glb` without a camera: framed by its bounds from X3D's default direction.
TEST(Gltf, AModelWithoutACameraIsFramedByItsBounds) {
  Flat f = flattened(triangleGltf());
  ASSERT_EQ(f.list.draws.size(), 1u);
  const glm::vec3 centre(0.5f, 0.5f, 0.0f);
  const float radius = std::sqrt(2.0f) / 2.0f;
  const glm::vec3 eye = f.list.camera.position();
  EXPECT_NEAR(eye.x, centre.x, 1e-5f);
  EXPECT_NEAR(eye.y, centre.y, 1e-5f);
  // The sphere around the box just fits the field of view (pi/4 by default).
  EXPECT_NEAR(radius / (eye.z - centre.z), std::sin(f.list.camera.fieldOfView / 2), 1e-5f);
  EXPECT_LT(f.list.camera.zNear, eye.z - radius);
  // Inlined, it is not: the including scene's Viewpoint (or X3D's default) stays.
  const fs::path dir = fs::temp_directory_path() / "vkx3d_gltf_test";
  fs::create_directories(dir);
  std::ofstream(dir / "tri.gltf") << triangleGltf();
  std::ofstream(dir / "inlined.x3d") << "<X3D profile='Full' version='4.0'><Scene><Inline url='\"tri.gltf\"'/></Scene></X3D>";
  x3d::ParseResult inlined = x3d::parseFile((dir / "inlined.x3d").string());
  scene::DrawList list = scene::flatten(inlined.scene, {}, inlined.diagnostics);
  EXPECT_EQ(list.camera.position(), glm::vec3(0, 0, 10));
  // --view-all frames any scene so, from its bound Viewpoint's direction.
  scene::DrawList all = scene::flatten(inlined.scene, {.viewAll = true}, inlined.diagnostics);
  EXPECT_NEAR(all.camera.position().z, radius / std::sin(all.camera.fieldOfView / 2), 1e-5f);
}

TEST(Gltf, NodeTransformsAndMaterialsMapOntoX3d) {
  Flat f = flattened(triangleGltf(R"("attributes": {"POSITION": 0}, "indices": 1, "material": 0)",
                                  R"(
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})",
                                  R"(, "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 0.5],
        "metallicFactor": 0.2, "roughnessFactor": 0.7}, "emissiveFactor": [0.1, 0.2, 0.3], "alphaMode": "BLEND",
        "doubleSided": true}])",
                                  R"("mesh": 0, "translation": [1, 2, 3], "scale": [2, 2, 2])"));
  ASSERT_TRUE(f.parsed.ok()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 1u);
  const scene::Draw& d = f.list.draws[0];
  ASSERT_TRUE(d.material);
  EXPECT_EQ(d.material->model, scene::MaterialModel::Physical);
  EXPECT_EQ(d.material->diffuseColor, glm::vec3(0.5f, 0.25f, 1.0f));  // baseColor
  EXPECT_FLOAT_EQ(d.material->metallic, 0.2f);
  EXPECT_FLOAT_EQ(d.material->roughness, 0.7f);
  EXPECT_FLOAT_EQ(d.material->transparency, 0.5f);  // 1 - alpha
  EXPECT_EQ(d.material->emissiveColor, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_FALSE(d.solid);  // doubleSided
  EXPECT_EQ(glm::vec3(d.worldFromLocal[3]), glm::vec3(1, 2, 3));
  EXPECT_EQ(d.worldFromLocal[0][0], 2.0f);
}

TEST(Gltf, AnAnimationIsATimerThatWaitsToBeStartedAndIsExported) {
  // Three keys, STEP: the translation jumps from 0 to 5 at t = 1 (and to 9 at 2, the end of the
  // cycle), once something starts the timer.
  std::string times = bytesOf<float>({0, 1, 2}), values = bytesOf<float>({0, 0, 0, 5, 0, 0, 9, 0, 0});
  std::string animated = triangleGltf(
      R"("attributes": {"POSITION": 0}, "indices": 1)", R"(
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
      {"bufferView": 2, "componentType": 5126, "count": 3, "type": "SCALAR"},
      {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC3"})",
      R"(, "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
          "samplers": [{"input": 2, "output": 3, "interpolation": "STEP"}]}])",
      R"("mesh": 0)", R"(, {"byteLength": 48, "uri": ")" + dataUri(times + values) + R"("})",
      R"(, {"buffer": 1, "byteOffset": 0, "byteLength": 12}, {"buffer": 1, "byteOffset": 12, "byteLength": 36})");
  const fs::path dir = fs::temp_directory_path() / "vkx3d_gltf_test";
  fs::create_directories(dir);
  std::ofstream(dir / "animated.gltf") << animated;
  // Played, as X3D content written for X_ITE plays it: IMPORT Timer1, set its loop TRUE.
  std::ofstream(dir / "play.x3d") << R"(<X3D profile='Full' version='4.0'><Scene>
    <Inline DEF='Model' url='"animated.gltf"'/>
    <TimeSensor DEF='Clock' loop='true'/><BooleanTrigger DEF='Start'/>
    <ROUTE fromNode='Clock' fromField='time' toNode='Start' toField='set_triggerTime'/>
    <IMPORT inlineDEF='Model' importedDEF='Timer1' AS='Timer1'/>
    <ROUTE fromNode='Start' fromField='triggerTrue' toNode='Timer1' toField='set_loop'/>
  </Scene></X3D>)";
  std::ofstream(dir / "still.x3d") << R"(<X3D profile='Full' version='4.0'><Scene>
    <Inline url='"animated.gltf"'/></Scene></X3D>)";
  auto translationAt = [&](const char* file, double t) {
    x3d::ParseResult parsed = x3d::parseFile((dir / file).string());
    EXPECT_TRUE(parsed.ok()) << allDiagnostics(parsed.diagnostics);
    scene::Animation animation = scene::prepareAnimation(parsed.scene, parsed.diagnostics);
    scene::animate(animation, t);
    scene::DrawList list = scene::flatten(parsed.scene, {}, parsed.diagnostics);
    EXPECT_EQ(list.draws.size(), 1u) << allDiagnostics(parsed.diagnostics);
    return list.draws.empty() ? -1.0f : list.draws[0].worldFromLocal[3].x;
  };
  EXPECT_EQ(translationAt("still.x3d", 1.5), 0.0f);  // nothing starts it: the rest pose
  EXPECT_EQ(translationAt("play.x3d", 0.5), 0.0f);   // STEP: still the first key
  EXPECT_EQ(translationAt("play.x3d", 1.5), 5.0f);   // jumped at t = 1 (fraction 0.75 of the cycle of 2)
}

// A named glTF node can be IMPORTed from the Inline by its DEF name (X_ITE's sanitized name)
// and routed to.
TEST(Gltf, NamedNodesAreExportedByTheirDefNames) {
  const fs::path dir = fs::temp_directory_path() / "vkx3d_gltf_test";
  fs::create_directories(dir);
  std::ofstream(dir / "named.gltf") << triangleGltf(R"("attributes": {"POSITION": 0}, "indices": 1)", R"(
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})", "", R"("mesh": 0, "name": "my_node 1")");
  std::ofstream(dir / "moves.x3d") << R"(<X3D profile='Full' version='4.0'><Scene>
    <Inline DEF='Model' url='"named.gltf"'/>
    <IMPORT inlineDEF='Model' importedDEF='my-node-1' AS='Part'/>
    <TimeSensor DEF='Clock' cycleInterval='2'/>
    <PositionInterpolator DEF='Move' key='0 1' keyValue='0 0 0 4 0 0'/>
    <ROUTE fromNode='Clock' fromField='fraction_changed' toNode='Move' toField='set_fraction'/>
    <ROUTE fromNode='Move' fromField='value_changed' toNode='Part' toField='set_translation'/>
  </Scene></X3D>)";
  x3d::ParseResult parsed = x3d::parseFile((dir / "moves.x3d").string());
  ASSERT_TRUE(parsed.ok()) << allDiagnostics(parsed.diagnostics);
  EXPECT_TRUE(parsed.diagnostics.items.empty()) << allDiagnostics(parsed.diagnostics);
  scene::Animation animation = scene::prepareAnimation(parsed.scene, parsed.diagnostics);
  scene::animate(animation, 1.0);
  scene::DrawList list = scene::flatten(parsed.scene, {}, parsed.diagnostics);
  ASSERT_EQ(list.draws.size(), 1u);
  EXPECT_FLOAT_EQ(list.draws[0].worldFromLocal[3].x, 2.0f);  // half way at t = 1 of 2
}

// glTF 3.5: several scenes are the choices of a Switch EXPORTed as "Scenes", whichChoice the
// file's `scene`; a node that two scenes hold is USEd by the later one.
TEST(Gltf, SeveralScenesAreASwitchThatContentCanImport) {
  std::string text = triangleGltf();
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace(R"("scene": 0, "scenes": [{"nodes": [0]}])",
          R"("scene": 1, "scenes": [{"name": "first", "nodes": [0, 2]}, {"nodes": [1, 2]}])");
  replace(R"("nodes": [{"mesh": 0}])", R"("nodes": [{"mesh": 0, "name": "A", "translation": [1, 0, 0]},
      {"mesh": 0, "translation": [0, 5, 0]}, {"mesh": 0, "translation": [0, 0, -3]}])");
  Flat f = flattened(text);
  ASSERT_TRUE(f.parsed.ok()) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  auto translations = [](const scene::DrawList& list) {
    std::vector<glm::vec3> out;
    for (const scene::Draw& d : list.draws) out.push_back(glm::vec3(d.worldFromLocal[3]));
    return out;
  };
  EXPECT_EQ(translations(f.list), (std::vector<glm::vec3>{{0, 5, 0}, {0, 0, -3}}));  // scene 1
  auto it = f.parsed.scene.defs.find("Scenes");
  ASSERT_NE(it, f.parsed.scene.defs.end());
  auto& choices = dynamic_cast<x3d::Switch&>(*it->second);
  EXPECT_EQ(choices.whichChoice, 1);
  EXPECT_NE(f.parsed.scene.defs.find("first"), f.parsed.scene.defs.end());   // scene 0's Group
  EXPECT_NE(f.parsed.scene.defs.find("Scene1"), f.parsed.scene.defs.end());  // unnamed scene 1's
  choices.whichChoice = 0;
  scene::DrawList first = scene::flatten(f.parsed.scene, {}, f.parsed.diagnostics);
  EXPECT_EQ(translations(first), (std::vector<glm::vec3>{{1, 0, 0}, {0, 0, -3}}));

  // Inlined: content IMPORTs the Switch and chooses a scene.
  const fs::path dir = fs::temp_directory_path() / "vkx3d_gltf_test";
  fs::create_directories(dir);
  std::ofstream(dir / "scenes.gltf") << text;
  std::ofstream(dir / "chooses.x3d") << R"(<X3D profile='Full' version='4.0'><Scene>
    <Inline DEF='Model' url='"scenes.gltf"'/>
    <IMPORT inlineDEF='Model' importedDEF='Scenes' AS='Scenes'/>
    <TimeSensor DEF='Clock' loop='true'/>
    <IntegerTrigger DEF='Choose' integerKey='0'/>
    <ROUTE fromNode='Clock' fromField='isActive' toNode='Choose' toField='set_boolean'/>
    <ROUTE fromNode='Choose' fromField='triggerValue' toNode='Scenes' toField='set_whichChoice'/>
  </Scene></X3D>)";
  x3d::ParseResult parsed = x3d::parseFile((dir / "chooses.x3d").string());
  ASSERT_TRUE(parsed.ok()) << allDiagnostics(parsed.diagnostics);
  EXPECT_TRUE(parsed.diagnostics.items.empty()) << allDiagnostics(parsed.diagnostics);
  EXPECT_EQ(translations(scene::flatten(parsed.scene, {}, parsed.diagnostics)),
            (std::vector<glm::vec3>{{0, 5, 0}, {0, 0, -3}}));
  scene::Animation animation = scene::prepareAnimation(parsed.scene, parsed.diagnostics);
  scene::animate(animation, 0.5);
  EXPECT_EQ(translations(scene::flatten(parsed.scene, {}, parsed.diagnostics)),
            (std::vector<glm::vec3>{{1, 0, 0}, {0, 0, -3}}));
}

// A camera of another scene than the one drawn is not bound: the model is framed by its bounds.
TEST(Gltf, OnlyACameraOfTheSceneDrawnIsBound) {
  auto model = [](int chosen) {
    std::string text = triangleGltf(R"("attributes": {"POSITION": 0}, "indices": 1)", R"(
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})",
                                    R"(, "cameras": [{"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}}])");
    const std::string from = R"("scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}])";
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos);
    if (at != std::string::npos)
      text.replace(at, from.size(), R"("scene": )" + std::to_string(chosen) + R"(, "scenes": [{"nodes": [0, 1]}, {"nodes": [0]}],
    "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0.5, 0.5, 20]}])");
    return text;
  };
  Flat withCamera = flattened(model(0));
  EXPECT_EQ(withCamera.list.camera.position(), glm::vec3(0.5f, 0.5f, 20.0f));
  EXPECT_FLOAT_EQ(withCamera.list.camera.fieldOfView, 0.5f);
  Flat without = flattened(model(1));
  const float radius = std::sqrt(2.0f) / 2.0f;
  EXPECT_NEAR(without.list.camera.position().z, radius / std::sin(without.list.camera.fieldOfView / 2), 1e-5f);
}

// glTF 3.7.2.2: the mesh's weights times each target's displacements, added to the base.
TEST(Gltf, MorphTargetsAreWeightedByTheMeshWeights) {
  std::string lift = bytesOf<float>({0, 0, 2, 0, 0, 2, 0, 0, 2});  // every vertex up by 2 in z
  std::string text = triangleGltf(R"("attributes": {"POSITION": 0}, "indices": 1, "targets": [{"POSITION": 2}])",
                                  R"(
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
      {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"})",
                                  "", R"("mesh": 0)", R"(, {"byteLength": 36, "uri": ")" + dataUri(lift) + R"("})",
                                  R"(, {"buffer": 1, "byteLength": 36})");
  text.replace(text.find(R"("name": "tri", )"), 15, R"("name": "tri", "weights": [0.25], )");
  Flat f = flattened(text);
  ASSERT_TRUE(f.parsed.ok()) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 1u);
  EXPECT_FLOAT_EQ(f.list.meshes[f.list.draws[0].mesh].bounds.min.z, 0.5f);
  EXPECT_FLOAT_EQ(f.list.meshes[f.list.draws[0].mesh].bounds.max.z, 0.5f);
}

// glTF 3.8.4 samplers: what tests/gltf/textures.gltf's picture cannot show against X_ITE
// (X_ITE 15 draws NEAREST as LINEAR): the filters and wrap modes reach the texture.
TEST(Gltf, SamplersBecomeTheTexturesFiltersAndWrapModes) {
  const fs::path dir = fs::temp_directory_path() / "vkx3d_gltf_test";
  fs::create_directories(dir);
  image::Image pixels{2, 2, std::vector<uint8_t>(12, 200)};
  ASSERT_TRUE(image::writePng((dir / "pixels.png").string(), pixels));
  std::ifstream in(dir / "pixels.png", std::ios::binary);
  const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string uv = bytesOf<float>({0, 0, 1, 0, 0, 1});
  std::string text = triangleGltf(
      R"("attributes": {"POSITION": 0, "TEXCOORD_0": 2}, "indices": 1, "material": 0)", R"(
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
      {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"})",
      R"(, "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9728, "minFilter": 9728, "wrapS": 33071, "wrapT": 33648}],
        "images": [{"uri": ")" + base::encodeDataUrl("image/png", reinterpret_cast<const uint8_t*>(png.data()), png.size()) +
          R"("}])",
      R"("mesh": 0)", R"(, {"byteLength": 24, "uri": ")" + dataUri(uv) + R"("})", R"(, {"buffer": 1, "byteLength": 24})");
  Flat f = flattened(text);
  ASSERT_TRUE(f.parsed.ok()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.textures.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  const scene::TextureSampling& s = f.list.textures[0].sampling;
  EXPECT_TRUE(s.nearestMagnification);
  EXPECT_TRUE(s.nearestMinification);
  EXPECT_EQ(s.wrapS, scene::TextureWrap::ClampToEdge);
  EXPECT_EQ(s.wrapT, scene::TextureWrap::MirroredRepeat);
}

// A material whose textures read TEXCOORD_1 gets that set as the shape's coordinates; one
// texture on another set than the first is a warning naming both.
TEST(Gltf, TheTexturesCoordinateSetIsTheOneTheShapeReads) {
  const std::string sets = bytesOf<float>({0, 0, 1, 0, 0, 1}) + bytesOf<float>({0.5f, 0.25f, 1, 0.25f, 0.5f, 1});
  auto model = [&](const std::string& material) {
    return triangleGltf(
        R"("attributes": {"POSITION": 0, "TEXCOORD_0": 2, "TEXCOORD_1": 3}, "indices": 1, "material": 0)", R"(
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
        {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"},
        {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC2"})",
        R"(, "materials": [)" + material + R"(], "textures": [{"source": 0}],
          "images": [{"uri": "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAIAAACQd1PeAAAADElEQVR4nGP4//8/AAX+Av4N70a4AAAAAElFTkSuQmCC"}])",
        R"("mesh": 0)", R"(, {"byteLength": 48, "uri": ")" + dataUri(sets) + R"("})",
        R"(, {"buffer": 1, "byteLength": 24}, {"buffer": 1, "byteOffset": 24, "byteLength": 24})");
  };
  Flat f = flattened(model(R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1}},
                               "emissiveTexture": {"index": 0, "texCoord": 1}})"));
  ASSERT_TRUE(f.parsed.ok()) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 1u);
  const scene::Mesh& mesh = f.list.meshes[f.list.draws[0].mesh];
  ASSERT_EQ(mesh.texCoords.size(), mesh.vertices.size());
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    const glm::vec3 p = mesh.vertices[mesh.indices[i]].position;
    // TEXCOORD_1 of the corner, v flipped: (0.5, 0.75), (1, 0.75), (0.5, 0).
    const glm::vec2 expected = p.x > 0.5f ? glm::vec2(1, 0.75f) : p.y > 0.5f ? glm::vec2(0.5f, 0) : glm::vec2(0.5f, 0.75f);
    EXPECT_EQ(mesh.texCoords[mesh.indices[i]], expected) << "corner " << i;
  }
  Flat mixed = flattened(model(R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}},
                                   "emissiveTexture": {"index": 0, "texCoord": 1}})"));
  EXPECT_NE(allDiagnostics(mixed.parsed.diagnostics)
                .find("materials[0].emissiveTexture: uses TEXCOORD_1, the material's first texture TEXCOORD_0"),
            std::string::npos)
      << allDiagnostics(mixed.parsed.diagnostics);
}

// Broken files: a message with the JSON path, the rest of the file still read.
struct BadCase {
  const char* name;
  std::string text;
  const char* message;  // a part of the diagnostic
};

std::vector<BadCase> badCases() {
  const std::string fine = R"(
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},)";
  return {
      {"AccessorPastItsView", triangleGltf(R"("attributes": {"POSITION": 0}, "indices": 1)",
                                           R"({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                                              {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})"),
       "meshes[0].primitives[0].attributes.POSITION: 4 elements do not fit in bufferViews[0] (36 bytes)"},
      {"HugeCount", triangleGltf(R"("attributes": {"POSITION": 0}, "indices": 1)",
                                 R"({"bufferView": 0, "componentType": 5126, "count": 4000000000000, "type": "VEC3"},
                                    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})"),
       "do not fit in bufferViews[0]"},
      {"IndexPastTheVertices", triangleGltf(R"("attributes": {"POSITION": 0}, "indices": 1)",
                                            fine + R"({"bufferView": 1, "componentType": 5123, "count": 4, "type": "SCALAR"})"),
       "meshes[0].primitives[0].indices: index 7 (element 3) is past the 3 vertices"},
      {"MissingAccessor", triangleGltf(R"("attributes": {"POSITION": 7}, "indices": 1)"), "accessor 7 does not exist"},
      {"WrongType", triangleGltf(R"("attributes": {"POSITION": 1})"), "it has 1 components, not the 3 its use needs"},
      {"NodeCycle", triangleGltf(R"("attributes": {"POSITION": 0}, "indices": 1)", R"(
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})", "", R"("mesh": 0, "children": [0])"),
       "nodes[0]: is a child of more than one node, or of itself"},
      {"UnknownMode", triangleGltf(R"("attributes": {"POSITION": 0}, "mode": 9)", fine.substr(0, fine.size() - 1)),
       "mode 9 is not one of glTF's"},
  };
}

class GltfBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(GltfBad, WarnsWithTheJsonPathAndDoesNotCrash) {
  const BadCase& c = GetParam();
  Flat f = flattened(c.text);
  EXPECT_NE(allDiagnostics(f.parsed.diagnostics).find(c.message), std::string::npos)
      << allDiagnostics(f.parsed.diagnostics);
}

INSTANTIATE_TEST_SUITE_P(Cases, GltfBad, ::testing::ValuesIn(badCases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) { return info.param.name; });

// A .bin beside the .gltf, the .gltf named by a relative path (as on a command line).
TEST(Gltf, ExternalBuffersAreReadRelativeToTheGltfFile) {
  fs::create_directories("gltf_relative/sub");
  std::string gltf = triangleGltf();
  const size_t uri = gltf.find("data:application/octet-stream");
  gltf.replace(uri, gltf.find('"', uri) - uri, "triangle.bin");
  std::ofstream("gltf_relative/sub/model.gltf") << gltf;
  std::ofstream("gltf_relative/sub/triangle.bin", std::ios::binary)
      << bytesOf<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}) + bytesOf<uint16_t>({0, 1, 2, 7});
  x3d::ParseResult parsed = x3d::parseFile("gltf_relative/sub/model.gltf");
  ASSERT_TRUE(parsed.ok()) << allDiagnostics(parsed.diagnostics);
  scene::DrawList list = scene::flatten(parsed.scene, {}, parsed.diagnostics);
  EXPECT_EQ(list.draws.size(), 1u) << allDiagnostics(parsed.diagnostics);
}

TEST(Gltf, ABufferFileThatIsMissingIsAnErrorNamingIt) {
  x3d::ParseResult parsed = x3d::parseString(R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": 8, "uri": "gone.bin"}]})", "model.gltf");
  EXPECT_FALSE(parsed.ok());
  EXPECT_NE(allDiagnostics(parsed.diagnostics).find("gone.bin"), std::string::npos) << allDiagnostics(parsed.diagnostics);
}

TEST(Gltf, NotGltfAtAllIsAnErrorNotACrash) {
  for (std::string text : {std::string("glTF\x02\0\0\0\xff\xff\xff\xff", 12), std::string(R"({"asset": 3})"),
                           std::string("glTF")}) {
    x3d::ParseResult parsed = x3d::parseString(text, "model.glb");
    EXPECT_FALSE(parsed.ok()) << text;
    EXPECT_NE(allDiagnostics(parsed.diagnostics).find("glTF"), std::string::npos) << allDiagnostics(parsed.diagnostics);
  }
}

TEST(DataUrl, DecodesBase64AndPercentEncodingAndRefusesBrokenOnes) {
  std::string why;
  auto bytes = base::decodeDataUrl("data:text/plain;base64,aGVsbG8=", nullptr, &why);
  ASSERT_TRUE(bytes) << why;
  EXPECT_EQ(std::string(bytes->begin(), bytes->end()), "hello");
  std::string media;
  bytes = base::decodeDataUrl("data:image/png,a%20b", &media, &why);
  ASSERT_TRUE(bytes) << why;
  EXPECT_EQ(std::string(bytes->begin(), bytes->end()), "a b");
  EXPECT_EQ(media, "image/png");
  for (const char* bad : {"data:;base64,a", "data:;base64,a$bc", "data:text/plain", "data:,%4"})
    EXPECT_FALSE(base::decodeDataUrl(bad, nullptr, &why)) << bad;
  for (std::string text : {std::string(), std::string("a"), std::string("ab"), std::string("abc"), std::string("abcd"), std::string("\0\xff\x10", 3)}) {
    std::string url = base::encodeDataUrl("x/y", reinterpret_cast<const uint8_t*>(text.data()), text.size());
    auto back = base::decodeDataUrl(url, nullptr, &why);
    ASSERT_TRUE(back) << url << ": " << why;
    EXPECT_EQ(std::string(back->begin(), back->end()), text) << url;
  }
}

}  // namespace
