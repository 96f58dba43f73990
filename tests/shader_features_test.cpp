// Pipelines specialized to a scene's shader features (gpu/shader_features.h): which features a
// scene needs, and that the specialized shaders draw the picture the full ones do.
#include <gtest/gtest.h>

#include <string>

#include "gpu/shader_features.h"
#include "scene/flatten.h"
#include "shared.h"
#include "test_support.h"

using namespace testing_support;

namespace {

uint32_t featuresOf(const std::string& shapes, const std::string& extra = "") {
  return gpu::shaderFeatures(drawListOf("<X3D><Scene>" + extra + shapes + "</Scene></X3D>"));
}

std::string shape(const std::string& appearance) {
  return "<Shape><Appearance>" + appearance + "</Appearance><Box/></Shape>";
}

scene::DrawList drawListOfFile(const std::string& name) {
  x3d::ParseResult parsed = x3d::parseFile(testing_support::sceneFile(name));
  EXPECT_TRUE(parsed.ok()) << name;
  return scene::flatten(parsed.scene, {}, parsed.diagnostics);
}

}  // namespace

TEST(ShaderFeatures, EachSceneNeedsOnlyWhatItHas) {
  EXPECT_EQ(featuresOf("<Shape><Box/></Shape>"), 0u);  // unlit white
  EXPECT_EQ(featuresOf(shape("<Material/>")), FEATURE_LIT);
  EXPECT_EQ(featuresOf(shape("<UnlitMaterial/>")), 0u);
  EXPECT_EQ(featuresOf(shape("<PhysicalMaterial/>")),
            FEATURE_LIT | FEATURE_PHYSICAL | FEATURE_POSITION);
  EXPECT_EQ(featuresOf(shape("<Material/>"), "<PointLight location='0 2 0'/>"),
            FEATURE_LIT | FEATURE_LIGHTS | FEATURE_POSITION);
  EXPECT_EQ(featuresOf(shape("<Material/>"), "<Fog visibilityRange='10'/>"),
            FEATURE_LIT | FEATURE_FOG | FEATURE_POSITION);
  // The eye vector only for a highlight: Material's default specularColor is black.
  EXPECT_EQ(featuresOf(shape("<Material specularColor='0.5 0.5 0.5'/>")),
            FEATURE_LIT | FEATURE_POSITION);
  EXPECT_EQ(featuresOf("<Shape><IndexedFaceSet coordIndex='0 1 2'><Coordinate point='0 0 0 1 0 0 "
                       "0 1 0'/><Color color='1 0 0 0 1 0 0 0 1'/></IndexedFaceSet></Shape>"),
            FEATURE_VERTEX_COLOR);
  EXPECT_EQ(featuresOf(shape("<Material/>"), "<Fog visibilityRange='0'/>"), FEATURE_LIT);
  EXPECT_EQ(featuresOf("<Shape><Appearance alphaMode='MASK'><Material/></Appearance><Box/></Shape>"),
            FEATURE_LIT | FEATURE_ALPHA_MODE);
  // Features add up over the draws.
  EXPECT_EQ(featuresOf(shape("<Material/>") + shape("<PhysicalMaterial/>")),
            FEATURE_LIT | FEATURE_PHYSICAL | FEATURE_POSITION);
}

TEST(ShaderFeatures, SceneFilesNeedTheirTextures) {
  EXPECT_NE(gpu::shaderFeatures(drawListOfFile("textures.x3d")) & FEATURE_TEXTURE, 0u);
  uint32_t material = gpu::shaderFeatures(drawListOfFile("material_textures.x3d"));
  EXPECT_NE(material & FEATURE_EMISSIVE_TEXTURE, 0u);
  EXPECT_NE(material & FEATURE_METALLIC_ROUGHNESS_TEXTURE, 0u);
  EXPECT_NE(gpu::shaderFeatures(drawListOfFile("normal_texture.x3d")) & FEATURE_NORMAL_TEXTURE, 0u);
}

// Every scene of scenes/ with a feature to leave out, in each shading mode: the pipelines made
// for its features alone give exactly the picture of the pipelines with all of them.
TEST(ShaderFeatures, SpecializedPipelinesDrawWhatTheFullOnesDraw) {
  REQUIRE_DEVICE(device);
  REQUIRE_SCENE("mineiro.x3d");
  for (const char* name : {"mineiro.x3d", "lighting_showcase.x3d", "fog.x3d", "physical_material.x3d", "textures.x3d",
                           "alpha_mode.x3d", "point_spot.x3d", "normal_texture.x3d",
                           "material_textures.x3d", "unlit_material.x3d", "point_line_sets.x3d",
                           "transparency.x3d", "vertex_colors.x3d"}) {
    scene::DrawList list = drawListOfFile(name);
    ASSERT_NE(gpu::shaderFeatures(list), FEATURES_ALL) << name << " tests nothing";
    for (gpu::Shading shading : {gpu::Shading::Flat, gpu::Shading::Gouraud, gpu::Shading::Phong}) {
      gpu::RenderSettings settings{.width = 160, .height = 120, .shading = shading,
                                   .samples = device->supportedSamples(4)};
      gpu::OffscreenContext specialized(*device), full(*device);
      full.pipelines().setSpecialized(false);
      image::Image a = specialized.render(list, settings);
      image::Image b = full.render(list, settings);
      ASSERT_EQ(a.rgb.size(), b.rgb.size());
      EXPECT_TRUE(a.rgb == b.rgb) << name << " shading " << int(shading) << ": see "
                                        << writeFailureImages(std::string("features-") + name, a, b);
    }
  }
}
