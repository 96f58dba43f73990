#include <gtest/gtest.h>

#include <cmath>

#include "scene/geometry.h"
#include "x3d/parser.h"

using namespace scene;

namespace {

// Parses a single geometry node (inside a Shape) and builds its mesh.
struct Built {
  Mesh mesh;
  std::vector<Vertex> corners;  // the triangles' corners, three per triangle, in order
  x3d::Diagnostics diagnostics;
};

std::vector<Vertex> cornersOf(const Mesh& m) {
  std::vector<Vertex> out;
  for (uint32_t i : m.indices) out.push_back(m.vertex(i));
  return out;
}

Built build(const std::string& geometryXml) {
  auto r = x3d::parseString("<X3D><Scene><Shape>" + geometryXml + "</Shape></Scene></X3D>");
  EXPECT_TRUE(r.ok());
  auto shape = std::dynamic_pointer_cast<x3d::Shape>(r.scene.roots.at(0));
  Built b;
  b.mesh = buildMesh(*shape->geometry, b.diagnostics);
  b.corners = cornersOf(b.mesh);
  return b;
}

size_t triangles(const Mesh& m) { return m.primitiveCount(); }

void expectNear(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

// Two unit squares sharing the edge x=0, folded 90 degrees: one in the XY plane (normal +Z),
// one in the YZ plane (normal +X).
const char* kFold = R"(<Coordinate point="0 0 0, 1 0 0, 1 1 0, 0 1 0, 0 0 1, 0 1 1"/>)";

}  // namespace

TEST(Geometry, TriangleSetCountsAndFacetedNormals) {
  Built b = build(R"(<TriangleSet><Coordinate point="0 0 0 1 0 0 0 1 0  1 0 0 1 1 0 0 1 0"/></TriangleSet>)");
  EXPECT_EQ(triangles(b.mesh), 2u);
  EXPECT_TRUE(b.diagnostics.items.empty());
  for (const Vertex& v : b.corners) expectNear(v.normal, {0, 0, 1});
}

TEST(Geometry, TriangleSetLeftoverPointsWarn) {
  Built b = build(R"(<TriangleSet><Coordinate point="0 0 0 1 0 0 0 1 0 5 5 5"/></TriangleSet>)");
  EXPECT_EQ(triangles(b.mesh), 1u);
  ASSERT_EQ(b.diagnostics.items.size(), 1u);
  EXPECT_NE(b.diagnostics.items[0].message.find("multiple of 3"), std::string::npos);
}

TEST(Geometry, IndexedFaceSetFanTriangulatesPolygons) {
  Built b = build(R"(<IndexedFaceSet coordIndex="0 1 2 3 -1 0 3 5 4">)" + std::string(kFold) +
                  "</IndexedFaceSet>");
  EXPECT_EQ(triangles(b.mesh), 4u) << "two quads, the last one without a closing -1";
}

TEST(Geometry, WindingIsCounterClockwiseAndCcwFalseFlipsIt) {
  const char* tri = R"(<Coordinate point="0 0 0 1 0 0 0 1 0"/>)";
  Built ccw = build(std::string("<IndexedFaceSet coordIndex='0 1 2'>") + tri + "</IndexedFaceSet>");
  Built cw = build(std::string("<IndexedFaceSet ccw='false' coordIndex='0 1 2'>") + tri +
                   "</IndexedFaceSet>");
  auto area = [](const Mesh& m) {
    return glm::cross(m.vertices[1].position - m.vertices[0].position,
                      m.vertices[2].position - m.vertices[0].position);
  };
  EXPECT_GT(area(ccw.mesh).z, 0.0f);
  expectNear(ccw.corners[0].normal, {0, 0, 1});
  EXPECT_LT(area(cw.mesh).z, 0.0f) << "ccw FALSE: the front face is the other side";
  expectNear(cw.corners[0].normal, {0, 0, -1});
  expectNear(cw.corners[0].faceNormal, {0, 0, -1});
}

TEST(Geometry, CreaseAngleZeroKeepsFacesFlat) {
  Built b = build(R"(<IndexedFaceSet coordIndex="0 1 2 3 -1 0 3 5 4 -1">)" + std::string(kFold) +
                  "</IndexedFaceSet>");
  ASSERT_EQ(triangles(b.mesh), 4u);
  for (int i = 0; i < 6; ++i) expectNear(b.corners[i].normal, {0, 0, 1});
  for (int i = 6; i < 12; ++i) expectNear(b.corners[i].normal, {1, 0, 0});
}

TEST(Geometry, CreaseAnglePiAveragesAcrossSharedPoints) {
  Built b = build(R"(<IndexedFaceSet creaseAngle="3.1416" coordIndex="0 1 2 3 -1 0 3 5 4 -1">)" +
                  std::string(kFold) + "</IndexedFaceSet>");
  ASSERT_EQ(triangles(b.mesh), 4u);
  const glm::vec3 shared = glm::normalize(glm::vec3(1, 0, 1));
  for (const Vertex& v : b.corners) {
    bool onEdge = v.position.x == 0.0f && v.position.z == 0.0f;  // points 0 and 3
    if (onEdge) expectNear(v.normal, shared);
    else expectNear(v.normal, v.faceNormal);
  }
}

TEST(Geometry, CreaseAngleBelowTheFoldKeepsItSharp) {
  Built b = build(R"(<IndexedFaceSet creaseAngle="1.5" coordIndex="0 1 2 3 -1 0 3 5 4 -1">)" +
                  std::string(kFold) + "</IndexedFaceSet>");
  for (const Vertex& v : b.corners) expectNear(v.normal, v.faceNormal);
}

TEST(Geometry, IndexedTriangleSetAveragesSharedIndices) {
  Built b = build(R"(<IndexedTriangleSet index="0 1 2 0 3 5">)" + std::string(kFold) +
                  "</IndexedTriangleSet>");
  ASSERT_EQ(triangles(b.mesh), 2u);
  // Point 0 is shared by a +Z and a +X triangle: the unweighted average of the two.
  expectNear(b.corners[0].normal, glm::normalize(glm::vec3(1, 0, 1)));
  expectNear(b.corners[1].normal, {0, 0, 1});
  expectNear(b.corners[5].normal, {1, 0, 0});
}

TEST(Geometry, TriangleStripsAlternateWinding) {
  // A strip over a 3x2 grid in the XY plane: 4 triangles, all facing +Z.
  Built b = build(R"(<IndexedTriangleStripSet index="0 3 1 4 2 5 -1">
      <Coordinate point="0 1 0, 1 1 0, 2 1 0, 0 0 0, 1 0 0, 2 0 0"/></IndexedTriangleStripSet>)");
  ASSERT_EQ(triangles(b.mesh), 4u);
  for (const Vertex& v : b.corners) expectNear(v.faceNormal, {0, 0, 1});
}

TEST(Geometry, GivenNormalsAreUsed) {
  Built b = build(R"(<IndexedFaceSet coordIndex="0 1 2" normalIndex="0 0 1">
      <Coordinate point="0 0 0 1 0 0 0 1 0"/><Normal vector="0 0 2, 0 1 0"/></IndexedFaceSet>)");
  ASSERT_EQ(triangles(b.mesh), 1u);
  expectNear(b.corners[0].normal, {0, 0, 1});
  expectNear(b.corners[2].normal, {0, 1, 0});
}

TEST(Geometry, PerFaceColours) {
  Built b = build(R"(<IndexedFaceSet colorPerVertex="false" coordIndex="0 1 2 -1 0 2 3" colorIndex="1 0">
      <Coordinate point="0 0 0 1 0 0 1 1 0 0 1 0"/><Color color="1 0 0, 0 0 1"/></IndexedFaceSet>)");
  ASSERT_EQ(triangles(b.mesh), 2u);
  EXPECT_TRUE(b.mesh.hasColor);
  EXPECT_EQ(b.corners[0].color, glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(b.corners[3].color, glm::vec4(1, 0, 0, 1));
}

TEST(Geometry, BadIndicesDropFacesWithOneWarning) {
  Built b = build(R"(<IndexedFaceSet coordIndex="0 1 2 -1 0 1 9 -1 0 7 8 -1 0 1">
      <Coordinate point="0 0 0 1 0 0 0 1 0"/></IndexedFaceSet>)");
  EXPECT_EQ(triangles(b.mesh), 1u);
  ASSERT_EQ(b.diagnostics.items.size(), 2u);
  EXPECT_NE(b.diagnostics.items[0].message.find("2 face(s) index points outside"), std::string::npos)
      << b.diagnostics.items[0].message;
  EXPECT_NE(b.diagnostics.items[1].message.find("fewer than 3"), std::string::npos);
}

TEST(Geometry, BoxIsTwelveOutwardTriangles) {
  Built b = build("<Box size='2 4 6'/>");
  ASSERT_EQ(triangles(b.mesh), 12u);
  for (size_t i = 0; i < b.corners.size(); i += 3) {
    glm::vec3 centre = (b.corners[i].position + b.corners[i + 1].position +
                        b.corners[i + 2].position) / 3.0f;
    EXPECT_GT(glm::dot(b.corners[i].faceNormal, centre), 0.0f) << "outward, CCW from outside";
    EXPECT_EQ(b.corners[i].normal, b.corners[i].faceNormal) << "faceted";
  }
  for (const Vertex& v : b.corners) {
    EXPECT_EQ(std::abs(v.position.x), 1.0f);
    EXPECT_EQ(std::abs(v.position.y), 2.0f);
    EXPECT_EQ(std::abs(v.position.z), 3.0f);
  }
}

TEST(Geometry, SphereTessellation) {
  Built b = build("<Sphere radius='2'/>");
  // 32 segments: 2 x 32 pole triangles and 12 bands of 32 quads.
  EXPECT_EQ(triangles(b.mesh), 2u * 32 + 12u * 32 * 2);
  for (size_t i = 0; i < b.corners.size(); ++i) {
    const Vertex& v = b.corners[i];
    EXPECT_NEAR(glm::length(v.position), 2.0f, 1e-5f);
    // Generated smooth normals point outwards, close to the exact sphere normal.
    EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position)), 0.99f);
    if (i % 3 == 0) {
      glm::vec3 c = (v.position + b.corners[i + 1].position + b.corners[i + 2].position);
      EXPECT_GT(glm::dot(v.faceNormal, c), 0.0f);
    }
  }
}

// --- The other triangle and quad sets ---------------------------------------------------------

namespace {

glm::vec3 triangleCross(const Built& b, size_t t) {
  return glm::cross(b.corners[3 * t + 1].position - b.corners[3 * t].position,
                    b.corners[3 * t + 2].position - b.corners[3 * t].position);
}

float totalArea(const Built& b) {
  float sum = 0.0f;
  for (size_t t = 0; t < triangles(b.mesh); ++t) sum += glm::length(triangleCross(b, t)) / 2;
  return sum;
}

// Every triangle is wound counter-clockwise around `normal` (its front face points that way).
void expectAllFacing(const Built& b, glm::vec3 normal) {
  for (size_t t = 0; t < triangles(b.mesh); ++t) {
    EXPECT_GT(glm::dot(triangleCross(b, t), normal), 0.0f) << "triangle " << t;
    expectNear(b.corners[3 * t].faceNormal, normal);
  }
}

bool warned(const Built& b, const std::string& text) {
  for (const auto& d : b.diagnostics.items)
    if (d.message.find(text) != std::string::npos) return true;
  return false;
}

// A 2 x 1 grid of points in the XY plane, row y=1 then row y=0.
const char* kGrid = R"(<Coordinate point="0 1 0, 1 1 0, 2 1 0, 0 0 0, 1 0 0, 2 0 0"/>)";

}  // namespace

TEST(Geometry, TriangleStripSetTakesPointsStripByStrip) {
  // Strip one: 4 points (2 triangles) zig-zagging over the grid; strip two: 3 points.
  Built b = build(R"(<TriangleStripSet stripCount="4 3"><Coordinate point="
      0 1 0, 0 0 0, 1 1 0, 1 0 0,   5 0 0, 6 0 0, 5 1 0"/></TriangleStripSet>)");
  ASSERT_EQ(triangles(b.mesh), 3u);
  EXPECT_TRUE(b.diagnostics.items.empty());
  expectAllFacing(b, {0, 0, 1});
  EXPECT_EQ(b.corners[6].position, glm::vec3(5, 0, 0)) << "the second strip starts at point 4";
}

TEST(Geometry, TriangleStripSetSmoothsAcrossItsSharedPoints) {
  // Four triangles folded along the Y axis: two face +X, two +Z. Points 2 and 3 are on the fold.
  Built b = build(R"(<TriangleStripSet stripCount="6"><Coordinate point="
      0 1 1, 0 0 1, 0 1 0, 0 0 0, 1 1 0, 1 0 0"/></TriangleStripSet>)");
  ASSERT_EQ(triangles(b.mesh), 4u);
  for (int i = 0; i < 6; ++i) expectNear(b.corners[i].faceNormal, {1, 0, 0});
  for (int i = 6; i < 12; ++i) expectNear(b.corners[i].faceNormal, {0, 0, 1});
  // Unweighted over the triangles using the point: (0 1 0) is in two +X and one +Z triangle.
  for (const Vertex& v : b.corners) {
    if (v.position == glm::vec3(0, 1, 0)) expectNear(v.normal, glm::normalize(glm::vec3(2, 0, 1)));
    if (v.position == glm::vec3(0, 0, 0)) expectNear(v.normal, glm::normalize(glm::vec3(1, 0, 2)));
    if (v.position.z == 1.0f) expectNear(v.normal, {1, 0, 0});
    if (v.position.x == 1.0f) expectNear(v.normal, {0, 0, 1});
  }
}

TEST(Geometry, StripAndFanCountsBelowThreeOrPastTheEndWarn) {
  Built b = build(R"(<TriangleStripSet stripCount="2 3 4"><Coordinate point="
      9 9 9, 9 9 9, 0 0 0, 1 0 0, 0 1 0, 5 5 5"/></TriangleStripSet>)");
  EXPECT_EQ(triangles(b.mesh), 1u) << "the 2 is skipped (its points too), the 4 runs out";
  EXPECT_EQ(b.corners[0].position, glm::vec3(0, 0, 0));
  EXPECT_EQ(b.diagnostics.items.size(), 2u);
  EXPECT_TRUE(warned(b, "1 stripCount value(s) below 3"));
  EXPECT_TRUE(warned(b, "stripCount adds up to 9 points but the Coordinate has 6"));
}

TEST(Geometry, TriangleFanSetFansFromEachFirstPoint) {
  // A fan of 5 points over the unit square's corners and one more: 3 triangles; then a fan of 3.
  Built b = build(R"(<TriangleFanSet fanCount="5 3"><Coordinate point="
      0 0 0, 1 0 0, 1 1 0, 0.5 1.5 0, 0 1 0,   5 0 0, 6 0 0, 5 1 0"/></TriangleFanSet>)");
  ASSERT_EQ(triangles(b.mesh), 4u);
  EXPECT_TRUE(b.diagnostics.items.empty());
  expectAllFacing(b, {0, 0, 1});
  for (int t = 0; t < 3; ++t) EXPECT_EQ(b.corners[3 * t].position, glm::vec3(0, 0, 0));
  EXPECT_NEAR(totalArea(b), 1.0f + 0.25f + 0.5f, 1e-6f);
  for (const Vertex& v : b.corners) expectNear(v.normal, {0, 0, 1});
}

TEST(Geometry, IndexedTriangleFanSetSplitsFansAtMinusOne) {
  Built b = build(std::string(R"(<IndexedTriangleFanSet index="3 4 1 0 -1 4 5 2 1">)") + kGrid +
                  "</IndexedTriangleFanSet>");
  ASSERT_EQ(triangles(b.mesh), 4u) << "two fans of 4 points, the last without a closing -1";
  expectAllFacing(b, {0, 0, 1});
  EXPECT_NEAR(totalArea(b), 2.0f, 1e-6f);
  EXPECT_EQ(b.corners[6].position, glm::vec3(1, 0, 0)) << "the second fan's centre is point 4";
}

TEST(Geometry, QuadSetIsFacetedPerQuad) {
  // The fold as two quads of their own points: nothing shared, so no smoothing.
  Built b = build(R"(<QuadSet><Coordinate point="0 0 0, 1 0 0, 1 1 0, 0 1 0,
      0 0 1, 0 0 0, 0 1 0, 0 1 1, 7 7 7"/></QuadSet>)");
  ASSERT_EQ(triangles(b.mesh), 4u);
  for (int i = 0; i < 6; ++i) expectNear(b.corners[i].normal, {0, 0, 1});
  for (int i = 6; i < 12; ++i) expectNear(b.corners[i].normal, {1, 0, 0});
  ASSERT_EQ(b.diagnostics.items.size(), 1u);
  EXPECT_TRUE(warned(b, "9 points, not a multiple of 4; the last 1 are ignored"));
}

TEST(Geometry, IndexedQuadSetSmoothsSharedIndicesAndColoursPerQuad) {
  Built b = build(R"(<IndexedQuadSet colorPerVertex="false" index="0 1 2 3 4 0 3 5">)" +
                  std::string(kFold) + R"(<Color color="1 0 0, 0 0 1"/></IndexedQuadSet>)");
  ASSERT_EQ(triangles(b.mesh), 4u);
  const glm::vec3 shared = glm::normalize(glm::vec3(1, 0, 1));
  for (const Vertex& v : b.corners) {
    bool onEdge = v.position.x == 0.0f && v.position.z == 0.0f;
    if (onEdge) expectNear(v.normal, shared);
    else expectNear(v.normal, v.faceNormal);
  }
  for (int i = 0; i < 6; ++i) EXPECT_EQ(b.corners[i].color, glm::vec4(1, 0, 0, 1));
  for (int i = 6; i < 12; ++i) EXPECT_EQ(b.corners[i].color, glm::vec4(0, 0, 1, 1));
}

// --- Concave polygons -------------------------------------------------------------------------

namespace {

// An L (area 3) and a U (area 7: a 3 x 3 square less its 1 x 2 notch), counter-clockwise in XY.
const char* kL = "0 0 0, 2 0 0, 2 1 0, 1 1 0, 1 2 0, 0 2 0";
const char* kU = "0 0 0, 3 0 0, 3 3 0, 2 3 0, 2 1 0, 1 1 0, 1 3 0, 0 3 0";

Built face(const std::string& points, bool convex, const std::string& extra = "") {
  size_t count = std::count(points.begin(), points.end(), ',') + 1;
  std::string index;
  for (size_t i = 0; i < count; ++i) index += std::to_string(i) + " ";
  return build("<IndexedFaceSet convex='" + std::string(convex ? "true" : "false") +
               "' coordIndex='" + index + "' " + extra + "><Coordinate point='" + points +
               "'/></IndexedFaceSet>");
}

}  // namespace

TEST(Geometry, ConcaveFacesKeepTheirAreaExactly) {
  Built l = face(kL, false);
  EXPECT_EQ(triangles(l.mesh), 4u) << "n - 2 triangles";
  EXPECT_FLOAT_EQ(totalArea(l), 3.0f);
  expectAllFacing(l, {0, 0, 1});
  Built u = face(kU, false);
  EXPECT_EQ(triangles(u.mesh), 6u);
  EXPECT_FLOAT_EQ(totalArea(u), 7.0f);
  expectAllFacing(u, {0, 0, 1});
  EXPECT_TRUE(l.diagnostics.items.empty() && u.diagnostics.items.empty())
      << "convex FALSE is supported: no warning";
}

TEST(Geometry, ConvexTrueKeepsTheFan) {
  Built u = face(kU, true);
  ASSERT_EQ(triangles(u.mesh), 6u);
  for (int t = 0; t < 6; ++t) EXPECT_EQ(u.corners[3 * t].position, glm::vec3(0, 0, 0));
  EXPECT_GT(totalArea(u), 7.5f) << "the fan over the notch overlaps itself: what X_ITE draws too";
}

TEST(Geometry, ConcaveFacesInAnyPlaneAndWithCcwFalse) {
  // The U in the YZ plane, counter-clockwise seen from -X, and the L written clockwise with ccw
  // FALSE.
  Built u = face("0 0 0, 0 -3 0, 0 -3 3, 0 -2 3, 0 -2 1, 0 -1 1, 0 -1 3, 0 0 3", false);
  EXPECT_FLOAT_EQ(totalArea(u), 7.0f);
  expectAllFacing(u, {-1, 0, 0});
  Built l = face("0 2 0, 1 2 0, 1 1 0, 2 1 0, 2 0 0, 0 0 0", false, "ccw='false'");
  EXPECT_FLOAT_EQ(totalArea(l), 3.0f);
  expectAllFacing(l, {0, 0, 1});
}

TEST(Geometry, CollinearCornersLoseNoArea) {
  // A 2 x 2 square with a point in the middle of every edge and two on the top edge.
  Built b = face("0 0 0, 1 0 0, 2 0 0, 2 1 0, 2 2 0, 1.5 2 0, 1 2 0, 0.5 2 0, 0 2 0, 0 1 0",
                 false);
  EXPECT_FLOAT_EQ(totalArea(b), 4.0f);
  expectAllFacing(b, {0, 0, 1});
  // The U with its notch floor split at a collinear point, and a repeated point.
  Built u = face("0 0 0, 3 0 0, 3 3 0, 2 3 0, 2 1 0, 1.5 1 0, 1.5 1 0, 1 1 0, 1 3 0, 0 3 0",
                 false);
  EXPECT_FLOAT_EQ(totalArea(u), 7.0f);
  expectAllFacing(u, {0, 0, 1});
}

TEST(Geometry, AHoleJoinedByABridgeIsLeftOpen) {
  // A 4 x 4 square with a 2 x 2 hole, written as one polygon that goes in along the bridge from
  // (0 0) to (1 1), round the hole clockwise and back: the way fonts and exporters write holes.
  Built b = face("0 0 0, 4 0 0, 4 4 0, 0 4 0, 0 0 0, 1 1 0, 1 3 0, 3 3 0, 3 1 0, 1 1 0", false);
  EXPECT_FLOAT_EQ(totalArea(b), 12.0f);
  expectAllFacing(b, {0, 0, 1});
}

TEST(Geometry, TriangulatePolygonHandlesManyCorners) {
  // A comb of 200 teeth: 803 corners, deeply concave, with 401 corners in a line along the
  // base's top. Area: base 200 x 1 plus 200 teeth of 0.5 x 1.
  std::vector<glm::vec3> comb{{0, 0, 0}, {200, 0, 0}};
  for (int t = 199; t >= 0; --t) {
    comb.push_back({t + 1.0f, 1, 0});
    comb.push_back({t + 1.0f, 2, 0});
    comb.push_back({t + 0.5f, 2, 0});
    comb.push_back({t + 0.5f, 1, 0});
  }
  comb.push_back({0, 1, 0});
  std::vector<uint32_t> tris = triangulatePolygon(comb);
  ASSERT_EQ(tris.size(), 3 * (comb.size() - 2));
  double area = 0;
  for (size_t i = 0; i < tris.size(); i += 3) {
    glm::vec3 c = glm::cross(comb[tris[i + 1]] - comb[tris[i]], comb[tris[i + 2]] - comb[tris[i]]);
    EXPECT_GT(c.z, 0.0f);
    area += c.z / 2;
  }
  EXPECT_NEAR(area, 300.0, 1e-3);
}

TEST(Geometry, TriangulatePolygonDropsRepeatedCorners) {
  // A gear of 60 teeth (inner radius 0.47, outer 0.52), counter-clockwise, each tooth's first
  // corner written twice and the first corner again at the end, as an exporter wrote a real
  // Extrusion's crossSection: its cap came out empty while the repeats stalled the ear search.
  std::vector<glm::vec3> gear;
  double expected = 0;
  std::vector<glm::dvec2> ring;
  for (int t = 0; t < 60; ++t)
    for (int k = 0; k < 4; ++k) {
      const double a = (t + k / 4.0) * 2 * 3.14159265358979 / 60, r = k == 1 || k == 2 ? 0.52 : 0.47;
      ring.push_back({r * std::cos(a), r * std::sin(a)});
      gear.push_back({float(ring.back().x), float(ring.back().y), 0.0f});
      if (k == 0) gear.push_back(gear.back());
    }
  gear.push_back(gear.front());
  for (size_t i = 0; i < ring.size(); ++i) {
    const glm::dvec2 &p = ring[i], &q = ring[(i + 1) % ring.size()];
    expected += (p.x * q.y - q.x * p.y) / 2;
  }
  std::vector<uint32_t> tris = triangulatePolygon(gear);
  double area = 0;
  for (size_t i = 0; i < tris.size(); i += 3) {
    glm::vec3 c = glm::cross(gear[tris[i + 1]] - gear[tris[i]], gear[tris[i + 2]] - gear[tris[i]]);
    EXPECT_GE(c.z, 0.0f);
    area += c.z / 2;
  }
  EXPECT_NEAR(area, expected, 1e-4);
  EXPECT_EQ(tris.size(), 3 * (ring.size() - 2)) << "a triangle for each corner that remains, less two";
}

TEST(Geometry, DegenerateFacesAreDroppedWithOneWarning) {
  // A good triangle, three points on a line, a face with only two distinct points, a point thrice.
  Built b = build(R"(<IndexedFaceSet coordIndex="0 1 2 -1 0 1 3 -1 0 1 0 1 -1 2 2 2 -1">
      <Coordinate point="0 0 0, 1 0 0, 0 1 0, 3 0 0"/></IndexedFaceSet>)");
  EXPECT_EQ(triangles(b.mesh), 1u);
  ASSERT_EQ(b.diagnostics.items.size(), 1u);
  EXPECT_TRUE(warned(b, "<IndexedFaceSet>: 3 degenerate face(s) (zero area) dropped"))
      << b.diagnostics.items[0].message;
  Built flat = build("<Box size='2 2 0'/>");
  EXPECT_EQ(triangles(flat.mesh), 4u) << "a flat Box keeps its two faces";
  EXPECT_TRUE(flat.diagnostics.items.empty()) << "and says nothing about its zero-area sides";
}

// --- Texture coordinates ----------------------------------------------------------------------

TEST(Geometry, TexCoordIndexPicksTextureCoordinatesPerCorner) {
  // textura.x3d: two triangles of a square, the texture's corners on the square's corners.
  Built b = build(R"(<IndexedFaceSet coordIndex="0 1 2 -1 2 3 0 -1" texCoordIndex="3 2 1 -1 1 0 3 -1">
      <Coordinate point="-1 -1 0, 1 -1 0, 1 1 0, -1 1 0"/>
      <TextureCoordinate point="0 0, 1 0, 1 1, 0 1"/></IndexedFaceSet>)");
  ASSERT_EQ(triangles(b.mesh), 2u);
  EXPECT_TRUE(b.diagnostics.items.empty());
  EXPECT_EQ(b.corners[0].texCoord, glm::vec2(0, 1));
  EXPECT_EQ(b.corners[1].texCoord, glm::vec2(1, 1));
  EXPECT_EQ(b.corners[2].texCoord, glm::vec2(1, 0));
  EXPECT_EQ(b.corners[4].texCoord, glm::vec2(0, 0));
}

TEST(Geometry, EmptyTexCoordIndexFollowsCoordIndex) {
  Built b = build(R"(<IndexedFaceSet coordIndex="0 1 2"><Coordinate point="-1 -1 0 1 -1 0 0 1 0"/>
      <TextureCoordinate point="0 0 1 0 0.5 1"/></IndexedFaceSet>)");
  ASSERT_EQ(triangles(b.mesh), 1u);
  EXPECT_EQ(b.corners[2].texCoord, glm::vec2(0.5f, 1));
  Built strip = build(R"(<IndexedTriangleStripSet index="2 1 0"><Coordinate point="-1 -1 0 1 -1 0 0 1 0"/>
      <TextureCoordinate point="0 0 1 0 0.5 1"/></IndexedTriangleStripSet>)");
  ASSERT_EQ(triangles(strip.mesh), 1u);
  for (const Vertex& v : strip.corners)
    EXPECT_EQ(v.texCoord, glm::vec2((v.position.x + 1) / 2, (v.position.y + 1) / 2))
        << "the triangle sets index texture coordinates like the points";
}

TEST(Geometry, TooFewTextureCoordinatesWarnAndFallBackToTheDefault) {
  Built b = build(R"(<IndexedFaceSet coordIndex="0 1 2" texCoordIndex="0 1 5">
      <Coordinate point="0 0 0 2 0 0 0 1 0"/><TextureCoordinate point="0 0 1 0"/></IndexedFaceSet>)");
  ASSERT_EQ(b.diagnostics.items.size(), 1u);
  EXPECT_TRUE(warned(b, "the TextureCoordinate node has too few points"));
  EXPECT_EQ(b.corners[1].texCoord, glm::vec2(1, 0));
  EXPECT_EQ(b.corners[2].texCoord, glm::vec2(0, 0.5f));
}

TEST(Geometry, DefaultTextureCoordinatesSpanTheBoundingBox) {
  // X3D 13.3.6: S along the longest side (here Z, 4 long), T along the next (Y, 2): both scaled
  // by the longest, so T ends at 0.5. X (1 long) is unused. Point 3 is in no face.
  Built b = build(R"(<IndexedFaceSet coordIndex="0 1 2 -1"><Coordinate point="
      1 1 1, 0 3 1, 1 1 5, 50 50 50"/></IndexedFaceSet>)");
  ASSERT_EQ(triangles(b.mesh), 1u);
  EXPECT_EQ(b.corners[0].texCoord, glm::vec2(0, 0));
  EXPECT_EQ(b.corners[1].texCoord, glm::vec2(0, 0.5f));
  EXPECT_EQ(b.corners[2].texCoord, glm::vec2(1, 0));
  Built set = build(R"(<TriangleSet><Coordinate point="0 0 0, 4 0 0, 0 2 0"/></TriangleSet>)");
  EXPECT_EQ(set.corners[1].texCoord, glm::vec2(1, 0));
  EXPECT_EQ(set.corners[2].texCoord, glm::vec2(0, 0.5f));
}

// --- Primitives -------------------------------------------------------------------------------

TEST(Geometry, BoxTexCoordsPutTheWholeTextureOnEachFace) {
  Built b = build("<Box/>");
  ASSERT_EQ(triangles(b.mesh), 12u);
  for (const Vertex& v : b.corners) {
    glm::vec3 n = v.faceNormal, p = v.position;
    // Seen from outside each face is upright: front S along +X; back along -X; right along -Z;
    // left along +Z; T up (+Y) on the sides; top T along -Z; bottom T along +Z.
    glm::vec2 expected;
    if (n.z > 0.5f) expected = {(p.x + 1) / 2, (p.y + 1) / 2};
    else if (n.z < -0.5f) expected = {(1 - p.x) / 2, (p.y + 1) / 2};
    else if (n.x > 0.5f) expected = {(1 - p.z) / 2, (p.y + 1) / 2};
    else if (n.x < -0.5f) expected = {(p.z + 1) / 2, (p.y + 1) / 2};
    else if (n.y > 0.5f) expected = {(p.x + 1) / 2, (1 - p.z) / 2};
    else expected = {(p.x + 1) / 2, (p.z + 1) / 2};
    EXPECT_EQ(v.texCoord, expected) << "at " << p.x << " " << p.y << " " << p.z;
  }
}

TEST(Geometry, SphereTexCoordsWrapFromMinusZ) {
  Built b = build("<Sphere/>");
  for (const Vertex& v : b.corners) {
    glm::vec3 p = v.position;
    EXPECT_NEAR(v.texCoord.y, std::acos(std::clamp(p.y, -1.0f, 1.0f)) / x3d::kPi * -1 + 1, 1e-5f);
    if (std::abs(p.y) > 0.999f) continue;  // poles: S of the triangle's middle
    // S = angle from -Z towards -X over 2 pi; at the seam 0 or 1.
    float s = std::atan2(-p.x, -p.z) / (2 * x3d::kPi);
    if (s < 0) s += 1;
    if (s < 1e-6f && v.texCoord.x > 0.5f) s = 1;
    EXPECT_NEAR(v.texCoord.x, s, 1e-5f) << p.x << " " << p.y << " " << p.z;
  }
}

namespace {

// Every triangle faces away from the primitive's axis (the Y axis) or along +-Y for caps.
void expectOutward(const Built& b) {
  for (size_t t = 0; t < triangles(b.mesh); ++t) {
    glm::vec3 centre = (b.corners[3 * t].position + b.corners[3 * t + 1].position +
                        b.corners[3 * t + 2].position) / 3.0f;
    glm::vec3 n = b.corners[3 * t].faceNormal;
    EXPECT_GT(glm::dot(triangleCross(b, t), n), 0.0f) << "counter-clockwise, triangle " << t;
    EXPECT_GT(glm::dot(n, centre), 0.0f) << "outward, triangle " << t;
  }
}

}  // namespace

TEST(Geometry, ConeIsTwentySidesAndAFanBottom) {
  Built b = build("<Cone height='4' bottomRadius='3'/>");
  EXPECT_EQ(triangles(b.mesh), 20u + 18u);
  EXPECT_EQ(b.mesh.vertices.size(), 20u * 3 + 20u) << "one vertex per face corner";
  expectOutward(b);
  // Side normals are the exact cone normal (4, 3) / 5 in (radial, up); the apex takes the
  // normal half-way round its triangle.
  for (size_t t = 0; t < 20; ++t) {
    for (int k = 0; k < 2; ++k) {
      const Vertex& v = b.corners[3 * t + k];
      EXPECT_NEAR(v.position.y, -2.0f, 1e-6f);
      glm::vec3 radial = glm::normalize(glm::vec3(v.position.x, 0, v.position.z));
      expectNear(v.normal, radial * 0.8f + glm::vec3(0, 0.6f, 0));
    }
    const Vertex& apex = b.corners[3 * t + 2];
    EXPECT_EQ(apex.position, glm::vec3(0, 2, 0));
    float mid = 2 * x3d::kPi * (t + 0.5f) / 20;
    expectNear(apex.normal, glm::vec3(-std::sin(mid) * 0.8f, 0.6f, -std::cos(mid) * 0.8f));
    EXPECT_NEAR(apex.texCoord.x, (t + 0.5f) / 20, 1e-6f);
    EXPECT_EQ(apex.texCoord.y, 1.0f);
  }
  EXPECT_EQ(b.corners[0].position, glm::vec3(0, -2, -3)) << "segment 0 at -Z";
  EXPECT_EQ(b.corners[0].texCoord, glm::vec2(0, 0));
  for (size_t i = 60; i < b.corners.size(); ++i) {
    expectNear(b.corners[i].normal, {0, -1, 0});
    glm::vec3 p = b.corners[i].position;
    expectNear(glm::vec3(b.corners[i].texCoord, 0), {(p.x / 3 + 1) / 2, (p.z / 3 + 1) / 2, 0});
  }
  EXPECT_EQ(triangles(build("<Cone bottom='false'/>").mesh), 20u);
  EXPECT_EQ(triangles(build("<Cone side='false'/>").mesh), 18u);
}

TEST(Geometry, CylinderIsTwentyQuadsAndTwoCaps) {
  Built b = build("<Cylinder height='4' radius='3'/>");
  EXPECT_EQ(triangles(b.mesh), 40u + 18u + 18u);
  expectOutward(b);
  for (size_t i = 0; i < 120; ++i) {  // the side: smooth radial normals, S around, T up
    const Vertex& v = b.corners[i];
    expectNear(v.normal, glm::normalize(glm::vec3(v.position.x, 0, v.position.z)));
    EXPECT_EQ(v.texCoord.y, v.position.y > 0 ? 1.0f : 0.0f);
  }
  for (size_t i = 120; i < b.corners.size(); ++i) {
    const Vertex& v = b.corners[i];
    bool top = v.position.y > 0;
    expectNear(v.normal, {0, top ? 1.0f : -1.0f, 0});
    glm::vec3 p = v.position / 3.0f;
    glm::vec2 expected{(p.x + 1) / 2, top ? (1 - p.z) / 2 : (p.z + 1) / 2};
    EXPECT_NEAR(v.texCoord.x, expected.x, 1e-6f);
    EXPECT_NEAR(v.texCoord.y, expected.y, 1e-6f);
  }
  EXPECT_EQ(triangles(build("<Cylinder top='false' bottom='false'/>").mesh), 40u);
  EXPECT_EQ(triangles(build("<Cylinder side='false' top='false'/>").mesh), 18u);
}

namespace {

// A cone of n sides as an IndexedFaceSet: apex 0 at (0, 0, height), rim points 1..n on the unit
// circle; every side has its own normal, so the apex sees n distinct normals.
std::string coneXml(int n, float creaseAngle, float height = 1.0f) {
  std::string points = "0 0 " + std::to_string(height), index;
  for (int i = 0; i < n; ++i) {
    double a = 2 * 3.14159265358979 * i / n;
    points += " " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0";
    index += "0 " + std::to_string(1 + i) + " " + std::to_string(1 + (i + 1) % n) + " -1 ";
  }
  return "<IndexedFaceSet creaseAngle='" + std::to_string(creaseAngle) + "' coordIndex='" +
         index + "'><Coordinate point='" + points + "'/></IndexedFaceSet>";
}

struct Smoothed {
  Mesh mesh;
  TriangulateReport report;
  size_t corners = 0;
};

Smoothed smooth(const std::string& geometryXml) {
  auto r = x3d::parseString("<X3D><Scene><Shape>" + geometryXml + "</Shape></Scene></X3D>");
  EXPECT_TRUE(r.ok());
  auto shape = std::dynamic_pointer_cast<x3d::Shape>(r.scene.roots.at(0));
  Polygons polygons = polygonsOf(*shape->geometry, r.diagnostics);
  Smoothed s;
  s.corners = polygons.corners.size();
  s.mesh = triangulate(polygons, &s.report);
  return s;
}

}  // namespace

// Smoothing is linear in the number of corners whatever meets at one point: the work it counts
// grows 4x for 4x the sides of a cone (and stays within 257 steps a corner). Counted, not timed.
TEST(Smoothing, WorkIsLinearInTheCornersAroundOnePoint) {
  for (float crease : {1.0f, 3.0f}) {  // apex faceted (normals 90 degrees apart) / smoothed
    SCOPED_TRACE(crease);
    Smoothed small = smooth(coneXml(5000, crease)), large = smooth(coneXml(20000, crease));
    EXPECT_LE(large.report.smoothingSteps, 257u * large.corners);
    EXPECT_LE(double(large.report.smoothingSteps), 4.2 * double(small.report.smoothingSteps));
    EXPECT_GE(double(large.report.smoothingSteps), 3.8 * double(small.report.smoothingSteps));
  }
}

// A cone of 1000 sides at creaseAngle 2: every side is within 90 degrees of every other, so
// the apex normal averages them all (the axis), as it does for a cone of 100 sides (compared
// face against face), and each rim point averages its two sides.
TEST(Smoothing, AnApexOfMoreThan256NormalsWithinTheCreaseIsSmooth) {
  for (int n : {100, 1000}) {
    SCOPED_TRACE(n);
    Smoothed s = smooth(coneXml(n, 2.0f));
    EXPECT_EQ(s.report.unsmoothedPoints, 0u);
    ASSERT_EQ(s.mesh.vertices.size(), 3u * n);
    for (uint32_t t = 0; t < uint32_t(n); ++t) {
      expectNear(s.mesh.vertices[3 * t].normal, glm::vec3(0, 0, 1));  // the apex corner
      glm::vec3 rim = s.mesh.vertices[3 * t + 1].position;  // (1 + t): shared with side t - 1
      glm::vec3 outward = glm::normalize(glm::vec3(rim.x, rim.y, 0.0f));
      // Both sides' normals tilt 45 degrees up; their average (n large) points almost so.
      EXPECT_NEAR(s.mesh.vertices[3 * t + 1].normal.z, std::sqrt(0.5f), 2e-3f);
      EXPECT_GT(glm::dot(s.mesh.vertices[3 * t + 1].normal, outward), 0.7f);
    }
  }
  // Beyond the crease of each other (a tall cone: its sides tilt 79 degrees from the axis, up to
  // 157 apart, past a crease of 1.5 radians) the apex of 1000 sides keeps faceted normals, and
  // says so; a low one (11 degrees) is within it.
  Smoothed tall = smooth(coneXml(1000, 1.5f, 5.0f)), low = smooth(coneXml(1000, 1.5f, 0.2f));
  EXPECT_EQ(tall.report.unsmoothedPoints, 1u);
  EXPECT_EQ(tall.mesh.vertex(0).normal, tall.mesh.vertex(0).faceNormal);
  EXPECT_EQ(low.report.unsmoothedPoints, 0u);
  expectNear(low.mesh.vertices[0].normal, glm::vec3(0, 0, 1));
}

// --- Extrusion (X3D 13.3.5) ----------------------------------------------------------------

namespace {

// Twice the signed area of triangle `t` (corners 3t .. 3t+2) as a vector along its normal.
glm::vec3 areaVector(const std::vector<Vertex>& corners, size_t t) {
  return glm::cross(corners[3 * t + 1].position - corners[3 * t].position,
                    corners[3 * t + 2].position - corners[3 * t].position);
}

std::string repeated(const std::string& item, size_t count) {
  std::string out;
  for (size_t i = 0; i < count; ++i) out += item;
  return out;
}

}  // namespace

TEST(Extrusion, DefaultIsAnOutwardFacingBoxWithCaps) {
  // Default spine (0 0 0)-(0 1 0) and the closed square crossSection of side 2.
  Built b = build("<Extrusion/>");
  EXPECT_TRUE(b.diagnostics.items.empty());
  ASSERT_EQ(triangles(b.mesh), 12u) << "4 sides of 2 triangles, 2 caps of 2";
  int beginCap = 0, endCap = 0;
  for (size_t t = 0; t < 12; ++t) {
    glm::vec3 a = areaVector(b.corners, t);
    glm::vec3 centre = (b.corners[3 * t].position + b.corners[3 * t + 1].position +
                        b.corners[3 * t + 2].position) / 3.0f;
    glm::vec3 outward = std::abs(a.y) > 0.5f ? glm::vec3(0, centre.y - 0.5f, 0)
                                             : glm::vec3(centre.x, 0, centre.z);
    EXPECT_GT(glm::dot(a, outward), 0.0f) << "triangle " << t << " faces inward";
    EXPECT_GT(glm::dot(b.corners[3 * t].normal, outward), 0.0f);
    if (a.y < -0.5f) ++beginCap;
    if (a.y > 0.5f) ++endCap;
  }
  EXPECT_EQ(beginCap, 2) << "the begin cap faces -Y, back along the spine";
  EXPECT_EQ(endCap, 2) << "the end cap faces +Y";
}

TEST(Extrusion, CcwFalseAndNoCapsFlipAndDropThem) {
  Built b = build("<Extrusion ccw='false' beginCap='false' endCap='false'/>");
  ASSERT_EQ(triangles(b.mesh), 8u);
  for (size_t t = 0; t < 8; ++t) {
    glm::vec3 c = b.corners[3 * t].position;
    EXPECT_LT(glm::dot(areaVector(b.corners, t), glm::vec3(c.x, 0, c.z)), 0.0f);
  }
}

TEST(Extrusion, BodyTextureCoordinatesFollowCrossSectionAndSpine) {
  Built b = build("<Extrusion endCap='false' beginCap='false' spine='0 0 0 0 2 0 0 4 0'/>");
  ASSERT_EQ(triangles(b.mesh), 16u);
  for (const Vertex& v : b.corners) {
    EXPECT_NEAR(v.texCoord.y, v.position.y / 4.0f, 1e-6f) << "T runs 0..1 along the spine";
    EXPECT_GE(v.texCoord.x, 0.0f);
    EXPECT_LE(v.texCoord.x, 1.0f);
  }
}

TEST(Extrusion, CollinearSpineTurnsPlusZWithTheSpine) {
  // 13.3.5 f: a straight spine along +Z: Y is +Z, Z is +Z rotated the way +Y turns onto the
  // spine (about +X by 90 degrees): -Y; X = Y x Z = +X.
  auto frames = extrusionFrames({{0, 0, 0}, {0, 0, 2}, {0, 0, 5}}, false);
  ASSERT_EQ(frames.size(), 3u);
  for (const glm::mat3& f : frames) {
    expectNear(f[0], {1, 0, 0});
    expectNear(f[1], {0, 0, 1});
    expectNear(f[2], {0, -1, 0});
  }
  // Along +Y the SCP is the identity: the cross-section lies in XZ as written.
  for (const glm::mat3& f : extrusionFrames({{0, 0, 0}, {0, 1, 0}, {0, 3, 0}}, false))
    for (int c = 0; c < 3; ++c) expectNear(f[c], glm::mat3(1.0f)[c]);
  // Straight down (+Y turned half round): the turn is about +Z, so Z stays +Z and X becomes -X,
  // as X_ITE draws it (an L-shaped cross-section checked against its render).
  for (const glm::mat3& f : extrusionFrames({{0, 1, 0}, {0, -1, 0}}, false)) {
    expectNear(f[0], {-1, 0, 0});
    expectNear(f[1], {0, -1, 0});
    expectNear(f[2], {0, 0, 1});
  }
  // Coincident spine points keep the last defined axis instead of an undefined one.
  auto repeatedPoint = extrusionFrames({{0, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, 3}}, false);
  for (const glm::mat3& f : repeatedPoint) expectNear(f[1], {0, 0, 1});
}

TEST(Extrusion, BentSpineZIsNormalToItsPlaneWithoutFlipping) {
  // A zigzag in the XY plane: the cross product alternates sign, rule g keeps Z one way.
  auto frames = extrusionFrames({{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}, {4, 0, 0}}, false);
  for (const glm::mat3& f : frames) {
    EXPECT_NEAR(std::abs(f[2].z), 1.0f, 1e-5f);
    EXPECT_NEAR(f[2].z, frames[0][2].z, 1e-5f) << "Z flipped along the spine";
    EXPECT_NEAR(glm::dot(f[1], f[2]), 0.0f, 1e-5f);
  }
  expectNear(frames[2][1], {1, 0, 0});  // Y at a bend bisects the two segments
}

TEST(Extrusion, ClosedSpineSharesTheSeam) {
  // A square ring in the XZ plane; the spine ends where it starts.
  const char* ring = "spine='1 0 0 0 0 -1 -1 0 0 0 0 1 1 0 0' crossSection='0.2 0.2 0.2 -0.2 "
                     "-0.2 -0.2 -0.2 0.2 0.2 0.2'";
  x3d::Extrusion node;
  node.spine = {{1, 0, 0}, {0, 0, -1}, {-1, 0, 0}, {0, 0, 1}, {1, 0, 0}};
  EXPECT_TRUE(extrusionSpineClosed(node));
  auto frames = extrusionFrames(node.spine, true);
  for (int c = 0; c < 3; ++c) expectNear(frames.front()[c], frames.back()[c]);
  expectNear(frames[0][1], {0, 0, -1});  // Y at the seam, from its neighbours across it
  node.scale = {{1, 1}, {2, 2}};
  EXPECT_FALSE(extrusionSpineClosed(node)) << "ends scaled differently do not close";

  x3d::Diagnostics diagnostics;
  auto r = x3d::parseString(std::string("<X3D><Scene><Shape><Extrusion beginCap='false' "
                                        "endCap='false' ") + ring + "/></Shape></Scene></X3D>");
  auto shape = std::dynamic_pointer_cast<x3d::Shape>(r.scene.roots.at(0));
  Polygons p = polygonsOf(*shape->geometry, diagnostics);
  EXPECT_TRUE(diagnostics.items.empty());
  EXPECT_EQ(p.faceCount(), 4u * 4u * 2u);
  // The last spine row and last cross-section column wrap to the first: 4 x 4 points in use.
  for (size_t i = 0; i < p.corners.size(); ++i) {
    EXPECT_LT(p.corners.coord(i), 4 * 5) << "a corner on the seam row";
    EXPECT_NE(p.corners.coord(i) % 5, 4) << "a corner on the seam column";
  }
}

TEST(Extrusion, CreaseAngleSmoothsTheBodyButNotTheCaps) {
  const std::string octagon =
      "crossSection='1 0 0.7071 -0.7071 0 -1 -0.7071 -0.7071 -1 0 -0.7071 0.7071 0 1 "
      "0.7071 0.7071 1 0'";
  Built flat = build("<Extrusion " + octagon + "/>");
  Built smooth = build("<Extrusion creaseAngle='1' " + octagon + "/>");
  ASSERT_EQ(triangles(flat.mesh), 16u + 12u);
  ASSERT_EQ(triangles(smooth.mesh), 16u + 12u);
  for (const Vertex& v : flat.corners) expectNear(v.normal, v.faceNormal);
  for (const Vertex& v : smooth.corners) {
    if (std::abs(v.faceNormal.y) > 0.5f) {
      expectNear(v.normal, v.faceNormal);  // a cap: 90 degrees from the sides
    } else {
      // Smoothed: horizontal and nearer the radial direction than either face there (which are
      // 22.5 degrees off); X_ITE's average is per triangle, so not exactly radial.
      const glm::vec3 radial = glm::normalize(glm::vec3(v.position.x, 0, v.position.z));
      EXPECT_NEAR(v.normal.y, 0.0f, 1e-5f);
      EXPECT_GT(glm::dot(v.normal, radial), std::cos(0.2f));
    }
  }
}

TEST(Extrusion, NonConvexCapIsEarClipped) {
  // A U-shaped cross-section (counter-clockwise seen from +Y, so its faces point out): a fan
  // from its first corner would cover the notch between the arms.
  const std::string ell =
      "crossSection='0 0 3 0 3 -2 2 -2 2 -1 1 -1 1 -2 0 -2 0 0' spine='0 0 0 0 1 0'";
  Built clipped = build("<Extrusion convex='false' " + ell + "/>");
  Built fanned = build("<Extrusion " + ell + "/>");
  auto capArea = [](const Built& b) {
    float area = 0;
    for (size_t t = 0; t < triangles(b.mesh); ++t) {
      glm::vec3 a = areaVector(b.corners, t);
      if (std::abs(a.y) > 1e-6f) area += std::abs(a.y) / 2;
    }
    return area;
  };
  EXPECT_NEAR(capArea(clipped), 2 * 5.0f, 1e-4f) << "two caps of area 5";
  EXPECT_EQ(triangles(clipped.mesh), 16u + 2 * 6u);
  // Both caps still face out of the body.
  for (size_t t = 0; t < triangles(clipped.mesh); ++t) {
    glm::vec3 a = areaVector(clipped.corners, t);
    if (std::abs(a.y) > 1e-6f) {
      EXPECT_EQ(a.y > 0, clipped.corners[3 * t].position.y > 0.5f) << "cap triangle " << t;
    }
  }
  EXPECT_NE(capArea(fanned), capArea(clipped)) << "convex TRUE is a fan, as X_ITE draws it";
}

TEST(Extrusion, ScaleAndOrientationApplyPerSpinePoint) {
  Built b = build("<Extrusion beginCap='false' endCap='false' spine='0 0 0 0 1 0' "
                  "scale='1 1 0.5 2' orientation='0 1 0 0 0 1 0 1.5708'/>");
  ASSERT_EQ(triangles(b.mesh), 8u);
  for (const Vertex& v : b.corners) {
    if (v.position.y < 0.5f) continue;
    // (x, z) scaled by (0.5, 2) then turned 90 degrees about Y: |x| = 2, |z| = 0.5.
    EXPECT_NEAR(std::abs(v.position.x), 2.0f, 1e-4f);
    EXPECT_NEAR(std::abs(v.position.z), 0.5f, 1e-4f);
  }
}

TEST(Extrusion, TooFewPointsWarnWithTheLineAndDrawNothing) {
  for (const char* bad : {"<Extrusion spine='0 0 0'/>", "<Extrusion spine=''/>",
                          "<Extrusion crossSection='1 1'/>", "<Extrusion crossSection=''/>"}) {
    Built b = build(bad);
    EXPECT_EQ(triangles(b.mesh), 0u) << bad;
    ASSERT_EQ(b.diagnostics.items.size(), 1u) << bad;
    EXPECT_GT(b.diagnostics.items[0].loc.line, 0) << bad;
    EXPECT_NE(b.diagnostics.items[0].message.find("nothing drawn"), std::string::npos) << bad;
  }
}

TEST(Extrusion, MismatchedScaleAndOrientationCountsWarnAndRepeatTheLast) {
  Built b = build("<Extrusion spine='0 0 0 0 1 0 0 2 0' scale='1 1 2 2' "
                  "orientation='0 1 0 0 0 1 0 1'/>");
  ASSERT_EQ(b.diagnostics.items.size(), 2u);
  EXPECT_NE(b.diagnostics.items[0].message.find("2 scale values for 3 spine points"),
            std::string::npos);
  EXPECT_NE(b.diagnostics.items[1].message.find("2 orientation values"), std::string::npos);
  EXPECT_EQ(triangles(b.mesh), 16u + 4u);
  for (const Vertex& v : b.corners) {
    if (v.position.y > 0.5f) {
      // Scale 2 (and orientation 1 rad) at spine points 1 and 2: the corners at 2 sqrt 2.
      EXPECT_NEAR(glm::length(glm::vec2(v.position.x, v.position.z)), 2 * std::sqrt(2.0f), 1e-4f);
    }
  }
}

TEST(Extrusion, HugeSpineTimesCrossSectionIsRefused) {
  std::string spine, section;
  for (int i = 0; i < 1001; ++i) spine += "0 " + std::to_string(i) + " 0 ";
  section = repeated("1 0 0 1 ", 501);
  Built b = build("<Extrusion spine='" + spine + "' crossSection='" + section + "'/>");
  EXPECT_EQ(triangles(b.mesh), 0u);
  ASSERT_EQ(b.diagnostics.items.size(), 1u);
  EXPECT_NE(b.diagnostics.items[0].message.find("nothing drawn"), std::string::npos);
}

TEST(Extrusion, CoincidentSpinePointsDropTheirEmptyQuads) {
  // The middle segment has zero length: its quads cover nothing and are left out.
  Built b = build("<Extrusion beginCap='false' endCap='false' spine='0 0 0 0 1 0 0 1 0 0 2 0'/>");
  EXPECT_EQ(triangles(b.mesh), 16u);
  EXPECT_TRUE(b.diagnostics.items.empty());
}

// --- ElevationGrid (X3D 13.3.4) ------------------------------------------------------------

TEST(ElevationGrid, CellsAreTwoUpwardTrianglesWithGridTexCoords) {
  Built b = build("<ElevationGrid xDimension='3' zDimension='2' xSpacing='2' zSpacing='0.5' "
                  "height='0 1 2 3 4 5'/>");
  EXPECT_TRUE(b.diagnostics.items.empty());
  ASSERT_EQ(triangles(b.mesh), 4u);
  for (size_t t = 0; t < 4; ++t) EXPECT_GT(areaVector(b.corners, t).y, 0.0f) << "faces +Y";
  for (const Vertex& v : b.corners) {
    // Point (i, j) at (2 i, height[i + 3 j], 0.5 j), texture (i / 2, j).
    const float i = v.position.x / 2, j = v.position.z / 0.5f;
    EXPECT_NEAR(v.position.y, i + 3 * j, 1e-6f);
    EXPECT_NEAR(v.texCoord.x, i / 2, 1e-6f);
    EXPECT_NEAR(v.texCoord.y, j, 1e-6f);
  }
  Built cw = build("<ElevationGrid ccw='false' xDimension='2' zDimension='2'/>");
  ASSERT_EQ(triangles(cw.mesh), 2u);
  EXPECT_LT(areaVector(cw.corners, 0).y, 0.0f) << "ccw FALSE: the front is underneath";
  expectNear(cw.corners[0].normal, {0, -1, 0});
}

TEST(ElevationGrid, CreaseAngleSmoothsAcrossCells) {
  // A ridge along Z: x = 0 and 2 at height 0, x = 1 at height 1 (45-degree slopes).
  const char* ridge = "xDimension='3' zDimension='2' height='0 1 0 0 1 0'";
  Built sharp = build(std::string("<ElevationGrid ") + ridge + "/>");
  Built smooth = build(std::string("<ElevationGrid creaseAngle='1.6' ") + ridge + "/>");
  for (const Vertex& v : sharp.corners) expectNear(v.normal, v.faceNormal);
  // On the ridge the slopes' normals (45 degrees each way) are averaged per triangle, as X_ITE
  // does: nearer +Y than either slope, though not exactly +Y (a point has 1 or 2 triangles of
  // each cell).
  for (const Vertex& v : smooth.corners) {
    if (v.position.x == 1.0f) {
      EXPECT_GT(v.normal.y, 0.9f);
      EXPECT_NEAR(v.normal.z, 0.0f, 1e-6f);
    } else {
      expectNear(v.normal, v.faceNormal);
    }
  }
}

TEST(ElevationGrid, ColoursAndNormalsPerCell) {
  Built b = build("<ElevationGrid xDimension='3' zDimension='2' colorPerVertex='false' "
                  "normalPerVertex='false'><Color color='1 0 0 0 0 1'/>"
                  "<Normal vector='0 1 0 1 0 0'/></ElevationGrid>");
  ASSERT_EQ(triangles(b.mesh), 4u);
  // Triangles 0-1 are cell 0, 2-3 cell 1.
  for (size_t t = 0; t < 4; ++t) {
    const glm::vec4 colour = t < 2 ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 0, 1, 1);
    const glm::vec3 normal = t < 2 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(b.corners[3 * t + k].color, colour) << "triangle " << t;
      expectNear(b.corners[3 * t + k].normal, normal);
    }
  }
}

TEST(ElevationGrid, BadDimensionsAndShortListsWarnWithTheLine) {
  for (const char* bad : {"<ElevationGrid/>", "<ElevationGrid xDimension='1' zDimension='5'/>",
                          "<ElevationGrid xDimension='-3' zDimension='2'/>",
                          "<ElevationGrid xDimension='2000000' zDimension='2000000'/>"}) {
    Built b = build(bad);
    EXPECT_EQ(triangles(b.mesh), 0u) << bad;
    ASSERT_EQ(b.diagnostics.items.size(), 1u) << bad;
    EXPECT_GT(b.diagnostics.items[0].loc.line, 0) << bad;
    EXPECT_NE(b.diagnostics.items[0].message.find("nothing drawn"), std::string::npos) << bad;
  }
  Built shortLists = build("<ElevationGrid xDimension='2' zDimension='2' height='1'>"
                           "<Color color='1 0 0'/><TextureCoordinate point='0 0'/></ElevationGrid>");
  EXPECT_EQ(triangles(shortLists.mesh), 2u);
  ASSERT_EQ(shortLists.diagnostics.items.size(), 3u);
  EXPECT_NE(shortLists.diagnostics.items[0].message.find("1 height values for 4 points"),
            std::string::npos);
  EXPECT_FALSE(shortLists.mesh.hasColor);
}

// A mesh of more than 100k faces is triangulated in pieces on several threads: the result is
// the concatenation of its quarters triangulated alone, degenerate faces, quads, colours and
// given normals included, and the bounds are those of all the vertices.
TEST(Geometry, BigMeshesTriangulatedInPiecesAsInOne) {
  auto grid = [](int rows, int firstRow) {
    Polygons p;
    const int columns = 400;
    for (int r = 0; r <= rows; ++r)
      for (int c = 0; c <= columns; ++c) {
        const float y = float(r + firstRow);
        p.points.push_back({float(c), y, std::sin(0.1f * c) * std::cos(0.07f * y)});
        p.colors.push_back({c / 400.0f, 0.5f, y / 300.0f, 1.0f});
      }
    auto at = [&](int r, int c) {
      int32_t i = r * (columns + 1) + c;
      return Corner{.coord = i, .color = i, .texCoord = -1};
    };
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < columns; ++c) {
        if ((r + c) % 5 == 0) {
          p.addFace({at(r, c), at(r, c + 1), at(r + 1, c + 1), at(r + 1, c)});  // a quad
        } else {
          p.addFace({at(r, c), at(r, c + 1), at(r + 1, c + 1)});
          p.addFace({at(r, c), at(r + 1, c + 1), at(r + 1, c)});
        }
        if ((r * columns + c) % 1000 == 0) p.addFace({at(r, c), at(r, c), at(r, c + 1)});
      }
    return p;
  };
  Mesh whole = triangulate(grid(300, 0));
  ASSERT_GT(whole.primitiveCount(), 200000u);
  // Quarters are below the size that is cut into pieces: each is triangulated on one thread.
  Mesh parts;
  std::vector<Vertex> partVertices;
  for (int quarter = 0; quarter < 4; ++quarter) {
    Mesh part = triangulate(grid(75, 75 * quarter));
    ASSERT_LT(part.primitiveCount(), 100000u);
    const uint32_t offset = static_cast<uint32_t>(partVertices.size());
    for (size_t i = 0; i < part.vertexCount(); ++i) partVertices.push_back(part.vertex(i));
    for (uint32_t i : part.indices) parts.indices.push_back(i + offset);
    parts.bounds.add(part.bounds);
  }
  ASSERT_EQ(whole.vertexCount(), partVertices.size());
  ASSERT_EQ(whole.indices, parts.indices);
  for (size_t i = 0; i < whole.vertexCount(); ++i) {
    const Vertex a = whole.vertex(i), &b = partVertices[i];
    ASSERT_EQ(a.position, b.position) << i;
    ASSERT_EQ(a.normal, b.normal) << i;
    ASSERT_EQ(a.faceNormal, b.faceNormal) << i;
    ASSERT_EQ(a.color, b.color) << i;
  }
  EXPECT_EQ(whole.bounds.min, parts.bounds.min);
  EXPECT_EQ(whole.bounds.max, parts.bounds.max);
}

// Polygons keep only the corner indices their node gives: the rest read as none (-1), and the
// texture coordinates as the points' (how the default ones are indexed).
TEST(Corners, IndicesNotKeptReadAsNoneOrAsThePoints) {
  Corners all, pointsOnly;
  pointsOnly.keepIndices(false, false, false);
  for (Corners* c : {&all, &pointsOnly})
    for (int32_t i = 0; i < 5; ++i)
      c->push_back({.coord = i, .normal = 10 + i, .color = 20 + i, .texCoord = 30 + i});
  EXPECT_EQ(all[3].normal, 13);
  EXPECT_EQ(all[3].color, 23);
  EXPECT_EQ(all[3].texCoord, 33);
  EXPECT_EQ(pointsOnly[3].coord, 3);
  EXPECT_EQ(pointsOnly[3].normal, -1);
  EXPECT_EQ(pointsOnly[3].color, -1);
  EXPECT_EQ(pointsOnly[3].texCoord, 3);
  // A face reversed (ccw FALSE) keeps each corner's indices together.
  all.reverse(1, 4);
  EXPECT_EQ(all[1].coord, 3);
  EXPECT_EQ(all[1].normal, 13);
  EXPECT_EQ(all[1].color, 23);
  EXPECT_EQ(all[1].texCoord, 33);
  EXPECT_EQ(all[4].coord, 4) << "outside the range";
  all.truncate(2);
  ASSERT_EQ(all.size(), 2u);
  all.push_back({.coord = 7, .normal = 8, .color = 9, .texCoord = 6});
  EXPECT_EQ(all[2].color, 9) << "every list shortened alike";
  all.texCoordsLikePoints();
  EXPECT_EQ(all[2].texCoord, 7);
  EXPECT_EQ(all[2].normal, 8);
}
