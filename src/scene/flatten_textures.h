// The textures one flatten gathers into DrawList::textures: one decoded Texture per
// ImageTexture or PixelTexture node however many shapes use it, one cube per cube-map node (cube_maps.h), and
// a GeneratedCube for each GeneratedCubeMapTexture. Decoded texels outlive a flatten in the
// FlattenCache's map, so an animation decodes each file once.
#pragma once
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "base/url_resolver.h"
#include "scene/drawlist.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

class TextureGatherer {
 public:
  using DecodedTexels = std::unordered_map<const x3d::Node*, std::optional<Texture>>;
  // `decoded`: the FlattenCache's texels by 2D texture node, or null (decode every time);
  // `changed`: the nodes changed since it was filled (FlattenOptions::changed), decoded again.
  TextureGatherer(DrawList& out, x3d::Diagnostics& diag, DecodedTexels* decoded,
                  const std::unordered_set<const x3d::Node*>* changed, const base::UrlResolver& urls)
      : out_(out), diag_(diag), decoded_(decoded), changed_(changed), urls_(urls) {}
  // What urls of nodes without a file of their own (not from an Inline or an ExternProto) are
  // relative to.
  void setSceneFile(const std::string& file) { sceneFile_ = file; }

  // The node's index in DrawList::textures, or -1 (with one warning) when it is unreadable.
  int32_t textureFor(const x3d::Texture2DNode& node);
  // A cube map as one cube texture, or -1 with one warning when its images are missing,
  // unreadable or of the wrong shape (X_ITE draws such a cube map blank too). A
  // GeneratedCubeMapTexture is placed where its first user is (`worldFromLocal`).
  int32_t textureFor(const x3d::EnvironmentTextureNode& node, const glm::mat4& worldFromLocal);

 private:
  std::optional<Texture> decoded(const x3d::Texture2DNode& node);
  std::optional<Texture> composedCube(const x3d::ComposedCubeMapTexture& node);
  std::optional<Texture> imageCube(const x3d::ImageCubeMapTexture& node);
  int32_t add(Texture texture);
  // The file a node was read from (an Inline's or an ExternProto's own), which its urls are
  // relative to.
  const std::string& fileOf(const x3d::Node& node) const {
    return node.loc.file.empty() ? sceneFile_ : node.loc.file;
  }

  DrawList& out_;
  x3d::Diagnostics& diag_;
  DecodedTexels* decoded_;
  const std::unordered_set<const x3d::Node*>* changed_;
  const base::UrlResolver& urls_;
  std::string sceneFile_;
  std::unordered_map<const x3d::Node*, int32_t> textureOfNode_;  // 2D texture or cube map
};

}  // namespace scene
