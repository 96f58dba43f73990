#include "scene/textures.h"

#include <algorithm>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "base/data_url.h"
#include "image/png.h"
#include "scene/texture_sampling.h"

namespace scene {

std::optional<Texture> loadTexture(const x3d::ImageTexture& node, const std::string& sceneFile,
                                   const base::UrlResolver& urls, x3d::Diagnostics& diag) {
  std::string tried;
  for (const std::string& url : node.url) {
    // Only local files and data: urls: vkx3d never fetches from the network, and says so.
    std::optional<image::Texels> texels;
    std::string why;
    if (base::isDataUrl(url)) {
      if (auto bytes = base::decodeDataUrl(url, nullptr, &why)) texels = image::decodeTexels(*bytes, &why);
    } else if (base::ResolvedUrl path = urls.resolve(url, sceneFile); path.ok()) {
      texels = image::readTexels(path.path, &why);
    } else {
      why = path.why(urls.rootShown());
    }
    if (texels) {
      // X3D puts t = 0 at the bottom of the image; Vulkan's first row is v = 0.
      const size_t row = size_t(texels->width) * 4;
      for (uint32_t y = 0; y < texels->height / 2; ++y)
        std::swap_ranges(texels->rgba.begin() + y * row, texels->rgba.begin() + (y + 1) * row,
                         texels->rgba.end() - (y + 1) * row);
      Texture t{.width = texels->width,
                .height = texels->height,
                .channels = texels->channels,
                .rgba = std::move(texels->rgba)};
      t.sampling = textureSampling(node, t.width, t.height, diag);
      for (size_t i = 3; i < t.rgba.size() && !t.translucent; i += 4)
        t.translucent = t.rgba[i] != 255;
      return t;
    }
    // A data: url is shown by its start, not its whole (often megabytes of) base64.
    const std::string shown = base::isDataUrl(url) && url.size() > 40 ? url.substr(0, 32) + "..." : url;
    tried += (tried.empty() ? "" : "; ") + ("'" + shown + "': " + why);
  }
  // A Background face's stand-in node names its field ("Background frontUrl").
  const std::string what = "<" + std::string(node.typeName.empty() ? "ImageTexture" : node.typeName) + ">";
  diag.warning(node.loc, node.url.empty()
                             ? what + " has no url; drawn without a texture"
                             : what + " could not be loaded (" + tried + "); drawn without a texture");
  return std::nullopt;
}

std::optional<Texture> pixelTexture(const x3d::PixelTexture& node, x3d::Diagnostics& diag) {
  const std::vector<int32_t>& image = node.image;
  auto fail = [&](const std::string& why) {
    diag.warning(node.loc, "<PixelTexture> image " + why + "; drawn without a texture");
    return std::nullopt;
  };
  if (image.size() < 3) return fail("needs width, height and components first");
  const int64_t width = image[0], height = image[1], components = image[2];
  // 0 0 0, the default, is no texture at all (X3D 18.4.7), and not worth a warning.
  if (width == 0 || height == 0) {
    if (image.size() > 3) return fail("has pixels but a width or height of 0");
    return std::nullopt;
  }
  if (width < 0 || height < 0) return fail("has a negative width or height");
  if (components < 1 || components > 4) return fail("has " + std::to_string(components) + " components (1 to 4)");
  const int64_t pixels = int64_t(image.size()) - 3;
  // Checked before any allocation: a width and height far past the pixels given is an error,
  // not a huge texture.
  if (pixels != width * height)
    return fail("is " + std::to_string(width) + " x " + std::to_string(height) + " but has " +
                std::to_string(pixels) + " pixels");
  Texture t{.width = uint32_t(width), .height = uint32_t(height), .channels = uint32_t(components)};
  t.rgba.resize(size_t(pixels) * 4);
  // Each pixel's components are its bytes, high to low: intensity, intensity alpha, RGB or
  // RGBA. The first pixel is the lower left one, which is row 0 here too (see loadTexture).
  const uint32_t mask = components == 4 ? 0xFFFFFFFFu : (1u << (8 * components)) - 1;
  bool outOfRange = false;
  for (int64_t i = 0; i < pixels; ++i) {
    const uint32_t v = uint32_t(image[size_t(3 + i)]);
    outOfRange |= (v & ~mask) != 0;
    auto byte = [&](int k) { return uint8_t(v >> (8 * k)); };  // k = 0: the lowest
    uint8_t* p = &t.rgba[size_t(i) * 4];
    switch (components) {
      case 1: p[0] = p[1] = p[2] = byte(0), p[3] = 255; break;
      case 2: p[0] = p[1] = p[2] = byte(1), p[3] = byte(0); break;
      case 3: p[0] = byte(2), p[1] = byte(1), p[2] = byte(0), p[3] = 255; break;
      default: p[0] = byte(3), p[1] = byte(2), p[2] = byte(1), p[3] = byte(0); break;
    }
    t.translucent |= p[3] != 255;
  }
  if (outOfRange)
    diag.warning(node.loc, "<PixelTexture> image has pixel values wider than " +
                               std::to_string(components) + " byte(s); the higher bytes are ignored");
  t.sampling = textureSampling(node, t.width, t.height, diag);
  return t;
}

std::optional<Texture> decodeTexture(const x3d::Texture2DNode& node, const std::string& sceneFile,
                                     const base::UrlResolver& urls, x3d::Diagnostics& diag) {
  if (node.kind == x3d::NodeKind::PixelTexture) return pixelTexture(x3d::as<x3d::PixelTexture>(node), diag);
  return loadTexture(x3d::as<x3d::ImageTexture>(node), sceneFile, urls, diag);
}

glm::mat4 textureMatrix(const x3d::TextureTransform& t) {
  const glm::mat4 I(1.0f);
  glm::vec3 c(t.center, 0.0f);
  return glm::translate(I, -c) * glm::scale(I, glm::vec3(t.scale, 1.0f)) *
         glm::rotate(I, t.rotation, glm::vec3(0, 0, 1)) * glm::translate(I, c) *
         glm::translate(I, glm::vec3(t.translation, 0.0f));
}

}  // namespace scene
