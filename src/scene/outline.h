// Filled outlines (glyphs) -> triangles: closed contours, outer ones with holes found by nesting,
// each hole bridged into its outer contour and the result ear-clipped (triangulate.cpp).
#pragma once
#include <glm/glm.hpp>
#include <cstdint>
#include <vector>

namespace scene {

using Contour = std::vector<glm::vec2>;  // closed: the last point joins the first

// A triangulated outline in its own units: triangles index points, counter-clockwise around +Z.
struct OutlineMesh {
  std::vector<glm::vec2> points;
  std::vector<uint32_t> indices;
  glm::vec2 min{0.0f}, max{0.0f};  // the contours' box; zero when there are none
};

// Which contours are outer and which are holes follows from their nesting and the nonzero
// winding rule fonts use (TrueType and CFF alike), whichever way the outer ones turn: a contour
// turning against the one around it cuts a hole, one turning with it adds nothing. Contours with
// fewer than 3 points or no area are dropped.
// *budget is ear-clipping steps, shared across calls (see triangulatePolygon).
OutlineMesh triangulateOutline(const std::vector<Contour>& contours, uint64_t* budget = nullptr);

// Twice the signed area (positive counter-clockwise).
double signedArea2(const Contour& contour);

}  // namespace scene
