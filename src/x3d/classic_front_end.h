// The ClassicVRML front end: X3D's ClassicVRML encoding (ISO/IEC 19776-2, "#X3D V3.3 utf8",
// .x3dv) and, as a mode of it, VRML 97 (ISO/IEC 14772-1, "#VRML V2.0 utf8", .wrl) read into
// the neutral tree (syntax.h), the elements the XML encoding of the same scene would give.
#pragma once
#include <optional>
#include <string>

#include "x3d/diagnostics.h"
#include "x3d/syntax.h"

namespace x3d::detail {

// `text` (used up: values stay views into it) as a tree; nullopt, with a diagnostic of
// `severity` at file:line:column, when it is not well-formed. `vrml97` maps VRML 97's node
// fields to X3D's (Switch choice, LOD level, Collision collide).
std::optional<syntax::Document> readClassic(std::string&& text, const std::string& fileName,
                                            Diagnostics& diagnostics, Severity severity, bool vrml97);

}  // namespace x3d::detail
