#include "scene/tone_mapping.h"

#include <algorithm>

namespace scene {
namespace {

glm::vec3 acesNarkowicz(glm::vec3 c) {
  return glm::clamp((c * (2.51f * c + 0.03f)) / (c * (2.43f * c + 0.59f) + 0.14f), 0.0f, 1.0f);
}

glm::vec3 acesHill(glm::vec3 c) {
  // Column-major, as the shader's mat3 constants.
  const glm::mat3 in(0.59719f, 0.07600f, 0.02840f, 0.35458f, 0.90834f, 0.13383f, 0.04823f, 0.01566f, 0.83777f);
  const glm::mat3 out(1.60475f, -0.10208f, -0.00327f, -0.53108f, 1.10813f, -0.07276f, -0.07367f, -0.00605f, 1.07602f);
  c = in * c;
  c = (c * (c + 0.0245786f) - 0.000090537f) / (c * (0.983729f * c + 0.4329510f) + 0.238081f);
  return glm::clamp(out * c, 0.0f, 1.0f);
}

glm::vec3 khrPbrNeutral(glm::vec3 c) {
  const float startCompression = 0.8f - 0.04f, desaturation = 0.15f;
  float x = std::min({c.r, c.g, c.b});
  float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
  c -= offset;
  float peak = std::max({c.r, c.g, c.b});
  if (peak < startCompression) return c;
  const float d = 1.0f - startCompression;
  float newPeak = 1.0f - d * d / (peak + d - startCompression);
  c *= newPeak / peak;
  float g = 1.0f - 1.0f / (desaturation * (peak - newPeak) + 1.0f);
  return glm::mix(c, glm::vec3(newPeak), g);
}

}  // namespace

glm::vec3 toneMapped(glm::vec3 c, vkx3d::ToneMapping op, float exposure) {
  using T = vkx3d::ToneMapping;
  c *= exposure;
  switch (op) {
    case T::AcesNarkowicz: return acesNarkowicz(c);
    case T::AcesHill: return acesHill(c);
    case T::AcesHillExposureBoost: return acesHill(c / 0.6f);
    case T::KhrPbrNeutral: return khrPbrNeutral(c);
    case T::None: break;
  }
  return c;
}

}  // namespace scene
