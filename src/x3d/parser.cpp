// The entry point: a file's bytes through its front end to the neutral tree, then the
// SceneBuilder.
#include "x3d/parser.h"

#include <optional>

#include "x3d/front_end.h"
#include "x3d/scene_builder.h"

namespace x3d {

namespace {

// `text` is used up (readDocument).
ParseResult parseText(std::string&& text, const std::string& fileName, const ParseOptions& options) {
  ParseResult result;
  result.scene.file = fileName;
  std::optional<syntax::Document> document =
      detail::readDocument(std::move(text), fileName, options.urls, result.diagnostics, Severity::Error);
  if (!document) return result;
  detail::SceneBuilder(result.diagnostics, options.urls).build(*document, result.scene);
  result.scene.frameByBounds = document->frameByBounds;
  return result;
}

}  // namespace

ParseResult parseString(std::string_view text, const std::string& fileName, const ParseOptions& options) {
  return parseText(std::string(text), fileName, options);
}

ParseResult parseFile(const std::string& path, const ParseOptions& options) {
  std::string text;
  ParseResult failed;
  failed.scene.file = path;
  if (!detail::readSceneFile(path, text, failed.diagnostics, Severity::Error)) return failed;
  return parseText(std::move(text), path, options);
}

}  // namespace x3d
