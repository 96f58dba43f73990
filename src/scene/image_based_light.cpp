#include "scene/image_based_light.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "scene/texel_sampling.h"

namespace scene {
namespace {

constexpr float kPi = 3.14159265358979f;

float radicalInverse(uint32_t bits) {
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return float(bits) * 2.3283064365386963e-10f;
}

// environment_filter.frag's importanceSample() and frameAround().
glm::vec3 importanceSample(uint32_t i, uint32_t n, bool lambertian, float roughness) {
  const float xi0 = float(i) / float(n), xi1 = radicalInverse(i);
  float cosTheta;
  if (lambertian) {
    cosTheta = std::sqrt(1.0f - xi1);
  } else {
    const float a = roughness * roughness;
    cosTheta = std::clamp(std::sqrt((1.0f - xi1) / (1.0f + (a * a - 1.0f) * xi1)), 0.0f, 1.0f);
  }
  const float sinTheta = std::sqrt(std::max(1.0f - cosTheta * cosTheta, 0.0f));
  const float phi = 2.0f * kPi * xi0;
  return glm::normalize(glm::vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta));
}

glm::mat3 frameAround(glm::vec3 N) {
  glm::vec3 up(0.0f, 1.0f, 0.0f);
  const float NdotUp = glm::dot(N, up);
  if (1.0f - std::abs(NdotUp) <= 1e-7f) up = NdotUp > 0.0f ? glm::vec3(0, 0, 1) : glm::vec3(0, 0, -1);
  const glm::vec3 tangent = glm::normalize(glm::cross(up, N));
  return glm::mat3(tangent, glm::cross(N, tangent), N);
}

glm::vec3 decoded(glm::vec4 c) { return glm::pow(glm::vec3(c), glm::vec3(2.2f)); }

// environment_filter.frag's filtered(): the texel of direction N.
glm::vec3 filtered(const Texture& source, glm::vec3 N, bool lambertian, uint32_t n, float roughness) {
  const glm::mat3 frame = frameAround(N);
  glm::vec3 color(0.0f);
  float weight = 0.0f;
  for (uint32_t i = 0; i < n; ++i) {
    const glm::vec3 H = frame * importanceSample(i, n, lambertian, roughness);
    if (lambertian) {
      color += decoded(sampleCube(source, H));
    } else {
      const glm::vec3 L = glm::normalize(glm::reflect(-N, H));
      const float NdotL = glm::dot(N, L);
      if (NdotL > 0.0f) {
        color += decoded(sampleCube(source, L)) * NdotL;
        weight += NdotL;
      }
    }
  }
  return weight != 0.0f ? color / weight : color / float(n);
}

// environment_filter.frag's texelDirection() for texel (x, y) of a face `size` texels wide. A
// texel one beyond the face's edge gives the direction of about the neighbouring face's edge
// texel there, which is where Vulkan's seamless cube filtering reads it.
glm::vec3 texelDirection(int face, int x, int y, uint32_t size) {
  const float sc = (float(x) + 0.5f) / float(size) * 2.0f - 1.0f;
  const float tc = (float(y) + 0.5f) / float(size) * 2.0f - 1.0f;
  glm::vec3 d;
  switch (face) {
    case 0: d = {1.0f, -tc, -sc}; break;
    case 1: d = {-1.0f, -tc, sc}; break;
    case 2: d = {sc, 1.0f, tc}; break;
    case 3: d = {sc, -1.0f, -tc}; break;
    case 4: d = {sc, -tc, 1.0f}; break;
    default: d = {-sc, -tc, -1.0f}; break;
  }
  return glm::normalize(d) * glm::vec3(-1.0f, 1.0f, 1.0f);  // X_ITE's mirror in x
}

// A filtered cube level of `size` texels a side read along d as a bilinear sampler reads it,
// each of the four texels filtered with `n` samples (1: level 0, the source itself), across
// the face's edges as Vulkan's seamless filtering does (a corner takes one texel where Vulkan
// averages three).
glm::vec3 readFiltered(const Texture& source, glm::vec3 d, uint32_t size, bool lambertian, uint32_t n,
                       float roughness) {
  const CubeCoordinates c = cubeCoordinates(d);
  const float u = c.st.x * float(size) - 0.5f, v = c.st.y * float(size) - 0.5f;
  const int u0 = int(std::floor(u)), v0 = int(std::floor(v));
  const float fu = u - float(u0), fv = v - float(v0);
  glm::vec3 sum(0.0f);
  for (int dv = 0; dv <= 1; ++dv)
    for (int du = 0; du <= 1; ++du) {
      const float w = (du ? fu : 1 - fu) * (dv ? fv : 1 - fv);
      if (w == 0.0f) continue;
      sum += w * filtered(source, texelDirection(c.face, u0 + du, v0 + dv, size), lambertian, n, roughness);
    }
  return sum;
}

float visibilityGGX(float NdotL, float NdotV, float a) {
  const float a2 = a * a;
  const float s = NdotL * std::sqrt(NdotV * NdotV * (1 - a2) + a2) + NdotV * std::sqrt(NdotL * NdotL * (1 - a2) + a2);
  return s > 0.0f ? 0.5f / s : 0.0f;
}

// environment_filter.frag's brdfTable() at a texel centre.
glm::vec2 brdfTexel(int x, int y) {
  const float NdotV = (float(x) + 0.5f) / float(kBrdfTableSize);
  const float roughness = (float(y) + 0.5f) / float(kBrdfTableSize);
  const glm::vec3 V(std::sqrt(1.0f - NdotV * NdotV), 0.0f, NdotV);
  const float a = roughness * roughness;
  glm::vec2 sum(0.0f);
  for (uint32_t i = 0; i < kBrdfTableSamples; ++i) {
    const glm::vec3 H = importanceSample(i, kBrdfTableSamples, false, roughness);
    const glm::vec3 L = glm::normalize(glm::reflect(-V, H));
    const float NdotL = std::clamp(L.z, 0.0f, 1.0f), NdotH = std::clamp(H.z, 0.0f, 1.0f);
    const float VdotH = std::clamp(glm::dot(V, H), 0.0f, 1.0f);
    if (NdotL > 0.0f && NdotH > 0.0f) {
      const float visibility = visibilityGGX(NdotL, NdotV, a) * VdotH * NdotL / NdotH;
      const float fresnel = std::pow(1.0f - VdotH, 5.0f);
      sum += glm::vec2(1.0f - fresnel, fresnel) * visibility;
    }
  }
  return 4.0f * sum / float(kBrdfTableSamples);
}

glm::vec2 brdfTable(float NdotV, float roughness) {
  const float u = std::clamp(NdotV, 0.0f, 1.0f) * kBrdfTableSize - 0.5f;
  const float v = std::clamp(roughness, 0.0f, 1.0f) * kBrdfTableSize - 0.5f;
  const int u0 = int(std::floor(u)), v0 = int(std::floor(v)), last = int(kBrdfTableSize) - 1;
  const float fu = u - float(u0), fv = v - float(v0);
  glm::vec2 sum(0.0f);
  for (int dv = 0; dv <= 1; ++dv)
    for (int du = 0; du <= 1; ++du) {
      const float w = (du ? fu : 1 - fu) * (dv ? fv : 1 - fv);
      if (w != 0.0f) sum += w * brdfTexel(std::clamp(u0 + du, 0, last), std::clamp(v0 + dv, 0, last));
    }
  return sum;
}

// physical.glsl's environmentFresnel().
glm::vec3 environmentFresnel(float NdotV, float roughness, glm::vec3 f0) {
  const glm::vec2 ab = brdfTable(NdotV, roughness);
  const glm::vec3 kS = f0 + (glm::max(glm::vec3(1.0f - roughness), f0) - f0) * std::pow(1.0f - NdotV, 5.0f);
  const glm::vec3 single = kS * ab.x + ab.y;
  const float multi = 1.0f - (ab.x + ab.y);
  const glm::vec3 average = f0 + (glm::vec3(1.0f) - f0) / 21.0f;
  return single + multi * single * average / (glm::vec3(1.0f) - average * multi);
}

}  // namespace

EnvironmentTerms environmentTerms(const DrawList& list, glm::vec3 base, float metallic, float roughness,
                                  glm::vec3 N, glm::vec3 V) {
  if (!list.environment) return {};
  const EnvironmentLighting& env = *list.environment;
  const Texture& source = list.textures.at(env.texture);
  const uint32_t levels = uint32_t(std::bit_width(source.width));
  metallic = std::clamp(metallic, 0.0f, 1.0f);
  roughness = std::clamp(roughness, 0.0f, 1.0f);
  const float NdotV = std::clamp(glm::dot(N, V), 0.0f, 1.0f);
  const glm::vec3 diffuse =
      readFiltered(source, env.cubeFromWorld * N, std::min(source.width, kEnvironmentDiffuseSize), true,
                   kDiffuseSamples, 0.0f) * env.color * base;
  const glm::vec3 R = env.cubeFromWorld * glm::normalize(glm::reflect(-V, N));
  // The two specular levels around roughness * (levels - 1), as a trilinear sampler reads them.
  const float lod = roughness * float(levels - 1);
  const uint32_t k0 = std::min(uint32_t(lod), levels - 1), k1 = std::min(k0 + 1, levels - 1);
  auto level = [&](uint32_t k) {
    const float r = levels > 1 ? float(k) / float(levels - 1) : 0.0f;
    return readFiltered(source, R, std::max(source.width >> k, 1u), false, k == 0 ? 1 : kSpecularSamples, r);
  };
  const float f = lod - float(k0);
  glm::vec3 specular = level(k0);
  if (f > 0.0f && k1 != k0) specular = glm::mix(specular, level(k1), f);
  specular *= env.color;
  const glm::vec3 Fd = environmentFresnel(NdotV, roughness, glm::vec3(0.04f));
  const glm::vec3 metal = environmentFresnel(NdotV, roughness, base) * specular;
  // mix(mix(diffuse, specular, Fd), metal, metallic), kept in its two parts.
  return {.diffuse = (1.0f - metallic) * (glm::vec3(1.0f) - Fd) * diffuse,
          .specular = (1.0f - metallic) * Fd * specular + metallic * metal};
}

}  // namespace scene
