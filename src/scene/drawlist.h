// What the renderer sees of a scene: indexed meshes (triangles, lines or points), draws of them
// with world transforms and materials, world-space light instances, textures, the camera, the
// background and fog. No X3D, no Vulkan.
#pragma once
#include <array>
#include <glm/glm.hpp>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/multi_texture.h"
#include "scene/texture_generation.h"
#include "x3d/diagnostics.h"

namespace x3d {
struct Node;
}

namespace scene {

// A vertex with all its attributes, as Mesh::vertex() gives it.
struct Vertex {
  glm::vec3 position;    // local space
  glm::vec3 normal;      // smooth normal by the X3D rules (creaseAngle, Normal node...)
  glm::vec3 faceNormal;  // the triangle's own normal, for flat shading (unused by lines, points)
  glm::vec4 color;       // Color/ColorRGBA, or white when the geometry has none
  glm::vec2 texCoord;    // TextureCoordinate or the geometry's default texture coordinates
};

// What a mesh stores of every vertex. The other attributes are stored only where they say
// something (Mesh::faceNormals, colors, texCoords): a million faceted triangles' vertices take
// 24 bytes each instead of 60, which is memory that is faulted in, written and read once more
// for the upload.
struct PointNormal {
  glm::vec3 position;
  glm::vec3 normal;
};

// std::allocator, except that resize() leaves new elements default-initialized (for vertex
// attributes and indices: unwritten) instead of zeroing them. A big mesh's vertices and indices
// are written once, by several threads, right after the resize (triangulate.cpp); zeroing them
// first would write all of that memory twice, and fault it in on one thread.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using Vertices = std::vector<PointNormal, DefaultInitAllocator<PointNormal>>;
template <class T>
using Attributes = std::vector<T, DefaultInitAllocator<T>>;
using Indices = std::vector<uint32_t, DefaultInitAllocator<uint32_t>>;

enum class Topology : uint32_t { Triangles = 0, Lines = 1, Points = 2 };

// An axis-aligned box in local space; empty until a point is added.
struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{std::numeric_limits<float>::lowest()};
  bool empty() const { return min.x > max.x; }
  void add(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void add(const Bounds& b) {
    min = glm::min(min, b.min);
    max = glm::max(max, b.max);
  }
  glm::vec3 center() const { return empty() ? glm::vec3(0.0f) : (min + max) * 0.5f; }
};

// Indexed primitives: triangles (3 indices each, counter-clockwise front faces: ccw FALSE is
// already undone), line segments (2 each) or points (1 each).
struct Mesh {
  Vertices vertices;
  // One per vertex, or empty: each vertex's face normal is its normal (a faceted mesh).
  Attributes<glm::vec3> faceNormals;
  Attributes<glm::vec4> colors;     // one per vertex, or empty: white
  Attributes<glm::vec2> texCoords;  // one per vertex, or empty: (0, 0)
  Indices indices;
  Topology topology = Topology::Triangles;
  bool hasColor = false;     // vertex colours come from a Color/ColorRGBA node
  bool hasColorAlpha = false;  // ... a ColorRGBA whose alpha makes the shape transparent
  // Built for untextured draws only: its geometry's texture coordinates were not made.
  bool texCoordsOmitted = false;
  Bounds bounds;

  uint32_t indicesPerPrimitive() const {
    return topology == Topology::Triangles ? 3 : topology == Topology::Lines ? 2 : 1;
  }
  size_t primitiveCount() const { return indices.size() / indicesPerPrimitive(); }
  size_t vertexCount() const { return vertices.size(); }
  Vertex vertex(size_t i) const {
    return Vertex{.position = vertices[i].position,
                  .normal = vertices[i].normal,
                  .faceNormal = faceNormals.empty() ? vertices[i].normal : faceNormals[i],
                  .color = colors.empty() ? glm::vec4(1.0f) : colors[i],
                  .texCoord = texCoords.empty() ? glm::vec2(0.0f) : texCoords[i]};
  }
  uint32_t cornerIndex(size_t primitive, uint32_t k) const {
    return indices[primitive * indicesPerPrimitive() + k];
  }
  Vertex corner(size_t primitive, uint32_t k) const { return vertex(cornerIndex(primitive, k)); }
  // Appends a vertex with every attribute stored (for the small meshes built vertex by vertex).
  uint32_t addVertex(const Vertex& v) {
    vertices.push_back({v.position, v.normal});
    faceNormals.push_back(v.faceNormal);
    colors.push_back(v.color);
    texCoords.push_back(v.texCoord);
    return static_cast<uint32_t>(vertices.size() - 1);
  }
  // Frees the vertices and indices (once they are on the device); the rest stays.
  void releaseVertices() {
    vertices = {}, faceNormals = {}, colors = {}, texCoords = {};
    indices = {};
  }
  void computeBounds() {
    Bounds box;  // local, not reloaded from the member after each store
    for (const PointNormal& v : vertices) box.add(v.position);
    bounds = box;
  }
};

// Which lighting equation a draw uses (X3D 4 17.2.2): Material's Phong-like one, none
// (UnlitMaterial) or PhysicalMaterial's metallic-roughness BRDF.
enum class MaterialModel : uint32_t { Phong = 0, Unlit = 1, Physical = 2 };

// X3D Material fields (17.2.2 names them OD, OS, OE, Oa); UnlitMaterial uses emissiveColor and
// transparency; PhysicalMaterial stores baseColor in diffuseColor and adds metallic, roughness.
struct MaterialParams {
  MaterialModel model = MaterialModel::Phong;
  glm::vec3 diffuseColor{0.8f};
  glm::vec3 specularColor{0.0f};
  glm::vec3 emissiveColor{0.0f};
  float shininess = 0.2f;
  float ambientIntensity = 0.2f;
  float transparency = 0.0f;
  float metallic = 1.0f;   // Physical
  float roughness = 1.0f;  // Physical
  float normalScale = 1.0f;  // scales the normal texture's x and y
  float occlusionStrength = 1.0f;  // Physical: how much the occlusion texture darkens
};

// X3D 4 Appearance.alphaMode: AUTO blends when something is translucent, OPAQUE ignores alpha,
// MASK discards fragments below alphaCutoff and draws the rest opaque, BLEND always blends.
enum class AlphaMode : uint32_t { Auto = 0, Opaque = 1, Mask = 2, Blend = 3 };

// How the GPU samples a texture (X3D 18.4.9 TextureProperties, or X_ITE's choices without
// one: scene/texture_sampling.h). Vulkan's fixed border colours are the ones CLAMP_TO_BOUNDARY
// can use.
enum class TextureWrap : uint8_t { Repeat, ClampToEdge, MirroredRepeat, ClampToBorder };
enum class TextureBorder : uint8_t { TransparentBlack, OpaqueBlack, OpaqueWhite };
enum class MipmapMode : uint8_t { None, Nearest, Linear };
struct TextureSampling {
  TextureWrap wrapS = TextureWrap::Repeat, wrapT = TextureWrap::Repeat;
  bool nearestMagnification = false, nearestMinification = false;
  MipmapMode mipmaps = MipmapMode::Linear;
  float anisotropy = 1.0f;  // 1: none
  TextureBorder border = TextureBorder::TransparentBlack;
  bool operator==(const TextureSampling&) const = default;
};

// A decoded ImageTexture or PixelTexture: RGBA8 texels, with how many channels the file had
// (X3D 4 18.2.2: one or two channels modulate the colour, three or four replace it).
struct Texture {
  uint32_t width = 0, height = 0;
  uint32_t channels = 4;
  std::vector<uint8_t> rgba;
  TextureSampling sampling;
  // Some texel is not opaque: the shape is blended (an RGBA file that is all opaque is not).
  bool translucent = false;
  // A cube map (ComposedCubeMapTexture): six square faces of width x height one after another
  // in `rgba`, in Vulkan's layer order +X, -X, +Y, -Y, +Z, -Z (right, left, top, bottom,
  // front, back), each with its image's top row first. The GPU's cube holds each face upside
  // down (gpu_scene.cpp uploadTexture()), as X_ITE copies them into its cube maps, which are
  // what files are made for (checked against X_ITE).
  bool cube = false;
  // A GeneratedCubeMapTexture's cube: no texels here, the renderer draws them (GeneratedCube).
  bool generated = false;
};

// X3D 34.4.2 GeneratedCubeMapTexture: a cube map the renderer draws from inside the scene
// (gpu/cube_captures.h) each frame, once or never (NONE: it stays black, as X_ITE leaves it).
// As X_ITE places it: at the origin of the coordinate system of the Shape that uses it and
// along its axes (here without its scale), with the shapes that use it left out of its
// pictures.
enum class CubeUpdate : uint8_t { None, NextFrameOnly, Always };
struct GeneratedCube {
  uint32_t texture = 0;  // into DrawList::textures: width x width texels a face, `generated`
  glm::mat4 worldFromCube{1.0f};
  CubeUpdate update = CubeUpdate::None;
};

struct Draw {
  uint32_t mesh = 0;
  glm::mat4 worldFromLocal{1.0f};
  std::optional<MaterialParams> material;  // none: unlit (white, or the vertex colours)
  bool solid = true;                       // back faces culled; otherwise lit from both sides
  // Only the back faces are drawn: the Appearance.backMaterial twin of a solid FALSE shape,
  // whose front faces are drawn (solid) by the draw before it.
  bool backFacesOnly = false;
  std::vector<uint32_t> lights;            // indices into DrawList::lights that reach it
  std::vector<uint32_t> clipPlanes;        // into DrawList::clipPlanes: what is kept of it
  int32_t texture = -1;                    // into DrawList::textures; -1: none
  // The surface texture multiplies the colour (a material's diffuse/baseTexture, any texture
  // under UnlitMaterial or PhysicalMaterial, a one- or two-channel Appearance texture, any
  // texture in an X3D 4 file) rather than replacing it (an RGB(A) Appearance texture under
  // Material in an X3D 3 or VRML 97 file: 17.2.2 of each version).
  bool textureModulates = false;
  int32_t emissiveTexture = -1;             // multiplies emissiveColor
  int32_t metallicRoughnessTexture = -1;    // Physical: B scales metallic, G roughness
  int32_t normalTexture = -1;               // tangent-space normals (Material, Physical)
  // Physical: R darkens the EnvironmentLight's light (X_ITE: only that), by occlusionStrength.
  int32_t occlusionTexture = -1;
  glm::mat4 textureFromLocalTexCoord{1.0f};  // TextureTransform (2D affine in a 4x4)
  // Appearance.texture's MultiTexture: its stages take texture's place (which stays -1).
  std::optional<MultiTextureParams> multiTexture;
  // A TextureCoordinateGenerator's: the texture coordinates are made per fragment.
  TextureGeneration texGen = TextureGeneration::None;
  AlphaMode alphaMode = AlphaMode::Auto;
  float alphaCutoff = 0.5f;
  // Lines: pixels across (LineProperties linewidthScaleFactor, at least 1); wider than 1, each
  // segment is a quad perpendicular to it, as X_ITE draws wide lines (shaders/lines.vert).
  float lineWidth = 1.0f;
  // Points with PointProperties: pixels across, scaleFactor / (a + b d + c d^2) for d the
  // distance to the viewer, clamped to [minValue, maxValue], round, as X_ITE draws them
  // (shaders/mesh.vert); none: one pixel, square.
  struct PointSize {
    float scaleFactor = 1.0f, minValue = 1.0f, maxValue = 1.0f;
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};
  };
  std::optional<PointSize> pointSize;
  bool transparent = false;                // blended after the opaque draws
  bool castShadow = true;                  // Shape.castShadow: in the lights' shadow maps
  bool environmentLit = false;             // DrawList::environment reaches it
  int32_t pointing = -1;                   // into DrawList::pointingGroups; -1: none senses it
  uint32_t layer = 0;                      // into DrawList::layers (0 without a LayerSet)
};

// The pointing device sensors (and Anchors) that sense a Shape (20.2.1): those of its nearest ancestor group that has
// any, in the group's coordinate system (each instance of a USEd group is a group of its own).
struct PointingGroup {
  std::vector<const x3d::Node*> sensors;
  glm::mat4 worldFromSensor{1.0f};
};

// An enabled ClipPlane placed in the world: a draw it scopes keeps the points p where
// dot(plane, (p, 1)) >= 0 (X3D 11.4.1), on the GPU and in the probe's ray casts.
struct ClipPlaneInstance {
  glm::vec4 plane{0, 1, 0, 0};  // world space
  x3d::FileLoc loc;             // the ClipPlane node's, for the probe
};
// At most this many ClipPlanes clip one draw (X_ITE's limit); more are one warning.
inline constexpr size_t kMaxClipPlanes = 6;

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
  // X3D 4 shadows: how much of the light a shadow caster blocks, 0 (shadows FALSE: none) to 1,
  // and the shadow map's depth offset (scene/shadows.h).
  float shadowIntensity = 0.0f;
  float shadowBias = 0.005f;
};

// X3D 4.1 EnvironmentLight: PhysicalMaterial lit from all around by a cube map, whose diffuse
// and specular light the GPU prefilters (gpu/environment_maps.h), as X_ITE draws it.
struct EnvironmentLighting {
  uint32_t texture = 0;  // into DrawList::textures: the specularTexture's cube
  glm::vec3 color{1.0f};  // colour times intensity
  // World directions -> the cube's: the inverse of the light's rotation in the world.
  glm::mat3 cubeFromWorld{1.0f};
};

// Without a Viewpoint node the camera is X3D's default Viewpoint: at (0, 0, 10) looking down -Z.
// NavigationInfo type (23.4.4): the first of its list that vkx3d has; ANY is EXAMINE.
enum class NavigationType { Examine, Walk, Fly, LookAt, None };

struct Camera {
  glm::mat4 worldFromView{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0),
                          glm::vec4(0, 0, 10, 1)};
  float fieldOfView = 0.785398f;  // on the smaller side of the viewport
  // OrthoViewpoint: an orthographic view of minX minY maxX maxY in view space (fieldOfView
  // unused), widened on one axis to the viewport's aspect (camera.cpp says how).
  bool orthographic = false;
  glm::vec4 orthoBox{-1, -1, 1, 1};
  float zNear = 0.125f;           // X3D default avatarSize[0] / 2, as browsers use
  float zFar = 1e5f;
  glm::vec3 position() const { return glm::vec3(worldFromView[3]); }
};

// X3D Background (24.4.1): colours on a sphere at infinity, sky from the zenith down, ground
// from the nadir up, both interpolated in angle. Without one the background is black.
struct Background {
  std::vector<glm::vec3> skyColor{glm::vec3(0.0f)};
  std::vector<float> skyAngle;
  std::vector<glm::vec3> groundColor;
  std::vector<float> groundAngle;
  float transparency = 0.0f;
  glm::mat3 worldFromBackground{1.0f};  // the rotation of its coordinate system
  // The panorama's faces (front, back, left, right, top, bottom: -Z, +Z, -X, +X, +Y, -Y of its
  // coordinate system), indices into DrawList::textures; -1: none (the sky shows there).
  std::array<int32_t, 6> faceTextures{-1, -1, -1, -1, -1, -1};
  bool hasFaces() const {
    for (int32_t t : faceTextures)
      if (t >= 0) return true;
    return false;
  }
  // One colour everywhere: drawn by clearing to skyColor[0].
  bool plain() const { return skyColor.size() <= 1 && groundColor.size() <= 1 && !hasFaces(); }
};

// X3D Fog (24.4.2): blends towards color with the distance from the viewer.
enum class FogType : uint32_t { None = 0, Linear = 1, Exponential = 2 };
struct Fog {
  FogType type = FogType::None;
  glm::vec3 color{1.0f};
  float visibilityRange = 0.0f;  // world units (the Fog's scale already applied); 0: no fog
};

// Where a draw came from, for tools that explain a pixel (the probe): the Shape's DEF name (or
// its geometry's when the Shape has none), the geometry's node type and the Shape's line.
struct DrawOrigin {
  std::string def, nodeType;
  x3d::FileLoc loc;
};

// One layer of a LayerSet (35): what it binds, where on the picture it is drawn. The layer the
// viewer navigates (DrawList::activeLayer) also fills DrawList's own camera, viewpoints,
// navigation, background and fog, which the window, the probe and the sensors read.
struct Layer {
  uint32_t index = 0;  // in its LayerSet: 0 is layer 0 (the root nodes), k is layers[k - 1]
  Camera camera;
  bool headlight = true;
  // Layer 0 always clears to its Background (X3D's default: black); another layer draws one
  // only when it binds one, and otherwise shows the layers below it.
  std::optional<Background> background;
  Fog fog;
  // Viewport.clipBoundary: left, right, bottom, top as fractions of the picture, in [0, 1].
  glm::vec4 viewport{0.0f, 1.0f, 0.0f, 1.0f};
  bool pickable = true;  // Layer.isPickable: FALSE hides it from pointing sensors
};

struct DrawList {
  std::vector<Mesh> meshes;
  std::vector<Draw> draws;
  std::vector<PointingGroup> pointingGroups;
  std::vector<DrawOrigin> origins;  // parallel to draws
  std::vector<LightInstance> lights;
  std::vector<ClipPlaneInstance> clipPlanes;
  // The first EnvironmentLight met (vkx3d draws one a scene, as X_ITE one a shape).
  std::optional<EnvironmentLighting> environment;
  std::vector<Texture> textures;
  // Some texture was decoded again for this list (a ROUTE or script set its url or image), so
  // a GpuScene made from the list before it has other texels (gpu/gpu_scene.h).
  bool texelsChanged = false;
  std::vector<GeneratedCube> generatedCubes;  // the textures that are GeneratedCubeMapTextures
  Camera camera;
  // Every Viewpoint's camera in document order (the first is `camera`), for the window's
  // PageUp/PageDown. Empty without Viewpoint nodes.
  std::vector<Camera> viewpoints;
  std::vector<std::string> viewpointNames;  // their DEF names, parallel
  bool headlight = true;  // NavigationInfo.headlight: a viewer-space light, added per frame
  // NavigationInfo type and speed: how the window's mouse moves the camera (navigation.h).
  NavigationType navigation = NavigationType::Examine;
  float navigationSpeed = 1.0f;
  // An LOD or Billboard was met: the list holds for the viewer it was made for, and a moving
  // camera needs a new flatten (FlattenOptions::viewer). Static lists never do.
  bool viewDependent = false;
  // A ProximitySensor or VisibilitySensor was met: what it senses follows the navigated camera,
  // which the window hands to the World (FlattenOptions::viewer) as for a view-dependent list.
  bool sensesViewer = false;
  Background background;
  Fog fog;
  // A LayerSet's layers (Draw::layer), drawn bottom to top in layerOrder (indices into layers,
  // a layer may be drawn twice). Empty without a LayerSet: the list is one full-picture layer.
  std::vector<Layer> layers;
  std::vector<uint32_t> layerOrder;
  uint32_t activeLayer = 0;  // into layers
};

}  // namespace scene
