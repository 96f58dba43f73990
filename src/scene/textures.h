// A 2D texture node -> decoded texels: an ImageTexture's url list tried in order, relative to
// the scene file, or a PixelTexture's image; each sampled as texture_sampling.h says.
#pragma once
#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "base/url_resolver.h"
#include "scene/drawlist.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

// nullopt, with one warning at the node's line, when no url gives a readable PNG or JPEG.
// The urls are resolved through `urls` (--root), relative to `sceneFile`.
std::optional<Texture> loadTexture(const x3d::ImageTexture& node, const std::string& sceneFile,
                                   const base::UrlResolver& urls, x3d::Diagnostics& diagnostics);

// A PixelTexture's image (X3D 5.3.6 SFImage); nullopt for the default 0 0 0, and with one
// warning for an image whose size, components or pixel count do not agree.
std::optional<Texture> pixelTexture(const x3d::PixelTexture& node, x3d::Diagnostics& diagnostics);

// Either of the above, by the node's kind.
std::optional<Texture> decodeTexture(const x3d::Texture2DNode& node, const std::string& sceneFile,
                                     const base::UrlResolver& urls, x3d::Diagnostics& diagnostics);

// X3D 18.4.8 TextureTransform as a matrix on (s, t, 0, 1).
glm::mat4 textureMatrix(const x3d::TextureTransform& t);

}  // namespace scene
