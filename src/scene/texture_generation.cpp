#include "scene/texture_generation.h"

#include <array>
#include <utility>

namespace scene {

std::optional<TextureGeneration> textureGenerationNamed(std::string_view mode) {
  using T = TextureGeneration;
  static constexpr std::array<std::pair<std::string_view, T>, 9> kModes{{
      {"SPHERE", T::Sphere},
      {"CAMERASPACENORMAL", T::CameraSpaceNormal},
      {"CAMERASPACEPOSITION", T::CameraSpacePosition},
      {"CAMERASPACEREFLECTIONVECTOR", T::CameraSpaceReflectionVector},
      {"SPHERE-LOCAL", T::SphereLocal},
      {"COORD", T::Coord},
      {"COORD-EYE", T::CoordEye},
      {"WORLDSPACENORMAL", T::WorldSpaceNormal},
      {"WORLDSPACEREFLECTIONVECTOR", T::WorldSpaceReflectionVector},
  }};
  for (const auto& [name, value] : kModes)
    if (name == mode) return value;
  return std::nullopt;
}

glm::vec2 generatedTexCoord(TextureGeneration mode, const TexGenInputs& in) {
  using T = TextureGeneration;
  const glm::mat3 viewRotation(in.viewFromWorld);
  const glm::vec3 N = glm::normalize(in.worldNormal);
  const glm::vec3 viewN = viewRotation * N;
  const glm::vec3 viewP = glm::vec3(in.viewFromWorld * glm::vec4(in.worldPosition, 1.0f));
  // The shape's own normal: worldNormal is normalFromLocal (the inverse transpose) times it.
  auto localNormal = [&] { return glm::normalize(glm::transpose(glm::mat3(in.worldFromLocal)) * N); };
  switch (mode) {
    case T::Sphere: return glm::vec2(glm::normalize(viewN)) * 0.5f + 0.5f;
    case T::CameraSpaceNormal: return glm::vec2(viewN);
    case T::CameraSpacePosition:
    case T::CoordEye: return glm::vec2(viewP);
    case T::CameraSpaceReflectionVector: return glm::vec2(glm::reflect(glm::normalize(viewP), viewN));
    case T::SphereLocal: return glm::vec2(localNormal()) * 0.5f + 0.5f;
    case T::Coord: return glm::vec2(glm::inverse(in.worldFromLocal) * glm::vec4(in.worldPosition, 1.0f));
    case T::WorldSpaceNormal: return glm::vec2(N);
    case T::WorldSpaceReflectionVector: {
      const glm::vec3 eye = glm::vec3(glm::inverse(in.viewFromWorld)[3]);
      return glm::vec2(glm::reflect(glm::normalize(in.worldPosition - eye), N));
    }
    case T::None: break;
  }
  return glm::vec2(0.0f);
}

}  // namespace scene
