#include "scene/cube_maps.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/glm.hpp>

namespace scene {
namespace {

// Decoded textures keep the image's bottom row first (scene/textures.cpp), and so does each
// face of a cube; rows below are counted from the image's top, as files and X_ITE count them.
const uint8_t* rowFromTop(const Texture& t, uint32_t y) {
  return t.rgba.data() + size_t(t.height - 1 - y) * t.width * 4;
}

// A cube of faces `size` square, all texels zero, in Vulkan's layer order.
Texture emptyCube(uint32_t size, uint32_t channels) {
  Texture cube{.width = size, .height = size, .channels = channels,
               .sampling = {.wrapS = TextureWrap::ClampToEdge, .wrapT = TextureWrap::ClampToEdge},
               .cube = true};
  cube.rgba.assign(size_t(size) * size * 4 * 6, 0);
  return cube;
}
uint8_t* faceRowFromTop(Texture& cube, uint32_t layer, uint32_t y) {
  const size_t face = size_t(cube.width) * cube.height * 4;
  return cube.rgba.data() + layer * face + size_t(cube.height - 1 - y) * cube.width * 4;
}

void markTranslucency(Texture& t) {
  for (size_t i = 3; i < t.rgba.size() && !t.translucent; i += 4) t.translucent = t.rgba[i] != 255;
}

// Vulkan's layer order +X, -X, +Y, -Y, +Z, -Z as indices into X3D's front, back, left, right,
// top, bottom (X_ITE's order of cube targets: +Z, -Z, -X, +X, +Y, -Y).
constexpr std::array<int, 6> kX3dFaceOfLayer{3, 2, 4, 5, 0, 1};

// X_ITE's cross: the cell (column, row from the top) of each face in X3D's order.
constexpr std::array<std::array<uint32_t, 2>, 6> kCrossCell{
    {{1, 1}, {3, 1}, {0, 1}, {2, 1}, {1, 0}, {1, 2}}};

Texture cubeFromCross(const Texture& image) {
  const uint32_t size = std::min(image.width / 4, image.height / 3);
  Texture cube = emptyCube(size, image.channels);
  for (uint32_t layer = 0; layer < 6; ++layer) {
    const auto [column, row] = kCrossCell[size_t(kX3dFaceOfLayer[layer])];
    for (uint32_t y = 0; y < size; ++y)
      std::memcpy(faceRowFromTop(cube, layer, y), rowFromTop(image, row * size + y) + size_t(column) * size * 4,
                  size_t(size) * 4);
  }
  return cube;
}

// GL's MIRRORED_REPEAT of a texel index into [0, n).
uint32_t mirrored(int64_t i, uint32_t n) {
  const int64_t period = 2 * int64_t(n);
  int64_t m = i % period;
  if (m < 0) m += period;
  return uint32_t(m < n ? m : period - 1 - m);
}

// The panorama at (u, v) (v = 0 at the image's top), bilinear and mirrored as X_ITE samples it.
glm::vec4 samplePanorama(const Texture& image, glm::vec2 uv) {
  const float x = uv.x * float(image.width) - 0.5f, y = uv.y * float(image.height) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  glm::vec4 sum(0.0f);
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const uint8_t* p = rowFromTop(image, mirrored(int64_t(y0) + dy, image.height)) +
                         size_t(mirrored(int64_t(x0) + dx, image.width)) * 4;
      const float w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
      sum += w * glm::vec4(p[0], p[1], p[2], p[3]);
    }
  return sum;
}

// X_ITE's Panorama shader: face f's texel at uv in [-1, 1]^2 (v = -1 on its first row) looks
// along uvToXYZ and reads the panorama at the direction's longitude and latitude.
glm::vec3 panoramaDirection(int x3dFace, glm::vec2 uv) {
  switch (x3dFace) {
    case 0: return {1, uv.y, uv.x};
    case 1: return {-1, uv.y, -uv.x};
    case 2: return {uv.x, uv.y, -1};
    case 3: return {-uv.x, uv.y, 1};
    case 4: return {uv.y, -1, uv.x};
    default: return {-uv.y, 1, uv.x};
  }
}

Texture cubeFromPanorama(const Texture& image) {
  const uint32_t size = image.height / 2;
  Texture cube = emptyCube(size, image.channels);
  constexpr float kPi = 3.14159265358979f;
  for (uint32_t layer = 0; layer < 6; ++layer)
    for (uint32_t y = 0; y < size; ++y) {
      uint8_t* row = faceRowFromTop(cube, layer, y);
      for (uint32_t x = 0; x < size; ++x) {
        const glm::vec2 uv((float(x) + 0.5f) / float(size) * 2 - 1, (float(y) + 0.5f) / float(size) * 2 - 1);
        const glm::vec3 d = glm::normalize(panoramaDirection(kX3dFaceOfLayer[layer], uv));
        const glm::vec2 src(0.5f + 0.5f * std::atan2(d.z, d.x) / kPi,
                            1.0f - std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi);
        const glm::vec4 c = samplePanorama(image, src);
        for (int i = 0; i < 4; ++i) row[x * 4 + i] = uint8_t(std::clamp(std::lround(c[i]), 0L, 255L));
      }
    }
  return cube;
}

}  // namespace

std::optional<GeneratedCube> generatedCube(const x3d::GeneratedCubeMapTexture& node,
                                           const glm::mat4& worldFromLocal, x3d::Diagnostics& diag) {
  if (node.size < 1 || node.size > 2048) {
    diag.warning(node.loc, "<GeneratedCubeMapTexture> size " + std::to_string(node.size) +
                               " is not 1 to 2048; the shape is drawn untextured");
    return std::nullopt;
  }
  GeneratedCube cube;
  if (node.update == "NEXT_FRAME_ONLY") cube.update = CubeUpdate::NextFrameOnly;
  else if (node.update == "ALWAYS") cube.update = CubeUpdate::Always;
  else if (node.update != "NONE")
    diag.warning(node.loc, "<GeneratedCubeMapTexture> update '" + node.update +
                               "' is not NONE, NEXT_FRAME_ONLY or ALWAYS; taken as NONE");
  // The axes without their lengths (a camera frame is rigid), and the origin.
  for (int i = 0; i < 3; ++i) {
    const glm::vec3 axis(worldFromLocal[i]);
    cube.worldFromCube[i] = glm::vec4(glm::length(axis) > 0 ? glm::normalize(axis) : axis, 0.0f);
  }
  cube.worldFromCube[3] = worldFromLocal[3];
  return cube;
}

std::optional<Texture> cubeFromFaces(const std::array<const Texture*, 6>& faces, std::string* why) {
  const uint32_t size = faces[0] ? faces[0]->width : 0;
  uint32_t channels = 0;
  for (const Texture* face : faces) {
    if (!face || face->width != face->height || face->width != size || size == 0) {
      if (face) *why = "a face is " + std::to_string(face->width) + "x" + std::to_string(face->height);
      return std::nullopt;
    }
    channels = std::max(channels, face->channels);
  }
  Texture cube = emptyCube(size, channels);
  const size_t faceBytes = size_t(size) * size * 4;
  for (uint32_t layer = 0; layer < 6; ++layer) {
    const Texture& face = *faces[size_t(kX3dFaceOfLayer[layer])];
    std::memcpy(cube.rgba.data() + layer * faceBytes, face.rgba.data(), faceBytes);
    cube.translucent |= face.translucent;
  }
  return cube;
}

std::optional<Texture> cubeFromImage(const Texture& image, std::string* why) {
  const double aspect = image.height ? double(image.width) / image.height : 0.0;
  // X_ITE's test: within 0.01 of the ratio.
  std::optional<Texture> cube;
  if (std::abs(aspect - 4.0 / 3.0) < 0.01 && image.height >= 3) cube = cubeFromCross(image);
  else if (std::abs(aspect - 2.0) < 0.01 && image.height >= 2) cube = cubeFromPanorama(image);
  if (!cube) {
    *why = "the image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
           ", neither a 4:3 cross nor a 2:1 panorama";
    return std::nullopt;
  }
  markTranslucency(*cube);
  return cube;
}

}  // namespace scene
