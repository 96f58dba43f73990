#include "x3d/script_node.h"

#include "x3d/fields.h"
#include "x3d/node_bindings.h"

namespace x3d {

std::optional<FieldType> routableFieldType(std::string_view typeName) {
  for (size_t i = 0; i <= size_t(kLastFieldType); ++i)
    if (fieldTypeName(FieldType(i)) == typeName) return FieldType(i);
  return std::nullopt;
}

FieldValue defaultValue(FieldType type) {
  switch (type) {
    case FieldType::SFBool: return false;
    case FieldType::SFFloat: return 0.0f;
    case FieldType::SFTime:
    case FieldType::SFDouble: return 0.0;
    case FieldType::SFVec2d: return glm::vec2(0.0f);
    case FieldType::SFVec3d: return glm::vec3(0.0f);
    case FieldType::SFVec4f:
    case FieldType::SFVec4d:
    case FieldType::SFColorRGBA: return glm::vec4(0.0f);
    case FieldType::MFVec2d: return std::vector<glm::vec2>();
    case FieldType::MFVec3d: return std::vector<glm::vec3>();
    case FieldType::MFVec4f: return std::vector<glm::vec4>();
    case FieldType::SFInt32: return int32_t(0);
    case FieldType::SFVec2f: return glm::vec2(0.0f);
    case FieldType::SFVec3f:
    case FieldType::SFColor: return glm::vec3(0.0f);
    case FieldType::SFRotation: return glm::vec4(0, 0, 1, 0);
    case FieldType::SFString: return std::string();
    case FieldType::MFFloat: return std::vector<float>();
    case FieldType::MFInt32:
    case FieldType::MFBool: return std::vector<int32_t>();
    case FieldType::MFVec2f: return std::vector<glm::vec2>();
    case FieldType::MFVec3f:
    case FieldType::MFColor: return std::vector<glm::vec3>();
    case FieldType::MFColorRGBA:
    case FieldType::MFRotation: return std::vector<glm::vec4>();
    case FieldType::MFString: return std::vector<std::string>();
  }
  return false;
}

std::string parseValue(FieldType type, std::string_view text, FieldValue& out) {
  FieldValue v = defaultValue(type);
  std::string err = type == FieldType::MFBool
                        ? parseBools(text, std::get<std::vector<int32_t>>(v))
                        : std::visit([&](auto& value) { return parseField(text, value); }, v);
  if (err.empty() || err.starts_with(kValueKept)) out = std::move(v);
  return err;
}

void makeScriptType(Script& script, const NodeType& base) {
  auto type = std::make_shared<NodeType>(base);
  for (size_t i = 0; i < script.fields.size(); ++i) {
    const ScriptField& declared = script.fields[i];
    if (declared.holdsNodes) {
      // A node field: a slot, so that the builder fills it and allNodes() reaches its nodes.
      bool many = declared.typeName == "MFNode";
      type->slots.push_back(
          {declared.name,
           [i, many](Node& node, const NodePtr& child) {
             auto& refs = static_cast<Script&>(node).fields[i].nodeRefs;
             if (!many) refs.clear();
             refs.push_back({.owned = child});
             return true;
           },
           [i](const Node& node) { return static_cast<const Script&>(node).fields[i].nodes(); },
           [i](Node& node) { static_cast<Script&>(node).fields[i].nodeRefs.clear(); }});
      continue;
    }
    if (!declared.routable) continue;
    FieldBinding b{.name = declared.name, .type = declared.type, .access = declared.access};
    if (b.access == Access::InitializeOnly || b.access == Access::InputOutput)
      b.parse = [i](Node& node, std::string_view text) {
        ScriptField& f = static_cast<Script&>(node).fields[i];
        return parseValue(f.type, text, f.value);
      };
    b.get = [i](const Node& node) { return static_cast<const Script&>(node).fields[i].value; };
    b.set = [i](Node& node, const FieldValue& value) { static_cast<Script&>(node).fields[i].value = value; };
    type->fields.push_back(std::move(b));
  }
  script.ownType = type;
  script.type = type.get();
}

namespace node_tables {

std::vector<NodeType> scriptTypes() {
  return {{"Script", "children", creator<Script>(),
           {field("url", &Script::url, FieldType::MFString, Access::InputOutput),
            field("directOutput", &Script::directOutput, FieldType::SFBool, Access::InitializeOnly),
            field("mustEvaluate", &Script::mustEvaluate, FieldType::SFBool, Access::InitializeOnly)},
           {},
           {"metadata"}}};
}

}  // namespace node_tables
}  // namespace x3d
