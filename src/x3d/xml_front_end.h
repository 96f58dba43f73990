// The XML encoding's front end (ISO/IEC 19776-1): tinyxml2, with the long field values kept
// in the file's text (long_attributes.h), to the neutral tree. The only code that sees
// tinyxml2.
#pragma once
#include <optional>
#include <string>

#include "x3d/diagnostics.h"
#include "x3d/syntax.h"

namespace x3d::detail {

// Errors of the XML are diagnostics of `severity` naming `fileName`.
std::optional<syntax::Document> readXml(std::string&& text, const std::string& fileName,
                                        Diagnostics& diagnostics, Severity severity);

}  // namespace x3d::detail
