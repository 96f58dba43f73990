// Cube-map textures from what files give: six face images (ComposedCubeMapTexture), or one
// image that holds all six (ImageCubeMapTexture), laid out as scene::Texture::cube wants them.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "scene/drawlist.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

// Six decoded face images in X3D's order front, back, left, right, top, bottom (null: the face
// is missing or unreadable) as one cube; nullopt, with why in `why`, unless all six are square
// and of one size.
std::optional<Texture> cubeFromFaces(const std::array<const Texture*, 6>& faces, std::string* why);

// One decoded image as a cube, as X_ITE's ImageCubeMapTexture reads a PNG or JPEG: a 4:3 image
// is a cross (top above front; left, front, right, back in a row; bottom below front), a 2:1
// image an equirectangular panorama resampled to six faces of half its height. Any other
// shape is nullopt, with why in `why`.
std::optional<Texture> cubeFromImage(const Texture& image, std::string* why);

// A GeneratedCubeMapTexture used by a Shape whose coordinate system is `worldFromLocal`: its
// update mode and place (the texture index left for the caller). nullopt, with one warning at
// the node's line, when its size is not 1 to 2048; an unknown update mode is NONE, warned.
std::optional<GeneratedCube> generatedCube(const x3d::GeneratedCubeMapTexture& node,
                                           const glm::mat4& worldFromLocal, x3d::Diagnostics& diag);

}  // namespace scene
