#include "scene/flatten.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <unordered_map>
#include <unordered_set>

#include "scene/background_binding.h"
#include "scene/camera.h"
#include "scene/clip_planes.h"
#include "scene/environment_light.h"
#include "scene/geometry.h"
#include "scene/grouping.h"
#include "scene/layers.h"
#include "scene/materials.h"
#include "scene/navigation.h"
#include "scene/placement.h"
#include "scene/shadows.h"
#include "scene/text.h"
#include "scene/flatten_textures.h"
#include "scene/textures.h"
#include "x3d/node_types.h"
#include "x3d/nodes_flat_geometry.h"
#include "x3d/nodes_grouping.h"

namespace scene {
namespace {

// Thrown out of the traversal when a limit is reached; flatten() turns it into an error.
struct LimitExceeded {
  std::string message;
};

// Whether `node` or a node in its fields (recursively) is in `changed`.
bool touches(const x3d::Node& node, const std::unordered_set<const x3d::Node*>& changed) {
  if (changed.count(&node)) return true;
  // The node's own table entry (none for a stand-in), not one looked up by its type name: a
  // stand-in's slots are not the named type's.
  if (!node.type) return false;
  for (const x3d::SlotBinding& slot : node.type->slots)
    if (slot.nodes)
      for (const x3d::NodePtr& child : slot.nodes(node))
        if (child && touches(*child, changed)) return true;
  return false;
}

class Flattener {
 public:
  Flattener(DrawList& out, x3d::Diagnostics& diag, const FlattenOptions& options,
            const Camera& viewer, std::unordered_set<const x3d::Node*>& built)
      : out_(out), diag_(diag), cache_(options.cache), changed_(options.changed),
        maxTriangles_(options.maxTriangles), maxInstances_(options.maxInstances),
        urls_(options.urls), fonts_(options.urls), headlightOption_(options.headlight),
        viewer_(viewer), built_(built),
        textures_(out, diag, options.cache ? &options.cache->textures : nullptr, options.changed,
                  options.urls) {}

  void run(const x3d::Scene& scene) {
    sceneFile_ = scene.file;
    textures_.setSceneFile(scene.file);
    if (const x3d::LayerSet* set = sceneLayerSet(scene.roots)) return runLayers(*set, scene.roots);
    visitChildren(scene.roots, glm::mat4(1.0f), {});
  }

  const x3d::NavigationInfo* navigationInfo = nullptr;
  std::vector<uint32_t> globalLights;
  // Where each layer's LOD and Billboard see the viewer from (DrawList::layers order); none
  // given: the viewer flatten() was made with.
  std::vector<Camera> layerViewers;
  std::vector<const x3d::Node*> meshGeometry;  // parallel to out_.meshes

 private:
  [[gnu::noinline]] uint32_t addLight(const x3d::LightNode& node, const glm::mat4& worldFromLocal) {
    LightInstance light = lightInstance(node, worldFromLocal);
    // Each shadow map is 4 MiB and a layer of one image (gpu/shadow_maps.h): past the limit a
    // light lights without shadows, said once.
    if (light.shadowIntensity > 0.0f && ++shadowLights_ > kMaxShadowLights) {
      light.shadowIntensity = 0.0f;
      if (shadowLights_ == kMaxShadowLights + 1)
        diag_.warning(node.loc, "more than " + std::to_string(kMaxShadowLights) +
                                    " light instances with shadows TRUE; this one and those after "
                                    "it light without shadows");
    }
    out_.lights.push_back(light);
    return static_cast<uint32_t>(out_.lights.size() - 1);
  }

  // The first EnvironmentLight met lights the draws it reaches; any other lights nothing.
  [[gnu::noinline]] bool addEnvironmentLight(const x3d::EnvironmentLight& node, const glm::mat4& worldFromLocal) {
    if (out_.environment) {
      if (warnedOnce_.insert(&node).second)
        diag_.warning(node.loc, "vkx3d draws one <EnvironmentLight> a scene, the first; this one "
                                "lights nothing");
      return false;
    }
    out_.environment = environmentLighting(node, worldFromLocal, textures_, diag_);
    return out_.environment.has_value();
  }

  // Each layer a scene of its own (35.2): its own bound nodes, its global lights lighting it
  // alone. The active layer's bindings end in DrawList's own fields, as a scene's without
  // layers do.
  void runLayers(const x3d::LayerSet& set, const std::vector<x3d::NodePtr>& roots) {
    const LayerPlan plan = planLayers(set, diag_);
    struct Bound {
      const x3d::NavigationInfo* navigationInfo;
      std::vector<Camera> viewpoints;
      std::vector<std::string> viewpointNames;
    };
    std::vector<Bound> bound;
    for (uint32_t i = 0; i < plan.layers.size(); ++i) {
      const uint32_t k = plan.layers[i];
      if (i < layerViewers.size()) viewer_ = layerViewers[i];
      layer_ = i;
      const size_t firstDraw = out_.draws.size();
      visitChildren(layerChildren(set, k, roots), glm::mat4(1.0f), {});
      for (size_t d = firstDraw; d < out_.draws.size(); ++d)
        out_.draws[d].lights.insert(out_.draws[d].lights.end(), globalLights.begin(), globalLights.end());
      Layer layer{.index = k,
                  .camera = out_.camera,
                  .headlight = headlightOption_.value_or(navigationInfo ? navigationInfo->headlight : true),
                  .fog = out_.fog,
                  .viewport = layerViewport(k > 0 ? set.layers[k - 1].get() : nullptr),
                  .pickable = k == 0 || set.layers[k - 1]->isPickable};
      if (backgroundBound_ || k == 0) layer.background = out_.background;
      if (i != plan.active && backgroundBound_ && !out_.background.plain())
        diag_.warning(set.loc, "vkx3d draws a sky or ground gradient or a panorama in the active layer only; "
                               "layer " + std::to_string(k) + "'s Background is its first sky colour");
      out_.layers.push_back(std::move(layer));
      bound.push_back({navigationInfo, std::move(out_.viewpoints), std::move(out_.viewpointNames)});
      out_.camera = Camera{}, out_.background = Background{}, out_.fog = Fog{};
      out_.viewpoints.clear(), out_.viewpointNames.clear(), globalLights.clear();
      navigationInfo = nullptr;
      viewpointBound_ = backgroundBound_ = fogBound_ = false;
    }
    const Layer& active = out_.layers[plan.active];
    out_.camera = active.camera;
    out_.background = active.background.value_or(Background{});
    out_.fog = active.fog;
    out_.viewpoints = bound[plan.active].viewpoints;
    out_.viewpointNames = bound[plan.active].viewpointNames;
    navigationInfo = bound[plan.active].navigationInfo;
    out_.layerOrder = plan.order;
    out_.activeLayer = plan.active;
  }

  // X3D 17.2.1: a light with global FALSE lights the siblings of its parent group and their
  // descendants; a global one lights the whole scene. Scoped lights are gathered before the
  // siblings are visited, so a light's position among its siblings does not matter.
  void visitChildren(const std::vector<x3d::NodePtr>& children, const glm::mat4& worldFromLocal,
                     std::vector<uint32_t> scopedLights) {
    // Pointing device sensors among the children sense the geometry below this group (20.2.1), unless a
    // lower group has its own.
    const int32_t outerPointing = pointing_;
    for (const x3d::NodePtr& child : children) {
      if (!x3d::isPointingSensor(child->kind)) continue;
      if (pointing_ == outerPointing) {
        pointing_ = int32_t(out_.pointingGroups.size());
        out_.pointingGroups.push_back({.worldFromSensor = worldFromLocal});
      }
      out_.pointingGroups[size_t(pointing_)].sensors.push_back(child.get());
    }
    visitLightsAndChildren(children, worldFromLocal, std::move(scopedLights));
    pointing_ = outerPointing;
  }

  void visitLightsAndChildren(const std::vector<x3d::NodePtr>& children, const glm::mat4& worldFromLocal,
                              std::vector<uint32_t> scopedLights) {
    for (const x3d::NodePtr& child : children) {
      if (!x3d::isLight(child->kind)) continue;
      const auto& light = static_cast<const x3d::LightNode&>(*child);
      if (!light.on) continue;
      uint32_t index = kEnvironmentLightSlot;
      if (light.kind != x3d::NodeKind::EnvironmentLight) index = addLight(light, worldFromLocal);
      else if (!addEnvironmentLight(static_cast<const x3d::EnvironmentLight&>(light), worldFromLocal)) continue;
      (light.global ? globalLights : scopedLights).push_back(index);
    }
    // X3D 11.4.1: a ClipPlane clips its siblings and their descendants, as a scoped light
    // lights them; the planes in force are clipScope_ while the children are visited.
    const size_t outerClipPlanes = clipScope_.size();
    for (const x3d::NodePtr& child : children)
      if (child->kind == x3d::NodeKind::ClipPlane) addClipPlane(static_cast<const x3d::ClipPlane&>(*child), worldFromLocal);
    for (const x3d::NodePtr& child : children)
      if (!x3d::isLight(child->kind)) visit(*child, worldFromLocal, scopedLights);
    clipScope_.resize(outerClipPlanes);
  }

  [[gnu::noinline]] void addClipPlane(const x3d::ClipPlane& node, const glm::mat4& worldFromLocal) {
    const bool firstTime = warnedOnce_.insert(&node).second;
    if (std::optional<ClipPlaneInstance> placed =
            clipPlaneInWorld(node, worldFromLocal, clipScope_.size(), firstTime ? &diag_ : nullptr)) {
      clipScope_.push_back(static_cast<uint32_t>(out_.clipPlanes.size()));
      out_.clipPlanes.push_back(*placed);
    }
  }

  // visit() and visitChildren() recurse once per level of the graph (up to the parser's depth
  // limit), so they keep their frames small: everything that builds strings or does real work
  // is out of line. Under AddressSanitizer an inlined warning made each level kilobytes.
  void visit(const x3d::Node& node, const glm::mat4& worldFromLocal,
             const std::vector<uint32_t>& scopedLights) {
    // USE fan-out multiplies instances (30 levels of two USEs: 2^30 from 4 KB of XML).
    if (++instances_ > maxInstances_) throwTooManyInstances();
    using K = x3d::NodeKind;
    switch (node.kind) {
      case K::Transform:
      case K::CADPart: {
        const auto& t = static_cast<const x3d::Transform&>(node);
        glm::mat4 m = worldFromLocal * transformMatrix(t);
        if (!isFinite(m)) return warnInfiniteTransform(t);
        return visitChildren(t.children, m, scopedLights);
      }
      case K::Switch: {
        const auto& sw = static_cast<const x3d::Switch&>(node);
        if (int k = switchChild(sw); k >= 0) visitChildren({sw.children[k]}, worldFromLocal, scopedLights);
        return;
      }
      case K::LOD: {
        const auto& lod = static_cast<const x3d::LOD&>(node);
        out_.viewDependent = true;
        if (int k = lodLevel(lod, worldFromLocal, viewer_.position()); k >= 0)
          visitChildren({lod.children[k]}, worldFromLocal, scopedLights);
        return;
      }
      case K::Billboard: {
        const auto& bb = static_cast<const x3d::Billboard&>(node);
        out_.viewDependent = true;
        return visitChildren(bb.children, worldFromLocal * billboardRotation(bb, worldFromLocal, viewer_),
                             scopedLights);
      }
      case K::Anchor: {
        // An Anchor senses its children as a TouchSensor would (20.2.1), unless a lower group
        // has a sensor of its own.
        const int32_t outerPointing = pointing_;
        pointing_ = int32_t(out_.pointingGroups.size());
        out_.pointingGroups.push_back({.sensors = {&node}, .worldFromSensor = worldFromLocal});
        visitChildren(static_cast<const x3d::GroupingNode&>(node).children, worldFromLocal, scopedLights);
        pointing_ = outerPointing;
        return;
      }
      case K::Group: case K::StaticGroup: case K::Collision: case K::Inline: case K::Viewport:
      case K::CADAssembly: case K::CADFace: case K::CADLayer:
        return visitChildren(static_cast<const x3d::GroupingNode&>(node).children, worldFromLocal, scopedLights);
      case K::Shape:
        return addShape(static_cast<const x3d::Shape&>(node), worldFromLocal, scopedLights);
      case K::Viewpoint:
      case K::OrthoViewpoint:
        return addViewpoint(static_cast<const x3d::Viewpoint&>(node), worldFromLocal);
      case K::ProximitySensor:
      case K::VisibilitySensor:
        out_.sensesViewer = true;
        return;
      case K::NavigationInfo:
        if (!navigationInfo) navigationInfo = static_cast<const x3d::NavigationInfo*>(&node);
        return;
      case K::Background:
      case K::TextureBackground:
        if (!backgroundBound_) bindBackground(static_cast<const x3d::Background&>(node), worldFromLocal);
        return;
      case K::Fog:
        if (!fogBound_) bindFog(static_cast<const x3d::Fog&>(node), worldFromLocal);
        return;
      default:  // nothing to draw, or drawn only inside a Shape
        return;
    }
  }

  [[noreturn, gnu::noinline]] void throwTooManyInstances() const {
    throw LimitExceeded{"the scene has more than " + std::to_string(maxInstances_) +
                        " node instances (USE fan-out?); the limit is --max-instances"};
  }

  [[gnu::noinline]] void warnInfiniteTransform(const x3d::Transform& t) {
    if (warnedOnce_.insert(&t).second)
      diag_.warning(t.loc, "<Transform> makes a matrix with inf or NaN (a scale, translation "
                           "or rotation too large for float); its children are not drawn");
  }

  [[gnu::noinline]] void bindBackground(const x3d::Background& b, const glm::mat4& worldFromLocal) {
    backgroundBound_ = true;
    out_.background = boundBackground(b, worldFromLocal, textures_, diag_);
  }

  [[gnu::noinline]] void bindFog(const x3d::Fog& f, const glm::mat4& worldFromLocal) {
    fogBound_ = true;
    out_.fog = fogInWorld(f, worldFromLocal, diag_);
  }

  // The first Viewpoint is bound; all of them are listed for the window to step through.
  [[gnu::noinline]] void addViewpoint(const x3d::Viewpoint& v, const glm::mat4& worldFromLocal) {
    std::optional<Camera> camera = viewpointCamera(v, worldFromLocal, &diag_);
    if (!camera) return;
    out_.viewpoints.push_back(*camera);
    out_.viewpointNames.push_back(v.defName);
    if (!viewpointBound_) out_.camera = *camera;
    viewpointBound_ = true;
  }

  [[gnu::noinline]] void addShape(const x3d::Shape& shape, const glm::mat4& worldFromLocal,
                const std::vector<uint32_t>& scopedLights) {
    if (!shape.geometry) return;
    const bool textured = shape.appearance && samplesTextures(*shape.appearance);
    Draw draw{.mesh = meshFor(*shape.geometry, textured),
              .worldFromLocal = worldFromLocal,
              .solid = shape.geometry->solid,
              .lights = scopedLights,
              .clipPlanes = clipScope_,
              .castShadow = shape.castShadow,
              .pointing = pointing_};
    draw.texGen = textureGenerationOf(*shape.geometry);
    const Mesh& mesh = out_.meshes[draw.mesh];
    if (mesh.vertices.empty()) return;
    if (!finiteInWorld(mesh.bounds, worldFromLocal)) {
      if (warnedOnce_.insert(&shape).second)
        diag_.warning(shape.loc, "<Shape> has points that become inf or NaN in world space "
                                 "(coordinates or scales too large for float); not drawn");
      return;
    }
    triangles_ += mesh.primitiveCount();
    if (triangles_ > maxTriangles_)
      throw LimitExceeded{"the scene has more than " + std::to_string(maxTriangles_) +
                          " triangles, lines and points counting every USE; the limit is "
                          "--max-triangles"};
    const x3d::Appearance* appearance = shape.appearance.get();
    DrawOrigin origin{.def = shape.defName.empty() ? shape.geometry->defName : shape.defName,
                      .nodeType = std::string(shape.geometry->typeName),
                      .loc = shape.loc};
    // X3D 4 backMaterial: a solid FALSE shape is drawn twice, its front faces with `material`
    // and its back faces with `backMaterial` (X_ITE does the same in one pass).
    std::shared_ptr<x3d::MaterialNode> backMaterial =
        !appearance                ? nullptr
        : appearance->backMaterial ? appearance->backMaterial
                                   : twoSidedBackMaterial(appearance->material.get());
    if (backMaterial && !draw.solid && mesh.topology == Topology::Triangles) {
      Draw back = draw;
      x3d::Appearance backAppearance = *appearance;
      backAppearance.material = backMaterial;
      addAppearance(backAppearance, *shape.geometry, back);
      back.backFacesOnly = true;
      draw.solid = true;
      addAppearance(*appearance, *shape.geometry, draw);
      pushDraw(std::move(draw), mesh, origin);
      pushDraw(std::move(back), mesh, origin);
      return;
    }
    if (appearance) addAppearance(*appearance, *shape.geometry, draw);
    pushDraw(std::move(draw), mesh, std::move(origin));
  }

  // The texCoord field's TextureCoordinateGenerator, if any; a mode vkx3d does not make is one
  // warning per node, and the mesh's own coordinates are used.
  TextureGeneration textureGenerationOf(const x3d::Node& geometry) {
    const x3d::TextureCoordinateGenerator* generator = nullptr;
    if (x3d::isComposedGeometry(geometry.kind))
      generator = static_cast<const x3d::ComposedGeometryNode&>(geometry).texCoordGenerator.get();
    else if (geometry.kind == x3d::NodeKind::ElevationGrid)
      generator = static_cast<const x3d::ElevationGrid&>(geometry).texCoordGenerator.get();
    if (!generator) return TextureGeneration::None;
    std::optional<TextureGeneration> mode = textureGenerationNamed(generator->mode);
    if (!mode) warnUnknownGenerator(*generator);
    return mode.value_or(TextureGeneration::None);
  }

  void warnUnknownGenerator(const x3d::TextureCoordinateGenerator& generator) {
    if (warnedOnce_.insert(&generator).second)
      diag_.warning(generator.loc, "<TextureCoordinateGenerator> mode '" + generator.mode +
                                       "' is not supported (SPHERE, SPHERE-LOCAL, CAMERASPACENORMAL, "
                                       "CAMERASPACEPOSITION, CAMERASPACEREFLECTIONVECTOR, COORD, "
                                       "COORD-EYE, WORLDSPACENORMAL and WORLDSPACEREFLECTIONVECTOR "
                                       "are); the geometry's own texture coordinates are used");
  }

  // A MultiTexture's stages, their transforms and texture coordinates (multi_texture.h).
  void addMultiTexture(const x3d::MultiTexture& node, const x3d::Appearance& appearance,
                       const x3d::GeometryNode& geometry, Draw& draw) {
    x3d::Diagnostics quiet;  // the node's warnings, once
    x3d::Diagnostics& diag = warnedOnce_.insert(&node).second ? diag_ : quiet;
    MultiTextureParams params = multiTextureParams(
        node, [&](const x3d::Texture2DNode& t) { return textures_.textureFor(t); }, diag);
    setStageTransforms(params, appearance);
    const bool anotherSet = setStageCoordinates(params, geometry);
    if (const x3d::MultiTextureCoordinate* coordinates = multiTexCoordOf(geometry)) {
      for (const x3d::NodePtr& entry : coordinates->texCoord)
        if (entry && entry->kind == x3d::NodeKind::TextureCoordinateGenerator) {
          const auto& generator = static_cast<const x3d::TextureCoordinateGenerator&>(*entry);
          if (!textureGenerationNamed(generator.mode)) warnUnknownGenerator(generator);
        }
      if (anotherSet && warnedOnce_.insert(coordinates).second)
        diag_.warning(coordinates->loc, "<MultiTextureCoordinate> holds more than one "
                                        "TextureCoordinate; vkx3d keeps one set per geometry, so "
                                        "every stage reads the first one");
    }
    draw.multiTexture = std::move(params);
  }

  void pushDraw(Draw draw, const Mesh& mesh, DrawOrigin origin) {
    bool textureAlpha = draw.texture >= 0 && out_.textures[draw.texture].translucent;
    // X_ITE's rule: a MultiTexture is translucent when one of its textures is; the alpha of
    // an opaque one's stages (a FACTOR alpha, an ADD past 1) is not drawn (gpu_scene.cpp).
    if (draw.multiTexture)
      for (const TextureStage& stage : draw.multiTexture->stages)
        textureAlpha |= stage.texture >= 0 && out_.textures[stage.texture].translucent;
    bool translucent = (draw.material && draw.material->transparency > 0.0f) || textureAlpha ||
                       mesh.hasColorAlpha;
    draw.transparent = draw.alphaMode == AlphaMode::Blend ||
                       (draw.alphaMode == AlphaMode::Auto && translucent);
    draw.layer = layer_;
    out_.draws.push_back(std::move(draw));
    out_.origins.push_back(std::move(origin));
  }

  // The material, its textures and the alpha mode (materials.h).
  [[gnu::noinline]] void addAppearance(const x3d::Appearance& appearance,
                                       const x3d::GeometryNode& geometry, Draw& draw) {
    draw.material = materialParams(appearance, diag_);
    AppearanceTextures textures = appearanceTextures(appearance);
    if (textures.multi) addMultiTexture(*textures.multi, appearance, geometry, draw);
    if (textures.cube || textures.surface) {
      draw.texture = textures.cube ? textures_.textureFor(*textures.cube, draw.worldFromLocal)
                                   : textures_.textureFor(*textures.surface);
      if (draw.texture >= 0)
        // 17.2.2: X3D 4 multiplies diffuseColor by an RGB(A) texture, X3D 3 and VRML 97
        // replace it (the version of the file the Appearance is in).
        draw.textureModulates = textures.surfaceFromMaterial || appearance.version >= 40 ||
                                out_.textures[draw.texture].channels <= 2 ||
                                (draw.material && draw.material->model != MaterialModel::Phong);
    }
    if (textures.emissive) draw.emissiveTexture = textures_.textureFor(*textures.emissive);
    if (textures.metallicRoughness)
      draw.metallicRoughnessTexture = textures_.textureFor(*textures.metallicRoughness);
    if (textures.normal) draw.normalTexture = textures_.textureFor(*textures.normal);
    if (textures.occlusion) draw.occlusionTexture = textures_.textureFor(*textures.occlusion);
    if (appearance.textureTransform)
      draw.textureFromLocalTexCoord = textureMatrix(*appearance.textureTransform);
    draw.alphaMode = alphaMode(appearance, diag_);
    draw.alphaCutoff = appearance.alphaCutoff;
    if (const x3d::PointProperties* points = appearance.pointProperties.get()) {
      // As X_ITE reads them: no negative size or attenuation term.
      draw.pointSize = Draw::PointSize{.scaleFactor = std::max(points->pointSizeScaleFactor, 0.0f),
                                       .minValue = std::max(points->pointSizeMinValue, 0.0f),
                                       .maxValue = std::max(points->pointSizeMaxValue, 0.0f),
                                       .attenuation = glm::max(points->attenuation, glm::vec3(0.0f))};
    }
    if (const x3d::LineProperties* lines = appearance.lineProperties.get(); lines && lines->applied) {
      // X_ITE: max(1, linewidthScaleFactor) pixels (its ContentScale is 1 here).
      draw.lineWidth = std::max(1.0f, lines->linewidthScaleFactor);
      if (lines->linetype != 1 && warnedOnce_.insert(lines).second)
        diag_.warning(lines->loc, "<LineProperties> linetype " + std::to_string(lines->linetype) +
                                      " is not supported; the lines are drawn solid (linetype 1)");
    }
  }

  // The mesh of `geometry`: built once per flatten, or taken from the cache. Only textured
  // draws need texture coordinates; a mesh built without them for an untextured draw is built
  // again with them when a textured draw of the same geometry comes (quietly: its warnings were
  // given the first time).
  uint32_t meshFor(const x3d::GeometryNode& geometry, bool textured) {
    auto [it, inserted] = meshOfGeometry_.try_emplace(&geometry, 0);
    if (!inserted) {
      if (textured && out_.meshes[it->second].texCoordsOmitted) {
        out_.meshes[it->second] = buildQuietly(geometry);
        if (cache_) {
          cache_->meshes.insert_or_assign(&geometry, out_.meshes[it->second]);
          built_.insert(&geometry);
        }
      }
      return it->second;
    }
    it->second = static_cast<uint32_t>(out_.meshes.size());
    if (!cache_) {
      out_.meshes.push_back(build(geometry, textured, diag_));
      return it->second;
    }
    auto cached = cache_->meshes.find(&geometry);
    // `built_` spans both passes of one flatten(): a mesh built in the first is not stale.
    if (cached == cache_->meshes.end() ||
        (changed_ && !built_.count(&geometry) && touches(geometry, *changed_))) {
      cached = cache_->meshes.insert_or_assign(&geometry, build(geometry, textured, diag_)).first;
      built_.insert(&geometry);
    } else if (textured && cached->second.texCoordsOmitted) {
      cached = cache_->meshes.insert_or_assign(&geometry, buildQuietly(geometry)).first;
      built_.insert(&geometry);
    }
    out_.meshes.push_back(cached->second);
    meshGeometry.push_back(&geometry);
    return it->second;
  }

  // Text needs fonts (loaded once per flatten, glyphs shared by every Text); the rest is
  // geometry.cpp's.
  Mesh build(const x3d::GeometryNode& geometry, bool textured, x3d::Diagnostics& diag) {
    if (geometry.kind == x3d::NodeKind::Text)
      return textMesh(static_cast<const x3d::Text&>(geometry), fonts_, fileOf(geometry), diag, maxTriangles_);
    return buildMesh(geometry, diag, {.texCoords = textured});
  }
  Mesh buildQuietly(const x3d::GeometryNode& geometry) {
    x3d::Diagnostics again;
    return build(geometry, true, again);
  }

  DrawList& out_;
  x3d::Diagnostics& diag_;
  // The file a node was read from (an Inline's or an ExternProto's own), which its urls are
  // relative to.
  const std::string& fileOf(const x3d::Node& node) const {
    return node.loc.file.empty() ? sceneFile_ : node.loc.file;
  }
  std::string sceneFile_;
  int32_t pointing_ = -1;  // the pointing group of the Shapes visited now
  uint32_t layer_ = 0;     // into DrawList::layers: the layer visited now
  bool viewpointBound_ = false, backgroundBound_ = false, fogBound_ = false;
  std::unordered_map<const x3d::GeometryNode*, uint32_t> meshOfGeometry_;
  FlattenCache* cache_;
  const std::unordered_set<const x3d::Node*>* changed_;
  uint64_t maxTriangles_, maxInstances_;
  uint64_t triangles_ = 0, instances_ = 0;
  uint32_t shadowLights_ = 0;  // light instances with shadows so far
  // One warning per node: a Transform or Shape out of float's range, a generator's mode.
  std::unordered_set<const x3d::Node*> warnedOnce_;
  const base::UrlResolver& urls_;
  Fonts fonts_;
  std::optional<bool> headlightOption_;  // FlattenOptions::headlight
  Camera viewer_;
  std::unordered_set<const x3d::Node*>& built_;  // geometry whose mesh this flatten() built
  TextureGatherer textures_;
  std::vector<uint32_t> clipScope_;  // the ClipPlanes (into DrawList::clipPlanes) in force
};

}  // namespace

DrawList flatten(const x3d::Scene& scene, const FlattenOptions& options,
                 x3d::Diagnostics& diagnostics) {
  std::unordered_set<const x3d::Node*> built;
  const Camera guess = options.viewer.value_or(Camera{});
  DrawList out;
  std::optional<Flattener> flattener;
  try {
    flattener.emplace(out, diagnostics, options, guess, built);
    flattener->run(scene);
    // LOD and Billboard met before the Viewpoint that binds saw the default camera: once
    // the bound camera is known, a view-dependent list is made again for it. Its warnings
    // were all given by the first pass.
    // A layer's LOD and Billboard see that layer's camera; the active layer's is the viewer's
    // when one is given.
    const bool layered = !out.layers.empty();
    if (out.viewDependent && (layered || (!options.viewer && out.camera.worldFromView != guess.worldFromView))) {
      const Camera bound = out.camera;
      std::vector<Camera> layerViewers;
      for (uint32_t i = 0; i < out.layers.size(); ++i)
        layerViewers.push_back(i == out.activeLayer && options.viewer ? *options.viewer : out.layers[i].camera);
      x3d::Diagnostics again;
      out = DrawList{};
      flattener.emplace(out, again, options, bound, built);
      flattener->layerViewers = std::move(layerViewers);
      flattener->run(scene);
      for (const x3d::Diagnostic& d : again.items)
        if (d.severity == x3d::Severity::Error) diagnostics.items.push_back(d);
    }
  } catch (const LimitExceeded& e) {
    diagnostics.error({scene.file, 0}, e.message);
    return DrawList{};
  }
  if (FlattenCache* cache = options.cache) {
    cache->rebuilt.clear();
    const std::vector<const x3d::Node*>& now = flattener->meshGeometry;
    for (uint32_t i = 0; i < now.size(); ++i)
      if (built.count(now[i]) || i >= cache->meshGeometry.size() || cache->meshGeometry[i] != now[i])
        cache->rebuilt.push_back(i);
    cache->meshGeometry = now;
  }

  out.headlight = options.headlight.value_or(
      flattener->navigationInfo ? flattener->navigationInfo->headlight : true);
  if (const x3d::NavigationInfo* info = flattener->navigationInfo) {
    out.navigation = navigationType(info->type);
    out.navigationSpeed = info->speed;
    // X3D 23.4.4; X_ITE does the same. A model a centimetre across is clipped away by the
    // default near plane (0.125 m) unless its NavigationInfo says how small the avatar is.
    if (!info->avatarSize.empty() && info->avatarSize[0] > 0.0f) out.camera.zNear = info->avatarSize[0] / 2.0f;
    if (info->visibilityLimit > 0.0f) out.camera.zFar = std::max(info->visibilityLimit, out.camera.zNear * 2.0f);
  }
  for (Draw& draw : out.draws)
    draw.lights.insert(draw.lights.end(), flattener->globalLights.begin(),
                       flattener->globalLights.end());
  takeEnvironmentLight(out.draws);
  if (options.viewAll || (scene.frameByBounds && out.viewpoints.empty()))
    if (std::optional<Bounds> box = drawBounds(out)) out.camera = framedToBounds(out.camera, *box);
  return out;
}

}  // namespace scene
