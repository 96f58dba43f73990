#version 450
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec4 inColor;
layout(location = 3) in vec3 inFrontColor;
layout(location = 4) in vec3 inBackColor;

layout(location = 0) out vec4 outColor;

void main() {
  GpuDraw draw = draws[drawIndex];
  float alpha = draw.diffuse.a * inColor.a;
  if (SHADING == SHADING_GOURAUD) {
    outColor = vec4(gl_FrontFacing ? inFrontColor : inBackColor, alpha);
    return;
  }
  // Flat: the face normal at every fragment (as interpolated it is constant); Phong: the
  // interpolated smooth normal. Back faces (only drawn when solid is FALSE) are lit from
  // their own side.
  vec3 N = normalize(inWorldNormal);
  if (!gl_FrontFacing) N = -N;
  outColor = vec4(surfaceColor(draw, inColor, inWorldPosition, N), alpha);
}
