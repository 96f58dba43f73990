// The pieces the node type tables are made of (node_types.cpp, node_tables.cpp): a field bound
// to a node's member, a slot for child nodes, and the field lists node families share. Not part
// of the x3d interface.
#pragma once
#include <memory>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "x3d/fields.h"
#include "x3d/node_types.h"
#include "x3d/nodes_animation.h"
#include "x3d/nodes_flat_geometry.h"
#include "x3d/nodes_grouping.h"
#include "x3d/nodes_sensors.h"
#include "x3d/script_node.h"

namespace x3d::node_tables {

template <class T, class Variant>
struct IsAlternative;
template <class T, class... Ts>
struct IsAlternative<T, std::variant<Ts...>> : std::bool_constant<(std::is_same_v<T, Ts> || ...)> {};
template <class T>
constexpr bool isFieldValue = IsAlternative<T, FieldValue>::value;

// The X3D type a member's C++ type stands for unless the binding says otherwise (colours).
template <class T>
constexpr FieldType defaultFieldType() {
  if constexpr (std::is_same_v<T, bool>) return FieldType::SFBool;
  else if constexpr (std::is_same_v<T, float>) return FieldType::SFFloat;
  else if constexpr (std::is_same_v<T, double>) return FieldType::SFTime;
  else if constexpr (std::is_same_v<T, int32_t>) return FieldType::SFInt32;
  else if constexpr (std::is_same_v<T, glm::vec2>) return FieldType::SFVec2f;
  else if constexpr (std::is_same_v<T, glm::vec3>) return FieldType::SFVec3f;
  else if constexpr (std::is_same_v<T, glm::vec4>) return FieldType::SFRotation;
  else if constexpr (std::is_same_v<T, std::string>) return FieldType::SFString;
  else if constexpr (std::is_same_v<T, std::vector<float>>) return FieldType::MFFloat;
  else if constexpr (std::is_same_v<T, std::vector<int32_t>>) return FieldType::MFInt32;
  else if constexpr (std::is_same_v<T, std::vector<glm::vec2>>) return FieldType::MFVec2f;
  else if constexpr (std::is_same_v<T, std::vector<glm::vec3>>) return FieldType::MFVec3f;
  else if constexpr (std::is_same_v<T, std::vector<glm::vec4>>) return FieldType::MFColorRGBA;
  else return FieldType::MFString;
}

// A field bound to a member; the member's type picks the X3D field parser and, unless `type`
// is given, the X3D type. Fields are inputOutput unless `access` says otherwise.
template <class N, class T>
FieldBinding field(std::string_view name, T N::*member, FieldType type = defaultFieldType<T>(),
                   Access access = Access::InputOutput) {
  FieldBinding b{.name = name, .type = type, .access = access};
  if (access == Access::InitializeOnly || access == Access::InputOutput)
    b.parse = [member](Node& node, std::string_view text) {
      return parseField(text, static_cast<N&>(node).*member);
    };
  // A member of another C++ type (an enum, say) parses but is not routable.
  if constexpr (isFieldValue<T>) {
    b.get = [member](const Node& node) { return FieldValue(static_cast<const N&>(node).*member); };
    b.set = [member](Node& node, const FieldValue& value) {
      static_cast<N&>(node).*member = std::get<T>(value);
    };
  }
  return b;
}

// Events in and out of sensors and interpolators: not settable from XML.
template <class N, class T>
FieldBinding inputOnly(std::string_view name, T N::*member, FieldType type = defaultFieldType<T>()) {
  return field(name, member, type, Access::InputOnly);
}
template <class N, class T>
FieldBinding outputOnly(std::string_view name, T N::*member, FieldType type = defaultFieldType<T>()) {
  return field(name, member, type, Access::OutputOnly);
}

inline void setRgb(ColorNode& node, const std::vector<glm::vec3>& rgb) {
  node.color.clear();
  for (const glm::vec3& c : rgb) node.color.emplace_back(c, 1.0f);
}

// MFColor stored as RGBA with alpha 1 (Color), or MFColorRGBA as is.
inline FieldBinding colorField(bool withAlpha) {
  if (withAlpha) return field("color", &ColorNode::color);
  FieldBinding b = field("color", &ColorNode::color, FieldType::MFColor);
  b.parse = [](Node& node, std::string_view text) {
    std::vector<glm::vec3> rgb;
    std::string err = parseField(text, rgb);
    if (err.empty()) setRgb(static_cast<ColorNode&>(node), rgb);
    return err;
  };
  b.get = [](const Node& node) {
    std::vector<glm::vec3> rgb;
    for (const glm::vec4& c : static_cast<const ColorNode&>(node).color) rgb.emplace_back(c);
    return FieldValue(std::move(rgb));
  };
  b.set = [](Node& node, const FieldValue& value) {
    setRgb(static_cast<ColorNode&>(node), std::get<std::vector<glm::vec3>>(value));
  };
  return b;
}

// ArcClose2D closureType: an SFString that must be PIE or CHORD.
inline FieldBinding closureTypeField() {
  return {.name = "closureType", .parse = [](Node& node, std::string_view text) {
            constexpr std::string_view kSpace = " \t\r\n";
            size_t begin = text.find_first_not_of(kSpace);
            size_t end = text.find_last_not_of(kSpace);
            std::string_view value = begin == text.npos ? "" : text.substr(begin, end - begin + 1);
            auto& closure = static_cast<ArcClose2D&>(node).closureType;
            if (value == "PIE") closure = ArcClose2D::Closure::Pie;
            else if (value == "CHORD") closure = ArcClose2D::Closure::Chord;
            else return "expected PIE or CHORD, got '" + std::string(value) + "'";
            return std::string{};
          }};
}

template <class N, class C>
SlotBinding singleNode(std::string_view name, std::shared_ptr<C> N::*member) {
  return {name,
          [member](Node& node, const NodePtr& child) {
            // The one cast left on purpose: whether the child's struct fits the slot's member
            // type is a question of the C++ hierarchy (a MaterialNode slot takes Material,
            // UnlitMaterial and PhysicalMaterial), which a dynamic cast answers exactly.
            auto typed = std::dynamic_pointer_cast<C>(child);
            if (!typed) return false;
            static_cast<N&>(node).*member = typed;
            return true;
          },
          [member](const Node& node) {
            const auto& child = static_cast<const N&>(node).*member;
            return child ? std::vector<NodePtr>{child} : std::vector<NodePtr>{};
          },
          [member](Node& node) { (static_cast<N&>(node).*member).reset(); }};
}

// A field that holds one node of one of several types, kept in the member of its type (the
// others emptied): a texCoord's TextureCoordinate, TextureCoordinateGenerator or
// MultiTextureCoordinate, an Appearance texture's 2D texture, cube map or MultiTexture.
template <class N, class... C>
SlotBinding oneOfNodes(std::string_view name, std::shared_ptr<C> N::*... members) {
  return {name,
          [=](Node& node, const NodePtr& child) {
            if (!(... || bool(std::dynamic_pointer_cast<C>(child)))) return false;
            auto& n = static_cast<N&>(node);
            bool placed = false;  // the first member that fits takes it
            ((n.*members = placed ? nullptr : std::dynamic_pointer_cast<C>(child),
              placed = placed || n.*members != nullptr),
             ...);
            return true;
          },
          [=](const Node& node) {
            const auto& n = static_cast<const N&>(node);
            std::vector<NodePtr> held;
            ((n.*members ? held.push_back(n.*members) : void()), ...);
            return held;
          },
          [=](Node& node) {
            auto& n = static_cast<N&>(node);
            ((n.*members).reset(), ...);
          }};
}
// An MFNode field whose nodes are all of type C.
template <class N, class C>
SlotBinding nodeList(std::string_view name, std::vector<std::shared_ptr<C>> N::*member) {
  return {name,
          [member](Node& node, const NodePtr& child) {
            auto typed = std::dynamic_pointer_cast<C>(child);
            if (!typed) return false;
            (static_cast<N&>(node).*member).push_back(typed);
            return true;
          },
          [member](const Node& node) {
            const auto& list = static_cast<const N&>(node).*member;
            return std::vector<NodePtr>(list.begin(), list.end());
          },
          [member](Node& node) { (static_cast<N&>(node).*member).clear(); }};
}
template <class N>
SlotBinding texCoordSlot() {
  return oneOfNodes("texCoord", &N::texCoord, &N::texCoordGenerator, &N::multiTexCoord);
}
inline SlotBinding appearanceTextureSlot() {
  return oneOfNodes("texture", &Appearance::texture, &Appearance::cubeTexture, &Appearance::multiTexture);
}

inline SlotBinding childrenSlot() {
  return {"children",
          [](Node& node, const NodePtr& child) {
            static_cast<GroupingNode&>(node).children.push_back(child);
            return true;
          },
          [](const Node& node) { return static_cast<const GroupingNode&>(node).children; },
          [](Node& node) { static_cast<GroupingNode&>(node).children.clear(); }};
}

// The kind of each node struct (nodes.h), for creator<N>().
template <class N>
constexpr NodeKind kindOf() {
  if constexpr (false) return NodeKind::Other;
  else if constexpr (std::is_same_v<N, Group>) return NodeKind::Group;
  else if constexpr (std::is_same_v<N, StaticGroup>) return NodeKind::StaticGroup;
  else if constexpr (std::is_same_v<N, Transform>) return NodeKind::Transform;
  else if constexpr (std::is_same_v<N, Switch>) return NodeKind::Switch;
  else if constexpr (std::is_same_v<N, LOD>) return NodeKind::LOD;
  else if constexpr (std::is_same_v<N, Billboard>) return NodeKind::Billboard;
  else if constexpr (std::is_same_v<N, Collision>) return NodeKind::Collision;
  else if constexpr (std::is_same_v<N, Anchor>) return NodeKind::Anchor;
  else if constexpr (std::is_same_v<N, Inline>) return NodeKind::Inline;
  else if constexpr (std::is_same_v<N, CADAssembly>) return NodeKind::CADAssembly;
  else if constexpr (std::is_same_v<N, CADFace>) return NodeKind::CADFace;
  else if constexpr (std::is_same_v<N, CADLayer>) return NodeKind::CADLayer;
  else if constexpr (std::is_same_v<N, Layer>) return NodeKind::Layer;
  else if constexpr (std::is_same_v<N, Viewport>) return NodeKind::Viewport;
  else if constexpr (std::is_same_v<N, LayerSet>) return NodeKind::LayerSet;
  else if constexpr (std::is_same_v<N, CADPart>) return NodeKind::CADPart;
  else if constexpr (std::is_same_v<N, Shape>) return NodeKind::Shape;
  else if constexpr (std::is_same_v<N, Appearance>) return NodeKind::Appearance;
  else if constexpr (std::is_same_v<N, Material>) return NodeKind::Material;
  else if constexpr (std::is_same_v<N, UnlitMaterial>) return NodeKind::UnlitMaterial;
  else if constexpr (std::is_same_v<N, PhysicalMaterial>) return NodeKind::PhysicalMaterial;
  else if constexpr (std::is_same_v<N, ImageTexture>) return NodeKind::ImageTexture;
  else if constexpr (std::is_same_v<N, PixelTexture>) return NodeKind::PixelTexture;
  else if constexpr (std::is_same_v<N, TextureTransform>) return NodeKind::TextureTransform;
  else if constexpr (std::is_same_v<N, FontStyle>) return NodeKind::FontStyle;
  else if constexpr (std::is_same_v<N, Box>) return NodeKind::Box;
  else if constexpr (std::is_same_v<N, Sphere>) return NodeKind::Sphere;
  else if constexpr (std::is_same_v<N, Cone>) return NodeKind::Cone;
  else if constexpr (std::is_same_v<N, Cylinder>) return NodeKind::Cylinder;
  else if constexpr (std::is_same_v<N, Extrusion>) return NodeKind::Extrusion;
  else if constexpr (std::is_same_v<N, ElevationGrid>) return NodeKind::ElevationGrid;
  else if constexpr (std::is_same_v<N, Text>) return NodeKind::Text;
  else if constexpr (std::is_same_v<N, IndexedFaceSet>) return NodeKind::IndexedFaceSet;
  else if constexpr (std::is_same_v<N, TriangleSet>) return NodeKind::TriangleSet;
  else if constexpr (std::is_same_v<N, QuadSet>) return NodeKind::QuadSet;
  else if constexpr (std::is_same_v<N, IndexedTriangleSet>) return NodeKind::IndexedTriangleSet;
  else if constexpr (std::is_same_v<N, IndexedQuadSet>) return NodeKind::IndexedQuadSet;
  else if constexpr (std::is_same_v<N, TriangleStripSet>) return NodeKind::TriangleStripSet;
  else if constexpr (std::is_same_v<N, TriangleFanSet>) return NodeKind::TriangleFanSet;
  else if constexpr (std::is_same_v<N, IndexedTriangleStripSet>) return NodeKind::IndexedTriangleStripSet;
  else if constexpr (std::is_same_v<N, IndexedTriangleFanSet>) return NodeKind::IndexedTriangleFanSet;
  else if constexpr (std::is_same_v<N, IndexedLineSet>) return NodeKind::IndexedLineSet;
  else if constexpr (std::is_same_v<N, LineSet>) return NodeKind::LineSet;
  else if constexpr (std::is_same_v<N, PointSet>) return NodeKind::PointSet;
  else if constexpr (std::is_same_v<N, Arc2D>) return NodeKind::Arc2D;
  else if constexpr (std::is_same_v<N, ArcClose2D>) return NodeKind::ArcClose2D;
  else if constexpr (std::is_same_v<N, Circle2D>) return NodeKind::Circle2D;
  else if constexpr (std::is_same_v<N, Disk2D>) return NodeKind::Disk2D;
  else if constexpr (std::is_same_v<N, Polyline2D>) return NodeKind::Polyline2D;
  else if constexpr (std::is_same_v<N, Polypoint2D>) return NodeKind::Polypoint2D;
  else if constexpr (std::is_same_v<N, Rectangle2D>) return NodeKind::Rectangle2D;
  else if constexpr (std::is_same_v<N, TriangleSet2D>) return NodeKind::TriangleSet2D;
  else if constexpr (std::is_same_v<N, Color>) return NodeKind::Color;
  else if constexpr (std::is_same_v<N, ColorRGBA>) return NodeKind::ColorRGBA;
  else if constexpr (std::is_same_v<N, Coordinate>) return NodeKind::Coordinate;
  else if constexpr (std::is_same_v<N, Normal>) return NodeKind::Normal;
  else if constexpr (std::is_same_v<N, TextureCoordinate>) return NodeKind::TextureCoordinate;
  else if constexpr (std::is_same_v<N, ComposedCubeMapTexture>) return NodeKind::ComposedCubeMapTexture;
  else if constexpr (std::is_same_v<N, ImageCubeMapTexture>) return NodeKind::ImageCubeMapTexture;
  else if constexpr (std::is_same_v<N, GeneratedCubeMapTexture>) return NodeKind::GeneratedCubeMapTexture;
  else if constexpr (std::is_same_v<N, TextureCoordinateGenerator>) return NodeKind::TextureCoordinateGenerator;
  else if constexpr (std::is_same_v<N, DirectionalLight>) return NodeKind::DirectionalLight;
  else if constexpr (std::is_same_v<N, PointLight>) return NodeKind::PointLight;
  else if constexpr (std::is_same_v<N, SpotLight>) return NodeKind::SpotLight;
  else if constexpr (std::is_same_v<N, EnvironmentLight>) return NodeKind::EnvironmentLight;
  else if constexpr (std::is_same_v<N, ClipPlane>) return NodeKind::ClipPlane;
  else if constexpr (std::is_same_v<N, Viewpoint>) return NodeKind::Viewpoint;
  else if constexpr (std::is_same_v<N, OrthoViewpoint>) return NodeKind::OrthoViewpoint;
  else if constexpr (std::is_same_v<N, NavigationInfo>) return NodeKind::NavigationInfo;
  else if constexpr (std::is_same_v<N, Background>) return NodeKind::Background;
  else if constexpr (std::is_same_v<N, TextureBackground>) return NodeKind::TextureBackground;
  else if constexpr (std::is_same_v<N, Fog>) return NodeKind::Fog;
  else if constexpr (std::is_same_v<N, TimeSensor>) return NodeKind::TimeSensor;
  else if constexpr (std::is_same_v<N, ProximitySensor>) return NodeKind::ProximitySensor;
  else if constexpr (std::is_same_v<N, TransformSensor>) return NodeKind::TransformSensor;
  else if constexpr (std::is_same_v<N, VisibilitySensor>) return NodeKind::VisibilitySensor;
  else if constexpr (std::is_same_v<N, TouchSensor>) return NodeKind::TouchSensor;
  else if constexpr (std::is_same_v<N, PlaneSensor>) return NodeKind::PlaneSensor;
  else if constexpr (std::is_same_v<N, CylinderSensor>) return NodeKind::CylinderSensor;
  else if constexpr (std::is_same_v<N, SphereSensor>) return NodeKind::SphereSensor;
  else if constexpr (std::is_same_v<N, KeySensor>) return NodeKind::KeySensor;
  else if constexpr (std::is_same_v<N, StringSensor>) return NodeKind::StringSensor;
  else if constexpr (std::is_same_v<N, ScalarInterpolator>) return NodeKind::ScalarInterpolator;
  else if constexpr (std::is_same_v<N, PositionInterpolator>) return NodeKind::PositionInterpolator;
  else if constexpr (std::is_same_v<N, PositionInterpolator2D>) return NodeKind::PositionInterpolator2D;
  else if constexpr (std::is_same_v<N, ColorInterpolator>) return NodeKind::ColorInterpolator;
  else if constexpr (std::is_same_v<N, OrientationInterpolator>) return NodeKind::OrientationInterpolator;
  else if constexpr (std::is_same_v<N, CoordinateInterpolator>) return NodeKind::CoordinateInterpolator;
  else if constexpr (std::is_same_v<N, CoordinateInterpolator2D>) return NodeKind::CoordinateInterpolator2D;
  else if constexpr (std::is_same_v<N, NormalInterpolator>) return NodeKind::NormalInterpolator;
  else if constexpr (std::is_same_v<N, SplinePositionInterpolator>) return NodeKind::SplinePositionInterpolator;
  else if constexpr (std::is_same_v<N, SplinePositionInterpolator2D>) return NodeKind::SplinePositionInterpolator2D;
  else if constexpr (std::is_same_v<N, SplineScalarInterpolator>) return NodeKind::SplineScalarInterpolator;
  else if constexpr (std::is_same_v<N, BooleanFilter>) return NodeKind::BooleanFilter;
  else if constexpr (std::is_same_v<N, BooleanToggle>) return NodeKind::BooleanToggle;
  else if constexpr (std::is_same_v<N, BooleanTrigger>) return NodeKind::BooleanTrigger;
  else if constexpr (std::is_same_v<N, IntegerTrigger>) return NodeKind::IntegerTrigger;
  else if constexpr (std::is_same_v<N, TimeTrigger>) return NodeKind::TimeTrigger;
  else if constexpr (std::is_same_v<N, BooleanSequencer>) return NodeKind::BooleanSequencer;
  else if constexpr (std::is_same_v<N, IntegerSequencer>) return NodeKind::IntegerSequencer;
  else if constexpr (std::is_same_v<N, ColorDamper>) return NodeKind::ColorDamper;
  else if constexpr (std::is_same_v<N, CoordinateDamper>) return NodeKind::CoordinateDamper;
  else if constexpr (std::is_same_v<N, OrientationDamper>) return NodeKind::OrientationDamper;
  else if constexpr (std::is_same_v<N, PositionDamper>) return NodeKind::PositionDamper;
  else if constexpr (std::is_same_v<N, PositionDamper2D>) return NodeKind::PositionDamper2D;
  else if constexpr (std::is_same_v<N, ScalarDamper>) return NodeKind::ScalarDamper;
  else if constexpr (std::is_same_v<N, TexCoordDamper2D>) return NodeKind::TexCoordDamper2D;
  else if constexpr (std::is_same_v<N, ColorChaser>) return NodeKind::ColorChaser;
  else if constexpr (std::is_same_v<N, CoordinateChaser>) return NodeKind::CoordinateChaser;
  else if constexpr (std::is_same_v<N, OrientationChaser>) return NodeKind::OrientationChaser;
  else if constexpr (std::is_same_v<N, PositionChaser>) return NodeKind::PositionChaser;
  else if constexpr (std::is_same_v<N, PositionChaser2D>) return NodeKind::PositionChaser2D;
  else if constexpr (std::is_same_v<N, ScalarChaser>) return NodeKind::ScalarChaser;
  else if constexpr (std::is_same_v<N, TexCoordChaser2D>) return NodeKind::TexCoordChaser2D;
  else if constexpr (std::is_same_v<N, Script>) return NodeKind::Script;
  else if constexpr (std::is_same_v<N, TwoSidedMaterial>) return NodeKind::Material;
  else if constexpr (std::is_same_v<N, MultiTexture>) return NodeKind::MultiTexture;
  else if constexpr (std::is_same_v<N, MultiTextureTransform>) return NodeKind::MultiTextureTransform;
  else if constexpr (std::is_same_v<N, MultiTextureCoordinate>) return NodeKind::MultiTextureCoordinate;
  else return NodeKind::Other;  // Node itself: the nodes with no picture
}

template <class N>
NodeFactory creator() {
  return {kindOf<N>(), [] { return std::make_shared<N>(); }};
}

template <class T>
std::vector<T> concat(std::vector<T> a, const std::vector<T>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

inline const std::vector<std::string_view> kBoundsFields = {"bboxCenter", "bboxSize"};
// The binding events of Viewpoint, Background, Fog...: vkx3d binds the first of each and
// nothing rebinds it, so ROUTEs to set_bind or from isBound/bindTime go nowhere.
inline const std::vector<std::string_view> kBindableEvents = {"set_bind", "isBound", "bindTime"};

// X3D 4 material textures name a TextureCoordinate mapping; vkx3d has one set of texture
// coordinates per geometry, which every material texture uses (as X_ITE does for one set).
inline const std::vector<std::string_view> kMaterialTextureMappings = {
    "ambientTextureMapping",  "diffuseTextureMapping",   "emissiveTextureMapping",
    "specularTextureMapping", "shininessTextureMapping", "baseTextureMapping",
    "metallicRoughnessTextureMapping", "occlusionTextureMapping", "normalTextureMapping"};

// Fields shared by the X3DComposedGeometryNode family.
inline std::vector<FieldBinding> composedFields() {
  return {field("solid", &ComposedGeometryNode::solid),
          field("ccw", &ComposedGeometryNode::ccw),
          field("colorPerVertex", &ComposedGeometryNode::colorPerVertex),
          field("normalPerVertex", &ComposedGeometryNode::normalPerVertex)};
}
inline std::vector<SlotBinding> composedSlots() {
  return {singleNode("coord", &ComposedGeometryNode::coord),
          singleNode("normal", &ComposedGeometryNode::normal),
          singleNode("color", &ComposedGeometryNode::color),
          texCoordSlot<ComposedGeometryNode>()};
}

inline std::vector<SlotBinding> pointOrLineSetSlots() {
  return {singleNode("coord", &PointOrLineSetNode::coord),
          singleNode("color", &PointOrLineSetNode::color)};
}

inline std::vector<FieldBinding> lightFields() {
  return {field("ambientIntensity", &LightNode::ambientIntensity), field("color", &LightNode::color, FieldType::SFColor),
          field("intensity", &LightNode::intensity), field("on", &LightNode::on),
          field("global", &LightNode::global), field("shadows", &LightNode::shadows),
          field("shadowIntensity", &LightNode::shadowIntensity),
          field("shadowBias", &LightNode::shadowBias)};
}

// X3DBackgroundNode's colours, shared by Background and TextureBackground.
inline std::vector<FieldBinding> backgroundFields() {
  return {field("skyColor", &Background::skyColor, FieldType::MFColor), field("skyAngle", &Background::skyAngle),
          field("groundColor", &Background::groundColor, FieldType::MFColor),
          field("groundAngle", &Background::groundAngle),
          field("transparency", &Background::transparency)};
}

inline std::vector<FieldBinding> positionalLightFields() {
  return concat(lightFields(), {field("attenuation", &PositionalLight::attenuation),
                                field("location", &PositionalLight::location),
                                field("radius", &PositionalLight::radius)});
}

inline std::vector<FieldBinding> transformFields() {
  return {field("center", &Transform::center), field("rotation", &Transform::rotation),
          field("scale", &Transform::scale), field("scaleOrientation", &Transform::scaleOrientation),
          field("translation", &Transform::translation)};
}

// The tables of node_tables.cpp, which node_types.cpp joins with its own.
std::vector<NodeType> animationTypes();
std::vector<NodeType> eventUtilityTypes();
std::vector<NodeType> environmentSensorTypes();
std::vector<NodeType> scriptTypes();  // script_node.cpp
std::vector<NodeType> followerTypes();
std::vector<NodeType> textTypes();
std::vector<NodeType> groupingTypes();
std::vector<NodeType> layeringTypes();
std::vector<NodeType> noPictureTypes();

}  // namespace x3d::node_tables
