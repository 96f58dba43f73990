// Instanced draws (gpu_scene.h DrawCall): runs of opaque draws of one mesh with one state become
// one instanced call, and the picture is the one separate draws give.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "gpu/gpu_scene.h"
#include "test_support.h"

using namespace testing_support;

namespace {

// `count` Shapes in a row, each with its own Material, all drawing `geometry(i)`; every fifth
// is mirrored (a negative scale flips its winding, so it needs the other front face) and the
// last two are transparent (sorted back to front, one call each).
std::string rowOfShapes(int count, std::string (*geometry)(int)) {
  std::string xml = "<X3D><Scene><Viewpoint position='0 0 14'/>";
  for (int i = 0; i < count; ++i) {
    float x = -6.0f + 12.0f * i / (count - 1);
    float transparency = i >= count - 2 ? 0.5f : 0.0f;
    std::string scale = i % 5 == 4 ? "-1 1 1" : "1 1 1";
    xml += "<Transform translation='" + std::to_string(x) + " " + std::to_string((i % 3) - 1.0f) +
           " " + std::to_string(-0.1f * i) + "' rotation='1 1 0 " + std::to_string(0.3f * i) +
           "' scale='" + scale + "'><Shape><Appearance><Material diffuseColor='" +
           std::to_string((i % 7) / 7.0f) + " 0.5 " + std::to_string(1.0f - (i % 4) / 4.0f) +
           "' transparency='" + std::to_string(transparency) + "'/></Appearance>" + geometry(i) +
           "</Shape></Transform>";
  }
  return xml + "</Scene></X3D>";
}

std::string usedBox(int i) {
  return i == 0 ? "<Box DEF='B' size='0.8 0.8 0.8'/>" : "<Box USE='B'/>";
}
std::string ownBox(int) { return "<Box size='0.8 0.8 0.8'/>"; }

}  // namespace

TEST(Instancing, FollowingUsesOfOneMeshBecomeOneCall) {
  REQUIRE_DEVICE(device);
  scene::DrawList list = drawListOf(rowOfShapes(20, usedBox));
  ASSERT_EQ(list.meshes.size(), 1u);
  gpu::OffscreenContext context(*device);
  gpu::GpuScene s = gpu::createGpuScene(*device, context.pipelines(), list);
  // 18 opaque draws: runs of 4 split by the mirrored ones (4, 9, 14: each a call of its own),
  // then the two transparent draws apart.
  std::vector<uint32_t> counts;
  for (const gpu::DrawCall& c : s.calls) counts.push_back(c.instanceCount);
  EXPECT_EQ(counts, (std::vector<uint32_t>{4, 1, 4, 1, 4, 1, 3, 1, 1}));
  // Every draw has exactly one instance slot.
  std::vector<uint32_t> slots = s.instanceData;
  std::sort(slots.begin(), slots.end());
  for (uint32_t i = 0; i < slots.size(); ++i) EXPECT_EQ(slots[i], i);
  EXPECT_EQ(slots.size(), 20u);
  gpu::destroyGpuScene(*device, s);
}

TEST(Instancing, InstancedDrawsGiveThePictureOfSeparateDraws) {
  REQUIRE_DEVICE(device);
  // Own Boxes are different meshes, so they are never grouped: one call per draw.
  scene::DrawList instanced = drawListOf(rowOfShapes(20, usedBox));
  scene::DrawList separate = drawListOf(rowOfShapes(20, ownBox));
  ASSERT_EQ(separate.meshes.size(), 20u);
  uint32_t before = device->validationMessages();
  for (gpu::Shading shading : {gpu::Shading::Flat, gpu::Shading::Gouraud, gpu::Shading::Phong}) {
    image::Image a = render(*device, instanced, 240, 120, shading, 4);
    image::Image b = render(*device, separate, 240, 120, shading, 4);
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    size_t drawn = std::count_if(a.rgb.begin(), a.rgb.end(), [](uint8_t v) { return v > 0; });
    EXPECT_GT(drawn, a.rgb.size() / 40) << "the boxes cover part of the picture";
    EXPECT_TRUE(a.rgb == b.rgb) << "shading " << int(shading) << ": see "
                                << writeFailureImages("instancing", a, b);
  }
  EXPECT_EQ(device->validationMessages(), before);
}
