#version 450
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "tone_mapping.glsl"

// X3D 24.4.1: skyColor[0] at the zenith, skyColor[i] at skyAngle[i-1], the last one down to
// the nadir; groundColor[0] at the nadir, groundColor[i] at groundAngle[i-1] up from it, and
// no ground above the last groundAngle. Colours are interpolated linearly in angle.
layout(push_constant) uniform BackgroundBlock { GpuBackgroundFrame background; };
// rgb: colour, a: its angle (0 for the first of each list); sky entries, then ground entries.
layout(std430, set = 0, binding = 3) readonly buffer ColorBlock { vec4 entries[]; };

layout(location = 0) in vec3 inDirection;
layout(location = 0) out vec4 outColor;

vec3 gradient(uint first, uint count, float angle) {
  for (uint i = 1; i < count; ++i) {
    vec4 a = entries[first + i - 1], b = entries[first + i];
    if (angle <= b.a) return mix(a.rgb, b.rgb, clamp((angle - a.a) / max(b.a - a.a, 1e-6), 0.0, 1.0));
  }
  return entries[first + count - 1].rgb;
}

void main() {
  vec3 d = normalize(inDirection);
  float fromZenith = acos(clamp(d.y, -1.0, 1.0));
  vec3 color = gradient(0u, background.skyCount, fromZenith);
  uint g = background.groundCount;
  if (g > 1u) {
    float fromNadir = 3.14159265 - fromZenith;
    if (fromNadir <= entries[background.skyCount + g - 1u].a)
      color = gradient(background.skyCount, g, fromNadir);
  }
  outColor = vec4(toneMapped(color, background.toneMapping, background.exposure), 1.0);
}
