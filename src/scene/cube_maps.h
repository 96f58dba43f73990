// Cube-map textures from what files give: six face images (ComposedCubeMapTexture), or one
// image that holds all six (ImageCubeMapTexture), laid out as scene::Texture::cube wants them.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "scene/drawlist.h"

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

}  // namespace scene
