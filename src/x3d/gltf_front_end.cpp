#include "x3d/gltf_front_end.h"

#include "x3d/tiny_gltf.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <map>
#include <set>
#include <vector>

#include "x3d/front_end.h"
#include "x3d/gltf_accessors.h"
#include "x3d/gltf_animations.h"
#include "x3d/gltf_decompress.h"
#include "x3d/gltf_materials.h"
#include "x3d/gltf_scenes.h"
#include "x3d/gltf_tree.h"

namespace x3d::detail {
namespace {

using syntax::Element;
using gltf::numbers;

// --- tinygltf's callbacks: every file it reads goes through the UrlResolver ------------------

struct FileAccess {
  const base::UrlResolver* urls;
  std::string namingFile;
  gltf::DecodedBuffers decoded;  // what gltf_decompress.cpp decoded, by the uris it gave them
};

constexpr uintmax_t kMaxExternalFile = uintmax_t(1) << 30;  // as for scene files

// A file outside --root "exists" here, so that readWholeFile says why it is not read.
bool fileExists(const std::string& path, void* user) {
  const auto& access = *static_cast<const FileAccess*>(user);
  if (access.decoded.count(path)) return true;
  base::ResolvedUrl resolved = access.urls->resolvePath(path, access.namingFile);
  std::error_code ec;
  return (resolved.ok() || resolved.kind == base::ResolvedUrl::Kind::Outside) &&
         std::filesystem::exists(resolved.path.empty() ? path : resolved.path, ec);
}

std::string expandFilePath(const std::string& path, void*) { return path; }  // no ~ or $VAR

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  const auto& access = *static_cast<const FileAccess*>(user);
  if (auto decoded = access.decoded.find(path); decoded != access.decoded.end()) {
    *out = decoded->second;
    return true;
  }
  base::ResolvedUrl resolved = access.urls->resolvePath(path, access.namingFile);
  if (!resolved.ok()) {
    *err += "'" + path + "': " + resolved.why(access.urls->rootShown()) + "\n";
    return false;
  }
  std::error_code ec;
  uintmax_t size = std::filesystem::file_size(resolved.path, ec);
  if (ec || !std::filesystem::is_regular_file(resolved.path, ec) || size > kMaxExternalFile) {
    *err += "'" + path + "': " + (ec ? "cannot be read" : "not a regular file of at most 1 GiB") + "\n";
    return false;
  }
  std::ifstream in(resolved.path, std::ios::binary);
  out->resize(size_t(size));
  if (!in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
    *err += "'" + path + "': cannot be read\n";
    return false;
  }
  return true;
}

bool writeWholeFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// Images are kept as their file's bytes: ImageTexture decodes them (with its colour
// management and its messages) when a texture is drawn, as it does any other texture.
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

// --- the mapping ---------------------------------------------------------------------------

class GltfMapper {
 public:
  GltfMapper(const tinygltf::Model& model, const std::string& file, Diagnostics& diagnostics, gltf::TreeWriter& tree)
      : model_(model), file_(file), diag_(diagnostics), tree_(tree) {}

  Element document() {
    Element x3d = element("X3D");
    set(x3d, "profile", "Full");
    set(x3d, "version", "4.0");
    Element scene = element("Scene");
    animated_ = gltf::animatedNodes(model_);
    weightsAnimated_ = gltf::meshesWithAnimatedWeights(model_);
    addScenes(scene);
    gltf::addAnimations(model_, tree_, nodeDefs_, morphs_, scene);
    // Every named node is EXPORTed by its DEF name, so that a scene Inlining the model can
    // IMPORT it and route to it (as X_ITE lets content reach glTF nodes by name).
    for (const auto& [index, def] : nodeDefs_) {
      if (model_.nodes[size_t(index)].name.empty()) continue;  // a name of ours, for a ROUTE
      Element exported = element("EXPORT");
      set(exported, "localDEF", def);
      set(exported, "AS", def);
      scene.children.push_back(std::move(exported));
    }
    x3d.children.push_back(std::move(scene));
    return x3d;
  }
  // Whether document() placed a glTF camera (else the model asks to be framed).
  bool wroteCamera() const { return wroteCamera_; }

 private:
  Element element(const char* name) const { return tree_.element(name); }
  void set(Element& e, const char* name, std::string value) { tree_.set(e, name, std::move(value)); }
  void warn(const std::string& path, const std::string& message) { tree_.warn(path, message); }
  std::string defName(const std::string& name) { return tree_.defName(name); }
  std::string sharedDefName(const std::string& name, const std::string& fallback) {
    return tree_.defNameOr(name, fallback);
  }
  void noteOnce(const std::string& topic, const std::string& path, const std::string& message) {
    tree_.warnOnce(topic, path, message);
  }

  // glTF 3.5: the scene drawn is `scene`, else scene 0. One scene's nodes are the X3D scene's
  // roots. Several scenes are the choices of a Switch, whichChoice the one drawn, DEF and
  // EXPORTed as "Scenes" (as X_ITE maps them), so that content Inlining the model can IMPORT
  // it and show another scene; each choice is a Group named by its scene (or Scene0, Scene1...).
  // A node in more than one scene is USEd by the later ones. Without scenes: every node that is
  // no other node's child.
  void addScenes(Element& scene) {
    if (model_.scenes.size() <= 1) {
      for (int node : model_.scenes.empty() ? gltf::parentlessNodes(model_) : model_.scenes[0].nodes)
        if (std::optional<Element> t = transform(node, 0)) scene.children.push_back(std::move(*t));
      return;
    }
    const size_t chosen = gltf::drawnScene(model_);
    inSeveralScenes_ = gltf::nodesInSeveralScenes(model_);
    placedIn_.assign(model_.nodes.size(), -1);
    Element choices = element("Switch");
    const std::string switchDef = defName("Scenes");
    set(choices, "DEF", switchDef);
    set(choices, "whichChoice", std::to_string(chosen));
    for (size_t i = 0; i < model_.scenes.size(); ++i) {
      const tinygltf::Scene& s = model_.scenes[i];
      scene_ = int(i);
      Element group = element("Group");
      set(group, "DEF", sharedDefName(s.name, "Scene" + std::to_string(i)));
      for (int node : s.nodes)
        if (std::optional<Element> t = transform(node, 0)) group.children.push_back(std::move(*t));
      choices.children.push_back(std::move(group));
    }
    scene.children.push_back(std::move(choices));
    // Only a camera of the scene drawn is bound; without one, the model is framed by its bounds.
    wroteCamera_ = gltf::holdsACamera(model_, model_.scenes[chosen]);
    Element exported = element("EXPORT");
    set(exported, "localDEF", switchDef);
    set(exported, "AS", switchDef);
    scene.children.push_back(std::move(exported));
  }

  std::optional<Element> transform(int index, int depth) {
    const std::string path = "nodes[" + std::to_string(index) + "]";
    if (index < 0 || size_t(index) >= model_.nodes.size()) {
      warn(path, "no such node; left out");
      return std::nullopt;
    }
    // glTF 3.5.1: the nodes form disjoint trees; a node reached twice or a cycle is an error.
    if (!visited_.insert(index).second) {
      const bool earlierScene = !placedIn_.empty() && placedIn_[size_t(index)] < scene_;
      if (earlierScene && nodeDefs_.count(index)) {  // a node an earlier scene placed
        Element use = element("Transform");
        set(use, "USE", nodeDefs_.at(index));
        return use;
      }
      warn(path, "is a child of more than one node, or of itself (glTF nodes form trees); left out here");
      return std::nullopt;
    }
    if (!placedIn_.empty()) placedIn_[size_t(index)] = scene_;
    if (depth >= kMaxNodeNesting) {
      warn(path, "is nested deeper than " + std::to_string(kMaxNodeNesting) + " levels; left out");
      return std::nullopt;
    }
    const tinygltf::Node& node = model_.nodes[size_t(index)];
    Element t = element("Transform");
    // An animated node is routed to and a node in several scenes is USEd, so they need a name
    // even when glTF gives them none.
    const bool needsName = animated_.count(index) || inSeveralScenes_.count(index);
    std::string def = needsName ? sharedDefName(node.name, "Node" + std::to_string(index + 1)) : defName(node.name);
    if (!def.empty()) {
      set(t, "DEF", def);
      nodeDefs_[index] = def;
    }
    setPlacement(t, node, path);
    if (node.camera >= 0) addCamera(t, node.camera);
    addLight(t, node, path);
    for (int child : node.children)
      if (std::optional<Element> c = transform(child, depth + 1)) t.children.push_back(std::move(*c));
    if (node.mesh >= 0) addMesh(t, node.mesh);
    if (node.skin >= 0) noteOnce("skins", path, "is skinned; drawn in its bind pose (skins are not read yet)");
    return t;
  }

  void setPlacement(Element& t, const tinygltf::Node& node, const std::string& path) {
    glm::dvec3 translation(0.0), scale(1.0);
    glm::dquat rotation(1.0, 0.0, 0.0, 0.0);
    if (node.matrix.size() == 16) {
      glm::dmat4 m = glm::make_mat4(node.matrix.data());  // column-major, as glTF stores it
      glm::dvec3 skew;
      glm::dvec4 perspective;
      if (!glm::decompose(m, scale, rotation, translation, skew, perspective)) {
        warn(path, "its matrix cannot be decomposed into translation, rotation and scale; left at identity");
        return;
      }
    } else {
      if (node.translation.size() == 3) translation = glm::make_vec3(node.translation.data());
      if (node.scale.size() == 3) scale = glm::make_vec3(node.scale.data());
      if (node.rotation.size() == 4)  // glTF's order is x y z w
        rotation = glm::normalize(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    }
    if (translation != glm::dvec3(0.0)) set(t, "translation", numbers({translation.x, translation.y, translation.z}));
    if (scale != glm::dvec3(1.0)) set(t, "scale", numbers({scale.x, scale.y, scale.z}));
    if (std::abs(rotation.w) < 1.0) {
      const double angle = 2.0 * std::acos(std::clamp(rotation.w, -1.0, 1.0));
      glm::dvec3 axis(rotation.x, rotation.y, rotation.z);
      if (glm::length(axis) > 1e-12) {
        axis = glm::normalize(axis);
        set(t, "rotation", numbers({axis.x, axis.y, axis.z, angle}));
      }
    }
  }

  void addCamera(Element& parent, int index) {
    const std::string path = "cameras[" + std::to_string(index) + "]";
    if (size_t(index) >= model_.cameras.size()) return warn(path, "no such camera; left out");
    const tinygltf::Camera& camera = model_.cameras[size_t(index)];
    const bool ortho = camera.type == "orthographic";
    Element v = element(ortho ? "OrthoViewpoint" : "Viewpoint");
    if (std::string def = defName(camera.name); !def.empty()) set(v, "DEF", def);
    std::string description = camera.name.empty() ? "Viewpoint " + std::to_string(index + 1) : camera.name;
    set(v, "description", description);
    set(v, "position", "0 0 0");
    if (ortho) {
      const auto& o = camera.orthographic;
      set(v, "fieldOfView", numbers({-o.xmag, -o.ymag, o.xmag, o.ymag}));
    } else if (camera.perspective.yfov > 0) {
      set(v, "fieldOfView", numbers({camera.perspective.yfov}));
    }
    parent.children.push_back(std::move(v));
    wroteCamera_ = true;
  }

  void addLight(Element& parent, const tinygltf::Node& node, const std::string& path) {
    auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext == node.extensions.end() || !ext->second.Has("light")) return;
    const int index = ext->second.Get("light").GetNumberAsInt();
    if (index < 0 || size_t(index) >= model_.lights.size()) return warn(path, "names light " + std::to_string(index) + ", which does not exist");
    const tinygltf::Light& light = model_.lights[size_t(index)];
    const char* type = light.type == "directional" ? "DirectionalLight"
                       : light.type == "point"     ? "PointLight"
                       : light.type == "spot"      ? "SpotLight"
                                                   : nullptr;
    if (!type) return warn(path, "light type '" + light.type + "' is not one of KHR_lights_punctual's");
    Element l = element(type);
    if (std::string def = defName(light.name); !def.empty()) set(l, "DEF", def);
    if (light.color.size() == 3) set(l, "color", numbers(light.color));
    set(l, "intensity", numbers({light.intensity}));
    set(l, "global", "TRUE");  // glTF lights light the whole scene
    if (light.type != "directional") {
      // glTF's falloff is 1/d^2 windowed by range (KHR_lights_punctual), which is what the
      // physical model already does with radius (scene/lighting.h: physicalFalloff); an X3D
      // attenuation of 0 0 1 on top (X_ITE's mapping) would make it 1/d^4. No range is an
      // unbounded one: a radius no scene reaches (a radius of -1, X_ITE's, would light nothing).
      set(l, "attenuation", "1 0 0");
      set(l, "radius", light.range > 0 ? numbers({light.range}) : "1e30");
    }
    if (light.type == "spot") {
      set(l, "beamWidth", numbers({light.spot.innerConeAngle}));
      set(l, "cutOffAngle", numbers({light.spot.outerConeAngle}));
    }
    parent.children.push_back(std::move(l));
  }

  // A mesh's primitives as Shapes, each DEF'd the first time so that another node using the
  // same mesh USEs them (glTF instancing, shared as X3D shares nodes).
  void addMesh(Element& parent, int index) {
    const std::string path = "meshes[" + std::to_string(index) + "]";
    if (size_t(index) >= model_.meshes.size()) return warn(path, "no such mesh; left out");
    auto done = meshShapes_.find(index);
    if (done != meshShapes_.end()) {
      for (const std::string& def : done->second) {
        Element use = element("Shape");
        set(use, "USE", def);
        parent.children.push_back(std::move(use));
      }
      return;
    }
    const tinygltf::Mesh& mesh = model_.meshes[size_t(index)];
    std::vector<std::string>& defs = meshShapes_[index];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string primitivePath = path + ".primitives[" + std::to_string(p) + "]";
      std::optional<Element> shape = this->shape(mesh.primitives[p], mesh, index, primitivePath);
      if (!shape) continue;
      std::string def = sharedDefName(mesh.name, "Mesh" + std::to_string(index + 1));
      set(*shape, "DEF", def);
      defs.push_back(def);
      parent.children.push_back(std::move(*shape));
    }
  }

  const tinygltf::Material* materialOf(const tinygltf::Primitive& primitive) const {
    return primitive.material >= 0 && size_t(primitive.material) < model_.materials.size()
               ? &model_.materials[size_t(primitive.material)]
               : nullptr;
  }

  std::optional<std::vector<float>> attribute(const tinygltf::Primitive& primitive, const char* name, int components,
                                              const std::string& path) {
    auto it = primitive.attributes.find(name);
    if (it == primitive.attributes.end()) return std::nullopt;
    std::string why;
    std::optional<std::vector<float>> values = gltf::readFloats(model_, it->second, components, &why);
    if (!values) warn(path + ".attributes." + name, why + "; not used");
    return values;
  }

  // Reads each morph target's displacements of `name` (POSITION or NORMAL), as many as
  // `base` has; a target without them displaces nothing (an empty entry).
  std::vector<std::vector<float>> morphDeltas(const tinygltf::Primitive& primitive, const char* name, size_t size,
                                              const std::string& path) {
    std::vector<std::vector<float>> deltas;
    for (size_t t = 0; t < primitive.targets.size(); ++t) {
      auto it = primitive.targets[t].find(name);
      std::vector<float>& delta = deltas.emplace_back();
      if (it == primitive.targets[t].end()) continue;
      std::string why;
      std::optional<std::vector<float>> read = gltf::readFloats(model_, it->second, 3, &why);
      const std::string where = path + ".targets[" + std::to_string(t) + "]." + name;
      if (!read) warn(where, why + "; not used");
      else if (read->size() != size) warn(where, "has " + std::to_string(read->size() / 3) + " elements, not one per vertex; not used");
      else delta = std::move(*read);
    }
    return deltas;
  }

  std::optional<Element> shape(const tinygltf::Primitive& primitive, const tinygltf::Mesh& mesh, int meshIndex,
                               const std::string& path) {
    std::optional<std::vector<float>> positions = attribute(primitive, "POSITION", 3, path);
    if (!positions) {
      if (!primitive.attributes.count("POSITION")) warn(path, "has no POSITION; left out");
      return std::nullopt;
    }
    const size_t vertexCount = positions->size() / 3;
    std::vector<uint32_t> index;
    const bool indexed = primitive.indices >= 0;
    if (indexed) {
      std::string why;
      std::optional<std::vector<uint32_t>> read = gltf::readIndices(model_, primitive.indices, vertexCount, &why);
      if (!read) {
        warn(path + ".indices", why + "; the primitive is left out");
        return std::nullopt;
      }
      index = std::move(*read);
    }
    const tinygltf::Material* material = materialOf(primitive);
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;

    Element shape = element("Shape");
    shape.children.push_back(materials_.appearance(primitive.material));
    Element geometry = element("IndexedTriangleSet");
    // The vertex order as X3D indices (the count fits: a vertex takes 12 bytes of a file of
    // at most 1 GiB).
    auto order = [&] {
      std::vector<int32_t> all(indexed ? index.size() : vertexCount);
      for (size_t i = 0; i < all.size(); ++i) all[i] = int32_t(indexed ? index[i] : i);
      return all;
    };
    switch (mode) {
      case TINYGLTF_MODE_POINTS: geometry.name = "PointSet"; break;
      case TINYGLTF_MODE_LINE: {  // pairs
        geometry.name = "IndexedLineSet";
        std::vector<int32_t> all = order(), lines;
        lines.reserve(all.size() / 2 * 3);
        for (size_t i = 0; i + 1 < all.size(); i += 2) lines.insert(lines.end(), {all[i], all[i + 1], -1});
        tree_.setInts(geometry, "coordIndex", std::move(lines));
        break;
      }
      case TINYGLTF_MODE_LINE_LOOP:  // one polyline, back to its start
      case TINYGLTF_MODE_LINE_STRIP: {
        geometry.name = "IndexedLineSet";
        std::vector<int32_t> line = order();
        if (mode == TINYGLTF_MODE_LINE_LOOP && !line.empty()) line.push_back(line.front());
        line.push_back(-1);
        tree_.setInts(geometry, "coordIndex", std::move(line));
        break;
      }
      case TINYGLTF_MODE_TRIANGLES:
      case TINYGLTF_MODE_TRIANGLE_STRIP:
      case TINYGLTF_MODE_TRIANGLE_FAN: {
        static const char* const kIndexed[] = {"IndexedTriangleSet", "IndexedTriangleStripSet", "IndexedTriangleFanSet"};
        static const char* const kPlain[] = {"TriangleSet", "TriangleStripSet", "TriangleFanSet"};
        const int k = mode - TINYGLTF_MODE_TRIANGLES;
        geometry.name = indexed ? kIndexed[k] : kPlain[k];
        if (indexed) tree_.setInts(geometry, "index", order());
        if (!indexed && k == 1) set(geometry, "stripCount", std::to_string(vertexCount));
        if (!indexed && k == 2) set(geometry, "fanCount", std::to_string(vertexCount));
        set(geometry, "solid", material && material->doubleSided ? "FALSE" : "TRUE");
        break;
      }
      default:
        warn(path, "mode " + std::to_string(mode) + " is not one of glTF's (0 to 6); left out");
        return std::nullopt;
    }
    const bool triangles = mode >= TINYGLTF_MODE_TRIANGLES;
    // A PointSet has no index: its attributes are taken through the indices here.
    auto perPoint = [&](std::vector<float> values, int components) {
      if (mode != TINYGLTF_MODE_POINTS || !indexed) return values;
      std::vector<float> out;
      out.reserve(index.size() * size_t(components));
      for (uint32_t i : index)
        out.insert(out.end(), values.begin() + i * components, values.begin() + (i + 1) * components);
      return out;
    };
    auto checkCount = [&](const std::optional<std::vector<float>>& values, int components, const char* name) {
      if (values && values->size() != vertexCount * size_t(components)) {
        warn(path + ".attributes." + name, "has " + std::to_string(values->size() / size_t(components)) +
                                               " elements, POSITION " + std::to_string(vertexCount) + "; not used");
        return false;
      }
      return values.has_value();
    };

    std::optional<std::vector<float>> normals = attribute(primitive, "NORMAL", 3, path);
    const bool hasNormals = checkCount(normals, 3, "NORMAL") && mode != TINYGLTF_MODE_POINTS;
    // Morph targets (glTF 3.7.2.2): the mesh's weights applied here; where an animation
    // changes them, the unweighted values and the displacements go to it (gltf_animations).
    std::string coordinateDef, normalDef;
    if (!primitive.targets.empty() && mode == TINYGLTF_MODE_POINTS) {
      noteOnce("morph points", path, "morphs points, which vkx3d does not read; drawn without the targets");
    } else if (!primitive.targets.empty()) {
      gltf::Morph morph;
      morph.positionDeltas = morphDeltas(primitive, "POSITION", positions->size(), path);
      if (hasNormals) morph.normalDeltas = morphDeltas(primitive, "NORMAL", normals->size(), path);
      std::vector<float> weights(mesh.weights.begin(), mesh.weights.end());
      if (weightsAnimated_.count(meshIndex)) {
        coordinateDef = sharedDefName("", "MorphCoordinate");
        if (hasNormals) normalDef = sharedDefName("", "MorphNormal");
        morph.coordinate = coordinateDef, morph.normal = normalDef;
        morph.positions = *positions;
        if (hasNormals) morph.normals = *normals;
      }
      *positions = gltf::morphed(*positions, morph.positionDeltas, weights.data(), weights.size());
      if (hasNormals) *normals = gltf::morphed(*normals, morph.normalDeltas, weights.data(), weights.size());
      if (!coordinateDef.empty()) morphs_[meshIndex].push_back(std::move(morph));
    }

    Element coordinate = element("Coordinate");
    if (!coordinateDef.empty()) set(coordinate, "DEF", coordinateDef);
    tree_.setFloats(coordinate, "point", perPoint(std::move(*positions), 3));
    geometry.children.push_back(std::move(coordinate));

    if (hasNormals) {
      Element normal = element("Normal");
      if (!normalDef.empty()) set(normal, "DEF", normalDef);
      tree_.setFloats(normal, "vector", std::move(*normals));
      geometry.children.push_back(std::move(normal));
    } else if (triangles) {
      set(geometry, "normalPerVertex", "FALSE");  // glTF 3.7.2.1: flat normals when none are given
    }

    const bool opaque = !material || material->alphaMode == "OPAQUE" || material->alphaMode.empty();
    auto colorIt = primitive.attributes.find("COLOR_0");
    if (colorIt != primitive.attributes.end() && size_t(colorIt->second) < model_.accessors.size()) {
      const int components = tinygltf::GetNumComponentsInType(uint32_t(model_.accessors[size_t(colorIt->second)].type));
      std::optional<std::vector<float>> colors = attribute(primitive, "COLOR_0", components == 4 ? 4 : 3, path);
      if (checkCount(colors, components == 4 ? 4 : 3, "COLOR_0")) {
        std::vector<float> values = perPoint(std::move(*colors), components == 4 ? 4 : 3);
        // An OPAQUE material ignores alpha (glTF 3.9.4), so its colours are RGB (as X_ITE has it).
        if (components == 4 && opaque) {
          std::vector<float> rgb;
          rgb.reserve(values.size() / 4 * 3);
          for (size_t i = 0; i + 3 < values.size(); i += 4) rgb.insert(rgb.end(), {values[i], values[i + 1], values[i + 2]});
          values = std::move(rgb);
        }
        Element color = element(components == 4 && !opaque ? "ColorRGBA" : "Color");
        tree_.setFloats(color, "color", std::move(values));
        geometry.children.push_back(std::move(color));
      }
    }

    if (gltf::usesTextures(material)) {
      const std::string set = "TEXCOORD_" + std::to_string(gltf::texCoordSet(material));
      std::optional<std::vector<float>> uv = attribute(primitive, set.c_str(), 2, path);
      if (checkCount(uv, 2, set.c_str())) {
        // glTF's v runs down the image, X3D's t up it (X_ITE does the same with a TextureTransform).
        for (size_t i = 1; i < uv->size(); i += 2) (*uv)[i] = 1.0f - (*uv)[i];
        Element texCoord = element("TextureCoordinate");
        tree_.setFloats(texCoord, "point", perPoint(std::move(*uv), 2));
        geometry.children.push_back(std::move(texCoord));
      }
    }
    shape.children.push_back(std::move(geometry));
    return shape;
  }

  const tinygltf::Model& model_;
  const std::string& file_;
  Diagnostics& diag_;
  gltf::TreeWriter& tree_;
  std::set<int> visited_;
  int scene_ = 0;                  // the scene being written, where there are several
  std::vector<int> placedIn_;      // per node: the scene that placed it (-1: none yet)
  std::set<int> inSeveralScenes_;  // nodes where a scene reaches an earlier scene's tree
  bool wroteCamera_ = false;
  std::set<int> animated_;              // nodes an animation channel targets
  std::set<int> weightsAnimated_;       // meshes whose morph weights an animation changes
  gltf::MeshMorphs morphs_;             // their primitives' targets
  std::map<int, std::string> nodeDefs_;  // node index -> its Transform's DEF name
  std::map<int, std::vector<std::string>> meshShapes_;
  gltf::MaterialMapper materials_{model_, tree_};
};

}  // namespace

std::optional<syntax::Document> readGltf(std::string&& bytes, const std::string& fileName,
                                         const base::UrlResolver& urls, Diagnostics& diagnostics,
                                         Severity severity) {
  tinygltf::TinyGLTF loader;
  FileAccess access{&urls, fileName, {}};
  loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &access});
  loader.SetImageLoader(&keepImageBytes, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  // No base folder: the uris reach the callbacks as the file wrote them, and the UrlResolver
  // makes them relative to the glTF file (tinygltf's own joining would be made twice).
  const std::string folder;
  const bool binary = encodingOf(bytes) == Encoding::Glb;
  if (bytes.size() > UINT32_MAX) {
    diagnostics.add({fileName, 1}, severity, "glTF: the file is larger than 4 GiB; not read");
    return std::nullopt;
  }
  // Draco and meshopt data are decoded first, into a plain glTF file (gltf_decompress.h).
  const gltf::BufferReader readBuffer = [&access](const std::string& uri,
                                                 std::string* why) -> std::optional<std::vector<uint8_t>> {
    std::vector<unsigned char> bytes;
    std::string err;
    if (readWholeFile(&bytes, &err, uri, &access)) return bytes;
    *why = err.substr(0, err.find_last_not_of('\n') + 1);
    return std::nullopt;
  };
  if (std::string why; !gltf::decompressFile(bytes, binary, readBuffer, &access.decoded, &why)) {
    diagnostics.add({fileName, 1}, severity, "glTF " + why + "; not read");
    return std::nullopt;
  }
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                                       reinterpret_cast<const unsigned char*>(bytes.data()),
                                                       unsigned(bytes.size()), folder)
                         : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(), unsigned(bytes.size()), folder);
  auto lines = [](const std::string& text, auto each) {
    size_t at = 0;
    while (at < text.size()) {
      size_t end = text.find('\n', at);
      if (end == std::string::npos) end = text.size();
      if (end > at) each(text.substr(at, end - at));
      at = end + 1;
    }
  };
  lines(warning, [&](const std::string& line) { diagnostics.warning({fileName, 1}, "glTF: " + line); });
  if (!ok) {
    std::string message = "glTF: not read";
    lines(error, [&](const std::string& line) { message += (message.back() == 'd' ? ": " : "; ") + line; });
    diagnostics.add({fileName, 1}, severity, message);
    return std::nullopt;
  }
  lines(error, [&](const std::string& line) { diagnostics.warning({fileName, 1}, "glTF: " + line); });
  auto storage = std::make_shared<gltf::Storage>();
  gltf::TreeWriter tree(fileName, diagnostics, *storage);
  syntax::Document document;
  GltfMapper mapper(model, fileName, diagnostics, tree);
  document.root = mapper.document();
  document.frameByBounds = !mapper.wroteCamera();
  document.storage = storage;
  return document;
}

}  // namespace x3d::detail
