// Geometry2D nodes and the point and line sets: topologies, counts, closed-form positions and
// areas, X_ITE's tessellation (40 segments to a full circle), and one warning per bad node.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/geometry.h"
#include "x3d/parser.h"

using namespace scene;

namespace {

// Every vertex of a mesh with all its attributes.
std::vector<Vertex> allVertices(const Mesh& m) {
  std::vector<Vertex> out;
  for (size_t i = 0; i < m.vertexCount(); ++i) out.push_back(m.vertex(i));
  return out;
}


constexpr float kPi = 3.14159265f;

struct Built {
  Mesh mesh;
  x3d::Diagnostics diagnostics;  // the parser's and the builder's
  bool solid = true;
};

// Parses one geometry node inside a Shape and builds its mesh.
Built build(const std::string& geometryXml) {
  auto r = x3d::parseString("<X3D><Scene><Shape>" + geometryXml + "</Shape></Scene></X3D>");
  EXPECT_TRUE(r.ok());
  Built b;
  b.diagnostics = r.diagnostics;
  auto shape = std::dynamic_pointer_cast<x3d::Shape>(r.scene.roots.at(0));
  if (!shape || !shape->geometry) {
    ADD_FAILURE() << "no geometry in " << geometryXml;
    return b;
  }
  b.mesh = buildMesh(*shape->geometry, b.diagnostics);
  b.solid = shape->geometry->solid;
  return b;
}

glm::vec3 corner(const Mesh& m, size_t primitive, uint32_t k) {
  return m.corner(primitive, k).position;
}

// Signed area in the XY plane (positive: counter-clockwise seen from +Z).
float signedArea(const Mesh& m, size_t triangle) {
  glm::vec3 a = corner(m, triangle, 0), b = corner(m, triangle, 1), c = corner(m, triangle, 2);
  return 0.5f * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

float totalArea(const Mesh& m) {
  float sum = 0.0f;
  for (size_t t = 0; t < m.primitiveCount(); ++t) sum += signedArea(m, t);
  return sum;
}

void expectNear(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

void expectFlatFront(const Mesh& m) {
  for (const Vertex& v : allVertices(m)) {
    EXPECT_EQ(v.position.z, 0.0f);
    EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(v.faceNormal, glm::vec3(0, 0, 1));
  }
}

size_t warnings(const Built& b) { return b.diagnostics.count(x3d::Severity::Warning); }
std::string firstMessage(const Built& b) {
  return b.diagnostics.items.empty() ? "" : b.diagnostics.items[0].message;
}

}  // namespace

TEST(Geometry2D, Polypoint2DIsPoints) {
  Built b = build("<Polypoint2D point='15 15, 1.2 2.6  5 8.2'/>");
  EXPECT_EQ(b.mesh.topology, Topology::Points);
  ASSERT_EQ(b.mesh.primitiveCount(), 3u);
  expectNear(corner(b.mesh, 1, 0), {1.2f, 2.6f, 0});
  EXPECT_FALSE(b.mesh.hasColor);
  EXPECT_EQ(warnings(b), 0u);
}

TEST(Geometry2D, Polyline2DConnectsConsecutivePoints) {
  // The octagon of the course's octogono scene: 9 points, the last repeating the first.
  Built b = build("<Polyline2D lineSegments='15.5 2.5  9.5 4.5  7.5 10.5  9.5 16.5  15.5 18.5 "
                  "21.5 16.5  23.5 10.5  21.5 4.5  15.5 2.5'/>");
  EXPECT_EQ(b.mesh.topology, Topology::Lines);
  ASSERT_EQ(b.mesh.primitiveCount(), 8u);
  for (size_t s = 0; s + 1 < 8; ++s) expectNear(corner(b.mesh, s, 1), corner(b.mesh, s + 1, 0));
  expectNear(corner(b.mesh, 0, 0), {15.5f, 2.5f, 0});
  expectNear(corner(b.mesh, 7, 1), {15.5f, 2.5f, 0});
  EXPECT_FALSE(b.solid) << "lines have nothing to cull";
  EXPECT_EQ(warnings(b), 0u);
}

TEST(Geometry2D, Circle2DIsAClosedLoopOf40Segments) {
  Built b = build("<Circle2D radius='16'/>");
  EXPECT_EQ(b.mesh.topology, Topology::Lines);
  ASSERT_EQ(b.mesh.primitiveCount(), 40u);
  for (size_t s = 0; s < 40; ++s) {
    EXPECT_EQ(b.mesh.indices[2 * s + 1], b.mesh.indices[2 * ((s + 1) % 40)]) << "closed loop";
    EXPECT_NEAR(glm::length(corner(b.mesh, s, 0)), 16.0f, 1e-4f);
    float angle = 2 * kPi * s / 40;
    expectNear(corner(b.mesh, s, 0), {16 * std::cos(angle), 16 * std::sin(angle), 0}, 1e-4f);
  }
  expectNear(corner(b.mesh, 0, 0), {16, 0, 0});  // starts on +X
  EXPECT_GT(corner(b.mesh, 0, 1).y, 0.0f) << "counter-clockwise";
  EXPECT_EQ(warnings(b), 0u);
}

TEST(Geometry2D, Arc2DRunsFromStartToEndAngle) {
  Built b = build("<Arc2D radius='2' startAngle='0.5' endAngle='2.5'/>");
  EXPECT_EQ(b.mesh.topology, Topology::Lines);
  // floor(2 * 40 / 2pi) = 12 segments.
  ASSERT_EQ(b.mesh.primitiveCount(), 12u);
  expectNear(corner(b.mesh, 0, 0), {2 * std::cos(0.5f), 2 * std::sin(0.5f), 0});
  expectNear(corner(b.mesh, 11, 1), {2 * std::cos(2.5f), 2 * std::sin(2.5f), 0});
  for (const Vertex& v : allVertices(b.mesh)) EXPECT_NEAR(glm::length(v.position), 2.0f, 1e-5f);
}

TEST(Geometry2D, Arc2DDefaultsAndWrapping) {
  // endAngle 1.570796 (just under pi/2): floor(9.99999) = 9 segments, as X_ITE makes.
  Built quarter = build("<Arc2D/>");
  EXPECT_EQ(quarter.mesh.primitiveCount(), 9u);
  expectNear(corner(quarter.mesh, 8, 1), {0, 1, 0}, 1e-5f);
  // From 3pi/2 counter-clockwise to pi/2 crosses angle 0: a half circle, on the +X side.
  Built half = build("<Arc2D startAngle='4.712389' endAngle='1.570796'/>");
  EXPECT_EQ(half.mesh.primitiveCount(), 19u);
  for (const Vertex& v : allVertices(half.mesh)) EXPECT_GT(v.position.x, -1e-5f);
  // A tiny sweep still gets X_ITE's minimum of 3 segments.
  EXPECT_EQ(build("<Arc2D startAngle='0' endAngle='0.01'/>").mesh.primitiveCount(), 3u);
}

TEST(Geometry2D, ArcClose2DPieAndChord) {
  // Half a disk of radius 2: floor(pi * 40 / 2pi) = 20 points, 19 pie slices, 18 chord fans.
  Built pie = build("<ArcClose2D radius='2' startAngle='0' endAngle='3.1415927'/>");
  Built chord = build("<ArcClose2D closureType='CHORD' radius='2' endAngle='3.1415927'/>");
  EXPECT_EQ(pie.mesh.topology, Topology::Triangles);
  ASSERT_EQ(pie.mesh.primitiveCount(), 19u);
  ASSERT_EQ(chord.mesh.primitiveCount(), 18u);
  // An inscribed polygon of 19 equal sectors; for a half disk the chord through the centre
  // closes the same region.
  const float polygon = 19 * 0.5f * 4 * std::sin(kPi / 19);
  EXPECT_NEAR(totalArea(pie.mesh), polygon, 1e-4f);
  EXPECT_NEAR(totalArea(chord.mesh), polygon, 1e-4f);
  for (size_t t = 0; t < pie.mesh.primitiveCount(); ++t) {
    EXPECT_GT(signedArea(pie.mesh, t), 0.0f) << "counter-clockwise";
    expectNear(corner(pie.mesh, t, 0), {0, 0, 0});
  }
  expectFlatFront(pie.mesh);
  EXPECT_FALSE(pie.solid) << "ArcClose2D solid defaults to FALSE";
  EXPECT_EQ(pie.mesh.vertex(0).texCoord, glm::vec2(0.5f));
}

TEST(Geometry2D, ArcClose2DChordCutsOffTheCentreTriangle) {
  // The default quarter (endAngle 1.570796): floor(9.99999) = 9 points, 8 slices, 7 fans.
  Built pie = build("<ArcClose2D/>");
  Built chord = build("<ArcClose2D closureType='CHORD'/>");
  ASSERT_EQ(pie.mesh.primitiveCount(), 8u);
  ASSERT_EQ(chord.mesh.primitiveCount(), 7u);
  const float sweep = 1.570796f, pieArea = 8 * 0.5f * std::sin(sweep / 8);
  EXPECT_NEAR(totalArea(pie.mesh), pieArea, 1e-5f);
  EXPECT_NEAR(totalArea(chord.mesh), pieArea - 0.5f * std::sin(sweep), 1e-5f);
  EXPECT_EQ(warnings(pie), 0u);
}

TEST(Geometry2D, Disk2DFilledAndRing) {
  Built disk = build("<Disk2D outerRadius='3'/>");
  EXPECT_EQ(disk.mesh.topology, Topology::Triangles);
  ASSERT_EQ(disk.mesh.primitiveCount(), 40u);
  EXPECT_NEAR(totalArea(disk.mesh), 40 * 0.5f * 9 * std::sin(2 * kPi / 40), 1e-3f);
  EXPECT_NEAR(totalArea(disk.mesh), kPi * 9, kPi * 9 * 0.005f) << "a 40-gon is 0.4% short";
  expectFlatFront(disk.mesh);
  EXPECT_FALSE(disk.solid);

  Built ring = build("<Disk2D innerRadius='1' outerRadius='2'/>");
  ASSERT_EQ(ring.mesh.primitiveCount(), 80u);
  for (size_t t = 0; t < 80; ++t) EXPECT_GT(signedArea(ring.mesh, t), 0.0f);
  EXPECT_NEAR(totalArea(ring.mesh), kPi * (4 - 1), kPi * 3 * 0.005f);
  for (const Vertex& v : allVertices(ring.mesh)) {
    float r = glm::length(v.position);
    EXPECT_TRUE(std::abs(r - 1) < 1e-5f || std::abs(r - 2) < 1e-5f) << r;
    // Texture coordinates: the outer circle touches the unit square, the hole shrinks with r.
    EXPECT_NEAR(glm::length(v.texCoord - glm::vec2(0.5f)), 0.25f * r, 1e-5f);
  }
  EXPECT_EQ(warnings(ring), 0u);
}

TEST(Geometry2D, Disk2DWithEqualRadiiIsACircleLine) {
  Built b = build("<Disk2D innerRadius='2' outerRadius='2'/>");
  EXPECT_EQ(b.mesh.topology, Topology::Lines);
  EXPECT_EQ(b.mesh.primitiveCount(), 40u);
  EXPECT_EQ(warnings(b), 0u);
}

TEST(Geometry2D, Rectangle2DCorners) {
  Built b = build("<Rectangle2D size='4 2'/>");
  EXPECT_EQ(b.mesh.topology, Topology::Triangles);
  ASSERT_EQ(b.mesh.primitiveCount(), 2u);
  expectNear(corner(b.mesh, 0, 0), {2, 1, 0});
  expectNear(corner(b.mesh, 0, 1), {-2, 1, 0});
  expectNear(corner(b.mesh, 0, 2), {-2, -1, 0});
  expectNear(corner(b.mesh, 1, 2), {2, -1, 0});
  EXPECT_NEAR(totalArea(b.mesh), 8.0f, 1e-5f);
  EXPECT_EQ(b.mesh.corner(0, 2).texCoord, glm::vec2(0, 0));
  EXPECT_EQ(b.mesh.corner(0, 0).texCoord, glm::vec2(1, 1));
  expectFlatFront(b.mesh);
  EXPECT_FALSE(b.solid);
  EXPECT_TRUE(build("<Rectangle2D solid='true'/>").solid);
}

TEST(Geometry2D, TriangleSet2DKeepsWindingWithFrontNormals) {
  // First triangle clockwise (as in the course's triangulos scene), second counter-clockwise.
  Built b = build("<TriangleSet2D vertices='5.1 5.5 12.2 17.4 16.2 10.1  0 0 2 0 0 4'/>");
  ASSERT_EQ(b.mesh.primitiveCount(), 2u);
  EXPECT_LT(signedArea(b.mesh, 0), 0.0f) << "clockwise stays clockwise: a back face, as in X_ITE";
  EXPECT_GT(signedArea(b.mesh, 1), 0.0f);
  expectFlatFront(b.mesh);
  EXPECT_FALSE(b.solid) << "TriangleSet2D solid defaults to FALSE";
  // Texture coordinates: the bounding box's longer side (y, 17.4) spans [0, 1].
  EXPECT_NEAR(b.mesh.corner(0, 1).texCoord.y, 1.0f, 1e-6f);
  EXPECT_NEAR(b.mesh.corner(1, 0).texCoord.x, 0.0f, 1e-6f);
  EXPECT_NEAR(b.mesh.corner(1, 1).texCoord.x, 2 / 17.4f, 1e-6f);
  EXPECT_EQ(warnings(b), 0u);
}

TEST(PointAndLineSets, PointSetWithColours) {
  Built b = build("<PointSet><Coordinate point='0 0 0, 1 2 3'/>"
                  "<ColorRGBA color='1 0 0 1, 0 1 0 0.5'/></PointSet>");
  EXPECT_EQ(b.mesh.topology, Topology::Points);
  ASSERT_EQ(b.mesh.primitiveCount(), 2u);
  expectNear(corner(b.mesh, 1, 0), {1, 2, 3});
  EXPECT_TRUE(b.mesh.hasColor);
  EXPECT_TRUE(b.mesh.hasColorAlpha);
  EXPECT_EQ(b.mesh.corner(1, 0).color, glm::vec4(0, 1, 0, 0.5f));
}

TEST(PointAndLineSets, LineSetVertexCount) {
  Built b = build("<LineSet vertexCount='3 2'><Coordinate point='0 0 0 1 0 0 1 1 0  5 5 5 6 6 6'/>"
                  "<Color color='1 0 0, 0 1 0, 0 0 1, 1 1 0, 1 1 1'/></LineSet>");
  EXPECT_EQ(b.mesh.topology, Topology::Lines);
  ASSERT_EQ(b.mesh.primitiveCount(), 3u) << "2 segments, then 1";
  expectNear(corner(b.mesh, 1, 1), {1, 1, 0});
  expectNear(corner(b.mesh, 2, 0), {5, 5, 5});
  EXPECT_TRUE(b.mesh.hasColor);
  EXPECT_FALSE(b.mesh.hasColorAlpha);
  EXPECT_EQ(b.mesh.corner(2, 1).color, glm::vec4(1, 1, 1, 1));
  EXPECT_EQ(warnings(b), 0u);
}

TEST(PointAndLineSets, IndexedLineSetSeparatorsAndColorIndex) {
  Built b = build(R"(<IndexedLineSet coordIndex="0 1 2 -1 2 3" colorIndex="1 1 1 -1 0 0">
      <Coordinate point="0 0 0, 1 0 0, 1 1 0, 0 1 0"/><Color color="1 0 0, 0 0 1"/>
      </IndexedLineSet>)");
  ASSERT_EQ(b.mesh.primitiveCount(), 3u);
  expectNear(corner(b.mesh, 2, 0), {1, 1, 0});
  expectNear(corner(b.mesh, 2, 1), {0, 1, 0});
  EXPECT_EQ(b.mesh.corner(0, 0).color, glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(b.mesh.corner(2, 1).color, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(warnings(b), 0u);
}

TEST(PointAndLineSets, IndexedLineSetColourPerPolyline) {
  Built b = build(R"(<IndexedLineSet colorPerVertex="false" coordIndex="0 1 -1 1 2 3"
      colorIndex="1 0"><Coordinate point="0 0 0, 1 0 0, 1 1 0, 0 1 0"/>
      <Color color="1 0 0, 0 0 1"/></IndexedLineSet>)");
  ASSERT_EQ(b.mesh.primitiveCount(), 3u);
  EXPECT_EQ(b.mesh.corner(0, 1).color, glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(b.mesh.corner(1, 0).color, glm::vec4(1, 0, 0, 1)) << "point 1 coloured per polyline";
  EXPECT_EQ(b.mesh.corner(2, 1).color, glm::vec4(1, 0, 0, 1));
}

TEST(BadInput, OneWarningPerNodeAndTheGoodPartsKept) {
  Built ils = build(R"(<IndexedLineSet coordIndex="0 1 -1 0 9 -1 2 -1 1 2">
      <Coordinate point="0 0 0, 1 0 0, 1 1 0"/></IndexedLineSet>)");
  EXPECT_EQ(ils.mesh.primitiveCount(), 2u) << "0-1 and 1-2 kept";
  ASSERT_EQ(warnings(ils), 1u);
  EXPECT_NE(firstMessage(ils).find("1 polyline(s) index points outside"), std::string::npos)
      << firstMessage(ils);
  EXPECT_NE(firstMessage(ils).find("fewer than 2"), std::string::npos);
  EXPECT_NE(firstMessage(ils).find("<IndexedLineSet>"), std::string::npos);
  EXPECT_EQ(ils.diagnostics.items[0].loc.line, 1);

  Built ls = build("<LineSet vertexCount='2 1 2 4'>"
                   "<Coordinate point='0 0 0 1 0 0 2 0 0 3 0 0 4 0 0'/><Color color='1 0 0'/>"
                   "</LineSet>");
  EXPECT_EQ(ls.mesh.primitiveCount(), 2u) << "points 0-1 and 3-4; the 1 and the 4 dropped";
  EXPECT_FALSE(ls.mesh.hasColor) << "one colour for five points";
  ASSERT_EQ(warnings(ls), 1u);
  EXPECT_NE(firstMessage(ls).find("below 2"), std::string::npos) << firstMessage(ls);
  EXPECT_NE(firstMessage(ls).find("too few colours"), std::string::npos);

  Built tris = build("<TriangleSet2D vertices='0 0 1 0 0 1 5 5'/>");
  EXPECT_EQ(tris.mesh.primitiveCount(), 1u);
  ASSERT_EQ(warnings(tris), 1u);
  EXPECT_NE(firstMessage(tris).find("not a multiple of 3"), std::string::npos);

  Built odd = build("<Polyline2D lineSegments='0 0 1 1 2'/>");
  EXPECT_EQ(odd.mesh.primitiveCount(), 0u);
  ASSERT_EQ(warnings(odd), 1u) << "the parser's: an MFVec2f needs whole pairs";
  EXPECT_NE(firstMessage(odd).find("multiple of 2"), std::string::npos);

  Built circle = build("<Circle2D radius='-2'/>");
  EXPECT_EQ(circle.mesh.primitiveCount(), 40u) << "drawn with the magnitude, as X_ITE does";
  EXPECT_NEAR(glm::length(circle.mesh.vertices[0].position), 2.0f, 1e-5f);
  ASSERT_EQ(warnings(circle), 1u);
  EXPECT_NE(firstMessage(circle).find("negative"), std::string::npos);

  Built disk = build("<Disk2D innerRadius='-3' outerRadius='1'/>");
  EXPECT_EQ(disk.mesh.primitiveCount(), 80u) << "radii 1 and 3";
  ASSERT_EQ(warnings(disk), 1u) << "negative and swapped, in one message";

  Built noCoord = build("<PointSet/>");
  EXPECT_TRUE(noCoord.mesh.vertices.empty());
  EXPECT_EQ(warnings(noCoord), 1u);

  Built closure = build("<ArcClose2D closureType='ROUND'/>");
  EXPECT_EQ(closure.mesh.primitiveCount(), 8u) << "PIE kept";
  EXPECT_EQ(warnings(closure), 1u);
}
