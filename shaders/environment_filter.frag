#version 450
// An EnvironmentLight's cube map filtered for image-based light (gpu/environment_maps.h), as
// X_ITE's Filter2.fs does it: per texel of the target, the mean of `sampleCount` importance
// samples of the source (Hammersley points), decoded with gamma 2.2, each read from the
// source's level 0. Filter2.fs asks for the level whose texel matches the sample's solid angle
// (filtered importance sampling), but X_ITE's pictures show level 0: on a cube of one face
// repeated, reading those levels (averaged in gamma space, so they darken the bright texels)
// measured MAE 2.01 and bias -3.1 against X_ITE, level 0 MAE 0.54 and bias +0.05.
//   FILTER_LAMBERTIAN: cosine-distributed around the texel's direction N (the diffuse light);
//   FILTER_GGX: GGX half vectors H around N (V = N), weighted by N.L (a specular level).
// FILTER_BRDF_TABLE draws the split-sum table instead (glTF IBL, Karis 2013): for N.V along x
// and roughness along y, the scale and bias that F0 takes in the GGX specular integral, with
// the height-correlated Smith visibility of physical.glsl.
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(set = 0, binding = 0) uniform samplerCube source;
layout(push_constant) uniform FilterBlock { GpuFilterFrame f; };
layout(location = 0) out vec4 outColor;

const float PI = 3.14159265358979;

float radicalInverse(uint bits) {
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return float(bits) * 2.3283064365386963e-10;
}

// Sample i of n in the tangent frame (z along N): cosine-distributed (Lambertian) or GGX half
// vectors of alpha roughness^2, as X_ITE draws them.
vec3 importanceSample(uint i, uint n, uint distribution, float roughness) {
  vec2 xi = vec2(float(i) / float(n), radicalInverse(i));
  float cosTheta;
  if (distribution == FILTER_LAMBERTIAN) {
    cosTheta = sqrt(1.0 - xi.y);
  } else {
    float a = roughness * roughness;
    cosTheta = clamp(sqrt((1.0 - xi.y) / (1.0 + (a * a - 1.0) * xi.y)), 0.0, 1.0);
  }
  float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
  float phi = 2.0 * PI * xi.x;
  return normalize(vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta));
}

// X_ITE's frame around N: tangent from up x N (z when N is up or down).
mat3 frameAround(vec3 N) {
  vec3 up = vec3(0.0, 1.0, 0.0);
  float NdotUp = dot(N, up);
  if (1.0 - abs(NdotUp) <= 1e-7) up = NdotUp > 0.0 ? vec3(0.0, 0.0, 1.0) : vec3(0.0, 0.0, -1.0);
  vec3 tangent = normalize(cross(up, N));
  return mat3(tangent, cross(N, tangent), N);
}

vec3 decoded(vec3 c) { return pow(c, vec3(2.2)); }

vec3 filtered(vec3 N) {
  mat3 frame = frameAround(N);
  vec3 color = vec3(0.0);
  float weight = 0.0;
  for (uint i = 0u; i < f.sampleCount; ++i) {
    vec3 H = frame * importanceSample(i, f.sampleCount, f.distribution, f.roughness);
    if (f.distribution == FILTER_LAMBERTIAN) {
      color += decoded(textureLod(source, H, 0.0).rgb);
    } else {
      vec3 L = normalize(reflect(-N, H));
      float NdotL = dot(N, L);
      if (NdotL > 0.0) {
        color += decoded(textureLod(source, L, 0.0).rgb) * NdotL;
        weight += NdotL;
      }
    }
  }
  return weight != 0.0 ? color / weight : color / float(f.sampleCount);
}

// The texel's direction on face f.face (Vulkan's cube-face table; row 0 is the image's first).
vec3 texelDirection() {
  vec2 st = gl_FragCoord.xy / f.targetSize * 2.0 - 1.0;
  float sc = st.x, tc = st.y;
  vec3 d;
  switch (f.face) {
    case 0u: d = vec3(1.0, -tc, -sc); break;
    case 1u: d = vec3(-1.0, -tc, sc); break;
    case 2u: d = vec3(sc, 1.0, tc); break;
    case 3u: d = vec3(sc, -1.0, -tc); break;
    case 4u: d = vec3(sc, -tc, 1.0); break;
    default: d = vec3(-sc, -tc, -1.0); break;
  }
  return normalize(d) * vec3(f.flipX, 1.0, 1.0);
}

float visibilityGGX(float NdotL, float NdotV, float a) {
  float a2 = a * a;
  float ggxv = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  float ggxl = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  float s = ggxv + ggxl;
  return s > 0.0 ? 0.5 / s : 0.0;
}

vec2 brdfTable(float NdotV, float roughness) {
  vec3 V = vec3(sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
  float a = roughness * roughness;
  vec2 sum = vec2(0.0);
  for (uint i = 0u; i < f.sampleCount; ++i) {
    vec3 H = importanceSample(i, f.sampleCount, FILTER_GGX, roughness);
    vec3 L = normalize(reflect(-V, H));
    float NdotL = clamp(L.z, 0.0, 1.0), NdotH = clamp(H.z, 0.0, 1.0), VdotH = clamp(dot(V, H), 0.0, 1.0);
    if (NdotL > 0.0 && NdotH > 0.0) {
      float visibility = visibilityGGX(NdotL, NdotV, a) * VdotH * NdotL / NdotH;
      float fresnel = pow(1.0 - VdotH, 5.0);
      sum += vec2(1.0 - fresnel, fresnel) * visibility;
    }
  }
  return 4.0 * sum / float(f.sampleCount);
}

void main() {
  if (f.distribution == FILTER_BRDF_TABLE) {
    vec2 p = gl_FragCoord.xy / f.targetSize;  // texel centres: (N.V, roughness) in (0, 1)
    outColor = vec4(brdfTable(p.x, p.y), 0.0, 1.0);
  } else {
    outColor = vec4(filtered(texelDirection()), 1.0);
  }
}
