// What the camera ray through a pixel's centre hits, on the CPU, interpolated like the
// rasterizer interpolates (barycentric in world space; the probe and the pixel tests use it to
// know what the GPU drew there).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>

#include "scene/drawlist.h"

namespace scene {

struct Hit {
  size_t draw;
  size_t primitive = 0;    // the triangle's index in its mesh
  glm::vec3 position;      // world
  glm::vec3 normal;        // world, interpolated smooth normal, unit length
  glm::vec3 faceNormal;    // world, unit length
  glm::vec3 barycentric;   // of the hit triangle
  std::array<Vertex, 3> triangle;  // its three vertices
  bool backFace = false;   // seen from behind (only for solid FALSE draws)
  // A nearer surface the ray passed through because a ClipPlane cuts it away there: its draw
  // and the plane (into DrawList::clipPlanes), the nearest such one.
  struct Clipped {
    size_t draw;
    uint32_t plane;
  };
  std::optional<Clipped> clippedNearer;
};


// The camera ray through the centre of pixel (x, y) of a width x height view (y down), in
// world coordinates; `direction` is unit length.
struct Ray {
  glm::vec3 origin, direction;
};
Ray pixelRay(const Camera& camera, uint32_t width, uint32_t height, float x, float y);

// The same ray seen by one layer of a LayerSet (DrawList::layers): through its own camera (the
// active layer's is `camera`), from its own rectangle. Without layers: pixelRay(camera, ...).
Ray layerRay(const DrawList& list, const Camera& camera, uint32_t width, uint32_t height, uint32_t x,
             uint32_t y, uint32_t layer);

// A local box's corners moved by m, and the axis-aligned box around them.
Bounds transformed(const Bounds& box, const glm::mat4& m);
// Whether the ray from origin along dir (t >= 0) meets the box, widened a little for rounding.
bool rayMeetsBox(const Bounds& box, glm::vec3 origin, glm::vec3 dir);

// Triangles only: lines and points are not hit. Culled back faces (solid TRUE) are not hit.
std::optional<Hit> castRay(const DrawList& drawList, uint32_t width, uint32_t height,
                           uint32_t x, uint32_t y);
// The same through `camera` (the window's navigated one) instead of the list's.
std::optional<Hit> castRay(const DrawList& drawList, const Camera& camera, uint32_t width, uint32_t height,
                           uint32_t x, uint32_t y);
// What pointing device sensors see: the same, through the layers with isPickable TRUE only.
std::optional<Hit> castPickRay(const DrawList& drawList, const Camera& camera, uint32_t width,
                               uint32_t height, uint32_t x, uint32_t y);

}  // namespace scene
