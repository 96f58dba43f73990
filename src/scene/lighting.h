// The X3D lighting equation (ISO/IEC 19775-1, 17.2.2) on the CPU, with the spec's names:
//
//   I = OE + SUM_i on_i * atten_i * spot_i * IL_i * (ambient_i + diffuse_i + specular_i)
//   ambient_i  = Iia * OD * Oa
//   diffuse_i  = Ii * OD * max(N.L, 0)
//   specular_i = Ii * OS * max(N.H, 0)^(shininess*128),   H = normalize(L + V)
//
// It is the twin of shaders/lighting.glsl, written separately so that tests can check the
// shader against it (pixel probes) and it against closed forms.
#pragma once
#include <glm/glm.hpp>
#include <algorithm>
#include <cmath>
#include <span>

#include "scene/drawlist.h"

namespace scene {

// atten_i = 1 / max(a1 + a2*d + a3*d^2, 1), 0 beyond radius; d in the light's own space.
inline float attenuation(const LightInstance& light, glm::vec3 P) {
  if (light.type == LightType::Directional) return 1.0f;
  float d = glm::length(light.location - P) * light.lightFromWorldScale;
  if (d > light.radius) return 0.0f;
  const glm::vec3& a = light.attenuation;
  return 1.0f / std::max(a.x + a.y * d + a.z * d * d, 1.0f);
}

// spot_i: 1 inside beamWidth, 0 beyond cutOffAngle, linear in the angle between.
inline float spotFactor(const LightInstance& light, glm::vec3 L) {
  if (light.type != LightType::Spot) return 1.0f;
  float angle = std::acos(std::clamp(glm::dot(-L, light.direction), -1.0f, 1.0f));
  float beam = std::min(light.beamWidth, light.cutOffAngle);
  if (angle >= light.cutOffAngle) return 0.0f;
  if (angle <= beam) return 1.0f;
  return (angle - light.cutOffAngle) / (beam - light.cutOffAngle);
}

// Shininess 0 makes the specular term OS everywhere (x^0 = 1, also for x = 0).
inline float specularPower(float NdotH, float shininess) {
  return shininess > 0.0f ? std::pow(std::max(NdotH, 0.0f), shininess * 128.0f) : 1.0f;
}

// H = normalize(L + V); a light straight behind the surface (L = -V) has no halfway vector
// and no highlight, so H = 0 there (N.H = 0).
inline glm::vec3 halfway(glm::vec3 L, glm::vec3 V) {
  glm::vec3 h = L + V;
  float length = glm::length(h);
  return length > 0.0f ? h / length : glm::vec3(0.0f);
}

// The light reaching P (world space) with unit normal N, seen from the eye position.
// `OD` is the diffuse colour (the vertex colour when the geometry has one).
inline glm::vec3 shade(const MaterialParams& m, glm::vec3 OD, glm::vec3 P, glm::vec3 N,
                       glm::vec3 eye, std::span<const LightInstance> lights) {
  glm::vec3 V = glm::normalize(eye - P);
  glm::vec3 I = m.emissiveColor;
  float Oa = std::clamp(m.ambientIntensity, 0.0f, 1.0f);
  float shininess = std::clamp(m.shininess, 0.0f, 1.0f);
  for (const LightInstance& light : lights) {
    glm::vec3 L = light.type == LightType::Directional ? -light.direction
                                                       : glm::normalize(light.location - P);
    glm::vec3 H = halfway(L, V);
    glm::vec3 ambient = light.ambientIntensity * OD * Oa;
    glm::vec3 diffuse = light.intensity * OD * std::max(glm::dot(N, L), 0.0f);
    glm::vec3 specular = light.intensity * m.specularColor * specularPower(glm::dot(N, H), shininess);
    I += attenuation(light, P) * spotFactor(light, L) * light.color * (ambient + diffuse + specular);
  }
  return glm::clamp(I, 0.0f, 1.0f);
}

// --- PhysicalMaterial ---------------------------------------------------------------------------
// glTF's metallic-roughness BRDF as X_ITE 15 draws it (the twin of shaders/physical.glsl, which
// says where each rule comes from). Colours are linear; encodeGamma() gives the pixel value.

constexpr float kPi = 3.14159265358979f;

// How much of a light's intensity reaches P in the physical model: X3D attenuation times
// glTF's 1/d^2 range falloff windowed by radius, and glTF's smooth (squared) spot cone;
// ambientIntensity is unused. Directional lights: 1.
inline float physicalFalloff(const LightInstance& light, glm::vec3 P, glm::vec3 L) {
  if (light.type == LightType::Directional) return 1.0f;
  float d = std::max(glm::length(light.location - P) * light.lightFromWorldScale, 1e-4f);
  if (d > light.radius) return 0.0f;
  const glm::vec3& a = light.attenuation;
  float atten = 1.0f / std::max(a.x + a.y * d + a.z * d * d, 1.0f);
  float range = std::clamp(1.0f - std::pow(d / light.radius, 4.0f), 0.0f, 1.0f) / (d * d);
  float spot = 1.0f;
  if (light.type == LightType::Spot) {
    float outer = std::cos(light.cutOffAngle), inner = std::cos(light.beamWidth);
    float actual = glm::dot(light.direction, -L);
    float s = (actual - outer) / (inner - outer);
    spot = actual <= outer ? 0.0f : actual >= inner ? 1.0f : s * s;
  }
  return atten * range * spot;
}

inline glm::vec3 physicalIntensity(const LightInstance& light, glm::vec3 P, glm::vec3 L) {
  return light.intensity * light.color * physicalFalloff(light, P, L);
}

inline glm::vec3 fresnelSchlick(glm::vec3 f0, float VdotH) {
  float x = std::clamp(1.0f - VdotH, 0.0f, 1.0f);
  return f0 + (glm::vec3(1.0f) - f0) * (x * x * x * x * x);
}

// Smith height-correlated visibility V = G / (4 N.L N.V).
inline float visibilityGGX(float NdotL, float NdotV, float a) {
  float a2 = a * a;
  float ggx = NdotL * std::sqrt(NdotV * NdotV * (1 - a2) + a2) +
              NdotV * std::sqrt(NdotL * NdotL * (1 - a2) + a2);
  return ggx > 0.0f ? 0.5f / ggx : 0.0f;
}

// Trowbridge-Reitz normal distribution.
inline float distributionGGX(float NdotH, float a) {
  float a2 = a * a;
  float f = NdotH * NdotH * (a2 - 1.0f) + 1.0f;
  return f > 0.0f ? a2 / (kPi * f * f) : 0.0f;
}

// One light's linear contribution, split as the probe shows it: `diffuse` the Lambert part
// that reaches the eye ((1 - metallic) (1 - F_dielectric) f_diffuse), `specular` the rest.
struct PhysicalTerms {
  float NdotL = 0, NdotH = 0, falloff = 0;
  glm::vec3 diffuse{0}, specular{0};
};

inline PhysicalTerms physicalTerms(const LightInstance& light, glm::vec3 base, float metallic,
                                   float roughness, glm::vec3 P, glm::vec3 N, glm::vec3 V) {
  glm::vec3 L = light.type == LightType::Directional ? -light.direction
                                                     : glm::normalize(light.location - P);
  glm::vec3 H = halfway(L, V);
  PhysicalTerms t{.NdotL = glm::dot(N, L), .NdotH = glm::dot(N, H),
                  .falloff = physicalFalloff(light, P, L)};
  float NdotL = std::clamp(t.NdotL, 0.0f, 1.0f);
  float NdotV = std::clamp(glm::dot(N, V), 0.0f, 1.0f);
  float NdotH = std::clamp(t.NdotH, 0.0f, 1.0f);
  float VdotH = std::clamp(glm::dot(V, H), 0.0f, 1.0f);
  float a = roughness * roughness;
  glm::vec3 I = light.intensity * light.color * t.falloff;
  glm::vec3 diffuse = I * NdotL * base / kPi;
  glm::vec3 specular = I * NdotL * visibilityGGX(NdotL, NdotV, a) * distributionGGX(NdotH, a);
  glm::vec3 Fd = fresnelSchlick(glm::vec3(0.04f), VdotH);
  glm::vec3 metal = fresnelSchlick(base, VdotH) * specular;
  // mix(mix(diffuse, specular, Fd), metal, metallic), kept in its two parts.
  t.diffuse = (1.0f - metallic) * (glm::vec3(1.0f) - Fd) * diffuse;
  t.specular = (1.0f - metallic) * Fd * specular + metallic * metal;
  return t;
}

inline glm::vec3 physicalLight(const LightInstance& light, glm::vec3 base, float metallic,
                               float roughness, glm::vec3 P, glm::vec3 N, glm::vec3 V) {
  PhysicalTerms t = physicalTerms(light, base, metallic, roughness, P, N, V);
  return t.diffuse + t.specular;
}

// The linear colour of a PhysicalMaterial (baseColor in m.diffuseColor, or `base` when a Color
// or texture changes it) at P with unit normal N.
inline glm::vec3 shadePhysical(const MaterialParams& m, glm::vec3 base, glm::vec3 P, glm::vec3 N,
                               glm::vec3 eye, std::span<const LightInstance> lights) {
  glm::vec3 V = glm::normalize(eye - P);
  float metallic = std::clamp(m.metallic, 0.0f, 1.0f);
  float roughness = std::clamp(m.roughness, 0.0f, 1.0f);
  glm::vec3 color = m.emissiveColor;
  for (const LightInstance& light : lights)
    color += physicalLight(light, base, metallic, roughness, P, N, V);
  return color;
}

// X_ITE's output encoding for PhysicalMaterial: gamma 1/2.2 (not the sRGB curve), clamped.
inline glm::vec3 encodeGamma(glm::vec3 linear) {
  return glm::clamp(glm::pow(glm::max(linear, glm::vec3(0.0f)), glm::vec3(1.0f / 2.2f)), 0.0f, 1.0f);
}

}  // namespace scene
