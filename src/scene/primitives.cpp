// Box and Sphere as polygons. Tessellation and vertex order follow X_ITE (the browser the
// reference images come from) so that silhouettes and interpolated normals match it.
#include <cmath>

#include "scene/geometry.h"

namespace scene {

Polygons boxPolygons(const x3d::Box& box) {
  Polygons p;
  glm::vec3 h = box.size * 0.5f;
  p.points = {{h.x, h.y, h.z},   {-h.x, h.y, h.z},   {-h.x, -h.y, h.z},  {h.x, -h.y, h.z},
              {h.x, h.y, -h.z},  {-h.x, h.y, -h.z},  {-h.x, -h.y, -h.z}, {h.x, -h.y, -h.z}};
  const int faces[6][4] = {{0, 1, 2, 3}, {5, 4, 7, 6}, {1, 5, 6, 2},   // front, back, left
                           {4, 0, 3, 7}, {4, 5, 1, 0}, {3, 2, 6, 7}};  // right, top, bottom
  for (const auto& f : faces) p.addFace({{f[0]}, {f[1]}, {f[2]}, {f[3]}});
  p.creaseAngle = 0.0f;  // faceted
  return p;
}

// A UV sphere of 32 segments and 14 bands: poles at +-Y, segment 0 at -Z, then towards -X.
// Normals are generated (creaseAngle pi), as X_ITE does, rather than taken from the sphere.
Polygons spherePolygons(const x3d::Sphere& sphere) {
  constexpr int kSegments = 32, kBands = 14;
  const float r = std::abs(sphere.radius);
  Polygons p;
  p.points.push_back({0, r, 0});
  for (int v = 1; v < kBands; ++v) {
    float theta = x3d::kPi * v / kBands;
    for (int u = 0; u < kSegments; ++u) {
      float phi = 2 * x3d::kPi * u / kSegments;
      p.points.push_back(r * glm::vec3(-std::sin(theta) * std::sin(phi), std::cos(theta),
                                       -std::sin(theta) * std::cos(phi)));
    }
  }
  const int south = static_cast<int>(p.points.size());
  p.points.push_back({0, -r, 0});

  auto ring = [&](int v, int u) { return 1 + (v - 1) * kSegments + (u % kSegments); };
  for (int u = 0; u < kSegments; ++u) p.addFace({{0}, {ring(1, u)}, {ring(1, u + 1)}});
  for (int v = 1; v + 1 < kBands; ++v)
    for (int u = 0; u < kSegments; ++u)
      p.addFace({{ring(v, u)}, {ring(v + 1, u)}, {ring(v + 1, u + 1)}, {ring(v, u + 1)}});
  for (int u = 0; u < kSegments; ++u)
    p.addFace({{south}, {ring(kBands - 1, u + 1)}, {ring(kBands - 1, u)}});
  p.creaseAngle = x3d::kPi;
  return p;
}

}  // namespace scene
