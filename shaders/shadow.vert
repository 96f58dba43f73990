#version 450
#extension GL_GOOGLE_include_directive : require
// The shadow pass: a light's shadow map is the depth of every Shape with castShadow TRUE that
// the light reaches, seen from the light (scene/shadows.h), with no culling (X_ITE's). Draws
// of other Shapes in the same instanced call collapse to a point off the map.
#include "shared.h"

layout(std430, set = 0, binding = 0) readonly buffer DrawBlock { GpuDraw draws[]; };
layout(std430, set = 0, binding = 2) readonly buffer LightIndexBlock { uint lightIndices[]; };
layout(std430, set = 0, binding = 6) readonly buffer InstanceBlock { uint instanceDraws[]; };
layout(push_constant) uniform ShadowBlock { GpuShadowFrame shadow; };

layout(location = 0) in vec3 inPosition;

void main() {
  uint d = instanceDraws[gl_InstanceIndex];
  bool casts = (draws[d].flags & DRAW_CASTS_SHADOW) != 0u;
  bool reached = false;
  for (uint i = 0u; casts && !reached && i < draws[d].lightCount; ++i)
    reached = lightIndices[draws[d].firstLight + i] == shadow.light;
  gl_Position = reached ? shadow.clipFromWorld * (draws[d].worldFromLocal * vec4(inPosition, 1.0))
                        : vec4(2.0, 2.0, 2.0, 1.0);
}
