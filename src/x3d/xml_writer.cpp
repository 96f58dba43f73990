#include "x3d/xml_writer.h"

#include <unordered_set>

#include "x3d/number_text.h"
#include "x3d/script_node.h"

namespace x3d {
namespace {

template <int N>
void appendVector(std::string& out, const glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i) {
    if (i) out += ' ';
    appendNumber(out, v[i]);
  }
}

void appendQuoted(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
}

// For an attribute written between single quotes.
std::string escaped(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '\'': out += "&apos;"; break;
      case '\n': out += "&#10;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* accessText(Access a) {
  switch (a) {
    case Access::InitializeOnly: return "initializeOnly";
    case Access::InputOnly: return "inputOnly";
    case Access::OutputOnly: return "outputOnly";
    default: return "inputOutput";
  }
}

struct Writer {
  std::string out;
  std::unordered_set<const Node*> written;

  bool full() const { return out.size() > kMaxXmlBytes; }

  void indent(int depth) { out.append(size_t(2 * depth), ' '); }

  void attribute(std::string_view name, const std::string& text) {
    out += ' ';
    out += name;
    out += "='";
    out += escaped(text);
    out += '\'';
  }

  void node(const Node& n, int depth, std::string_view container) {
    if (full()) return;
    indent(depth);
    out += '<';
    out += n.typeName;
    if (!n.defName.empty() && !written.insert(&n).second) {  // met again: USE
      attribute("USE", n.defName);
      if (!container.empty()) attribute("containerField", std::string(container));
      out += "/>\n";
      return;
    }
    if (!n.defName.empty()) attribute("DEF", n.defName);
    if (!container.empty()) attribute("containerField", std::string(container));
    const bool script = n.kind == NodeKind::Script;
    bool body;
    if (script) {
      body = scriptAttributes(static_cast<const Script&>(n));
    } else {
      fields(n);
      body = hasChildNodes(n);
    }
    if (!body) {
      out += "/>\n";
      return;
    }
    out += ">\n";
    if (script) scriptBody(static_cast<const Script&>(n), depth + 1);
    else childNodes(n, depth + 1);
    indent(depth);
    out += "</";
    out += n.typeName;
    out += ">\n";
  }

  // The fields that differ from a new node's, as attributes.
  void fields(const Node& n) {
    if (!n.type) return;
    NodePtr fresh = n.type->factory.make ? n.type->factory.make() : nullptr;
    for (const FieldBinding& f : n.type->fields) {
      if (!f.parse || !f.get) continue;  // not written in a file, or not readable
      FieldValue value = f.get(n);
      if (fresh && f.get(*fresh) == value) continue;
      attribute(f.name, fieldText(f.type, value));
    }
  }

  // A node field that shares another's nodes is one field under two names (Switch's children
  // and VRML's choice): written once.
  std::vector<std::pair<const SlotBinding*, std::vector<NodePtr>>> slotsToWrite(const Node& n) {
    std::vector<std::pair<const SlotBinding*, std::vector<NodePtr>>> slots;
    if (!n.type || n.kind == NodeKind::Inline) return slots;  // what an Inline loaded is its file's
    for (const SlotBinding& slot : n.type->slots) {
      if (!slot.nodes) continue;
      std::vector<NodePtr> nodes = slot.nodes(n);
      if (nodes.empty()) continue;
      bool alias = false;
      for (const auto& [other, held] : slots) alias = alias || held == nodes;
      if (!alias) slots.emplace_back(&slot, std::move(nodes));
    }
    return slots;
  }

  bool hasChildNodes(const Node& n) { return !slotsToWrite(n).empty(); }

  void childNodes(const Node& n, int depth) {
    for (const auto& [slot, nodes] : slotsToWrite(n))
      for (const NodePtr& child : nodes) {
        if (!child) continue;
        const NodeType* type = child->type;
        bool usual = type && type->containerField == slot->name;
        node(*child, depth, usual ? "" : slot->name);
      }
  }

  bool scriptAttributes(const Script& s) {
    if (!s.url.empty()) attribute("url", fieldText(FieldType::MFString, s.url));
    if (s.directOutput) attribute("directOutput", "true");
    if (s.mustEvaluate) attribute("mustEvaluate", "true");
    return !s.fields.empty() || !s.sourceCode.empty();
  }

  void scriptBody(const Script& s, int depth) {
    for (const ScriptField& f : s.fields) {
      indent(depth);
      out += "<field";
      attribute("accessType", accessText(f.access));
      attribute("type", f.typeName);
      attribute("name", f.name);
      const bool hasValue = f.access == Access::InitializeOnly || f.access == Access::InputOutput;
      if (hasValue && f.routable) attribute("value", fieldText(f.type, f.value));
      std::vector<NodePtr> nodes = hasValue && f.holdsNodes ? f.nodes() : std::vector<NodePtr>{};
      if (nodes.empty()) {
        out += "/>\n";
        continue;
      }
      out += ">\n";
      for (const NodePtr& child : nodes) node(*child, depth + 1, "");
      indent(depth);
      out += "</field>\n";
    }
    if (s.sourceCode.empty()) return;
    indent(depth);
    out += "<![CDATA[";
    // "]]>" cannot be in a CDATA section: it is split across two.
    std::string_view code = s.sourceCode;
    for (size_t at; (at = code.find("]]>")) != std::string_view::npos; code.remove_prefix(at + 2)) {
      out.append(code.substr(0, at + 2));
      out += "]]><![CDATA[";
    }
    out.append(code);
    out += "]]>\n";
  }

  std::string finish() {
    if (full()) out += "<!-- cut: the XML passed " + std::to_string(kMaxXmlBytes >> 20) + " MiB -->\n";
    return std::move(out);
  }
};

}  // namespace

std::string fieldText(FieldType type, const FieldValue& value) {
  std::string out;
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) out = v ? "true" : "false";
        else if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double> || std::is_same_v<T, int32_t>)
          appendNumber(out, v);
        else if constexpr (std::is_same_v<T, glm::vec2> || std::is_same_v<T, glm::vec3> || std::is_same_v<T, glm::vec4>)
          appendVector(out, v);
        else if constexpr (std::is_same_v<T, std::string>) out = v;
        else {
          for (size_t i = 0; i < v.size(); ++i) {
            using E = typename T::value_type;
            if constexpr (std::is_same_v<E, std::string>) {
              if (i) out += ' ';
              appendQuoted(out, v[i]);
            } else if constexpr (std::is_same_v<E, int32_t>) {
              if (i) out += ' ';
              if (type == FieldType::MFBool) out += v[i] ? "true" : "false";
              else appendNumber(out, v[i]);
            } else if constexpr (std::is_same_v<E, float>) {
              if (i) out += ' ';
              appendNumber(out, v[i]);
            } else {
              if (i) out += ", ";
              appendVector(out, v[i]);
            }
          }
        }
      },
      value);
  return out;
}

std::string nodeToXml(const Node& node, int depth) {
  Writer w;
  w.node(node, depth, "");
  return w.finish();
}

std::string sceneToXml(const Scene& scene) {
  Writer w;
  w.out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<X3D profile='Full' version='4.0'>\n  <Scene>\n";
  for (const NodePtr& root : scene.roots)
    if (root) w.node(*root, 2, "");
  for (const Route& r : scene.routes) {
    // The file's own ROUTEs: both ends named in its DEF namespace (not an Inline's file's or a
    // prototype body's, which the builder resolved in theirs) and written above (a node with
    // no picture, a KeySensor, is not in the graph).
    auto named = [&](const std::string& name, const NodePtr& node) {
      auto it = scene.defs.find(name);
      return it != scene.defs.end() && (!node || it->second == node) && w.written.count(it->second.get());
    };
    if (!named(r.fromNode, r.from) || !named(r.toNode, r.to)) continue;
    w.indent(2);
    w.out += "<ROUTE";
    w.attribute("fromNode", r.fromNode);
    w.attribute("fromField", r.fromField);
    w.attribute("toNode", r.toNode);
    w.attribute("toField", r.toField);
    w.out += "/>\n";
  }
  if (!w.full()) w.out += "  </Scene>\n</X3D>\n";
  return w.finish();
}

}  // namespace x3d
