#include "x3d/node_types.h"

#include <unordered_map>

#include "x3d/fields.h"
#include "x3d/nodes_grouping.h"

namespace x3d {
namespace {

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

void setRgb(ColorNode& node, const std::vector<glm::vec3>& rgb) {
  node.color.clear();
  for (const glm::vec3& c : rgb) node.color.emplace_back(c, 1.0f);
}

// MFColor stored as RGBA with alpha 1 (Color), or MFColorRGBA as is.
FieldBinding colorField(bool withAlpha) {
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
FieldBinding closureTypeField() {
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

SlotBinding childrenSlot() {
  return {"children",
          [](Node& node, const NodePtr& child) {
            static_cast<GroupingNode&>(node).children.push_back(child);
            return true;
          },
          [](const Node& node) { return static_cast<const GroupingNode&>(node).children; },
          [](Node& node) { static_cast<GroupingNode&>(node).children.clear(); }};
}

template <class N>
std::function<NodePtr()> creator() {
  return [] { return std::make_shared<N>(); };
}

template <class T>
std::vector<T> concat(std::vector<T> a, const std::vector<T>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::vector<std::string_view> kBoundsFields = {"bboxCenter", "bboxSize"};
// The binding events of Viewpoint, Background, Fog...: vkx3d binds the first of each and
// nothing rebinds it, so ROUTEs to set_bind or from isBound/bindTime go nowhere.
const std::vector<std::string_view> kBindableEvents = {"set_bind", "isBound", "bindTime"};

// X3D 4 material textures name a TextureCoordinate mapping; vkx3d has one set of texture
// coordinates per geometry, which every material texture uses (as X_ITE does for one set).
const std::vector<std::string_view> kMaterialTextureMappings = {
    "ambientTextureMapping",  "diffuseTextureMapping",   "emissiveTextureMapping",
    "specularTextureMapping", "shininessTextureMapping", "baseTextureMapping",
    "metallicRoughnessTextureMapping", "occlusionTextureMapping", "normalTextureMapping"};

// Fields shared by the X3DComposedGeometryNode family.
std::vector<FieldBinding> composedFields() {
  return {field("solid", &ComposedGeometryNode::solid),
          field("ccw", &ComposedGeometryNode::ccw),
          field("colorPerVertex", &ComposedGeometryNode::colorPerVertex),
          field("normalPerVertex", &ComposedGeometryNode::normalPerVertex)};
}
std::vector<SlotBinding> composedSlots() {
  return {singleNode("coord", &ComposedGeometryNode::coord),
          singleNode("normal", &ComposedGeometryNode::normal),
          singleNode("color", &ComposedGeometryNode::color),
          singleNode("texCoord", &ComposedGeometryNode::texCoord)};
}

std::vector<SlotBinding> pointOrLineSetSlots() {
  return {singleNode("coord", &PointOrLineSetNode::coord),
          singleNode("color", &PointOrLineSetNode::color)};
}

std::vector<FieldBinding> lightFields() {
  return {field("ambientIntensity", &LightNode::ambientIntensity), field("color", &LightNode::color, FieldType::SFColor),
          field("intensity", &LightNode::intensity), field("on", &LightNode::on),
          field("global", &LightNode::global)};
}

std::vector<FieldBinding> positionalLightFields() {
  return concat(lightFields(), {field("attenuation", &PositionalLight::attenuation),
                                field("location", &PositionalLight::location),
                                field("radius", &PositionalLight::radius)});
}

// --- Time and interpolation -------------------------------------------------------------------
std::vector<FieldBinding> timeSensorFields() {
  return {field("cycleInterval", &TimeSensor::cycleInterval), field("enabled", &TimeSensor::enabled),
          field("loop", &TimeSensor::loop), field("startTime", &TimeSensor::startTime),
          field("stopTime", &TimeSensor::stopTime), field("pauseTime", &TimeSensor::pauseTime),
          field("resumeTime", &TimeSensor::resumeTime),
          outputOnly("cycleTime", &TimeSensor::cycleTime),
          outputOnly("elapsedTime", &TimeSensor::elapsedTime),
          outputOnly("fraction_changed", &TimeSensor::fraction_changed),
          outputOnly("isActive", &TimeSensor::isActive),
          outputOnly("isPaused", &TimeSensor::isPaused), outputOnly("time", &TimeSensor::time)};
}

std::vector<FieldBinding> interpolatorFields() {
  return {field("key", &InterpolatorNode::key),
          inputOnly("set_fraction", &InterpolatorNode::set_fraction)};
}
// `one` is the X3D type of one value (value_changed), `many` that of keyValue.
template <class I>
std::vector<FieldBinding> keyedFields(FieldType one, FieldType many) {
  return concat(interpolatorFields(), {field("keyValue", &I::keyValue, many),
                                       outputOnly("value_changed", &I::value_changed, one)});
}
template <class I>
std::vector<FieldBinding> arrayFields(FieldType many) {
  return concat(interpolatorFields(), {field("keyValue", &I::keyValue, many),
                                       outputOnly("value_changed", &I::value_changed, many)});
}
template <class I>
std::vector<FieldBinding> splineFields(FieldType one, FieldType many) {
  return concat(keyedFields<I>(one, many),
                {field("closed", &I::closed), field("keyVelocity", &I::keyVelocity, many),
                 field("normalizeVelocity", &I::normalizeVelocity)});
}

std::vector<NodeType> animationTypes() {
  using F = FieldType;
  return {
      {"TimeSensor", "children", creator<TimeSensor>(), timeSensorFields(), {}, {"description"}},
      {"ScalarInterpolator", "children", creator<ScalarInterpolator>(),
       keyedFields<ScalarInterpolator>(F::SFFloat, F::MFFloat), {}, {}},
      {"PositionInterpolator", "children", creator<PositionInterpolator>(),
       keyedFields<PositionInterpolator>(F::SFVec3f, F::MFVec3f), {}, {}},
      {"PositionInterpolator2D", "children", creator<PositionInterpolator2D>(),
       keyedFields<PositionInterpolator2D>(F::SFVec2f, F::MFVec2f), {}, {}},
      {"ColorInterpolator", "children", creator<ColorInterpolator>(),
       keyedFields<ColorInterpolator>(F::SFColor, F::MFColor), {}, {}},
      {"OrientationInterpolator", "children", creator<OrientationInterpolator>(),
       keyedFields<OrientationInterpolator>(F::SFRotation, F::MFRotation), {}, {}},
      {"CoordinateInterpolator", "children", creator<CoordinateInterpolator>(),
       arrayFields<CoordinateInterpolator>(F::MFVec3f), {}, {}},
      {"CoordinateInterpolator2D", "children", creator<CoordinateInterpolator2D>(),
       arrayFields<CoordinateInterpolator2D>(F::MFVec2f), {}, {}},
      {"NormalInterpolator", "children", creator<NormalInterpolator>(),
       arrayFields<NormalInterpolator>(F::MFVec3f), {}, {}},
      {"SplinePositionInterpolator", "children", creator<SplinePositionInterpolator>(),
       splineFields<SplinePositionInterpolator>(F::SFVec3f, F::MFVec3f), {}, {}},
      {"SplinePositionInterpolator2D", "children", creator<SplinePositionInterpolator2D>(),
       splineFields<SplinePositionInterpolator2D>(F::SFVec2f, F::MFVec2f), {}, {}},
      {"SplineScalarInterpolator", "children", creator<SplineScalarInterpolator>(),
       splineFields<SplineScalarInterpolator>(F::SFFloat, F::MFFloat), {}, {}},
  };
}

// --- Text -------------------------------------------------------------------------------------
std::vector<NodeType> textTypes() {
  return {
      {"Text", "geometry", creator<Text>(),
       {field("string", &Text::string), field("length", &Text::length),
        field("maxExtent", &Text::maxExtent), field("solid", &GeometryNode::solid)},
       {singleNode("fontStyle", &Text::fontStyle)},
       // Outputs X3D computes for scripts; nothing in the picture.
       {"lineBounds", "origin", "textBounds"}},
      {"FontStyle", "fontStyle", creator<FontStyle>(),
       {field("family", &FontStyle::family), field("justify", &FontStyle::justify),
        field("style", &FontStyle::style), field("language", &FontStyle::language),
        field("size", &FontStyle::size), field("spacing", &FontStyle::spacing),
        field("horizontal", &FontStyle::horizontal), field("leftToRight", &FontStyle::leftToRight),
        field("topToBottom", &FontStyle::topToBottom)},
       {}, {}},
  };
}

// --- Grouping nodes and Inline (nodes_grouping.h) ----------------------------------------------
// A single-node slot that fills children, for CADFace's `shape`.
SlotBinding shapeSlot() {
  return {"shape",
          [](Node& node, const NodePtr& child) {
            static_cast<GroupingNode&>(node).children = {child};
            return true;
          },
          [](const Node& node) { return static_cast<const GroupingNode&>(node).children; },
          [](Node& node) { static_cast<GroupingNode&>(node).children.clear(); }};
}
// VRML's name for a group's children (Switch `choice`, LOD `level`), still met in old files.
SlotBinding childrenSlotNamed(std::string_view name) {
  SlotBinding s = childrenSlot();
  s.name = name;
  return s;
}
std::vector<FieldBinding> transformFields() {
  return {field("center", &Transform::center), field("rotation", &Transform::rotation),
          field("scale", &Transform::scale), field("scaleOrientation", &Transform::scaleOrientation),
          field("translation", &Transform::translation)};
}

std::vector<NodeType> groupingTypes() {
  const std::vector<std::string_view> kBounds = kBoundsFields;
  auto with = [&](std::vector<std::string_view> more) {
    more.insert(more.end(), kBounds.begin(), kBounds.end());
    return more;
  };
  // Inline's children come from its file, never from XML children: the slot refuses them.
  SlotBinding inlineChildren = childrenSlot();
  inlineChildren.assign = [](Node&, const NodePtr&) { return false; };
  return {
      {"Collision", "children", creator<Collision>(), {},
       {childrenSlot(), singleNode("proxy", &Collision::proxy)}, with({"enabled"})},
      {"Anchor", "children", creator<Anchor>(), {}, {childrenSlot()},
       with({"url", "description", "parameter", "autoRefresh", "autoRefreshTimeLimit", "load"})},
      {"StaticGroup", "children", creator<StaticGroup>(), {}, {childrenSlot()}, kBounds},
      {"Switch", "children", creator<Switch>(), {field("whichChoice", &Switch::whichChoice)},
       {childrenSlot(), childrenSlotNamed("choice")}, kBounds},
      {"LOD", "children", creator<LOD>(),
       {field("center", &LOD::center, FieldType::SFVec3f, Access::InitializeOnly),
        field("range", &LOD::range, FieldType::MFFloat, Access::InitializeOnly),
        field("forceTransitions", &LOD::forceTransitions, FieldType::SFBool,
              Access::InitializeOnly)},
       {childrenSlot(), childrenSlotNamed("level")}, kBounds},
      {"Billboard", "children", creator<Billboard>(),
       {field("axisOfRotation", &Billboard::axisOfRotation)}, {childrenSlot()}, kBounds},
      {"CADAssembly", "children", creator<CADAssembly>(), {}, {childrenSlot()}, with({"name"})},
      {"CADLayer", "children", creator<CADLayer>(), {}, {childrenSlot()}, with({"name", "visible"})},
      {"CADPart", "children", creator<CADPart>(), transformFields(), {childrenSlot()},
       with({"name"})},
      // Files often leave a Shape in CADFace at its default containerField, children.
      {"CADFace", "children", creator<CADFace>(), {}, {shapeSlot(), childrenSlot()}, with({"name"})},
      // url and load are inputOutput as X3D has them, so ROUTEs to them are valid; the file
      // is read once while parsing, and an event changes nothing.
      {"Inline", "children", creator<Inline>(),
       {field("url", &Inline::url, FieldType::MFString), field("load", &Inline::load)},
       {inlineChildren}, with({"description", "autoRefresh", "autoRefreshTimeLimit"})},
  };
}

// Nodes with nothing to draw: accepted without a word (7 Metadata; 20, 21 and 22 pointing,
// key and environmental sensors; 16 Sound). Event utilities (BooleanToggle, IntegerSequencer...)
// are not here: they change what is drawn, so leaving them out earns the unknown-node warning.
std::vector<NodeType> noPictureTypes() {
  std::vector<NodeType> out;
  auto add = [&](std::string_view name, std::string_view container) {
    NodeType t{name, container, creator<Node>(), {}, {}, {}};
    t.noPicture = true;
    out.push_back(std::move(t));
  };
  for (std::string_view name : {"MetadataBoolean", "MetadataDouble", "MetadataFloat",
                                "MetadataInteger", "MetadataSet", "MetadataString"})
    add(name, "metadata");
  for (std::string_view name :
       {"TouchSensor", "ProximitySensor", "VisibilitySensor", "TransformSensor", "KeySensor",
        "StringSensor", "PlaneSensor", "SphereSensor", "CylinderSensor", "Sound",
        "SpatialSound"})
    add(name, "children");
  add("AudioClip", "source");
  return out;
}

std::vector<NodeType> makeTypes() {
  return {
      // Documentation only: accepted so that it draws no "unknown node" warning.
      {"WorldInfo", "children", creator<Node>(), {}, {}, {"info", "title"}},
      {"Group", "children", creator<Group>(), {}, {childrenSlot()}, kBoundsFields},
      {"Transform", "children", creator<Transform>(),
       {field("center", &Transform::center), field("rotation", &Transform::rotation),
        field("scale", &Transform::scale), field("scaleOrientation", &Transform::scaleOrientation),
        field("translation", &Transform::translation)},
       {childrenSlot()}, kBoundsFields},
      {"Shape", "children", creator<Shape>(), {},
       {singleNode("appearance", &Shape::appearance), singleNode("geometry", &Shape::geometry)},
       kBoundsFields},
      {"Appearance", "appearance", creator<Appearance>(),
       {field("alphaMode", &Appearance::alphaMode), field("alphaCutoff", &Appearance::alphaCutoff)},
       {singleNode("material", &Appearance::material),
        singleNode("backMaterial", &Appearance::backMaterial),
        singleNode("texture", &Appearance::texture),
        singleNode("textureTransform", &Appearance::textureTransform)},
       {}},
      {"ImageTexture", "texture", creator<ImageTexture>(),
       {field("url", &ImageTexture::url), field("repeatS", &ImageTexture::repeatS),
        field("repeatT", &ImageTexture::repeatT)},
       {}, {"description"}},
      {"TextureTransform", "textureTransform", creator<TextureTransform>(),
       {field("center", &TextureTransform::center), field("rotation", &TextureTransform::rotation),
        field("scale", &TextureTransform::scale),
        field("translation", &TextureTransform::translation)},
       {}, {}},
      {"Material", "material", creator<Material>(),
       {field("ambientIntensity", &Material::ambientIntensity),
        field("diffuseColor", &Material::diffuseColor, FieldType::SFColor),
        field("emissiveColor", &Material::emissiveColor, FieldType::SFColor), field("shininess", &Material::shininess),
        field("specularColor", &Material::specularColor, FieldType::SFColor),
        field("normalScale", &Material::normalScale),
        field("transparency", &MaterialNode::transparency)},
       {singleNode("diffuseTexture", &Material::diffuseTexture),
        singleNode("emissiveTexture", &Material::emissiveTexture),
        singleNode("ambientTexture", &Material::ambientTexture),
        singleNode("specularTexture", &Material::specularTexture),
        singleNode("shininessTexture", &Material::shininessTexture),
        singleNode("occlusionTexture", &Material::occlusionTexture),
        singleNode("normalTexture", &Material::normalTexture)},
       kMaterialTextureMappings},
      {"UnlitMaterial", "material", creator<UnlitMaterial>(),
       {field("emissiveColor", &UnlitMaterial::emissiveColor, FieldType::SFColor),
        field("normalScale", &UnlitMaterial::normalScale),
        field("transparency", &MaterialNode::transparency)},
       {singleNode("emissiveTexture", &UnlitMaterial::emissiveTexture)},
       kMaterialTextureMappings},
      {"PhysicalMaterial", "material", creator<PhysicalMaterial>(),
       {field("baseColor", &PhysicalMaterial::baseColor, FieldType::SFColor),
        field("emissiveColor", &PhysicalMaterial::emissiveColor, FieldType::SFColor),
        field("metallic", &PhysicalMaterial::metallic),
        field("roughness", &PhysicalMaterial::roughness),
        field("occlusionStrength", &PhysicalMaterial::occlusionStrength),
        field("normalScale", &PhysicalMaterial::normalScale),
        field("transparency", &MaterialNode::transparency)},
       {singleNode("baseTexture", &PhysicalMaterial::baseTexture),
        singleNode("emissiveTexture", &PhysicalMaterial::emissiveTexture),
        singleNode("metallicRoughnessTexture", &PhysicalMaterial::metallicRoughnessTexture),
        singleNode("occlusionTexture", &PhysicalMaterial::occlusionTexture),
        singleNode("normalTexture", &PhysicalMaterial::normalTexture)},
       kMaterialTextureMappings},
      {"Coordinate", "coord", creator<Coordinate>(), {field("point", &Coordinate::point)}, {}, {}},
      {"Normal", "normal", creator<Normal>(), {field("vector", &Normal::vector)}, {}, {}},
      {"Color", "color", creator<Color>(), {colorField(false)}, {}, {}},
      {"ColorRGBA", "color", creator<ColorRGBA>(), {colorField(true)}, {}, {}},
      {"TextureCoordinate", "texCoord", creator<TextureCoordinate>(),
       {field("point", &TextureCoordinate::point)}, {}, {}},
      {"TriangleSet", "geometry", creator<TriangleSet>(), composedFields(), composedSlots(), {}},
      {"TriangleStripSet", "geometry", creator<TriangleStripSet>(),
       concat(composedFields(), {field("stripCount", &TriangleStripSet::stripCount)}),
       composedSlots(), {}},
      {"TriangleFanSet", "geometry", creator<TriangleFanSet>(),
       concat(composedFields(), {field("fanCount", &TriangleFanSet::fanCount)}), composedSlots(),
       {}},
      {"QuadSet", "geometry", creator<QuadSet>(), composedFields(), composedSlots(), {}},
      {"IndexedTriangleSet", "geometry", creator<IndexedTriangleSet>(),
       concat(composedFields(), {field("index", &IndexedTriangleSet::index)}), composedSlots(), {}},
      {"IndexedTriangleStripSet", "geometry", creator<IndexedTriangleStripSet>(),
       concat(composedFields(), {field("index", &IndexedTriangleStripSet::index)}),
       composedSlots(), {}},
      {"IndexedTriangleFanSet", "geometry", creator<IndexedTriangleFanSet>(),
       concat(composedFields(), {field("index", &IndexedTriangleFanSet::index)}),
       composedSlots(), {}},
      {"IndexedQuadSet", "geometry", creator<IndexedQuadSet>(),
       concat(composedFields(), {field("index", &IndexedQuadSet::index)}), composedSlots(), {}},
      {"IndexedFaceSet", "geometry", creator<IndexedFaceSet>(),
       concat(composedFields(),
              {field("convex", &IndexedFaceSet::convex),
               field("creaseAngle", &IndexedFaceSet::creaseAngle),
               field("coordIndex", &IndexedFaceSet::coordIndex),
               field("normalIndex", &IndexedFaceSet::normalIndex),
               field("colorIndex", &IndexedFaceSet::colorIndex),
               field("texCoordIndex", &IndexedFaceSet::texCoordIndex)}),
       composedSlots(), {}},
      {"Box", "geometry", creator<Box>(),
       {field("size", &Box::size), field("solid", &GeometryNode::solid)}, {}, {}},
      {"Sphere", "geometry", creator<Sphere>(),
       {field("radius", &Sphere::radius), field("solid", &GeometryNode::solid)}, {}, {}},
      {"PointSet", "geometry", creator<PointSet>(), {}, pointOrLineSetSlots(), {}},
      {"LineSet", "geometry", creator<LineSet>(), {field("vertexCount", &LineSet::vertexCount)},
       pointOrLineSetSlots(), {}},
      {"IndexedLineSet", "geometry", creator<IndexedLineSet>(),
       {field("colorPerVertex", &IndexedLineSet::colorPerVertex),
        field("coordIndex", &IndexedLineSet::coordIndex),
        field("colorIndex", &IndexedLineSet::colorIndex)},
       pointOrLineSetSlots(), {}},
      {"Polypoint2D", "geometry", creator<Polypoint2D>(), {field("point", &Polypoint2D::point)},
       {}, {}},
      {"Polyline2D", "geometry", creator<Polyline2D>(),
       {field("lineSegments", &Polyline2D::lineSegments)}, {}, {}},
      {"Circle2D", "geometry", creator<Circle2D>(), {field("radius", &Circle2D::radius)}, {}, {}},
      {"Arc2D", "geometry", creator<Arc2D>(),
       {field("startAngle", &Arc2D::startAngle), field("endAngle", &Arc2D::endAngle),
        field("radius", &Arc2D::radius)},
       {}, {}},
      {"ArcClose2D", "geometry", creator<ArcClose2D>(),
       {closureTypeField(), field("startAngle", &ArcClose2D::startAngle),
        field("endAngle", &ArcClose2D::endAngle), field("radius", &ArcClose2D::radius),
        field("solid", &GeometryNode::solid)},
       {}, {}},
      {"Disk2D", "geometry", creator<Disk2D>(),
       {field("innerRadius", &Disk2D::innerRadius), field("outerRadius", &Disk2D::outerRadius),
        field("solid", &GeometryNode::solid)},
       {}, {}},
      {"Rectangle2D", "geometry", creator<Rectangle2D>(),
       {field("size", &Rectangle2D::size), field("solid", &GeometryNode::solid)}, {}, {}},
      {"TriangleSet2D", "geometry", creator<TriangleSet2D>(),
       {field("vertices", &TriangleSet2D::vertices), field("solid", &GeometryNode::solid)}, {}, {}},
      {"Cone", "geometry", creator<Cone>(),
       {field("bottomRadius", &Cone::bottomRadius), field("height", &Cone::height),
        field("side", &Cone::side), field("bottom", &Cone::bottom),
        field("solid", &GeometryNode::solid)},
       {}, {}},
      {"Cylinder", "geometry", creator<Cylinder>(),
       {field("height", &Cylinder::height), field("radius", &Cylinder::radius),
        field("side", &Cylinder::side), field("top", &Cylinder::top),
        field("bottom", &Cylinder::bottom), field("solid", &GeometryNode::solid)},
       {}, {}},
      {"ElevationGrid", "geometry", creator<ElevationGrid>(),
       {field("ccw", &ElevationGrid::ccw, FieldType::SFBool, Access::InitializeOnly),
        field("colorPerVertex", &ElevationGrid::colorPerVertex, FieldType::SFBool,
              Access::InitializeOnly),
        field("normalPerVertex", &ElevationGrid::normalPerVertex, FieldType::SFBool,
              Access::InitializeOnly),
        field("creaseAngle", &ElevationGrid::creaseAngle, FieldType::SFFloat, Access::InitializeOnly),
        field("xDimension", &ElevationGrid::xDimension, FieldType::SFInt32, Access::InitializeOnly),
        field("zDimension", &ElevationGrid::zDimension, FieldType::SFInt32, Access::InitializeOnly),
        field("xSpacing", &ElevationGrid::xSpacing, FieldType::SFFloat, Access::InitializeOnly),
        field("zSpacing", &ElevationGrid::zSpacing, FieldType::SFFloat, Access::InitializeOnly),
        field("height", &ElevationGrid::height, FieldType::MFFloat, Access::InitializeOnly),
        field("solid", &GeometryNode::solid, FieldType::SFBool, Access::InitializeOnly)},
       {singleNode("color", &ElevationGrid::color), singleNode("normal", &ElevationGrid::normal),
        singleNode("texCoord", &ElevationGrid::texCoord)},
       {}},
      {"Extrusion", "geometry", creator<Extrusion>(),
       {field("beginCap", &Extrusion::beginCap, FieldType::SFBool, Access::InitializeOnly),
        field("endCap", &Extrusion::endCap, FieldType::SFBool, Access::InitializeOnly),
        field("ccw", &Extrusion::ccw, FieldType::SFBool, Access::InitializeOnly),
        field("convex", &Extrusion::convex, FieldType::SFBool, Access::InitializeOnly),
        field("creaseAngle", &Extrusion::creaseAngle, FieldType::SFFloat, Access::InitializeOnly),
        field("crossSection", &Extrusion::crossSection, FieldType::MFVec2f, Access::InitializeOnly),
        field("orientation", &Extrusion::orientation, FieldType::MFRotation, Access::InitializeOnly),
        field("scale", &Extrusion::scale, FieldType::MFVec2f, Access::InitializeOnly),
        field("spine", &Extrusion::spine, FieldType::MFVec3f, Access::InitializeOnly),
        field("solid", &GeometryNode::solid, FieldType::SFBool, Access::InitializeOnly)},
       {}, {}},
      {"Viewpoint", "children", creator<Viewpoint>(),
       {field("position", &Viewpoint::position), field("orientation", &Viewpoint::orientation),
        field("fieldOfView", &Viewpoint::fieldOfView)},
       {}, concat(kBindableEvents, {"description", "centerOfRotation", "jump", "retainUserOffsets"})},
      {"OrthoViewpoint", "children", creator<OrthoViewpoint>(),
       {field("position", &Viewpoint::position), field("orientation", &Viewpoint::orientation),
        field("fieldOfView", &OrthoViewpoint::orthoFieldOfView)},
       {}, concat(kBindableEvents, {"description", "centerOfRotation", "jump", "retainUserOffsets"})},
      {"NavigationInfo", "children", creator<NavigationInfo>(),
       {field("headlight", &NavigationInfo::headlight)}, {},
       concat(kBindableEvents, {"type", "speed", "avatarSize", "visibilityLimit", "transitionType",
                                "transitionTime", "transitionComplete"})},
      {"Background", "children", creator<Background>(),
       {field("skyColor", &Background::skyColor, FieldType::MFColor), field("skyAngle", &Background::skyAngle),
        field("groundColor", &Background::groundColor, FieldType::MFColor),
        field("groundAngle", &Background::groundAngle),
        field("transparency", &Background::transparency)},
       {}, kBindableEvents},
      {"Fog", "children", creator<Fog>(),
       {field("color", &Fog::color, FieldType::SFColor), field("fogType", &Fog::fogType),
        field("visibilityRange", &Fog::visibilityRange)},
       {}, kBindableEvents},
      {"DirectionalLight", "children", creator<DirectionalLight>(),
       concat(lightFields(), {field("direction", &DirectionalLight::direction)}),
       {}, {}},
      {"PointLight", "children", creator<PointLight>(), positionalLightFields(), {}, {}},
      {"SpotLight", "children", creator<SpotLight>(),
       concat(positionalLightFields(),
              {field("beamWidth", &SpotLight::beamWidth),
               field("cutOffAngle", &SpotLight::cutOffAngle),
               field("direction", &SpotLight::direction)}),
       {}, {}},
  };
}

}  // namespace

const NodeType* findNodeType(std::string_view name) {
  static const std::vector<NodeType> types = [] {
    std::vector<NodeType> all = makeTypes();
    for (NodeType& t : animationTypes()) all.push_back(std::move(t));
    for (NodeType& t : textTypes()) all.push_back(std::move(t));
    for (NodeType& t : groupingTypes()) all.push_back(std::move(t));
    for (NodeType& t : noPictureTypes()) all.push_back(std::move(t));
    return all;
  }();
  static const std::unordered_map<std::string_view, const NodeType*> byName = [] {
    std::unordered_map<std::string_view, const NodeType*> map;
    for (const NodeType& t : types) map[t.name] = &t;
    return map;
  }();
  auto it = byName.find(name);
  return it == byName.end() ? nullptr : it->second;
}

const FieldBinding* findField(const NodeType& type, std::string_view name) {
  auto named = [&](std::string_view n) -> const FieldBinding* {
    for (const FieldBinding& f : type.fields)
      if (f.name == n) return &f;
    return nullptr;
  };
  if (const FieldBinding* f = named(name)) return f;
  constexpr std::string_view kSet = "set_", kChanged = "_changed";
  const FieldBinding* f = nullptr;
  if (name.starts_with(kSet)) f = named(name.substr(kSet.size()));
  else if (name.ends_with(kChanged)) f = named(name.substr(0, name.size() - kChanged.size()));
  return f && f->access == Access::InputOutput ? f : nullptr;
}

std::string_view fieldTypeName(FieldType type) {
  static constexpr std::string_view kNames[] = {
      "SFBool",  "SFFloat", "SFTime",  "SFInt32", "SFVec2f", "SFVec3f",     "SFColor",    "SFRotation",
      "SFString", "MFFloat", "MFInt32", "MFVec2f", "MFVec3f", "MFColor", "MFColorRGBA", "MFRotation",
      "MFString"};
  return kNames[static_cast<size_t>(type)];
}

}  // namespace x3d
