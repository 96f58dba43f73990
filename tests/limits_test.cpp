// Hostile input at the library level: integer ranges, the USE depth and fan-out limits,
// transforms that overflow, and normal smoothing that stays linear.
#include <gtest/gtest.h>

#include <chrono>

#include "scene/flatten.h"
#include "scene/geometry.h"
#include "x3d/fields.h"
#include "x3d/parser.h"

namespace {

std::string wrap(const std::string& body) { return "<X3D><Scene>" + body + "</Scene></X3D>"; }

size_t countMessages(const x3d::Diagnostics& d, const std::string& part) {
  size_t n = 0;
  for (const auto& item : d.items) n += item.message.find(part) != std::string::npos;
  return n;
}

}  // namespace

TEST(Limits, Int32OutOfRangeIsBadNotWrapped) {
  std::vector<int32_t> v;
  std::string err = x3d::parseField("0 1 0x1FFFFFFFF 2 99999999999 -1", v);
  EXPECT_TRUE(err.starts_with(x3d::kValueKept)) << err;
  EXPECT_NE(err.find("2 value(s)"), std::string::npos) << err;
  EXPECT_EQ(v, (std::vector<int32_t>{0, 1, x3d::kBadInt32, 2, x3d::kBadInt32, -1}));
  // 32-bit hex keeps its bits (0xFFFFFFFF is -1), as browsers read it.
  EXPECT_EQ(x3d::parseField("0xFFFFFFFF -0x80000000 0x7fffffff", v), "");
  EXPECT_EQ(v, (std::vector<int32_t>{-1, INT32_MIN, INT32_MAX}));
  int32_t one = 7;
  EXPECT_NE(x3d::parseField("0x1FFFFFFFF", one), "");
  EXPECT_EQ(one, 7);
}

TEST(Limits, OneBadIndexDropsOnlyItsFace) {
  auto r = x3d::parseString(wrap(
      "<Shape><IndexedFaceSet coordIndex='0 1 2 -1 0 2 0x1FFFFFFFF -1 0 2 3'>"
      "<Coordinate point='0 0 0 1 0 0 1 1 0 0 1 0'/></IndexedFaceSet></Shape>"));
  ASSERT_TRUE(r.ok());
  scene::DrawList list = scene::flatten(r.scene, {}, r.diagnostics);
  ASSERT_EQ(list.meshes.size(), 1u);
  EXPECT_EQ(list.meshes[0].primitiveCount(), 2u);
  EXPECT_EQ(countMessages(r.diagnostics, "not a 32-bit integer"), 1u);
}

TEST(Limits, UseChainDeeperThanTheLimitIsCut) {
  std::string body = "<Group DEF='g0'><Shape><Box/></Shape></Group>";
  const int n = x3d::kMaxSceneDepth + 50;
  for (int i = 1; i < n; ++i)
    body += "<Group DEF='g" + std::to_string(i) + "'><Group USE='g" + std::to_string(i - 1) +
            "'/></Group>";
  auto r = x3d::parseString(wrap(body));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(countMessages(r.diagnostics, "deeper than 1000 levels (through USE)"), 1u);
  scene::DrawList list = scene::flatten(r.scene, {}, r.diagnostics);
  EXPECT_FALSE(r.diagnostics.hasErrors());
  // g_i is i + 3 levels deep (Group, Shape, Box): g998 loses its child, and every chain that
  // runs through it draws nothing, so g0 .. g997 draw one Box each.
  EXPECT_EQ(list.draws.size(), size_t(x3d::kMaxSceneDepth - 2));
}

TEST(Limits, UseFanOutStopsWithAnError) {
  std::string body = "<Group DEF='l0'><Shape><Box/></Shape></Group>";
  for (int i = 1; i <= 30; ++i) {
    std::string prev = "l" + std::to_string(i - 1);
    body += "<Group DEF='l" + std::to_string(i) + "'><Group USE='" + prev + "'/><Group USE='" +
            prev + "'/></Group>";
  }
  auto r = x3d::parseString(wrap(body));
  ASSERT_TRUE(r.ok());
  const auto start = std::chrono::steady_clock::now();
  scene::DrawList list = scene::flatten(r.scene, {.maxInstances = 100'000}, r.diagnostics);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_TRUE(r.diagnostics.hasErrors());
  EXPECT_EQ(countMessages(r.diagnostics, "more than 100000 node instances"), 1u);
  EXPECT_TRUE(list.draws.empty());

  x3d::Diagnostics again;
  scene::flatten(r.scene, {.maxTriangles = 1000}, again);
  EXPECT_EQ(countMessages(again, "more than 1000 triangles"), 1u);
}

TEST(Limits, OverflowingTransformDropsTheShapeWithOneWarning) {
  auto r = x3d::parseString(wrap(
      "<Transform DEF='big' scale='1e30 1e30 1e30'><Transform scale='1e30 1e30 1e30'>"
      "<Shape><Box/></Shape></Transform></Transform><Transform USE='big'/>"
      "<Shape><Sphere/></Shape>"));
  ASSERT_TRUE(r.ok());
  scene::DrawList list = scene::flatten(r.scene, {}, r.diagnostics);
  EXPECT_EQ(list.draws.size(), 1u);  // the Sphere
  EXPECT_EQ(countMessages(r.diagnostics, "inf or NaN"), 1u);
}

TEST(Limits, RotationAxisOfAnyLength) {
  auto matrixOf = [](const std::string& rotation) {
    auto r = x3d::parseString(wrap("<Transform rotation='" + rotation + "'><Shape><Box/></Shape></Transform>"));
    scene::DrawList list = scene::flatten(r.scene, {}, r.diagnostics);
    EXPECT_TRUE(r.diagnostics.items.empty());
    return list.draws.at(0).worldFromLocal;
  };
  glm::mat4 big = matrixOf("1e30 0 1e30 0.5"), unit = matrixOf("1 0 1 0.5");
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(big[c][k], unit[c][k], 1e-6f);
}

// 200k triangles around one point: smoothing took minutes when it compared every pair of faces
// at the point. A flat disc smooths to its plane's normal everywhere.
TEST(Limits, SmoothingAFanOf200kTrianglesGivesThePlanesNormal) {
  const int n = 200000;
  std::string points = "0 0 0", index;
  for (int i = 0; i < n; ++i) {
    double a = 2 * 3.14159265358979 * i / n;
    points += " " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0";
    index += "0 " + std::to_string(1 + i) + " " + std::to_string(1 + (i + 1) % n) + " -1 ";
  }
  auto r = x3d::parseString(wrap("<Shape><IndexedFaceSet creaseAngle='3' coordIndex='" + index +
                                 "'><Coordinate point='" + points + "'/></IndexedFaceSet></Shape>"));
  ASSERT_TRUE(r.ok());
  // How fast is counted, not timed: Smoothing.WorkIsLinearInTheCornersAroundOnePoint.
  scene::DrawList list = scene::flatten(r.scene, {}, r.diagnostics);
  ASSERT_EQ(list.meshes.size(), 1u);
  for (const scene::PointNormal& v : list.meshes[0].vertices) {
    EXPECT_NEAR(v.normal.z, 1.0f, 1e-5f);
    if (std::abs(v.normal.z - 1.0f) > 1e-5f) break;
  }
}
