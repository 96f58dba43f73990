// X3D 4 shadows (the shadows, shadowIntensity and shadowBias fields of the lights, Shape's
// castShadow): where each light's shadow map looks, as X_ITE places it, so that the two
// browsers' shadows fall on the same texels. The renderer draws the maps (gpu/shadow_maps.h)
// and the shaders filter them (lighting.glsl); the probe asks shadowAt() instead, ray casts
// through the same texels, to say what blocks a light.
#pragma once
#include <glm/glm.hpp>
#include <optional>

#include "scene/drawlist.h"

namespace scene {

// X_ITE's shadowMapSize default: texels on a side of each light's map.
inline constexpr uint32_t kShadowMapSize = 1024;
// Light instances (DEF/USE count each) that cast shadows at most; flatten turns the shadows of
// any after them off with a warning. X_ITE lights a Shape with 8 lights at most.
inline constexpr uint32_t kMaxShadowLights = 16;

// Whether the renderer draws shadows for this light: shadows TRUE with an intensity above 0.
bool castsShadows(const LightInstance& light);

// What a light's shadow map sees: OpenGL clip space (depth -1 near to 1 far) from world space.
//   DirectionalLight: an orthographic box around the shadow casters the light reaches, seen
//     along its direction (X_ITE's orthoBox of the light's group);
//   SpotLight: a perspective of twice cutOffAngle from its location, near 0.125, far 10000 or
//     the farthest caster (X_ITE's, which the bias is measured in).
// None: no caster the light reaches lies in front of it.
std::optional<glm::mat4> shadowClipFromWorld(const DrawList& list, uint32_t light);

// Clip space to the map's texture coordinates and depth, each in [0, 1] (X_ITE's bias matrix).
glm::mat4 shadowMapFromClip();

// One drawing into a light's map: what it sees (OpenGL clip space) and where in the map it
// lands (x, y, width, height, in [0, 1] of the map's side; y counts texel rows).
struct ShadowView {
  glm::mat4 clipFromWorld;
  glm::vec4 viewport{0, 0, 1, 1};
};
// How a light's map is drawn and read. DirectionalLight and SpotLight: one view
// (shadowClipFromWorld), read at shadowMapFromClip() * clip. PointLight: X_ITE's six 90-degree
// views from its location (near 0.125, far 10000), the four sideways ones in the top half of
// the map at a quarter of its width each, down and up in the bottom half; read with
// pointShadowTexCoord() and pointShadowDepth() of the vector from the light.
struct ShadowMapPlan {
  std::vector<ShadowView> views;
  glm::mat4 lookupFromWorld;  // map coordinates (directional, spot), the vector from the light (point)
};
// None: no caster the light reaches (a SpotLight: in front of it), or shadows FALSE.
std::optional<ShadowMapPlan> planShadowMap(const DrawList& list, uint32_t light);

// Where a PointLight's map holds the direction `fromLight`: X_ITE's compact cube layout, with
// its inset of two `texel` (1 / (2 * kShadowMapSize) as X_ITE passes it) from each face's edge.
glm::vec2 pointShadowTexCoord(glm::vec3 fromLight, float texel);
// The map depth in [0, 1] of a point at `fromLight` (its 90-degree view along the axis it is
// farthest along).
float pointShadowDepth(glm::vec3 fromLight);

// The light's shadow map at `point`, as lighting.glsl reads it, computed by ray casts over
// the casters' triangles instead of a drawn map: each texel is the caster nearest the light
// along the ray through the texel's centre. None: the light draws no map.
struct ShadowBlocker {
  uint32_t draw;   // into list.draws
  float distance;  // from the point, in world units
  // Beyond the bias: the map shadows the point. A caster just above the surface lies within
  // it: the map cannot tell it from the surface, and the shadow starts farther away.
  bool shadows;
};
struct ShadowAtPoint {
  // The caster the map holds on the way from the point to the light, if any.
  std::optional<ShadowBlocker> blocker;
  // X_ITE's 3x3 filter: the share of the texels around the point whose caster lies beyond the
  // bias. The light loses shadowIntensity times this.
  float coverage = 0;
};
std::optional<ShadowAtPoint> shadowAt(const DrawList& list, uint32_t light, const glm::vec3& point);

}  // namespace scene
