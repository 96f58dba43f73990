#version 450
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"
#include "physical.glsl"
#include "tone_mapping.glsl"

// frame.eyeWorld.w is the exposure.
vec3 toneMapped(vec3 c) { return HAS_TONE_MAPPING ? toneMapped(c, frame.toneMapping, frame.eyeWorld.w) : c; }

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec4 inColor;
layout(location = 3) in vec2 inTexCoord;
layout(location = 4) in vec3 inFrontFactor;
layout(location = 5) in vec3 inFrontRest;
layout(location = 6) in vec3 inBackFactor;
layout(location = 7) in vec3 inBackRest;
layout(location = 8) flat in uint inDrawIndex;
layout(location = 9) flat in float inPointSize;  // mesh.vert: a point of PointProperties

#ifdef OIT
// --oit (gpu/oit.h): weighted blended order-independent transparency as X_ITE draws it. The
// colour, premultiplied and weighted, adds up in the first target, whose alpha the blend state
// multiplies by (1 - alpha) instead; the weighted alphas add up in the second. The weight is
// X_ITE's, of OpenGL's window depth (0 at the near plane), the reverse of this one.
layout(location = 0) out vec4 outAccum;
layout(location = 1) out vec4 outWeight;
void writeColor(vec4 c) {
  float z = 1.0 - gl_FragCoord.z;
  float w = clamp(pow(min(1.0, c.a * 10.0) + 0.01, 3.0) * 1e8 * pow(1.0 - z * 0.9, 3.0), 1e-2, 3e3);
  outAccum = vec4(c.rgb * c.a * w, c.a);
  outWeight = vec4(c.a * w);
}
#else
layout(location = 0) out vec4 outColor;
void writeColor(vec4 c) { outColor = c; }
#endif

void main() {
#ifdef POINT_SPRITES
  // Written (all samples kept) for every fragment, since a shader that writes the mask for
  // some leaves it undefined for the others; round points narrow it below. Only this build
  // (gpu/pipelines.cpp: points of PointProperties) has the output at all: a shader that has it
  // cost a tenth of the 1M-triangle grid at 1080p on lavapipe, and one whose writes the
  // constants had removed left the mask undefined and drew nothing.
  gl_SampleMask[0] = -1;
#endif
  // Inputs the scene does not need are not read, so the driver does not interpolate them.
  vec3 P = HAS_POSITION ? inWorldPosition : vec3(0.0);
  vec4 vertexColor = HAS_VERTEX_COLOR ? inColor : vec4(1.0);
  // Derivatives first, where every lane of the quad takes part (see mappedNormal()).
  vec3 dPdx = dFdx(P), dPdy = dFdy(P);
  vec2 dTdx = dFdx(inTexCoord), dTdy = dFdy(inTexCoord);
  meshTexCoordDx = dTdx, meshTexCoordDy = dTdy;
  vec3 dNdx = HAS_TEXTURE_GENERATION ? dFdx(inWorldNormal) : vec3(0.0);
  vec3 dNdy = HAS_TEXTURE_GENERATION ? dFdy(inWorldNormal) : vec3(0.0);
  GpuDraw draw = draws[inDrawIndex];
  // The interpolated normal, turned towards a back face's viewer (before any normal map).
  float side = gl_FrontFacing ? 1.0 : -1.0;
  vec3 N = side * normalize(inWorldNormal);
  vec2 texCoord = inTexCoord;
  // A point of PointProperties is a sprite: its texture spans it, upright (the framebuffer is
  // upside down, so Vulkan's top-left gl_PointCoord origin is the picture's bottom left).
  if (HAS_POINT_SIZE && inPointSize > 0.0) texCoord = gl_PointCoord;
  // A cube map without a generator reads (s, t, 0), as X_ITE's.
  vec3 direction = vec3(inTexCoord, 0.0), dDdx = vec3(dTdx, 0.0), dDdy = vec3(dTdy, 0.0);
  if (HAS_TEXTURE_GENERATION && draw.texGen != TEXGEN_NONE) {
    // Made here from buffer values, which helper lanes do not see (sampleMapped()): the
    // derivatives are the differences to the coordinates at the neighbouring pixels' position
    // and normal, made in this lane.
    direction = generatedTexCoord(draw, P, N);
    dDdx = generatedTexCoord(draw, P + dPdx, side * normalize(inWorldNormal + dNdx)) - direction;
    dDdy = generatedTexCoord(draw, P + dPdy, side * normalize(inWorldNormal + dNdy)) - direction;
    texCoord = direction.xy, dTdx = dDdx.xy, dTdy = dDdy.xy;
  }
  texCoordDx = dTdx, texCoordDy = dTdy;
  // The TextureTransform maps s and t (its 2D affine map), p stays.
  mat2 m = mat2(draw.textureRow0.x, draw.textureRow1.x, draw.textureRow0.y, draw.textureRow1.y);
  cubeDirection = vec3(dot(draw.textureRow0.xyw, vec3(direction.xy, 1.0)),
                       dot(draw.textureRow1.xyw, vec3(direction.xy, 1.0)), direction.z);
  cubeDx = vec3(m * dDdx.xy, dDdx.z), cubeDy = vec3(m * dDdy.xy, dDdy.z);
  vec4 base = baseColor(draw, vertexColor, texCoord);
  bool lit = HAS_LIT && (draw.flags & (DRAW_LIT | DRAW_POINTS_LINES)) == DRAW_LIT;
  bool multiTextured = HAS_MULTI_TEXTURE && (draw.flags & DRAW_MULTI_TEXTURE) != 0u;
  // X_ITE combines a MultiTexture with the colour before lighting, and in Gouraud (a Material
  // lit per vertex) with the lit colour (below). The neighbours' position and normal give a
  // generator's derivatives.
  vec3 Nx = side * normalize(inWorldNormal + dNdx), Ny = side * normalize(inWorldNormal + dNdy);
  vec4 multiSpecular = vec4(lit && draw.model == MODEL_PHONG ? draw.specular.rgb : vec3(1.0), draw.diffuse.a);
  bool vertexLit = lit && SHADING == SHADING_GOURAUD && draw.model == MODEL_PHONG;
  if (multiTextured && !vertexLit)
    base = multiTextureColor(draw, base, multiSpecular, inTexCoord, P, N, P + dPdx, Nx, P + dPdy, Ny);
  if (multiTextured) base.a = clamp(base.a, 0.0, 1.0);  // an ADD may pass 1
  // After every derivative above, as alphaMode MASK's discard below.
  if (clippedAway(draw, P)) discard;
  // X3D 4 Appearance.alphaMode (X_ITE applies it to the lit colour; alpha is the same).
  if (HAS_ALPHA_MODE && (draw.flags & DRAW_ALPHA_MASK) != 0u) {
    if (base.a < draw.physical.z) discard;
    base.a = 1.0;
  }
  if (HAS_ALPHA_MODE && (draw.flags & DRAW_ALPHA_OPAQUE) != 0u) base.a = 1.0;
  if (HAS_POINT_SIZE && inPointSize > 0.0 && (draw.flags & DRAW_TEXTURE) == 0u) {
    // X_ITE's getPointColor: round, its edge fading over a pixel; under a pixel, faint. An
    // opaque point covers that share of the pixel's samples, as X_ITE's alpha to coverage
    // does, and stays opaque. A textured point is its whole square sprite, as X_ITE shows it.
    float coverage = inPointSize > 1.0 ? clamp(inPointSize * (0.5 - distance(vec2(0.5), gl_PointCoord)), 0.0, 1.0)
                                       : inPointSize;
#ifdef POINT_SPRITES
    if (base.a >= 1.0) {
      uint covered = uint(coverage * float(view.samples) + 0.5);
      if (covered == 0u) discard;
      gl_SampleMask[0] = int((1u << covered) - 1u);
    } else
#endif
    {
      base.a *= coverage;
    }
  }
  vec3 color = base.rgb;
  // Flat: the face normal at every fragment (as interpolated it is constant); Phong: the
  // interpolated smooth normal. Back faces (only drawn when solid is FALSE) are lit from
  // their own side.
  if (HAS_NORMAL_TEXTURE && (draw.flags & DRAW_NORMAL_TEXTURE) != 0u)
    N = mappedNormal(draw, normalize(inWorldNormal), gl_FrontFacing, dPdx, dPdy, dTdx, dTdy, texCoord);
  if (HAS_PHYSICAL && lit && draw.model == MODEL_PHYSICAL) {
    // Lit per fragment in every shading mode (X_ITE has no per-vertex physical lighting); fog
    // is applied in linear colour before the encoding, as X_ITE does.
    vec3 linear = physicalColor(draw, base.rgb, emissiveColor(draw, texCoord),
                                P, N, texCoord);
    writeColor(vec4(physicalOutput(toneMapped(applyFog(linear, P))), base.a));
    return;
  }
  if (HAS_PHYSICAL &&
      (draw.flags & (DRAW_POINTS_LINES | DRAW_LIT)) == (DRAW_POINTS_LINES | DRAW_LIT) &&
      draw.model == MODEL_PHYSICAL) {
    writeColor(vec4(physicalOutput(toneMapped(applyFog(color, P))), base.a));
    return;
  }
  if (lit && SHADING == SHADING_GOURAUD) {
    // The emissive texture is per fragment; the vertices lit without it.
    vec3 emissive = HAS_EMISSIVE_TEXTURE && (draw.flags & DRAW_EMISSIVE_TEXTURE) != 0u ? emissiveColor(draw, texCoord)
                                                                : vec3(0.0);
    color = gl_FrontFacing ? clamp(inFrontRest + emissive + inFrontFactor * base.rgb, 0.0, 1.0)
                           : clamp(inBackRest + emissive + inBackFactor * base.rgb, 0.0, 1.0);
    if (multiTextured) {
      vec4 c = multiTextureColor(draw, vec4(color, base.a), multiSpecular, inTexCoord, P, N, P + dPdx,
                                 Nx, P + dPdy, Ny);
      color = clamp(c.rgb, 0.0, 1.0);
      if ((draw.flags & DRAW_ALPHA_OPAQUE) == 0u) base.a = clamp(c.a, 0.0, 1.0);
    }
  } else if (lit) {
    color = litColor(lightSurface(draw, P, N, emissiveColor(draw, texCoord)),
                     base.rgb);
  }
  writeColor(vec4(toneMapped(applyFog(color, P)), base.a));
}
