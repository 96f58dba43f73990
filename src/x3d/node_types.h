// The table of supported node types: how to create each, which XML attributes are its fields,
// and which child-node fields (slots) it has. Adding a node is adding one entry in
// node_types.cpp.
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "x3d/nodes.h"

namespace x3d {

// The X3D field types a ROUTE can join. SFVec3f and SFColor share a C++ type but are different
// X3D types: a ROUTE from one to the other is a type mismatch (19775-1, 4.4.8.2).
enum class FieldType {
  SFBool, SFFloat, SFTime, SFInt32, SFVec2f, SFVec3f, SFColor, SFRotation, SFString,
  MFFloat, MFInt32, MFVec2f, MFVec3f, MFColor, MFColorRGBA, MFRotation, MFString,
  MFBool,  // held as std::vector<int32_t> of 0 and 1
  // Types that Script fields hold (no built-in node field of vkx3d has them): the d types in
  // single precision, as vkx3d draws.
  SFDouble, SFVec2d, SFVec3d, SFVec4f, SFVec4d, SFColorRGBA, MFVec2d, MFVec3d, MFVec4f,
};
inline constexpr FieldType kLastFieldType = FieldType::MFVec4f;
constexpr bool isMultipleValued(FieldType t) {
  return (t >= FieldType::MFFloat && t <= FieldType::MFBool) || t >= FieldType::MFVec2d;
}
std::string_view fieldTypeName(FieldType type);

// A field's value as ROUTEs and interpolators pass it; the FieldType says which X3D type a
// glm::vec3 or vec4 is.
using FieldValue =
    std::variant<bool, float, double, int32_t, glm::vec2, glm::vec3, glm::vec4, std::string,
                 std::vector<float>, std::vector<int32_t>, std::vector<glm::vec2>,
                 std::vector<glm::vec3>, std::vector<glm::vec4>, std::vector<std::string>>;

// X3D access types: which fields a ROUTE may read (outputOnly, inputOutput) and write
// (inputOnly, inputOutput), and which an XML attribute may set (initializeOnly, inputOutput).
enum class Access { InitializeOnly, InputOnly, OutputOnly, InputOutput };

struct FieldBinding {
  std::string_view name;
  // Parses the attribute text into the node; returns an error message or "". Empty for
  // inputOnly and outputOnly fields, which XML cannot set.
  std::function<std::string(Node&, std::string_view)> parse;
  FieldType type = FieldType::SFString;
  Access access = Access::InitializeOnly;
  // The typed value, for ROUTEs and the animation runtime; empty where not routable.
  std::function<FieldValue(const Node&)> get;
  std::function<void(Node&, const FieldValue&)> set;  // the value must hold `type`'s C++ type
};

struct SlotBinding {
  std::string_view name;
  // Stores a child node; false if the child's type does not fit the slot.
  std::function<bool(Node&, const NodePtr&)> assign;
  // The nodes in the slot (what a change to a Coordinate must reach, say); may be empty.
  std::function<std::vector<NodePtr>(const Node&)> nodes;
  // Empties the slot (a prototype's IS sets a node field to the interface's value, NULL too).
  std::function<void(Node&)> clear;
};

// Makes a node of one struct, and knows that struct's kind.
struct NodeFactory {
  NodeKind kind = NodeKind::Other;
  std::function<NodePtr()> make;
};

struct NodeType {
  std::string_view name;
  std::string_view containerField;  // the slot of the parent this node goes into by default
  NodeFactory factory;
  std::vector<FieldBinding> fields;
  std::vector<SlotBinding> slots;
  // Fields that are valid X3D but change nothing in a still image (description, bbox...).
  std::vector<std::string_view> inertFields;
  // A node with no picture (a sensor, Metadata, Sound...): accepted silently with any fields
  // and children, never drawn, and ROUTEs to or from it are dropped without a warning.
  bool noPicture = false;

  NodeKind kind() const { return factory.kind; }
  // A new node of this type, pointing at it.
  NodePtr create() const {
    NodePtr node = factory.make();
    node->typeName = name;
    node->type = this;
    node->kind = factory.kind;
    return node;
  }
};

const NodeType* findNodeType(std::string_view name);

// The field a ROUTE names: the field itself, or an inputOutput field by its set_x (input) or
// x_changed (output) name (19775-1, 4.4.2.2). nullptr if there is none.
const FieldBinding* findField(const NodeType& type, std::string_view name);

}  // namespace x3d
