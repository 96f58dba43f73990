#include "scene/texture_sampling.h"

#include <algorithm>
#include <array>
#include <optional>
#include <string_view>

namespace scene {
namespace {

// A filter name's pixel filter (nearest or not) and, with mipmaps, its mipmap mode.
struct Filter {
  bool nearest = false;
  MipmapMode mipmaps = MipmapMode::Linear;
};

std::optional<Filter> minification(std::string_view name) {
  if (name == "AVG_PIXEL_AVG_MIPMAP" || name == "NICEST" || name == "DEFAULT") return Filter{false, MipmapMode::Linear};
  if (name == "AVG_PIXEL") return Filter{false, MipmapMode::None};
  if (name == "AVG_PIXEL_NEAREST_MIPMAP") return Filter{false, MipmapMode::Nearest};
  if (name == "NEAREST_PIXEL_AVG_MIPMAP") return Filter{true, MipmapMode::Linear};
  if (name == "NEAREST_PIXEL_NEAREST_MIPMAP") return Filter{true, MipmapMode::Nearest};
  if (name == "NEAREST_PIXEL" || name == "FASTEST") return Filter{true, MipmapMode::None};
  return std::nullopt;
}

std::optional<bool> magnificationIsNearest(std::string_view name) {
  if (name == "AVG_PIXEL" || name == "NICEST" || name == "DEFAULT") return false;
  if (name == "NEAREST_PIXEL" || name == "FASTEST") return true;
  return std::nullopt;
}

std::optional<TextureWrap> boundaryMode(std::string_view name) {
  if (name == "REPEAT") return TextureWrap::Repeat;
  if (name == "CLAMP" || name == "CLAMP_TO_EDGE") return TextureWrap::ClampToEdge;
  if (name == "MIRRORED_REPEAT") return TextureWrap::MirroredRepeat;
  if (name == "CLAMP_TO_BOUNDARY") return TextureWrap::ClampToBorder;
  return std::nullopt;
}

TextureWrap repeatOrClamp(bool repeat) { return repeat ? TextureWrap::Repeat : TextureWrap::ClampToEdge; }

TextureSampling fromProperties(const x3d::TextureProperties& p, x3d::Diagnostics& diag) {
  auto unknown = [&](std::string_view field, const std::string& value, std::string_view used) {
    diag.warning(p.loc, "<TextureProperties> " + std::string(field) + " '" + value +
                            "' is not an X3D value; " + std::string(used) + " is used");
  };
  // X3D 3.3 and older default both filters to FASTEST (X_ITE keeps that for those files).
  auto unset = [&](const std::string& value) { return p.version <= 33 && value == "DEFAULT" ? std::string("FASTEST") : value; };

  TextureSampling s;
  std::optional<Filter> min = minification(unset(p.minificationFilter));
  if (!min) unknown("minificationFilter", p.minificationFilter, "AVG_PIXEL_AVG_MIPMAP"), min = Filter{};
  s.nearestMinification = min->nearest;
  s.mipmaps = p.generateMipMaps ? min->mipmaps : MipmapMode::None;
  std::optional<bool> mag = magnificationIsNearest(unset(p.magnificationFilter));
  if (!mag) unknown("magnificationFilter", p.magnificationFilter, "AVG_PIXEL"), mag = false;
  s.nearestMagnification = *mag;

  std::optional<TextureWrap> wrapS = boundaryMode(p.boundaryModeS), wrapT = boundaryMode(p.boundaryModeT);
  if (!wrapS) unknown("boundaryModeS", p.boundaryModeS, "REPEAT");
  if (!wrapT) unknown("boundaryModeT", p.boundaryModeT, "REPEAT");
  s.wrapS = wrapS.value_or(TextureWrap::Repeat);
  s.wrapT = wrapT.value_or(TextureWrap::Repeat);
  if (!boundaryMode(p.boundaryModeR)) unknown("boundaryModeR", p.boundaryModeR, "REPEAT");

  s.anisotropy = std::max(p.anisotropicDegree, 1.0f);
  if (s.wrapS == TextureWrap::ClampToBorder || s.wrapT == TextureWrap::ClampToBorder) {
    // Vulkan without an extension has three border colours: the nearest one is used.
    constexpr std::array<std::pair<TextureBorder, glm::vec4>, 3> borders{
        {{TextureBorder::TransparentBlack, glm::vec4(0, 0, 0, 0)},
         {TextureBorder::OpaqueBlack, glm::vec4(0, 0, 0, 1)},
         {TextureBorder::OpaqueWhite, glm::vec4(1, 1, 1, 1)}}};
    const glm::vec4 c = glm::clamp(p.borderColor, 0.0f, 1.0f);
    auto nearest = std::min_element(borders.begin(), borders.end(), [&](const auto& a, const auto& b) {
      return glm::length(a.second - c) < glm::length(b.second - c);
    });
    s.border = nearest->first;
    if (nearest->second != p.borderColor)
      diag.warning(p.loc, "<TextureProperties> borderColor must be 0 0 0 0, 0 0 0 1 or 1 1 1 1 for "
                          "CLAMP_TO_BOUNDARY (Vulkan's border colours); the nearest of them is used");
  }
  if (p.borderWidth != 0)
    diag.warning(p.loc, "<TextureProperties> borderWidth is not supported (the texture has no border texels); 0 is used");
  return s;
}

}  // namespace

TextureSampling textureSampling(const x3d::Texture2DNode& node, uint32_t width, uint32_t height,
                                x3d::Diagnostics& diag) {
  if (node.textureProperties) return fromProperties(*node.textureProperties, diag);
  TextureSampling s{.wrapS = repeatOrClamp(node.repeatS), .wrapT = repeatOrClamp(node.repeatT)};
  if (std::max(width, height) < kNearestBelowSize)
    s.nearestMagnification = s.nearestMinification = true, s.mipmaps = MipmapMode::None;
  return s;
}

TextureSampling cubeSampling(const x3d::EnvironmentTextureNode& node, TextureSampling plain,
                             x3d::Diagnostics& diag) {
  if (!node.textureProperties) return plain;
  TextureSampling s = fromProperties(*node.textureProperties, diag);
  s.wrapS = plain.wrapS, s.wrapT = plain.wrapT, s.border = plain.border;
  return s;
}

}  // namespace scene
