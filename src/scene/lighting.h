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

}  // namespace scene
