#include "scene/textures.h"

#include <algorithm>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "image/png.h"

namespace scene {
namespace {

}  // namespace

std::optional<Texture> loadTexture(const x3d::ImageTexture& node, const std::string& sceneFile,
                                   const base::UrlResolver& urls, x3d::Diagnostics& diag) {
  std::string tried;
  for (const std::string& url : node.url) {
    // Only local files: vkx3d never fetches from the network, and says so.
    base::ResolvedUrl path = urls.resolve(url, sceneFile);
    std::string why = path.why(urls.rootShown());
    if (path.ok()) {
      if (auto texels = image::readTexels(path.path, &why)) {
        // X3D puts t = 0 at the bottom of the image; Vulkan's first row is v = 0.
        const size_t row = size_t(texels->width) * 4;
        for (uint32_t y = 0; y < texels->height / 2; ++y)
          std::swap_ranges(texels->rgba.begin() + y * row, texels->rgba.begin() + (y + 1) * row,
                           texels->rgba.end() - (y + 1) * row);
        Texture t{.width = texels->width,
                  .height = texels->height,
                  .channels = texels->channels,
                  .rgba = std::move(texels->rgba),
                  .repeatS = node.repeatS,
                  .repeatT = node.repeatT};
        for (size_t i = 3; i < t.rgba.size() && !t.translucent; i += 4)
          t.translucent = t.rgba[i] != 255;
        return t;
      }
    }
    tried += (tried.empty() ? "" : "; ") + ("'" + url + "': " + why);
  }
  // A Background face's stand-in node names its field ("Background frontUrl").
  const std::string what = "<" + std::string(node.typeName.empty() ? "ImageTexture" : node.typeName) + ">";
  diag.warning(node.loc, node.url.empty()
                             ? what + " has no url; drawn without a texture"
                             : what + " could not be loaded (" + tried + "); drawn without a texture");
  return std::nullopt;
}

glm::mat4 textureMatrix(const x3d::TextureTransform& t) {
  const glm::mat4 I(1.0f);
  glm::vec3 c(t.center, 0.0f);
  return glm::translate(I, -c) * glm::scale(I, glm::vec3(t.scale, 1.0f)) *
         glm::rotate(I, t.rotation, glm::vec3(0, 0, 1)) * glm::translate(I, c) *
         glm::translate(I, glm::vec3(t.translation, 0.0f));
}

}  // namespace scene
