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
// The panorama: front, back, left, right, top, bottom (-Z, +Z, -X, +X, +Y, -Y); a white texel
// where a face has none (and its bit in `faces` is off).
layout(set = 1, binding = 0) uniform sampler2D faceTextures[6];

layout(location = 0) in vec3 inDirection;
layout(location = 0) out vec4 outColor;

vec3 gradient(uint first, uint count, float angle) {
  for (uint i = 1; i < count; ++i) {
    vec4 a = entries[first + i - 1], b = entries[first + i];
    if (angle <= b.a) return mix(a.rgb, b.rgb, clamp((angle - a.a) / max(b.a - a.a, 1e-6), 0.0, 1.0));
  }
  return entries[first + count - 1].rgb;
}

// Which face of the cube around the viewer the direction d meets.
uint faceOf(vec3 d) {
  vec3 a = abs(d);
  if (a.z >= a.x && a.z >= a.y) return d.z < 0.0 ? 0u : 1u;
  if (a.x >= a.y) return d.x < 0.0 ? 2u : 3u;
  return d.y > 0.0 ? 4u : 5u;
}

// Where d meets the face, in its image (t up), as X_ITE's six quads map their images: each
// seen from inside the cube, upright, the top and bottom ones with -Z up and +Z up.
vec2 faceCoordinates(vec3 d, uint face) {
  vec3 a = abs(d);
  if (face <= 1u) {
    vec2 p = d.xy / a.z;
    return vec2(face == 0u ? p.x : -p.x, p.y) * 0.5 + 0.5;
  }
  if (face <= 3u) {
    vec2 p = d.zy / a.x;
    return vec2(face == 2u ? -p.x : p.x, p.y) * 0.5 + 0.5;
  }
  vec2 p = d.xz / a.y;
  return vec2(p.x, face == 4u ? p.y : -p.y) * 0.5 + 0.5;
}

// The face's texel at d: gradients taken within the one face (the neighbour pixels'
// directions mapped through this face's projection), so a seam picks no coarse mip level.
vec4 faceTexel(vec3 d, uint face, vec3 dx, vec3 dy) {
  vec2 st = faceCoordinates(d, face);
  vec2 sx = faceCoordinates(d + dx, face) - st, sy = faceCoordinates(d + dy, face) - st;
  // Constant indices: the face varies from pixel to pixel, and GLSL's sampler arrays take only
  // dynamically uniform ones.
  switch (face) {
    case 0u: return textureGrad(faceTextures[0], st, sx, sy);
    case 1u: return textureGrad(faceTextures[1], st, sx, sy);
    case 2u: return textureGrad(faceTextures[2], st, sx, sy);
    case 3u: return textureGrad(faceTextures[3], st, sx, sy);
    case 4u: return textureGrad(faceTextures[4], st, sx, sy);
    default: return textureGrad(faceTextures[5], st, sx, sy);
  }
}

// The sky with `face` drawn over it at d, blended by its alpha (X_ITE blends translucent
// images); a face without an image leaves the sky.
vec3 overSky(vec3 sky, uint face, vec3 d, vec3 dx, vec3 dy) {
  if ((background.faces & (1u << face)) == 0u) return sky;
  vec4 t = faceTexel(d, face, dx, dy);
  return mix(sky, toneMapped(t.rgb, background.toneMapping, background.exposure), t.a);
}

// Vulkan's standard 4-sample positions, from the pixel's centre (framebuffer axes).
const vec2 kSamples4[4] = vec2[](vec2(-0.125, -0.375), vec2(0.375, -0.125), vec2(-0.375, 0.125),
                                 vec2(0.125, 0.375));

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
  color = toneMapped(color, background.toneMapping, background.exposure);
  vec3 dx = dFdx(inDirection), dy = dFdy(inDirection);  // outside any branch
  if (background.faces != 0u) {
    // X_ITE's six quads are antialiased along their edges by MSAA: each sample takes the
    // face that covers it, shaded once at the pixel's centre (extrapolated past the quad's
    // edge). This pass shades once per pixel, so a pixel whose samples see more than one face
    // averages the four itself (shading every sample made the panorama 3 times dearer).
    uint faces[4];
    bool seam = false;
    for (int i = 0; i < 4; ++i) {
      faces[i] = faceOf(inDirection + kSamples4[i].x * dx + kSamples4[i].y * dy);
      seam = seam || (background.samples == 4u && faces[i] != faces[0]);
    }
    if (seam) {
      vec3 sum = vec3(0.0);
      for (int i = 0; i < 4; ++i) sum += overSky(color, faces[i], inDirection, dx, dy);
      color = sum * 0.25;
    } else {
      color = overSky(color, faceOf(inDirection), inDirection, dx, dy);
    }
  }
  outColor = vec4(color, 1.0);
}
