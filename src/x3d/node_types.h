// The table of supported node types: how to create each, which XML attributes are its fields,
// and which child-node fields (slots) it has. Adding a node is adding one entry in
// node_types.cpp.
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "x3d/nodes.h"

namespace x3d {

struct FieldBinding {
  std::string_view name;
  // Parses the attribute text into the node; returns an error message or "".
  std::function<std::string(Node&, std::string_view)> parse;
};

struct SlotBinding {
  std::string_view name;
  // Stores a child node; false if the child's type does not fit the slot.
  std::function<bool(Node&, const NodePtr&)> assign;
};

struct NodeType {
  std::string_view name;
  std::string_view containerField;  // the slot of the parent this node goes into by default
  std::function<NodePtr()> create;
  std::vector<FieldBinding> fields;
  std::vector<SlotBinding> slots;
  // Fields that are valid X3D but change nothing in a still image (description, bbox...).
  std::vector<std::string_view> inertFields;
};

const NodeType* findNodeType(std::string_view name);

}  // namespace x3d
