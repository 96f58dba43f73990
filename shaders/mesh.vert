#version 450
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;      // smooth normal (X3D rules)
layout(location = 2) in vec3 inFaceNormal;  // the triangle's normal
layout(location = 3) in vec4 inColor;

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outWorldNormal;
layout(location = 2) out vec4 outColor;
layout(location = 3) out vec3 outFrontColor;  // Gouraud: lit here, for each side
layout(location = 4) out vec3 outBackColor;

void main() {
  GpuDraw draw = draws[drawIndex];
  vec4 world = draw.worldFromLocal * vec4(inPosition, 1.0);
  vec3 normal = SHADING == SHADING_FLAT ? inFaceNormal : inNormal;
  vec3 N = normalize(mat3(draw.normalFromLocal) * normal);
  outWorldPosition = world.xyz;
  outWorldNormal = N;
  outColor = inColor;
  if (SHADING == SHADING_GOURAUD) {
    outFrontColor = surfaceColor(draw, inColor, world.xyz, N);
    outBackColor = surfaceColor(draw, inColor, world.xyz, -N);
  } else {
    outFrontColor = vec3(0.0);
    outBackColor = vec3(0.0);
  }
  gl_Position = frame.clipFromWorld * world;
}
