// What the renderer sees of a scene: triangle meshes, draws of them with world transforms and
// materials, world-space light instances, and the camera. No X3D, no Vulkan.
#pragma once
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace scene {

struct Vertex {
  glm::vec3 position;    // local space
  glm::vec3 normal;      // smooth normal by the X3D rules (creaseAngle, Normal node...)
  glm::vec3 faceNormal;  // the triangle's own normal, for flat shading
  glm::vec4 color;       // Color/ColorRGBA, or white when the geometry has none
};

// A triangle list whose front faces are counter-clockwise (ccw FALSE is already undone).
struct Mesh {
  std::vector<Vertex> vertices;
  bool hasColor = false;
};

// X3D Material fields (17.2.2 names them OD, OS, OE, Oa).
struct MaterialParams {
  glm::vec3 diffuseColor{0.8f};
  glm::vec3 specularColor{0.0f};
  glm::vec3 emissiveColor{0.0f};
  float shininess = 0.2f;
  float ambientIntensity = 0.2f;
  float transparency = 0.0f;
};

struct Draw {
  uint32_t mesh = 0;
  glm::mat4 worldFromLocal{1.0f};
  std::optional<MaterialParams> material;  // none: unlit (white, or the vertex colours)
  bool solid = true;                       // back faces culled; otherwise lit from both sides
  std::vector<uint32_t> lights;            // indices into DrawList::lights that reach it
};

enum class LightType : uint32_t { Directional = 0, Point = 1, Spot = 2 };

// A light placed in the world (one X3D light node can give several instances through DEF/USE).
struct LightInstance {
  LightType type = LightType::Directional;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float ambientIntensity = 0.0f;
  glm::vec3 location{0.0f};         // world space (point, spot)
  glm::vec3 direction{0, 0, -1};    // world space, normalized (directional, spot)
  glm::vec3 attenuation{1, 0, 0};   // a1 a2 a3 over the distance in the light's own space
  float radius = 100.0f;            // in the light's own space
  float beamWidth = 1.570796f;
  float cutOffAngle = 0.785398f;
  float lightFromWorldScale = 1.0f;  // world distances times this = light-space distances
};

// Without a Viewpoint node the camera is X3D's default Viewpoint: at (0, 0, 10) looking down -Z.
struct Camera {
  glm::mat4 worldFromView{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0),
                          glm::vec4(0, 0, 10, 1)};
  float fieldOfView = 0.785398f;  // on the smaller side of the viewport
  float zNear = 0.125f;           // X3D default avatarSize[0] / 2, as browsers use
  float zFar = 1e5f;
  glm::vec3 position() const { return glm::vec3(worldFromView[3]); }
};

struct DrawList {
  std::vector<Mesh> meshes;
  std::vector<Draw> draws;
  std::vector<LightInstance> lights;
  Camera camera;
};

}  // namespace scene
