// The flat geometry nodes, drawn in the local XY plane with the front side towards +Z:
// Geometry2D (ISO/IEC 19775-1, 14) and Text with its FontStyle (15). Kept apart from nodes.h,
// as the other node families are (nodes_grouping.h, nodes_sensors.h, nodes_animation.h).
#pragma once
#include "x3d/nodes.h"

namespace x3d {

// --- Geometry2D (ISO/IEC 19775-1, 14): in the local XY plane, front side towards +Z ----------
struct Polypoint2D : LinesOrPointsNode {
  std::vector<glm::vec2> point;
};
struct Polyline2D : LinesOrPointsNode {
  std::vector<glm::vec2> lineSegments;  // one polyline through all the points
};
struct Circle2D : LinesOrPointsNode {
  float radius = 1.0f;
};
// The spec's endAngle default is 1.570796, just under pi/2; X_ITE's segment count floors
// sweep * 40 / 2pi, so the default quarter arc gets 9 segments, not 10.
struct Arc2D : LinesOrPointsNode {
  float endAngle = 1.570796f;
  float radius = 1.0f;
  float startAngle = 0.0f;
};
// The filled 2D nodes default to solid FALSE, unlike the 3D ones.
struct ArcClose2D : GeometryNode {
  ArcClose2D() { solid = false; }
  enum class Closure { Pie, Chord };
  Closure closureType = Closure::Pie;
  float endAngle = 1.570796f;
  float radius = 1.0f;
  float startAngle = 0.0f;
};
struct Disk2D : GeometryNode {
  Disk2D() { solid = false; }
  float innerRadius = 0.0f;
  float outerRadius = 1.0f;
};
struct Rectangle2D : GeometryNode {
  Rectangle2D() { solid = false; }
  glm::vec2 size{2.0f};
};
struct TriangleSet2D : GeometryNode {
  TriangleSet2D() { solid = false; }
  std::vector<glm::vec2> vertices;  // three per triangle
};

// --- Text (ISO/IEC 19775-1, 15): flat glyphs in the local XY plane, front side towards +Z ------
struct FontStyle : Node {
  std::vector<std::string> family{"SERIF"};  // the first one available is used
  std::vector<std::string> justify{"BEGIN"};  // major [, minor]: FIRST, BEGIN, MIDDLE, END
  std::string style = "PLAIN";                // PLAIN, BOLD, ITALIC, BOLDITALIC
  std::string language;                       // accepted, no effect
  float size = 1.0f;                          // the em height, in local units
  float spacing = 1.0f;                       // between lines (columns), times size
  bool horizontal = true;
  bool leftToRight = true;
  bool topToBottom = true;
};
struct Text : GeometryNode {
  Text() { solid = false; }
  std::vector<std::string> string;  // UTF-8, one line each
  std::vector<float> length;        // per line; 0 or missing: the natural length
  float maxExtent = 0.0f;           // 0: unlimited
  std::shared_ptr<FontStyle> fontStyle;
};

}  // namespace x3d
