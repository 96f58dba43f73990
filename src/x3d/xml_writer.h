// Nodes and scenes back to X3D's XML encoding, for scripts' toXMLString (ISO/IEC 19777-1:
// SFNode, MFNode and X3DScene). What is written is what the graph holds now, after prototypes
// and Inlines were expanded: each node by its type, with the fields that differ from a new
// node's, its node fields as child elements (containerField where the field is not the
// child's default), and USE for a named node met again. A Script writes its <field>
// declarations and its code. Inline writes its url, not what it loaded.
#pragma once
#include <string>

#include "x3d/node_types.h"
#include "x3d/nodes.h"

namespace x3d {

// A field's value as the XML encoding writes it in an attribute (before XML escaping):
// MFString as quoted strings, MF vectors with commas between the values.
std::string fieldText(FieldType type, const FieldValue& value);

// The XML of `node` and what it holds, indented by `depth` levels of two spaces.
std::string nodeToXml(const Node& node, int depth = 0);

// The whole scene: the X3D header, its root nodes and the ROUTEs of its file.
std::string sceneToXml(const Scene& scene);

// Output past this size ends with a comment that says it was cut (a USE fan-out of unnamed
// nodes would otherwise write without end).
inline constexpr size_t kMaxXmlBytes = size_t(16) << 20;

}  // namespace x3d
