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

glm::vec3 generatedTexCoord(TextureGeneration mode, const TexGenInputs& in) {
  using T = TextureGeneration;
  const glm::mat3 viewRotation(in.viewFromWorld);
  const glm::vec3 N = glm::normalize(in.worldNormal);
  const glm::vec3 viewN = viewRotation * N;
  const glm::vec3 viewP = glm::vec3(in.viewFromWorld * glm::vec4(in.worldPosition, 1.0f));
  // The shape's own normal: worldNormal is normalFromLocal (the inverse transpose) times it.
  auto localNormal = [&] { return glm::normalize(glm::transpose(glm::mat3(in.worldFromLocal)) * N); };
  switch (mode) {
    case T::Sphere: return glm::vec3(glm::vec2(glm::normalize(viewN)) * 0.5f + 0.5f, 0.0f);
    case T::CameraSpaceNormal: return viewN;
    case T::CameraSpacePosition:
    case T::CoordEye: return viewP;
    case T::CameraSpaceReflectionVector: return glm::reflect(glm::normalize(viewP), viewN);
    case T::SphereLocal: return glm::vec3(glm::vec2(localNormal()) * 0.5f + 0.5f, 0.0f);
    case T::Coord: return glm::vec3(glm::inverse(in.worldFromLocal) * glm::vec4(in.worldPosition, 1.0f));
    case T::WorldSpaceNormal: return N;
    case T::WorldSpaceReflectionVector: {
      const glm::vec3 eye = glm::vec3(glm::inverse(in.viewFromWorld)[3]);
      return glm::reflect(glm::normalize(in.worldPosition - eye), N);
    }
    case T::None: break;
  }
  return glm::vec3(0.0f);
}

}  // namespace scene
