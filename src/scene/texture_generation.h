// TextureCoordinateGenerator (X3D 18.4.8): texture coordinates made per fragment from the
// surface's position or normal instead of read from the mesh. The shaders make them in
// lighting.glsl generatedTexCoord(), the probe with generatedTexCoord() here; both as X_ITE
// makes them (its getTexCoord()), plus Castle Game Engine's two world-space modes.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string_view>

namespace scene {

// The values are shared.h's TEXGEN_* (GpuDraw::texGen).
enum class TextureGeneration : uint32_t {
  None = 0,                         // the mesh's own texture coordinates
  Sphere = 1,                       // the camera-space normal's x y, mapped to 0..1
  CameraSpaceNormal = 2,            // the camera-space normal
  CameraSpacePosition = 3,          // the camera-space position
  CameraSpaceReflectionVector = 4,  // the view ray reflected about the normal, camera space
  SphereLocal = 5,                  // as Sphere with the normal in the shape's own space
  Coord = 6,                        // the position in the shape's own space
  CoordEye = 7,                     // = CameraSpacePosition
  WorldSpaceNormal = 8,             // Castle's extension: the normal in world space
  WorldSpaceReflectionVector = 9,   // Castle's extension: the reflected view ray, world space
};

// The mode's X3D name (SPHERE, CAMERASPACENORMAL, COORD-EYE...), or none for a mode vkx3d does
// not make (NOISE, SPHERE-REFLECT, Castle's BOUNDS, MIRROR-PLANE...) or a misspelt one.
std::optional<TextureGeneration> textureGenerationNamed(std::string_view mode);

// What one fragment samples at, before the TextureTransform: the generated vector (2D
// textures read its x and y as s and t, cube maps all three). `normal` is the interpolated world normal, turned towards the
// viewer's side for a back face, as the GPU has it.
struct TexGenInputs {
  glm::vec3 worldPosition;
  glm::vec3 worldNormal;
  glm::mat4 worldFromLocal;
  glm::mat4 viewFromWorld;
};
glm::vec3 generatedTexCoord(TextureGeneration mode, const TexGenInputs& in);

}  // namespace scene
