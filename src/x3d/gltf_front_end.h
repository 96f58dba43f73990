// The glTF front end: glTF 2.0 (.gltf with its .bin files and images, .glb, data: uris) read
// with tinygltf (Debian's libtinygltf-dev) and mapped onto X3D 4 nodes in the neutral tree
// (syntax.h), the way X3D 4 (Annex on glTF) and X_ITE's GLTF2Parser map them: nodes to
// Transforms, primitives to Shapes, materials to PhysicalMaterial, cameras to Viewpoints,
// KHR_lights_punctual to lights. The SceneBuilder then reads it like any X3D file, so an
// Inline of a .glb and `vkx3d model.glb` share everything after this step.
#pragma once
#include <optional>
#include <string>

#include "base/url_resolver.h"
#include "x3d/diagnostics.h"
#include "x3d/syntax.h"

namespace x3d::detail {

// `bytes` (used up; .glb or JSON) as a tree; nullopt, with a diagnostic of `severity`, when it
// is not glTF 2.0 that tinygltf can read. External buffers and images are read through `urls`
// (held to --root), relative to `fileName`.
std::optional<syntax::Document> readGltf(std::string&& bytes, const std::string& fileName,
                                         const base::UrlResolver& urls, Diagnostics& diagnostics,
                                         Severity severity);

}  // namespace x3d::detail
