// The JSON front end: X3D's JSON encoding (ISO/IEC 19776-5, .x3dj, .json) read into the
// neutral tree (syntax.h), on nlohmann-json (Debian's nlohmann-json3-dev). JSON's objects map
// one to one onto the XML encoding's elements: "@field" is an attribute, "-field" holds the
// nodes of a node field, "ProtoInterface", "field", "IS", "connect"... are elements.
#pragma once
#include <optional>
#include <string>

#include "x3d/diagnostics.h"
#include "x3d/syntax.h"

namespace x3d::detail {

// `text` (used up) as a tree; nullopt, with a diagnostic of `severity` at file:line:column,
// when it is not well-formed JSON or not an X3D JSON document.
std::optional<syntax::Document> readJson(std::string&& text, const std::string& fileName,
                                         Diagnostics& diagnostics, Severity severity);

}  // namespace x3d::detail
