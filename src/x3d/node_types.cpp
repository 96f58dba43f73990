#include "x3d/node_types.h"

#include <unordered_map>

#include "x3d/node_bindings.h"

namespace x3d {
namespace {

using namespace node_tables;

// PixelTexture.image: an SFImage, whose pixels are unsigned (parseImage), held as MFInt32 (a
// ROUTE or script sees its integers).
FieldBinding imageField() {
  FieldBinding b = field("image", &PixelTexture::image);
  b.parse = [](Node& node, std::string_view text) { return parseImage(text, static_cast<PixelTexture&>(node).image); };
  return b;
}

// MultiTextureCoordinate.texCoord: TextureCoordinate and TextureCoordinateGenerator nodes.
SlotBinding multiTexCoordSlot() {
  return {"texCoord",
          [](Node& node, const NodePtr& child) {
            if (!child || (child->kind != NodeKind::TextureCoordinate &&
                           child->kind != NodeKind::TextureCoordinateGenerator))
              return false;
            static_cast<MultiTextureCoordinate&>(node).texCoord.push_back(child);
            return true;
          },
          [](const Node& node) { return static_cast<const MultiTextureCoordinate&>(node).texCoord; },
          [](Node& node) { static_cast<MultiTextureCoordinate&>(node).texCoord.clear(); }};
}

std::vector<NodeType> makeTypes() {
  return {
      // Documentation only: accepted so that it draws no "unknown node" warning.
      {"WorldInfo", "children", creator<Node>(), {}, {}, {"info", "title"}},
      {"Group", "children", creator<Group>(), {}, {childrenSlot()}, kBoundsFields},
      {"Transform", "children", creator<Transform>(), transformFields(), {childrenSlot()},
       kBoundsFields},
      {"Shape", "children", creator<Shape>(), {field("castShadow", &Shape::castShadow)},
       {singleNode("appearance", &Shape::appearance), singleNode("geometry", &Shape::geometry)},
       kBoundsFields},
      {"Appearance", "appearance", creator<Appearance>(),
       {field("alphaMode", &Appearance::alphaMode), field("alphaCutoff", &Appearance::alphaCutoff)},
       {singleNode("material", &Appearance::material),
        singleNode("backMaterial", &Appearance::backMaterial),
        appearanceTextureSlot(),
        oneOfNodes("textureTransform", &Appearance::textureTransform,
                   &Appearance::multiTextureTransform),
        singleNode("lineProperties", &Appearance::lineProperties),
        singleNode("pointProperties", &Appearance::pointProperties)},
       {}},
      {"LineProperties", "lineProperties", creator<LineProperties>(),
       {field("applied", &LineProperties::applied), field("linetype", &LineProperties::linetype),
        field("linewidthScaleFactor", &LineProperties::linewidthScaleFactor)},
       {}, {}},
      {"PointProperties", "pointProperties", creator<PointProperties>(),
       {field("pointSizeScaleFactor", &PointProperties::pointSizeScaleFactor),
        field("pointSizeMinValue", &PointProperties::pointSizeMinValue),
        field("pointSizeMaxValue", &PointProperties::pointSizeMaxValue),
        field("attenuation", &PointProperties::attenuation, FieldType::SFVec3f)},
       {}, {}},
      {"ImageTexture", "texture", creator<ImageTexture>(),
       {field("url", &ImageTexture::url), field("repeatS", &ImageTexture::repeatS),
        field("repeatT", &ImageTexture::repeatT)},
       {singleNode("textureProperties", &ImageTexture::textureProperties)}, {"description"}},
      {"PixelTexture", "texture", creator<PixelTexture>(),
       {imageField(), field("repeatS", &PixelTexture::repeatS),
        field("repeatT", &PixelTexture::repeatT)},
       {singleNode("textureProperties", &PixelTexture::textureProperties)}, {"description"}},
      {"TextureProperties", "textureProperties", creator<TextureProperties>(),
       {field("borderColor", &TextureProperties::borderColor, FieldType::SFColorRGBA),
        field("borderWidth", &TextureProperties::borderWidth),
        field("anisotropicDegree", &TextureProperties::anisotropicDegree),
        field("generateMipMaps", &TextureProperties::generateMipMaps),
        field("minificationFilter", &TextureProperties::minificationFilter),
        field("magnificationFilter", &TextureProperties::magnificationFilter),
        field("boundaryModeS", &TextureProperties::boundaryModeS),
        field("boundaryModeT", &TextureProperties::boundaryModeT),
        field("boundaryModeR", &TextureProperties::boundaryModeR),
        field("textureCompression", &TextureProperties::textureCompression),
        field("texturePriority", &TextureProperties::texturePriority)},
       {}, {}},
      {"ComposedCubeMapTexture", "texture", creator<ComposedCubeMapTexture>(), {},
       {singleNode("frontTexture", &ComposedCubeMapTexture::frontTexture),
        singleNode("backTexture", &ComposedCubeMapTexture::backTexture),
        singleNode("leftTexture", &ComposedCubeMapTexture::leftTexture),
        singleNode("rightTexture", &ComposedCubeMapTexture::rightTexture),
        singleNode("topTexture", &ComposedCubeMapTexture::topTexture),
        singleNode("bottomTexture", &ComposedCubeMapTexture::bottomTexture),
        // X3D 3's names
        singleNode("front", &ComposedCubeMapTexture::frontTexture),
        singleNode("back", &ComposedCubeMapTexture::backTexture),
        singleNode("left", &ComposedCubeMapTexture::leftTexture),
        singleNode("right", &ComposedCubeMapTexture::rightTexture),
        singleNode("top", &ComposedCubeMapTexture::topTexture),
        singleNode("bottom", &ComposedCubeMapTexture::bottomTexture),
        singleNode("textureProperties", &ComposedCubeMapTexture::textureProperties)},
       {"description"}},
      {"ImageCubeMapTexture", "texture", creator<ImageCubeMapTexture>(),
       {field("url", &ImageCubeMapTexture::url)},
       {singleNode("textureProperties", &ImageCubeMapTexture::textureProperties)}, {"description"}},
      {"GeneratedCubeMapTexture", "texture", creator<GeneratedCubeMapTexture>(),
       {field("update", &GeneratedCubeMapTexture::update), field("size", &GeneratedCubeMapTexture::size)},
       {singleNode("textureProperties", &GeneratedCubeMapTexture::textureProperties)}, {"description"}},
      {"MultiTexture", "texture", creator<MultiTexture>(),
       {field("mode", &MultiTexture::mode), field("source", &MultiTexture::source),
        field("function", &MultiTexture::function),
        field("color", &MultiTexture::color, FieldType::SFColor), field("alpha", &MultiTexture::alpha)},
       {nodeList("texture", &MultiTexture::texture)}, {"description"}},
      {"MultiTextureTransform", "textureTransform", creator<MultiTextureTransform>(), {},
       {nodeList("textureTransform", &MultiTextureTransform::textureTransform)}, {}},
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
      {"TwoSidedMaterial", "material", creator<TwoSidedMaterial>(),
       {field("ambientIntensity", &Material::ambientIntensity),
        field("diffuseColor", &Material::diffuseColor, FieldType::SFColor),
        field("emissiveColor", &Material::emissiveColor, FieldType::SFColor), field("shininess", &Material::shininess),
        field("specularColor", &Material::specularColor, FieldType::SFColor),
        field("transparency", &MaterialNode::transparency),
        field("separateBackColor", &TwoSidedMaterial::separateBackColor),
        field("backAmbientIntensity", &TwoSidedMaterial::backAmbientIntensity),
        field("backDiffuseColor", &TwoSidedMaterial::backDiffuseColor, FieldType::SFColor),
        field("backEmissiveColor", &TwoSidedMaterial::backEmissiveColor, FieldType::SFColor),
        field("backShininess", &TwoSidedMaterial::backShininess),
        field("backSpecularColor", &TwoSidedMaterial::backSpecularColor, FieldType::SFColor),
        field("backTransparency", &TwoSidedMaterial::backTransparency)},
       {}, {}},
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
      {"TextureCoordinateGenerator", "texCoord", creator<TextureCoordinateGenerator>(),
       {field("mode", &TextureCoordinateGenerator::mode),
        field("parameter", &TextureCoordinateGenerator::parameter)},
       {}, {}},
      {"MultiTextureCoordinate", "texCoord", creator<MultiTextureCoordinate>(), {},
       {multiTexCoordSlot()}, {}},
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
        texCoordSlot<ElevationGrid>()},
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
        field("fieldOfView", &Viewpoint::fieldOfView), field("description", &Viewpoint::description)},
       {}, concat(kBindableEvents, {"centerOfRotation", "jump", "retainUserOffsets"})},
      {"OrthoViewpoint", "children", creator<OrthoViewpoint>(),
       {field("position", &Viewpoint::position), field("orientation", &Viewpoint::orientation),
        field("fieldOfView", &OrthoViewpoint::orthoFieldOfView), field("description", &Viewpoint::description)},
       {}, concat(kBindableEvents, {"centerOfRotation", "jump", "retainUserOffsets"})},
      {"NavigationInfo", "children", creator<NavigationInfo>(),
       {field("headlight", &NavigationInfo::headlight), field("type", &NavigationInfo::type),
        field("speed", &NavigationInfo::speed), field("avatarSize", &NavigationInfo::avatarSize),
        field("visibilityLimit", &NavigationInfo::visibilityLimit)},
       {},
       concat(kBindableEvents, {"avatarSize", "visibilityLimit", "transitionType",
                                "transitionTime", "transitionComplete"})},
      {"Background", "children", creator<Background>(),
       concat(backgroundFields(),
              {field("frontUrl", &Background::frontUrl, FieldType::MFString),
               field("backUrl", &Background::backUrl, FieldType::MFString),
               field("leftUrl", &Background::leftUrl, FieldType::MFString),
               field("rightUrl", &Background::rightUrl, FieldType::MFString),
               field("topUrl", &Background::topUrl, FieldType::MFString),
               field("bottomUrl", &Background::bottomUrl, FieldType::MFString)}),
       {}, kBindableEvents},
      {"TextureBackground", "children", creator<TextureBackground>(), backgroundFields(),
       {singleNode("frontTexture", &TextureBackground::frontTexture),
        singleNode("backTexture", &TextureBackground::backTexture),
        singleNode("leftTexture", &TextureBackground::leftTexture),
        singleNode("rightTexture", &TextureBackground::rightTexture),
        singleNode("topTexture", &TextureBackground::topTexture),
        singleNode("bottomTexture", &TextureBackground::bottomTexture)},
       kBindableEvents},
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
      {"EnvironmentLight", "children", creator<EnvironmentLight>(),
       concat(lightFields(),
              {field("origin", &EnvironmentLight::origin),
               field("rotation", &EnvironmentLight::rotation),
               field("diffuseCoefficients", &EnvironmentLight::diffuseCoefficients)}),
       {singleNode("diffuseTexture", &EnvironmentLight::diffuseTexture),
        singleNode("specularTexture", &EnvironmentLight::specularTexture)},
       {"shadowColor", "shadowMapSize"}},
      {"ClipPlane", "children", creator<ClipPlane>(),
       {field("enabled", &ClipPlane::enabled), field("plane", &ClipPlane::plane, FieldType::SFVec4f)},
       {}, {}},
  };
}

}  // namespace

const NodeType* findNodeType(std::string_view name) {
  static const std::vector<NodeType> types = [] {
    std::vector<NodeType> all = makeTypes();
    for (NodeType& t : animationTypes()) all.push_back(std::move(t));
    for (NodeType& t : eventUtilityTypes()) all.push_back(std::move(t));
    for (NodeType& t : environmentSensorTypes()) all.push_back(std::move(t));
    for (NodeType& t : scriptTypes()) all.push_back(std::move(t));
    for (NodeType& t : followerTypes()) all.push_back(std::move(t));
    for (NodeType& t : textTypes()) all.push_back(std::move(t));
    for (NodeType& t : groupingTypes()) all.push_back(std::move(t));
    for (NodeType& t : layeringTypes()) all.push_back(std::move(t));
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
      "MFString", "MFBool",  "SFDouble", "SFVec2d", "SFVec3d", "SFVec4f", "SFVec4d", "SFColorRGBA",
      "MFVec2d",  "MFVec3d", "MFVec4f"};
  return kNames[static_cast<size_t>(type)];
}

}  // namespace x3d
