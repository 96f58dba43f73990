// Reading a scene file into the neutral tree (syntax.h): the bytes decide which front end
// reads them, whatever the file's name: XML (xml_front_end), ClassicVRML and VRML 97
// (classic_front_end), JSON (json_front_end), glTF (gltf_front_end); gzip is inflated first. VRML 1.0 is recognised
// and refused with a message that says it is VRML 1.0.
#pragma once
#include <optional>
#include <string>

#include "base/url_resolver.h"
#include "x3d/diagnostics.h"
#include "x3d/syntax.h"

namespace x3d::detail {

// Nodes nested in a ClassicVRML or JSON file, at most: their front ends read nodes recursively,
// and under AddressSanitizer (frames with red zones) 990 levels overflowed the 8 MiB stack.
// No real file comes near it (the XML reader, tinyxml2, stops at 100 element levels).
inline constexpr int kMaxNodeNesting = 250;

// The encodings a file's first bytes show (after a UTF-8 byte order mark and white space):
// "<" XML; "#X3D" ClassicVRML; "#VRML V2.0" VRML 97; "#VRML V1.0" VRML 1.0; "{" JSON;
// 1f 8b gzip.
// "glTF" binary glTF (.glb); JSON without an "X3D" key is taken as glTF (.gltf).
enum class Encoding { Xml, ClassicVrml, Vrml97, Vrml1, Json, Gzip, Glb, Unknown };
Encoding encodingOf(std::string_view bytes);

// `text` (used up) as a tree; nullopt, with a diagnostic of `severity` naming `fileName`,
// when it is not a scene this front end can read. `urls` reads the files a glTF file names.
std::optional<syntax::Document> readDocument(std::string&& text, const std::string& fileName,
                                             const base::UrlResolver& urls, Diagnostics& diagnostics,
                                             Severity severity);

// Reads a scene file within the size limits; false (with a diagnostic) if it cannot.
bool readSceneFile(const std::string& path, std::string& text, Diagnostics& diagnostics,
                   Severity severity);

}  // namespace x3d::detail
