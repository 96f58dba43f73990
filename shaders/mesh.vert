#version 450
#extension GL_GOOGLE_include_directive : require
#define VERTEX_STAGE
#include "bindings.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 inPosition;
// GpuVertex (shared.h): each normal is two snorm16 (octahedral) in a uint, the colour RGBA16.
layout(location = 1) in uint inPackedNormal;      // smooth normal (X3D rules)
layout(location = 2) in uint inPackedFaceNormal;  // the triangle's normal
layout(location = 3) in vec4 inColor;
layout(location = 4) in vec2 inTexCoord;

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outWorldNormal;
layout(location = 2) out vec4 outColor;
layout(location = 3) out vec2 outTexCoord;
// Gouraud: lit here for each side, as I = rest + diffuseFactor * OD. Without a texture OD is
// folded in here (diffuseFactor 0), so the colour is lit and clamped per vertex.
layout(location = 4) out vec3 outFrontFactor;
layout(location = 5) out vec3 outFrontRest;
layout(location = 6) out vec3 outBackFactor;
layout(location = 7) out vec3 outBackRest;
layout(location = 8) flat out uint outDrawIndex;
layout(location = 9) flat out float outPointSize;  // pixels; 0: not a point of PointProperties

// The octahedral encoding's inverse (shared.h GpuVertex); the length is normalized later.
vec3 unpackNormal(uint packed) {
  vec2 e = unpackSnorm2x16(packed);
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(e.x >= 0.0 ? 1.0 : -1.0, e.y >= 0.0 ? 1.0 : -1.0);
  return n;
}

void gouraud(GpuDraw draw, vec3 P, vec3 N, out vec3 factor, out vec3 rest) {
  // An emissive texture is added per fragment (mesh.frag), so the sum stays unclamped here.
  bool emissiveTextured = HAS_EMISSIVE_TEXTURE && (draw.flags & DRAW_EMISSIVE_TEXTURE) != 0u;
  Lit lit = lightSurface(draw, P, N, emissiveTextured ? vec3(0.0) : draw.emissive.rgb);
  if ((HAS_TEXTURE && (draw.flags & DRAW_TEXTURE) != 0u) || emissiveTextured) {
    factor = lit.diffuseFactor;
    rest = lit.rest;
  } else {
    factor = vec3(0.0);
    rest = litColor(lit, baseColor(draw, inColor, inTexCoord).rgb);
  }
}

void main() {
  outDrawIndex = instanceDraws[gl_InstanceIndex];
  GpuDraw draw = draws[outDrawIndex];
  vec4 world = draw.worldFromLocal * vec4(inPosition, 1.0);
  vec3 normal = unpackNormal(SHADING == SHADING_FLAT ? inPackedFaceNormal : inPackedNormal);
  vec3 N = normalize(mat3(draw.normalFromLocal) * normal);
  outWorldPosition = world.xyz;
  outWorldNormal = N;
  outColor = inColor;
  outTexCoord = inTexCoord;
  outFrontFactor = outFrontRest = outBackFactor = outBackRest = vec3(0.0);
  bool lit = HAS_LIT && (draw.flags & (DRAW_LIT | DRAW_POINTS_LINES)) == DRAW_LIT;
  if (SHADING == SHADING_GOURAUD && lit && draw.model == MODEL_PHONG) {
    gouraud(draw, world.xyz, N, outFrontFactor, outFrontRest);
    gouraud(draw, world.xyz, -N, outBackFactor, outBackRest);
  }
  gl_Position = frame.clipFromWorld * world;
  gl_PointSize = 1.0;
  outPointSize = 0.0;
  if (HAS_POINT_SIZE && (draw.flags & DRAW_POINT_SIZE) != 0u) {  // X_ITE's getPointSize
    float d = distance(world.xyz, frame.eyeWorld.xyz);
    vec3 attenuation = vec3(draw.physical.xy, draw.physical.w);
    float size = clamp(draw.specular.x / max(dot(attenuation, vec3(1.0, d, d * d)), 1e-30),
                       draw.specular.y, draw.specular.z);
    // Untextured, X_ITE draws a point wider than one pixel one pixel wider still.
    if ((draw.flags & DRAW_TEXTURE) == 0u && size > 1.0) size += 1.0;
    gl_PointSize = outPointSize = size;
  }
}
