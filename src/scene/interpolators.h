// The X3D interpolators as pure functions of the fraction (ISO/IEC 19775-1, 19): linear,
// spherical (rotations, normals), HSV (colours) and the Hermite splines of 19.2.4. The
// animation runtime calls interpolate() when an interpolator receives set_fraction; tests call
// the functions directly.
#pragma once
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <vector>

#include "x3d/nodes_animation.h"

namespace scene {

// Where fraction f falls among the keys: between keys i0 and i1 (= i0 + 1) at weight w in
// [0, 1), or at an end (i0 == i1) when f is outside [key.front(), key.back()]. `count` is how
// many keys have values (<= key.size()); it must be >= 1.
struct KeySpan {
  size_t i0 = 0, i1 = 0;
  float w = 0.0f;
};
KeySpan findSpan(const std::vector<float>& key, size_t count, float f);

// An axis-angle rotation as a unit quaternion (a zero axis: no rotation).
glm::quat quatOf(const glm::vec4& axisAngle);
// A unit quaternion as axis-angle; no rotation keeps `restingAxis` (0 0 1 when zero).
glm::vec4 axisAngleOf(const glm::quat& q, const glm::vec3& restingAxis);
// Axis-angle rotations along the shorter arc (quaternion slerp; q and -q are one rotation).
glm::vec4 slerpRotation(const glm::vec4& a, const glm::vec4& b, float t);
// Unit vectors along their great circle; the result is unit length.
glm::vec3 slerpNormal(const glm::vec3& a, const glm::vec3& b, float t);

// HSV with h, s, v in [0, 1] (h in turns).
glm::vec3 hsvFromRgb(const glm::vec3& rgb);
glm::vec3 rgbFromHsv(const glm::vec3& hsv);
// Between two HSV colours, hue the shorter way round the circle (hue in turns).
glm::vec3 lerpHsv(const glm::vec3& a, const glm::vec3& b, float t);
// X3D 19.4.1: RGB colours through HSV, hue the shorter way round the circle; an unsaturated
// end (grey, whose hue means nothing) takes the other end's hue.
glm::vec3 lerpColorHsv(const glm::vec3& a, const glm::vec3& b, float t);

// The spline value at fraction f (19.2.4), for SplineScalarInterpolator, SplinePosition-
// Interpolator and SplinePositionInterpolator2D.
float splineValue(const x3d::SplineInterpolator<float>& node, float f);
glm::vec2 splineValue(const x3d::SplineInterpolator<glm::vec2>& node, float f);
glm::vec3 splineValue(const x3d::SplineInterpolator<glm::vec3>& node, float f);

// Computes value_changed from set_fraction for any interpolator node; false if `node` is not
// one.
bool interpolate(x3d::Node& node);

}  // namespace scene
