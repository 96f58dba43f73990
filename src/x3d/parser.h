// A scene file -> node graph: the entry point over the front ends (front_end.h, which the
// file's bytes pick) and the SceneBuilder (scene_builder.h). Never throws on bad input:
// problems become diagnostics with file:line, unknown nodes and fields are skipped with a
// warning, and the rest is kept.
#pragma once
#include <string>
#include <string_view>

#include "base/url_resolver.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace x3d {

// The deepest scene graph accepted, counting the levels USE adds (a chain of groups each
// USEing the previous one is shallow XML but a deep graph). Every later stage walks the graph
// recursively, and so does the shared_ptr teardown, so this bounds their stack use.
inline constexpr int kMaxSceneDepth = 1000;

struct ParseResult {
  Scene scene;
  Diagnostics diagnostics;
  bool ok() const { return !diagnostics.hasErrors(); }
};

struct ParseOptions {
  // Where the files that Inline and ExternProtoDeclare name may be read from (--root).
  base::UrlResolver urls;
};

ParseResult parseFile(const std::string& path, const ParseOptions& options = {});
// `fileName` is only used in messages, and is what relative urls are relative to.
ParseResult parseString(std::string_view text, const std::string& fileName = "<string>",
                        const ParseOptions& options = {});

}  // namespace x3d
