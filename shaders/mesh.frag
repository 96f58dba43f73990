#version 450
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec4 inColor;
layout(location = 3) in vec2 inTexCoord;
layout(location = 4) in vec3 inFrontFactor;
layout(location = 5) in vec3 inFrontRest;
layout(location = 6) in vec3 inBackFactor;
layout(location = 7) in vec3 inBackRest;
layout(location = 8) flat in uint inDrawIndex;

layout(location = 0) out vec4 outColor;

void main() {
  GpuDraw draw = draws[inDrawIndex];
  vec4 base = baseColor(draw, inColor, inTexCoord);
  vec3 color = base.rgb;
  bool lit = (draw.flags & (DRAW_LIT | DRAW_POINTS_LINES)) == DRAW_LIT;
  if (lit && SHADING == SHADING_GOURAUD) {
    color = gl_FrontFacing ? clamp(inFrontRest + inFrontFactor * base.rgb, 0.0, 1.0)
                           : clamp(inBackRest + inBackFactor * base.rgb, 0.0, 1.0);
  } else if (lit) {
    // Flat: the face normal at every fragment (as interpolated it is constant); Phong: the
    // interpolated smooth normal. Back faces (only drawn when solid is FALSE) are lit from
    // their own side.
    vec3 N = normalize(inWorldNormal);
    if (!gl_FrontFacing) N = -N;
    color = litColor(lightSurface(draw, inWorldPosition, N), base.rgb);
  }
  outColor = vec4(applyFog(color, inWorldPosition), base.a);
}
