// The X3D node graph: one struct per node type, fields with the spec's names and defaults
// (ISO/IEC 19775-1). Nodes shared by DEF/USE are the same shared_ptr; the graph is acyclic
// (the parser refuses a USE of an ancestor).
#pragma once
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "x3d/diagnostics.h"

namespace x3d {

constexpr float kPi = 3.14159265358979f;

// What a node is: one kind per node struct, so code that treats node types differently
// (flatten, geometry, materials, lines) switches on it instead of trying casts in an order
// that matters. X3D types that share a struct share its kind (a CADPart is a Transform).
// The families below say which kinds share a base struct.
enum class NodeKind : uint8_t {
  Other,  // a node with no picture (a sensor, Metadata...) or a stand-in for an unsupported one
  // grouping (GroupingNode; CADPart is a Transform)
  Group, StaticGroup, Transform, Switch, LOD, Billboard, Collision, Anchor, Inline, Layer, Viewport, CADAssembly, CADFace, CADLayer, CADPart,
  // layering (35): a LayerSet holds Layers; it is no child of a group
  LayerSet,
  // shapes and their appearance
  Shape, Appearance, Material, UnlitMaterial, PhysicalMaterial, ImageTexture, PixelTexture, ComposedCubeMapTexture, ImageCubeMapTexture, GeneratedCubeMapTexture, MultiTexture, TextureTransform, MultiTextureTransform, FontStyle,
  // geometry: primitives and the rest
  Box, Sphere, Cone, Cylinder, Extrusion, ElevationGrid, Text,
  // geometry: the composed sets (ComposedGeometryNode)
  IndexedFaceSet, TriangleSet, QuadSet, IndexedTriangleSet, IndexedQuadSet, TriangleStripSet, TriangleFanSet, IndexedTriangleStripSet, IndexedTriangleFanSet,
  // lines and points
  IndexedLineSet, LineSet, PointSet,
  // geometry 2D
  Arc2D, ArcClose2D, Circle2D, Disk2D, Polyline2D, Polypoint2D, Rectangle2D, TriangleSet2D,
  // geometry properties
  Color, ColorRGBA, Coordinate, Normal, TextureCoordinate, TextureCoordinateGenerator, MultiTextureCoordinate,
  // lights (LightNode; Point and Spot are PositionalLight)
  DirectionalLight, PointLight, SpotLight, EnvironmentLight,
  // scoped like a light (11.4.1)
  ClipPlane,
  // bindable nodes
  Viewpoint, OrthoViewpoint, NavigationInfo, Background, TextureBackground, Fog,
  // time and interpolation
  TimeSensor, ScalarInterpolator, PositionInterpolator, PositionInterpolator2D, ColorInterpolator, OrientationInterpolator, CoordinateInterpolator, CoordinateInterpolator2D, NormalInterpolator, SplinePositionInterpolator, SplinePositionInterpolator2D, SplineScalarInterpolator,
  // event utilities
  BooleanFilter, BooleanToggle, BooleanTrigger, IntegerTrigger, TimeTrigger, BooleanSequencer, IntegerSequencer,
  // followers (dampers, then chasers)
  ColorDamper, CoordinateDamper, OrientationDamper, PositionDamper, PositionDamper2D, ScalarDamper, TexCoordDamper2D,
  ColorChaser, CoordinateChaser, OrientationChaser, PositionChaser, PositionChaser2D, ScalarChaser, TexCoordChaser2D,
  // scripting (x3d/script_node.h)
  Script,
  // environmental sensors (22)
  ProximitySensor, TransformSensor, VisibilitySensor,
  // pointing device sensors (20): TouchSensor, then the drag sensors
  TouchSensor, PlaneSensor, CylinderSensor, SphereSensor,
  // key device sensors (21)
  KeySensor, StringSensor,
};

constexpr bool isGrouping(NodeKind k) { return k >= NodeKind::Group && k <= NodeKind::CADPart; }
constexpr bool isTransform(NodeKind k) { return k == NodeKind::Transform || k == NodeKind::CADPart; }
constexpr bool isLight(NodeKind k) { return k >= NodeKind::DirectionalLight && k <= NodeKind::EnvironmentLight; }
constexpr bool isComposedGeometry(NodeKind k) {
  return k >= NodeKind::IndexedFaceSet && k <= NodeKind::IndexedTriangleFanSet;
}
constexpr bool isEventUtility(NodeKind k) { return k >= NodeKind::BooleanFilter && k <= NodeKind::IntegerSequencer; }
constexpr bool isFollower(NodeKind k) { return k >= NodeKind::ColorDamper && k <= NodeKind::TexCoordChaser2D; }
constexpr bool isDamper(NodeKind k) { return k >= NodeKind::ColorDamper && k <= NodeKind::TexCoordDamper2D; }
constexpr bool isEnvironmentSensor(NodeKind k) {
  return k >= NodeKind::ProximitySensor && k <= NodeKind::VisibilitySensor;
}
constexpr bool isPointingSensor(NodeKind k) { return k >= NodeKind::TouchSensor && k <= NodeKind::SphereSensor; }
constexpr bool isDragSensor(NodeKind k) { return k >= NodeKind::PlaneSensor && k <= NodeKind::SphereSensor; }
constexpr bool isKeyDeviceSensor(NodeKind k) { return k == NodeKind::KeySensor || k == NodeKind::StringSensor; }
constexpr bool isBackground(NodeKind k) { return k == NodeKind::Background || k == NodeKind::TextureBackground; }
constexpr bool isViewpoint(NodeKind k) { return k == NodeKind::Viewpoint || k == NodeKind::OrthoViewpoint; }

struct NodeType;  // node_types.h: the table entry of a node type
struct Node;

// One interface field of a prototype instance (19775-1, 4.4.4) and the body node fields it is
// IS-connected to. The node that stands for the instance (its ProtoBody's first node) keeps
// them, so that a script's SFNode of the instance reads, sets and routes the instance's own
// fields, as browsers let it. Weak: a body node may be the instance node itself.
struct InstanceField {
  std::string name;
  std::string access;  // as declared: inputOutput, initializeOnly... (or VRML 97's names)
  std::vector<std::pair<std::weak_ptr<Node>, std::string>> targets;
};

struct Node {
  virtual ~Node() = default;
  std::string_view typeName;  // the element name, e.g. "Transform"
  const NodeType* type = nullptr;  // its table entry; none for a stand-in
  NodeKind kind = NodeKind::Other;  // its type's kind, here so that a switch needs no lookup
  std::string defName;        // DEF name, empty if none
  FileLoc loc;                // where the node was defined
  // The X3D version of the file it was written in, as major * 10 + minor (40: X3D 4.0, 33:
  // 3.3, 20: VRML 97), for the rules that differ between versions (README, "Versions").
  int version = 40;
  // Set on the node that stands for a prototype instance: the instance's interface fields.
  std::shared_ptr<const std::vector<InstanceField>> instanceFields;
};
using NodePtr = std::shared_ptr<Node>;

// The node as the struct its kind names, once a switch on the kind (or a family test above)
// has said which: static_cast, with the reason written where it is used.
template <class N>
const N& as(const Node& node) {
  return static_cast<const N&>(node);
}

// --- Grouping ---------------------------------------------------------------------------------
struct GroupingNode : Node {
  std::vector<NodePtr> children;
};
struct Group : GroupingNode {};
struct Transform : GroupingNode {
  glm::vec3 center{0.0f};
  glm::vec4 rotation{0, 0, 1, 0};  // axis xyz, angle w (radians)
  glm::vec3 scale{1.0f};
  glm::vec4 scaleOrientation{0, 0, 1, 0};
  glm::vec3 translation{0.0f};
};

// --- Appearance -------------------------------------------------------------------------------
// X3D 18.4.9: how the textures that hold it are sampled (scene/texture_sampling.h); its
// boundary modes replace their repeatS and repeatT. Filters are kept as written, checked there.
struct TextureProperties : Node {
  glm::vec4 borderColor{0.0f};
  int32_t borderWidth = 0;
  float anisotropicDegree = 1.0f;
  bool generateMipMaps = false;
  std::string minificationFilter = "DEFAULT", magnificationFilter = "DEFAULT";
  std::string boundaryModeS = "REPEAT", boundaryModeT = "REPEAT", boundaryModeR = "REPEAT";
  std::string textureCompression = "DEFAULT";
  float texturePriority = 0.0f;
};
// X3DTexture2DNode (X3D 18.3.2): what a 2D texture slot holds, ImageTexture or PixelTexture.
struct Texture2DNode : Node {
  bool repeatS = true;
  bool repeatT = true;
  std::shared_ptr<TextureProperties> textureProperties;
};
// X3D 18.4.2. The url list is tried in order, relative to the scene file.
struct ImageTexture : Texture2DNode {
  std::vector<std::string> url;
};
// X3D 18.4.7: the texels in the file, an SFImage (width height components, then one integer
// per pixel, bottom row first), held as its integers.
struct PixelTexture : Texture2DNode {
  std::vector<int32_t> image{0, 0, 0};
};
// X3D 18.4.3: up to four 2D textures (stages) combined in order, each with its own mode
// (RGB and alpha, "RGBMODE,ALPHAMODE"), source and function (scene/multi_texture.h).
struct MultiTexture : Node {
  std::vector<std::shared_ptr<Texture2DNode>> texture;
  std::vector<std::string> mode, source, function;
  glm::vec3 color{1.0f};
  float alpha = 1.0f;
};
// X3DEnvironmentTextureNode (X3D 34.3.1): a cube map, read along a direction.
struct EnvironmentTextureNode : Node {
  std::shared_ptr<TextureProperties> textureProperties;  // its filters (scene/texture_sampling.h)
};
// X3D 4 34.4.1: a cube map of six 2D textures (front +Z, back -Z, left -X, right +X, top +Y,
// bottom -Y), square and of one size; X3D 3's field names (front, back...) are aliases.
struct ComposedCubeMapTexture : EnvironmentTextureNode {
  std::shared_ptr<Texture2DNode> frontTexture, backTexture, leftTexture, rightTexture, topTexture,
      bottomTexture;
};
// X3D 34.4.3: a cube map from one file. The spec names DDS; vkx3d reads what X_ITE reads from
// a PNG or JPEG (scene/cube_maps.h): a 4:3 cross or a 2:1 panorama.
struct ImageCubeMapTexture : EnvironmentTextureNode {
  std::vector<std::string> url;
  // What flatten loads the file through (scene/textures.h), kept here so the flatten cache
  // knows it from frame to frame, as Background keeps its faces.
  mutable ImageTexture image;
};
// X3D 34.4.2: a cube map the browser draws from inside the scene (update NONE: never, so it
// stays black; NEXT_FRAME_ONLY: once; ALWAYS: every frame), size x size texels a face.
struct GeneratedCubeMapTexture : EnvironmentTextureNode {
  std::string update = "NONE";
  int32_t size = 128;
};
// X3DMaterialNode: what Appearance.material holds (Material, UnlitMaterial, PhysicalMaterial).
struct MaterialNode : Node {
  float transparency = 0.0f;
};
// X3D 4 12.4.4 (Material): X3D 3's fields plus its textures (X3D 4 17.2.2.3).
struct Material : MaterialNode {
  float ambientIntensity = 0.2f;
  glm::vec3 diffuseColor{0.8f};
  glm::vec3 emissiveColor{0.0f};
  float shininess = 0.2f;
  glm::vec3 specularColor{0.0f};
  std::shared_ptr<Texture2DNode> diffuseTexture;   // multiplies diffuseColor
  std::shared_ptr<Texture2DNode> emissiveTexture;  // multiplies emissiveColor
  std::shared_ptr<Texture2DNode> normalTexture;    // tangent-space normals, x y scaled
  float normalScale = 1.0f;
  // Parsed, not drawn (flatten warns): ambient, specular, shininess, occlusion.
  std::shared_ptr<Texture2DNode> ambientTexture, specularTexture, shininessTexture,
      occlusionTexture;
};
// X3D 3.2 12.4.6 (deprecated in X3D 4 for Appearance.backMaterial): a Material whose back
// faces, with separateBackColor, take the back* fields (scene/flatten.cpp draws them as a
// backMaterial). Its kind is Material's.
struct TwoSidedMaterial : Material {
  bool separateBackColor = false;
  float backAmbientIntensity = 0.2f;
  glm::vec3 backDiffuseColor{0.8f};
  glm::vec3 backEmissiveColor{0.0f};
  float backShininess = 0.2f;
  glm::vec3 backSpecularColor{0.0f};
  float backTransparency = 0.0f;
};
// X3D 4 12.4.8: not lit; the colour is emissiveColor (times emissiveTexture).
struct UnlitMaterial : MaterialNode {
  glm::vec3 emissiveColor{1.0f};
  std::shared_ptr<Texture2DNode> emissiveTexture;
  float normalScale = 1.0f;
};
// X3D 4 12.4.6: glTF's metallic-roughness model.
struct PhysicalMaterial : MaterialNode {
  glm::vec3 baseColor{1.0f};
  glm::vec3 emissiveColor{0.0f};
  float metallic = 1.0f;
  float roughness = 1.0f;
  float occlusionStrength = 1.0f;
  float normalScale = 1.0f;
  std::shared_ptr<Texture2DNode> baseTexture;
  std::shared_ptr<Texture2DNode> emissiveTexture;
  std::shared_ptr<Texture2DNode> metallicRoughnessTexture;  // metallic in B, roughness in G
  std::shared_ptr<Texture2DNode> occlusionTexture;
  std::shared_ptr<Texture2DNode> normalTexture;
};
// X3D 18.4.8: Tc' = -C * S * R * C * T * Tc.
struct TextureTransform : Node {
  glm::vec2 center{0.0f};
  float rotation = 0.0f;
  glm::vec2 scale{1.0f};
  glm::vec2 translation{0.0f};
};
// X3D 18.4.5: one TextureTransform per MultiTexture stage; a stage past the last takes the
// last one (X_ITE's rule).
struct MultiTextureTransform : Node {
  std::vector<std::shared_ptr<TextureTransform>> textureTransform;
};
// X3D 12.4.3: how a Shape's lines are drawn (scene/flatten.cpp: Draw::lineWidth).
struct LineProperties : Node {
  bool applied = true;
  int32_t linetype = 1;  // 1 solid; the patterns 2 to 16 are not drawn (one warning)
  float linewidthScaleFactor = 0.0f;
};
// X3D 4 12.4.5: how big a Shape's points are, in pixels (scene::Draw::pointSize).
struct PointProperties : Node {
  float pointSizeScaleFactor = 1.0f, pointSizeMinValue = 1.0f, pointSizeMaxValue = 1.0f;
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};
};
struct Appearance : Node {
  std::shared_ptr<MaterialNode> material;
  std::shared_ptr<MaterialNode> backMaterial;  // X3D 4: the back faces of solid FALSE shapes
  std::shared_ptr<Texture2DNode> texture;
  std::shared_ptr<EnvironmentTextureNode> cubeTexture;  // or this in the texture field
  std::shared_ptr<MultiTexture> multiTexture;           // or this
  std::shared_ptr<TextureTransform> textureTransform;
  std::shared_ptr<MultiTextureTransform> multiTextureTransform;  // or this in textureTransform
  std::shared_ptr<LineProperties> lineProperties;
  std::shared_ptr<PointProperties> pointProperties;
  std::string alphaMode = "AUTO";  // X3D 4: AUTO, OPAQUE, MASK or BLEND
  float alphaCutoff = 0.5f;        // MASK: fragments with a lower alpha are discarded
};

// --- Geometry properties ----------------------------------------------------------------------
struct Coordinate : Node {
  std::vector<glm::vec3> point;
};
struct Normal : Node {
  std::vector<glm::vec3> vector;
};
// Color and ColorRGBA both store RGBA (Color with alpha 1) so geometry code handles one type.
struct ColorNode : Node {
  std::vector<glm::vec4> color;
};
struct Color : ColorNode {};
struct ColorRGBA : ColorNode {};
struct TextureCoordinate : Node {
  std::vector<glm::vec2> point;
};
// X3D 18.4.8: texture coordinates computed per fragment from the surface's position or normal
// (scene/texture_generation.h); it takes TextureCoordinate's place in a texCoord field.
struct TextureCoordinateGenerator : Node {
  std::string mode = "SPHERE";
  std::vector<float> parameter;
};
// X3D 18.4.4: one texture coordinate set per MultiTexture stage, each a TextureCoordinate or
// a TextureCoordinateGenerator; a stage past the last takes the last (X_ITE's rule).
struct MultiTextureCoordinate : Node {
  std::vector<NodePtr> texCoord;
};

// --- Geometry ---------------------------------------------------------------------------------
struct GeometryNode : Node {
  bool solid = true;
};
struct ComposedGeometryNode : GeometryNode {
  bool ccw = true;
  bool colorPerVertex = true;
  bool normalPerVertex = true;
  std::shared_ptr<Coordinate> coord;
  std::shared_ptr<Normal> normal;
  std::shared_ptr<ColorNode> color;
  std::shared_ptr<TextureCoordinate> texCoord;
  std::shared_ptr<TextureCoordinateGenerator> texCoordGenerator;  // or this in texCoord
  std::shared_ptr<MultiTextureCoordinate> multiTexCoord;          // or this
};
struct TriangleSet : ComposedGeometryNode {};
struct TriangleStripSet : ComposedGeometryNode {
  std::vector<int32_t> stripCount;  // points per strip, taken one strip after another
};
struct TriangleFanSet : ComposedGeometryNode {
  std::vector<int32_t> fanCount;  // points per fan, taken one fan after another
};
struct QuadSet : ComposedGeometryNode {};
struct IndexedTriangleSet : ComposedGeometryNode {
  std::vector<int32_t> index;
};
struct IndexedTriangleStripSet : ComposedGeometryNode {
  std::vector<int32_t> index;  // strips separated by -1
};
struct IndexedTriangleFanSet : ComposedGeometryNode {
  std::vector<int32_t> index;  // fans separated by -1
};
struct IndexedQuadSet : ComposedGeometryNode {
  std::vector<int32_t> index;  // four per quad
};
struct IndexedFaceSet : ComposedGeometryNode {
  bool convex = true;
  float creaseAngle = 0.0f;
  std::vector<int32_t> coordIndex;  // faces separated by -1
  std::vector<int32_t> normalIndex;
  std::vector<int32_t> colorIndex;
  std::vector<int32_t> texCoordIndex;  // per corner like coordIndex; empty: coordIndex
};
struct Box : GeometryNode {
  glm::vec3 size{2.0f};
};
struct Sphere : GeometryNode {
  float radius = 1.0f;
};
struct Cone : GeometryNode {
  float bottomRadius = 1.0f;
  float height = 2.0f;
  bool side = true;
  bool bottom = true;
};
struct Cylinder : GeometryNode {
  float height = 2.0f;
  float radius = 1.0f;
  bool side = true;
  bool top = true;
  bool bottom = true;
};
// X3D 13.3.4: a height field over xDimension x zDimension points in the local XZ plane.
struct ElevationGrid : GeometryNode {
  bool ccw = true;
  bool colorPerVertex = true;
  bool normalPerVertex = true;
  float creaseAngle = 0.0f;
  int32_t xDimension = 0;
  int32_t zDimension = 0;
  float xSpacing = 1.0f;
  float zSpacing = 1.0f;
  std::vector<float> height;  // row by row: point (i, j) is height[i + j * xDimension]
  std::shared_ptr<ColorNode> color;
  std::shared_ptr<Normal> normal;
  std::shared_ptr<TextureCoordinate> texCoord;
  std::shared_ptr<TextureCoordinateGenerator> texCoordGenerator;  // or this in texCoord
  std::shared_ptr<MultiTextureCoordinate> multiTexCoord;          // or this
};
// X3D 13.3.5: crossSection swept along spine, scaled and rotated at each spine point.
struct Extrusion : GeometryNode {
  bool beginCap = true;
  bool endCap = true;
  bool ccw = true;
  bool convex = true;
  float creaseAngle = 0.0f;
  std::vector<glm::vec2> crossSection{{1, 1}, {1, -1}, {-1, -1}, {-1, 1}, {1, 1}};
  std::vector<glm::vec4> orientation{{0, 0, 1, 0}};  // axis xyz, angle w (radians)
  std::vector<glm::vec2> scale{{1, 1}};
  std::vector<glm::vec3> spine{{0, 0, 0}, {0, 1, 0}};
};

// Lines and points have no faces to cull and no solid field; solid FALSE says so to the
// renderer.
struct LinesOrPointsNode : GeometryNode {
  LinesOrPointsNode() { solid = false; }
};

// Point and line sets (Rendering component): unlit, coloured by Color or emissiveColor.
struct PointOrLineSetNode : LinesOrPointsNode {
  std::shared_ptr<Coordinate> coord;
  std::shared_ptr<ColorNode> color;
};
struct PointSet : PointOrLineSetNode {};
struct LineSet : PointOrLineSetNode {
  std::vector<int32_t> vertexCount;  // points per polyline, each >= 2
};
struct IndexedLineSet : PointOrLineSetNode {
  bool colorPerVertex = true;
  std::vector<int32_t> coordIndex;  // polylines separated by -1
  std::vector<int32_t> colorIndex;
};

// Geometry2D and Text: nodes_flat_geometry.h.

struct Shape : Node {
  bool castShadow = true;  // X3D 4: seen by the shadow maps of lights with shadows TRUE
  std::shared_ptr<Appearance> appearance;
  std::shared_ptr<GeometryNode> geometry;
};

// --- Bindable and lights ----------------------------------------------------------------------
struct Viewpoint : Node {
  glm::vec3 position{0, 0, 10};
  glm::vec4 orientation{0, 0, 1, 0};
  float fieldOfView = kPi / 4;
  std::string description;  // what a user picks it by (libvkx3d's World::viewpoints)
};
// OrthoViewpoint (23.4.5): an orthographic view of the box minX minY maxX maxY (fieldOfView)
// in view space; Viewpoint's fieldOfView is not used.
struct OrthoViewpoint : Viewpoint {
  std::vector<float> orthoFieldOfView{-1, -1, 1, 1};
};
struct NavigationInfo : Node {
  bool headlight = true;
  std::vector<std::string> type{"EXAMINE", "ANY"};
  float speed = 1.0f;  // metres per second (WALK, FLY)
  // X3D 23.4.4: the near clipping plane is avatarSize[0] / 2 away, the far one visibilityLimit
  // (0: as far as the renderer goes); scene/flatten.cpp sets Camera::zNear and zFar by them.
  std::vector<float> avatarSize{0.25f, 1.6f, 0.75f};
  float visibilityLimit = 0.0f;
};

// X3D 11.4.1: keeps what lies where plane . (x y z 1) >= 0 in its own coordinates, of the
// geometry among its siblings and their descendants (scene/flatten.cpp: Draw::clipPlanes).
struct ClipPlane : Node {
  bool enabled = true;
  glm::vec4 plane{0, 1, 0, 0};
};

struct LightNode : Node {
  float ambientIntensity = 0.0f;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  bool on = true;
  bool global = false;
  // X3D 4 X3DLightNode: shadows cast by Shapes with castShadow TRUE that this light reaches.
  bool shadows = false;
  float shadowIntensity = 1.0f;  // 0: none visible, 1: the light fully blocked
  float shadowBias = 0.005f;     // offset of the shadow map's depths (X_ITE: in [0, 1] depth)
};
struct DirectionalLight : LightNode {
  glm::vec3 direction{0, 0, -1};
};
// The fields PointLight and SpotLight share; both are global by default.
struct PositionalLight : LightNode {
  PositionalLight() { global = true; }
  glm::vec3 attenuation{1, 0, 0};
  glm::vec3 location{0.0f};
  float radius = 100.0f;
};
struct PointLight : PositionalLight {};
struct SpotLight : PositionalLight {
  float beamWidth = kPi / 2;
  float cutOffAngle = kPi / 4;
  glm::vec3 direction{0, 0, -1};
};
// X3D 4.1 17.4.1 EnvironmentLight: light from all around, the cube map specularTexture, for
// PhysicalMaterial (gpu/environment_maps.h). As in X_ITE, the diffuse light is filtered from
// specularTexture too: diffuseCoefficients and diffuseTexture are read, and unused. Global by
// default, as X_ITE has it.
struct EnvironmentLight : LightNode {
  EnvironmentLight() { global = true; }
  glm::vec3 origin{0.0f};
  glm::vec4 rotation{0, 0, 1, 0};  // axis xyz, angle w (radians)
  std::vector<float> diffuseCoefficients;
  std::shared_ptr<EnvironmentTextureNode> diffuseTexture, specularTexture;
};

// --- Environment ------------------------------------------------------------------------------
// X3D 24.4.1; the first one met is bound.
struct Background : Node {
  std::vector<glm::vec3> skyColor{glm::vec3(0.0f)};
  std::vector<float> skyAngle;
  std::vector<glm::vec3> groundColor;
  std::vector<float> groundAngle;
  float transparency = 0.0f;
  // The panorama's images: a cube around the viewer, in front of the sky and ground.
  std::vector<std::string> frontUrl, backUrl, leftUrl, rightUrl, topUrl, bottomUrl;
  // What flatten loads each face through (scene/textures.h), in that order: an ImageTexture
  // per face, clamped at its edges, kept here so the flatten cache knows it from frame to frame.
  mutable std::array<ImageTexture, 6> faceTextures;
};
// X3D 24.4.3: a Background whose faces are texture nodes (drawn with their own repeatS and
// repeatT, as X_ITE draws them) instead of urls; it shares the Background binding stack.
struct TextureBackground : Background {
  std::shared_ptr<Texture2DNode> frontTexture, backTexture, leftTexture, rightTexture, topTexture,
      bottomTexture;
};
// X3D 24.4.2; the first one met is bound.
struct Fog : Node {
  glm::vec3 color{1.0f};
  std::string fogType = "LINEAR";
  float visibilityRange = 0.0f;
};

// --- The document -----------------------------------------------------------------------------
struct Route {
  std::string fromNode, fromField, toNode, toField;
  FileLoc loc;
  // The nodes, when the parser resolved the names itself: in an inlined file or a prototype
  // body (their own DEF namespaces), or through a prototype's interface. Null: look the names
  // up in Scene::defs.
  NodePtr from, to;
};

struct Scene {
  std::string file;
  std::vector<NodePtr> roots;  // the children of <Scene>
  // Nodes that are animated but never drawn: a ProtoBody's nodes after the first (its
  // TimeSensors, interpolators...). Traversals for animation include them.
  std::vector<NodePtr> undrawn;
  std::vector<Route> routes;
  // DEF name -> node (the last DEF of a name, as later USEs see it): what ROUTEs, Inline
  // IMPORT/EXPORT and tools address nodes by.
  std::unordered_map<std::string, NodePtr> defs;
  // The file asks to be framed by its bounds when it binds no Viewpoint (a glTF model
  // without a camera: syntax::Document::frameByBounds); flatten() then does so.
  bool frameByBounds = false;
};

}  // namespace x3d
