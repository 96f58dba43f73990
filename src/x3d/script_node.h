// The Script node (ISO/IEC 19775-1, 29.4.1): a node whose fields are declared by the file
// (<field> in XML, "field SFVec3f x" in ClassicVRML), so each Script carries a node type of its
// own (Script::ownType: the built-in url, directOutput and mustEvaluate, then its fields), and
// ROUTEs, IS and the script runtime (scene/script_runtime.h) find its fields as any node's.
#pragma once
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "x3d/node_types.h"

namespace x3d {

// A node an SFNode or MFNode field holds: owned, or only referred to when it is an ancestor
// of the Script (a Script inside the Transform it moves, holding USE of it), which owning
// would make a cycle of shared pointers that never frees.
struct ScriptNodeRef {
  NodePtr owned;
  std::weak_ptr<Node> ancestor;
  NodePtr get() const { return owned ? owned : ancestor.lock(); }
};

struct ScriptField {
  std::string name;
  std::string typeName;  // as declared: "SFVec3f", "SFNode"...
  Access access = Access::InitializeOnly;
  // A routable type (node_types.h) holds its value here; SFNode and MFNode hold `nodes`.
  bool routable = false;
  bool holdsNodes = false;
  FieldType type = FieldType::SFBool;
  FieldValue value;
  std::vector<ScriptNodeRef> nodeRefs;
  // The nodes held now (an ancestor that is gone is left out).
  std::vector<NodePtr> nodes() const {
    std::vector<NodePtr> out;
    for (const ScriptNodeRef& r : nodeRefs)
      if (NodePtr n = r.get()) out.push_back(std::move(n));
    return out;
  }
  FileLoc loc;  // its declaration
};

struct Script : Node {
  std::vector<std::string> url;
  bool directOutput = false, mustEvaluate = false;
  // The code written inside the node (XML's CDATA, JSON's "#sourceCode"), and its first line.
  std::string sourceCode;
  FileLoc sourceLoc;
  std::deque<ScriptField> fields;  // a deque: the type's bindings keep pointers to the names
  std::shared_ptr<const NodeType> ownType;
};

// The X3D type named `typeName`, when a Script field of it can be routed and held.
std::optional<FieldType> routableFieldType(std::string_view typeName);
// `field`'s default value for its type (0, "", empty arrays; SFRotation 0 0 1 0).
FieldValue defaultValue(FieldType type);
// Parses `text` as a value of `type` into `out`; an error message, or "".
std::string parseValue(FieldType type, std::string_view text, FieldValue& out);

// The Script's own type: `base` (the table's Script entry) plus a binding per declared field,
// a value binding for routable types and a slot for SFNode and MFNode. Call after the last
// field is added; sets script.type and script.ownType.
void makeScriptType(Script& script, const NodeType& base);

}  // namespace x3d
