#include "scene/background_binding.h"

#include <algorithm>
#include <array>
#include <string>

namespace scene {

// X3D 24.4.1: N colours need N-1 angles, increasing, within [0, pi] (sky) or [0, pi/2]
// (ground); a list that breaks this is cut to its valid part with a warning.
Background boundBackground(const x3d::Background& b, const glm::mat4& worldFromLocal,
                           TextureGatherer& textures, x3d::Diagnostics& diag) {
  Background out;
  out.skyColor = b.skyColor.empty() ? std::vector<glm::vec3>{glm::vec3(0.0f)} : b.skyColor;
  out.skyAngle = b.skyAngle;
  out.groundColor = b.groundColor;
  out.groundAngle = b.groundAngle;
  out.transparency = std::clamp(b.transparency, 0.0f, 1.0f);
  auto check = [&](std::vector<glm::vec3>& colors, std::vector<float>& angles, float limit,
                   const char* name) {
    // Files write pi/2 and pi rounded up (1.5708, 3.1416): within 1e-4 rad of the limit
    // counts as the limit.
    constexpr float kRoundedLimit = 1e-4f;
    size_t valid = 0;
    while (valid < angles.size() && angles[valid] >= (valid ? angles[valid - 1] : 0.0f) &&
           angles[valid] <= limit + kRoundedLimit) {
      angles[valid] = std::min(angles[valid], limit);
      ++valid;
    }
    size_t keep = std::min(colors.size(), valid + 1);
    if (colors.size() > 1 && (keep != colors.size() || angles.size() != colors.size() - 1))
      diag.warning(b.loc, "<" + std::string(b.typeName) + "> " + name + ": " +
                              std::to_string(colors.size()) + " colours need " +
                              std::to_string(colors.size() - 1) +
                              " increasing angles; using the first " + std::to_string(keep));
    colors.resize(keep);
    angles.resize(keep ? keep - 1 : 0);
  };
  check(out.skyColor, out.skyAngle, x3d::kPi, "skyColor/skyAngle");
  check(out.groundColor, out.groundAngle, x3d::kPi / 2, "groundColor/groundAngle");
  // Only the rotation of its coordinate system matters: the sphere is at infinity.
  glm::mat3 m(worldFromLocal);
  for (int i = 0; i < 3; ++i) m[i] = glm::length(m[i]) > 0 ? glm::normalize(m[i]) : m[i];
  out.worldFromBackground = m;
  if (b.kind == x3d::NodeKind::TextureBackground) {
    const auto& t = static_cast<const x3d::TextureBackground&>(b);
    const std::array<const x3d::Texture2DNode*, 6> faces{t.frontTexture.get(), t.backTexture.get(),
                                                        t.leftTexture.get(), t.rightTexture.get(),
                                                        t.topTexture.get(), t.bottomTexture.get()};
    for (size_t i = 0; i < 6; ++i)
      if (faces[i]) out.faceTextures[i] = textures.textureFor(*faces[i]);
    return out;
  }
  static constexpr std::array<const char*, 6> kFaceFields{
      "Background frontUrl", "Background backUrl", "Background leftUrl",
      "Background rightUrl", "Background topUrl", "Background bottomUrl"};
  const std::array<const std::vector<std::string>*, 6> urls{&b.frontUrl, &b.backUrl, &b.leftUrl,
                                                            &b.rightUrl, &b.topUrl, &b.bottomUrl};
  for (size_t i = 0; i < 6; ++i) {
    if (urls[i]->empty()) continue;
    x3d::ImageTexture& face = b.faceTextures[i];
    face.typeName = kFaceFields[i];
    face.loc = b.loc;
    face.url = *urls[i];
    face.repeatS = face.repeatT = false;
    out.faceTextures[i] = textures.textureFor(face);
  }
  return out;
}

}  // namespace scene
