// Small geometry shared by flatten and the functions that place nodes in the world
// (placement.cpp): whether a matrix or a box in the world is finite, a direction moved into
// the world, and the scale from world distances to a light's own.
#pragma once
#include <cmath>
#include <glm/glm.hpp>

namespace scene {

struct Bounds;

// Every entry finite (no inf or NaN).
inline bool isFinite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// Whether every corner of `b` is finite in world space (the points are finite when parsed).
bool finiteInWorld(const Bounds& b, const glm::mat4& worldFromLocal);

// Light-space distance per world-space distance (exact for uniform scale).
inline float lightFromWorldScale(const glm::mat4& worldFromLight) {
  float det = std::abs(glm::determinant(glm::mat3(worldFromLight)));
  return det > 0.0f ? 1.0f / std::cbrt(det) : 1.0f;
}

// A local direction in the world, unit length (0 0 -1 for a degenerate one).
inline glm::vec3 worldDirection(const glm::mat4& worldFromLocal, glm::vec3 direction) {
  glm::vec3 d = glm::mat3(worldFromLocal) * direction;
  float length = glm::length(d);
  return length > 0.0f ? d / length : glm::vec3(0, 0, -1);
}

}  // namespace scene
