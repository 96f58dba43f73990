// X3D 4 materials (UnlitMaterial, PhysicalMaterial, Material's textures) and Appearance
// alphaMode: parsing and defaults, what flatten makes of them, and rendered pixels against
// lighting.h's closed forms (on the device).
#include <gtest/gtest.h>

#include <stb_image_write.h>

#include <filesystem>
#include <fstream>

#include "scene/flatten.h"
#include "scene/lighting.h"
#include "scene/raycast.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace scene;
using namespace testing_support;

namespace {

std::filesystem::path tempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("vkx3d-materials-" + std::string(info->name()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A 2x2 PNG of one colour.
void writeSolid(const std::filesystem::path& file, glm::u8vec4 c) {
  const uint8_t px[16] = {c.r, c.g, c.b, c.a, c.r, c.g, c.b, c.a,
                          c.r, c.g, c.b, c.a, c.r, c.g, c.b, c.a};
  ASSERT_TRUE(stbi_write_png(file.string().c_str(), 2, 2, 4, px, 8));
}

const char* kQuad =
    "<IndexedFaceSet coordIndex='0 1 2 3'><Coordinate point='-1 -1 0 1 -1 0 1 1 0 -1 1 0'/>"
    "</IndexedFaceSet>";

std::string shape(const std::string& appearance) {
  return "<Shape><Appearance" + appearance + "</Appearance>" + kQuad + "</Shape>";
}

}  // namespace

TEST(Materials, UnlitMaterialDefaultsAndModel) {
  auto r = x3d::parseString("<X3D><Scene><Shape><Appearance><UnlitMaterial DEF='u'/></Appearance>"
                            "</Shape></Scene></X3D>");
  ASSERT_TRUE(r.ok());
  auto& u = dynamic_cast<const x3d::UnlitMaterial&>(*r.scene.defs.at("u"));
  EXPECT_EQ(u.emissiveColor, glm::vec3(1.0f));  // X3D 4 12.4.8: white
  EXPECT_EQ(u.transparency, 0.0f);
  EXPECT_EQ(u.normalScale, 1.0f);
  EXPECT_TRUE(r.diagnostics.items.empty());

  Flattened f = flattenFile(tempDir() / "s.x3d",
                            shape("><UnlitMaterial emissiveColor='0.1 0.2 0.3' transparency='0.25'/>"));
  ASSERT_EQ(f.list.draws.size(), 1u);
  const Draw& d = f.list.draws[0];
  ASSERT_TRUE(d.material);
  EXPECT_EQ(d.material->model, MaterialModel::Unlit);
  EXPECT_EQ(d.material->emissiveColor, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_TRUE(d.transparent) << "transparency 0.25 under alphaMode AUTO blends";
}

TEST(Materials, PhysicalMaterialDefaultsAndClamping) {
  auto r = x3d::parseString(
      "<X3D><Scene><Shape><Appearance><PhysicalMaterial DEF='p'/></Appearance></Shape>"
      "<Shape><Appearance><PhysicalMaterial DEF='q' metallic='1.5' roughness='-1' "
      "baseColor='0.5 0.6 0.7' emissiveColor='0.1 0 0'/></Appearance>" +
      std::string(kQuad) + "</Shape></Scene></X3D>");
  ASSERT_TRUE(r.ok());
  auto& p = dynamic_cast<const x3d::PhysicalMaterial&>(*r.scene.defs.at("p"));
  EXPECT_EQ(p.baseColor, glm::vec3(1.0f));  // X3D 4 12.4.6
  EXPECT_EQ(p.metallic, 1.0f);
  EXPECT_EQ(p.roughness, 1.0f);
  EXPECT_EQ(p.occlusionStrength, 1.0f);
  EXPECT_EQ(p.emissiveColor, glm::vec3(0.0f));
  EXPECT_EQ(p.transparency, 0.0f);
  x3d::Diagnostics diag = r.diagnostics;
  DrawList list = flatten(r.scene, {}, diag);
  ASSERT_EQ(list.draws.size(), 1u);  // the first Shape has no geometry
  const MaterialParams& m = *list.draws[0].material;
  EXPECT_EQ(m.model, MaterialModel::Physical);
  EXPECT_EQ(m.diffuseColor, glm::vec3(0.5f, 0.6f, 0.7f));
  EXPECT_EQ(m.metallic, 1.0f) << "clamped to [0, 1] as X_ITE does";
  EXPECT_EQ(m.roughness, 0.0f);
  EXPECT_FALSE(list.draws[0].transparent);
}

TEST(Materials, MaterialTexturesAndWhichTextureWins) {
  auto dir = tempDir();
  writeSolid(dir / "a.png", {255, 0, 0, 255});
  writeSolid(dir / "b.png", {0, 255, 0, 255});
  writeSolid(dir / "c.png", {0, 0, 255, 255});
  // Material.diffuseTexture is used in place of Appearance.texture and always multiplies.
  Flattened f = flattenFile(dir / "s.x3d",
      shape("><Material><ImageTexture containerField='diffuseTexture' url='\"a.png\"'/>"
            "<ImageTexture containerField='emissiveTexture' url='\"b.png\"'/></Material>"
            "<ImageTexture url='\"c.png\"'/>") +
      shape("><Material/><ImageTexture url='\"c.png\"'/>") +
      shape("><PhysicalMaterial><ImageTexture containerField='baseTexture' url='\"a.png\"'/>"
            "<ImageTexture containerField='metallicRoughnessTexture' url='\"c.png\"'/>"
            "</PhysicalMaterial>") +
      shape("><UnlitMaterial><ImageTexture containerField='emissiveTexture' url='\"b.png\"'/>"
            "</UnlitMaterial><ImageTexture url='\"c.png\"'/>"));
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << f.parsed.diagnostics.items.at(0).format();
  ASSERT_EQ(f.list.draws.size(), 4u);
  auto url = [&](int32_t texture) { return f.list.textures.at(texture).rgba[0] ? "a" : f.list.textures.at(texture).rgba[1] ? "b" : "c"; };
  const Draw& material = f.list.draws[0];
  EXPECT_STREQ(url(material.texture), "a");
  EXPECT_TRUE(material.textureModulates);
  EXPECT_STREQ(url(material.emissiveTexture), "b");
  const Draw& plain = f.list.draws[1];
  EXPECT_STREQ(url(plain.texture), "c");
  // A file without a version has X3D 4's rules (17.2.2: multiplied); X3D 3's replacing is in
  // encodings_test.cpp, Versions.
  EXPECT_TRUE(plain.textureModulates) << "an RGB Appearance texture multiplies diffuseColor in X3D 4";
  const Draw& physical = f.list.draws[2];
  EXPECT_STREQ(url(physical.texture), "a");
  EXPECT_STREQ(url(physical.metallicRoughnessTexture), "c");
  EXPECT_EQ(physical.emissiveTexture, -1);
  const Draw& unlit = f.list.draws[3];
  EXPECT_STREQ(url(unlit.texture), "b") << "UnlitMaterial's emissiveTexture wins";
  EXPECT_TRUE(unlit.textureModulates);
}

TEST(Materials, UndrawnMaterialTexturesWarnOnce) {
  auto dir = tempDir();
  writeSolid(dir / "a.png", {255, 0, 0, 255});
  Flattened f = flattenFile(dir / "s.x3d",
      shape("><Material><ImageTexture containerField='specularTexture' url='\"a.png\"'/>"
            "</Material>"));
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u);
  EXPECT_NE(f.parsed.diagnostics.items[0].format().find("specularTexture is not drawn"),
            std::string::npos) << f.parsed.diagnostics.items[0].format();
  EXPECT_NE(f.parsed.diagnostics.items[0].format().find("s.x3d:1"), std::string::npos);
}

TEST(AlphaMode, DecidesWhetherADrawIsBlended) {
  auto dir = tempDir();
  Flattened f = flattenFile(dir / "s.x3d",
      shape(" alphaMode='AUTO'><Material transparency='0.5'/>") +
      shape(" alphaMode='OPAQUE'><Material transparency='0.5'/>") +
      shape(" alphaMode='MASK' alphaCutoff='0.3'><Material transparency='0.5'/>") +
      shape(" alphaMode='BLEND'><Material/>") + shape("><Material/>") +
      shape(" alphaMode='SOMETIMES'><Material/>"));
  ASSERT_EQ(f.list.draws.size(), 6u);
  EXPECT_TRUE(f.list.draws[0].transparent);
  EXPECT_FALSE(f.list.draws[1].transparent);
  EXPECT_EQ(f.list.draws[1].alphaMode, AlphaMode::Opaque);
  EXPECT_FALSE(f.list.draws[2].transparent) << "MASK draws in the opaque pass";
  EXPECT_EQ(f.list.draws[2].alphaMode, AlphaMode::Mask);
  EXPECT_FLOAT_EQ(f.list.draws[2].alphaCutoff, 0.3f);
  EXPECT_TRUE(f.list.draws[3].transparent) << "BLEND blends even an opaque material";
  EXPECT_FALSE(f.list.draws[4].transparent);
  EXPECT_EQ(f.list.draws[4].alphaMode, AlphaMode::Auto) << "the default";
  EXPECT_FLOAT_EQ(f.list.draws[4].alphaCutoff, 0.5f);
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u);
  EXPECT_NE(f.parsed.diagnostics.items[0].format().find("alphaMode 'SOMETIMES'"), std::string::npos);
}

// --- On the device --------------------------------------------------------------------------

namespace {

image::Image renderSquare(const gpu::Device& device, const DrawList& list,
                          gpu::Shading shading = gpu::Shading::Phong) {
  return render(device, list, 100, 100, shading, 1);
}

}  // namespace

TEST(MaterialsRender, UnlitMaterialIgnoresLightsInEveryShadingMode) {
  REQUIRE_DEVICE(device);
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<DirectionalLight direction='0 0 -1' intensity='1' ambientIntensity='1'/>" +
      shape("><UnlitMaterial emissiveColor='0.2 0.4 0.6'/>"));
  for (gpu::Shading s : {gpu::Shading::Flat, gpu::Shading::Gouraud, gpu::Shading::Phong})
    EXPECT_EQ(pixelAt(renderSquare(*device, f.list, s), 50, 50), glm::ivec3(51, 102, 153));
}

TEST(MaterialsRender, PhysicalPixelIsTheCpuTwin) {
  REQUIRE_DEVICE(device);
  // A dielectric and a metal head on under the headlight and a PointLight, probed at the
  // quad's centre: the pixel is encodeGamma(shadePhysical) within a level or two.
  for (const char* material : {"metallic='0' roughness='0.5' baseColor='0.8 0.3 0.2'",
                               "metallic='1' roughness='0.3' baseColor='0.9 0.7 0.3'",
                               "metallic='0.5' roughness='1' baseColor='0.2 0.9 0.4' "
                               "emissiveColor='0.05 0 0.1'"}) {
    Flattened f = flattenFile(tempDir() / "s.x3d",
        "<PointLight location='1 1 3' intensity='6' color='1 0.9 0.8'/>" +
        shape(std::string("><PhysicalMaterial ") + material + "/>"));
    image::Image img = renderSquare(*device, f.list);
    auto hit = castRay(f.list, 100, 100, 50, 50);
    ASSERT_TRUE(hit);
    std::vector<LightInstance> lights = f.list.lights;
    lights.push_back(headlightFor(f.list.camera));
    const MaterialParams& m = *f.list.draws[0].material;
    glm::vec3 expected = encodeGamma(shadePhysical(m, m.diffuseColor, hit->position, hit->normal,
                                                   f.list.camera.position(), lights));
    glm::ivec3 p = pixelAt(img, 50, 50);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], expected[c] * 255.0f, 2.0f) << material << " channel " << c;
  }
}

TEST(MaterialsRender, MaskDiscardsBelowTheCutoffAndOpaqueIgnoresAlpha) {
  REQUIRE_DEVICE(device);
  // An unlit Material-less quad... with a Material of emissive white and transparency 0.6
  // (alpha 0.4) over the black background.
  auto render = [&](const std::string& mode) {
    Flattened f = flattenFile(tempDir() / "s.x3d",
        shape(" " + mode + "><Material diffuseColor='0 0 0' emissiveColor='1 1 1' transparency='0.6'/>"));
    return pixelAt(renderSquare(*device, f.list), 50, 50);
  };
  EXPECT_EQ(render("alphaMode='MASK' alphaCutoff='0.5'"), glm::ivec3(0)) << "discarded";
  EXPECT_EQ(render("alphaMode='MASK' alphaCutoff='0.3'"), glm::ivec3(255)) << "kept, opaque";
  EXPECT_EQ(render("alphaMode='OPAQUE'"), glm::ivec3(255));
  EXPECT_NEAR(render("alphaMode='AUTO'").r, 102, 1) << "blended: 0.4 * 255";
}

TEST(Materials, BackMaterialDrawsTheBackFacesOfATwoSidedShape) {
  const std::string two = "<Appearance><Material emissiveColor='1 0 0' diffuseColor='0 0 0'/>"
                          "<UnlitMaterial containerField='backMaterial' emissiveColor='0 1 0'/>"
                          "</Appearance>";
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<Shape>" + two + "<IndexedFaceSet solid='false' coordIndex='0 1 2 3'>"
      "<Coordinate point='-1 -1 0 1 -1 0 1 1 0 -1 1 0'/></IndexedFaceSet></Shape>"
      "<Shape>" + two + kQuad + "</Shape>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty());
  ASSERT_EQ(f.list.draws.size(), 3u) << "solid FALSE: front and back draws; solid TRUE: one";
  EXPECT_TRUE(f.list.draws[0].solid);
  EXPECT_EQ(f.list.draws[0].material->model, MaterialModel::Phong);
  EXPECT_TRUE(f.list.draws[1].backFacesOnly);
  EXPECT_EQ(f.list.draws[1].material->model, MaterialModel::Unlit);
  EXPECT_EQ(f.list.draws[1].mesh, f.list.draws[0].mesh);
  EXPECT_FALSE(f.list.draws[2].backFacesOnly);
  EXPECT_EQ(f.list.origins.size(), f.list.draws.size());
}

TEST(Materials, TwoSidedMaterialDrawsItsBackFieldsOnTheBackFaces) {
  auto draws = [](const std::string& material) {
    return flattenFile(tempDir() / "s.x3d",
                       "<Shape><Appearance>" + material + "</Appearance><IndexedFaceSet solid='false' "
                       "coordIndex='0 1 2 3'><Coordinate point='-1 -1 0 1 -1 0 1 1 0 -1 1 0'/>"
                       "</IndexedFaceSet></Shape>");
  };
  Flattened f = draws("<TwoSidedMaterial separateBackColor='true' diffuseColor='1 0 0' "
                      "backDiffuseColor='0 0 1' backShininess='0.7' backAmbientIntensity='0.4' "
                      "backSpecularColor='0.5 0.5 0.5' backEmissiveColor='0 0.1 0' backTransparency='0.25'/>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 2u);
  EXPECT_EQ(f.list.draws[0].material->diffuseColor, glm::vec3(1, 0, 0));
  const MaterialParams& back = *f.list.draws[1].material;
  EXPECT_TRUE(f.list.draws[1].backFacesOnly);
  EXPECT_EQ(back.diffuseColor, glm::vec3(0, 0, 1));
  EXPECT_EQ(back.shininess, 0.7f);
  EXPECT_EQ(back.ambientIntensity, 0.4f);
  EXPECT_EQ(back.specularColor, glm::vec3(0.5f));
  EXPECT_EQ(back.emissiveColor, glm::vec3(0, 0.1f, 0));
  EXPECT_EQ(back.transparency, 0.25f);
  EXPECT_TRUE(f.list.draws[1].transparent);
  EXPECT_FALSE(f.list.draws[0].transparent);
  // Without separateBackColor, both sides take the front fields: one draw, lit from both sides.
  Flattened same = draws("<TwoSidedMaterial diffuseColor='1 0 0' backDiffuseColor='0 0 1'/>");
  ASSERT_EQ(same.list.draws.size(), 1u);
  EXPECT_EQ(same.list.draws[0].material->diffuseColor, glm::vec3(1, 0, 0));
}

TEST(MaterialsRender, BackMaterialColoursTheBackFaces) {
  REQUIRE_DEVICE(device);
  auto pixel = [&](const char* rotation) {
    Flattened f = flattenFile(tempDir() / "s.x3d",
        std::string("<NavigationInfo headlight='false'/><Transform rotation='") + rotation +
        "'><Shape><Appearance><UnlitMaterial emissiveColor='1 0 0'/>"
        "<UnlitMaterial containerField='backMaterial' emissiveColor='0 1 0'/></Appearance>"
        "<IndexedFaceSet solid='false' coordIndex='0 1 2 3'>"
        "<Coordinate point='-1 -1 0 1 -1 0 1 1 0 -1 1 0'/></IndexedFaceSet></Shape></Transform>");
    auto hit = castRay(f.list, 100, 100, 50, 50);
    EXPECT_TRUE(hit && hit->backFace == (rotation[6] == '3'));
    return pixelAt(renderSquare(*device, f.list), 50, 50);
  };
  EXPECT_EQ(pixel("0 1 0 0"), glm::ivec3(255, 0, 0)) << "front: material";
  EXPECT_EQ(pixel("0 1 0 3.14159"), glm::ivec3(0, 255, 0)) << "back: backMaterial";
}

TEST(Materials, NormalTextureAndNormalScaleReachTheDraw) {
  auto dir = tempDir();
  writeSolid(dir / "n.png", {128, 128, 255, 255});
  Flattened f = flattenFile(dir / "s.x3d",
      shape("><PhysicalMaterial normalScale='0.5'><ImageTexture containerField='normalTexture' "
            "url='\"n.png\"'/></PhysicalMaterial>") +
      shape("><Material normalScale='2'><ImageTexture containerField='normalTexture' "
            "url='\"n.png\"'/></Material>"));
  EXPECT_TRUE(f.parsed.diagnostics.items.empty());
  ASSERT_EQ(f.list.draws.size(), 2u);
  EXPECT_GE(f.list.draws[0].normalTexture, 0);
  EXPECT_FLOAT_EQ(f.list.draws[0].material->normalScale, 0.5f);
  EXPECT_EQ(f.list.draws[0].texture, -1) << "a normal map is not a colour texture";
  EXPECT_GE(f.list.draws[1].normalTexture, 0);
  EXPECT_FLOAT_EQ(f.list.draws[1].material->normalScale, 2.0f);
}

TEST(MaterialsRender, NormalTextureBendsTheNormal) {
  REQUIRE_DEVICE(device);
  // Head on under the headlight: a flat normal map (0, 0, 1) changes nothing; one tilted 45
  // degrees about the tangent frame's axis gives N.L = cos 45 for a diffuse-only Material.
  auto dir = tempDir();
  writeSolid(dir / "flat.png", {128, 128, 255, 255});
  writeSolid(dir / "tilted.png", {218, 128, 218, 255});  // (0.71, 0, 0.71)
  auto pixel = [&](const std::string& texture) {
    Flattened f = flattenFile(dir / "s.x3d",
        shape("><Material diffuseColor='1 1 1' ambientIntensity='0'>" + texture + "</Material>"));
    return pixelAt(renderSquare(*device, f.list), 50, 50);
  };
  glm::ivec3 plain = pixel("");
  EXPECT_EQ(plain, glm::ivec3(255));
  EXPECT_NEAR(pixel("<ImageTexture containerField='normalTexture' url='\"flat.png\"'/>").r, 255, 1);
  EXPECT_NEAR(pixel("<ImageTexture containerField='normalTexture' url='\"tilted.png\"'/>").r,
              255 * std::cos(glm::radians(45.0f)), 3);
}
