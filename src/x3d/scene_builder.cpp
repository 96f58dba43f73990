#include "x3d/scene_builder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <unordered_map>
#include <unordered_set>

#include "x3d/fields.h"
#include "x3d/node_types.h"

namespace x3d::detail {
namespace {

// Attributes of every element that are not fields.
bool isStructuralAttribute(std::string_view name) {
  // "#..." are what a front end adds (syntax.h: a Script's "#sourceCode").
  return name == "DEF" || name == "USE" || name == "containerField" || name == "class" ||
         name == "id" || name.starts_with('#');
}

// Nodes kept out of every slot without a word: those with no picture (Metadata, sensors...)
// and the stand-ins for unsupported nodes (already warned about once per type).
bool isQuiet(const Node& node) {
  return !node.type || node.type->noPicture;
}

// Type names of unsupported nodes outlive the parse (a stand-in's typeName points here).
std::string_view internTypeName(std::string_view name) {
  static std::mutex mutex;
  static std::unordered_set<std::string> names;
  std::lock_guard lock(mutex);
  return *names.emplace(name).first;
}

}  // namespace

void SceneBuilder::build(const syntax::Document& document, Scene& scene) {
  Namespace top{.file = scene.file, .top = true};
  top.scene = document.root.firstChild("Scene");
  ns_ = &top;
  std::error_code ec;
  std::filesystem::path canonical = std::filesystem::weakly_canonical(scene.file, ec);
  fileChain_.push_back(ec ? scene.file : canonical.string());
  relativeNames_ = std::filesystem::path(scene.file).is_relative();
  const syntax::Element* root = &document.root;
  if (!root->is("X3D")) {
    diag_.error(at(root->line), "the root element must be <X3D>, found <" + std::string(root->name) + ">");
    return;
  }
  const syntax::Element* sceneElement = root->firstChild("Scene");
  if (!sceneElement) {
    diag_.error(at(root->line), "<X3D> has no <Scene>");
    return;
  }
  readUnits(*root);
  readVersion(*root);
  parseSceneChildren(*sceneElement, scene.roots);
  resolveRoutes(top);
  reportUnsupported();
  scene.defs = std::move(top.defs);
  scene.routes = std::move(resolved_);  // in document order per namespace
  scene.undrawn = std::move(undrawn_);
  ns_ = nullptr;
}

// X3D 4.3.6: a UNIT statement scales every value of its category in its file. Mass and force
// govern no field vkx3d draws; a repeated category takes the last statement.
void SceneBuilder::readUnits(const syntax::Element& root) {
  ns_->units = {};
  const syntax::Element* head = root.firstChild("head");
  if (!head) return;
  for (const syntax::Element* u : head->each("unit")) {
    const char* category = u->attribute("category");
    const char* text = u->attribute("conversionFactor");
    std::string_view c = category ? category : "";
    double factor = 0.0;
    if (text) {
      auto [end, ec] = std::from_chars(text, text + std::strlen(text), factor);
      if (ec != std::errc() || *end != '\0') factor = 0.0;
    }
    if (c != "angle" && c != "length" && c != "mass" && c != "force") {
      warn(*u, "UNIT category '" + std::string(c) + "' is not one of angle, force, length, mass; ignored");
    } else if (!(factor > 0.0) || !std::isfinite(factor)) {
      warn(*u, "UNIT " + std::string(c) + ": conversionFactor '" + (text ? text : "") +
                   "' is not a positive number; ignored");
    } else if (c == "angle") {
      ns_->units.angle = factor;
    } else if (c == "length") {
      ns_->units.length = factor;
    }
  }
}

void SceneBuilder::readVersion(const syntax::Element& root) {
  ns_->version = 40;
  const char* text = root.attribute("version");
  if (!text) return;
  int major = 0, minor = 0;
  const char* end = text + std::strlen(text);
  auto [dot, ec] = std::from_chars(text, end, major);
  if (ec != std::errc() || major < 1 || major > 9) return;
  if (*dot == '.') std::from_chars(dot + 1, end, minor);
  ns_->version = major * 10 + std::clamp(minor, 0, 9);
}

std::string_view SceneBuilder::inDefaultUnits(const NodeType& type, const FieldBinding& binding,
                                              std::string_view text, std::string& scratch) const {
  if (!ns_->units.any()) return text;
  return toDefaultUnits(text, unitRule(type.name, binding), ns_->units, scratch) ? std::string_view(scratch) : text;
}

void SceneBuilder::parseSceneChildren(const syntax::Element& sceneElement, std::vector<NodePtr>& roots) {
  for (const syntax::Element* e : sceneElement.each()) {
    if (statement(*e)) continue;
    NodePtr node = parseNode(*e);
    if (!node || isQuiet(*node)) continue;
    std::string_view container = containerFieldOf(*e, *node);
    if (container != "children")
      warn(*e, "<" + std::string(e->name) + "> with containerField '" + std::string(container) +
                   "' cannot be a child of <Scene>; ignored");
    else
      roots.push_back(std::move(node));
  }
}

bool SceneBuilder::statement(const syntax::Element& e) {
  std::string_view name = e.name;
  if (name == "ROUTE") ns_->routes.push_back(parseRoute(e));
  else if (name == "ProtoDeclare") declareProto(e);
  else if (name == "ExternProtoDeclare") declareExternProto(e);
  else if (name == "IMPORT") {
    if (!importedEarly_.count(&e)) importDef(e);
  }
  else if (name == "EXPORT") exportDef(e);
  else return false;
  return true;
}

std::string_view SceneBuilder::containerFieldOf(const syntax::Element& e, const Node& node) const {
  if (const char* explicitField = e.attribute("containerField")) return explicitField;
  const NodeType* type = findNodeType(node.typeName);
  return type ? type->containerField : "children";
}

Route SceneBuilder::parseRoute(const syntax::Element& e) {
  Route route{.loc = at(e.line)};
  auto get = [&](const char* name, std::string& out) {
    if (const char* value = e.attribute(name)) out = value;
    else warn(e, std::string("ROUTE has no ") + name);
  };
  get("fromNode", route.fromNode);
  get("fromField", route.fromField);
  get("toNode", route.toNode);
  get("toField", route.toField);
  return route;
}

// A ROUTE names nodes of its own namespace; one naming a prototype instance reaches the body
// fields its interface field is connected to (IS), one ROUTE per connection.
void SceneBuilder::resolveRoutes(Namespace& ns) {
  using Ends = std::vector<Connection>;
  auto ends = [&](const std::string& node, const std::string& field, bool& found) {
    found = true;
    if (auto inst = ns.instances.find(node); inst != ns.instances.end()) {
      const Interface& iface = *inst->second;
      if (auto c = iface.connections.find(field); c != iface.connections.end()) return c->second;
      if (iface.decl && iface.decl->field(field)) return Ends{};  // declared, connected to nothing
      // An inputOutput interface field is also set_x and x_changed (4.4.2.2).
      std::string_view bare = field;
      if (bare.starts_with("set_")) bare.remove_prefix(4);
      else if (bare.ends_with("_changed")) bare.remove_suffix(8);
      const ProtoField* declared = iface.decl && bare != field ? iface.decl->field(bare) : nullptr;
      if (declared && (declared->access == "inputOutput" || declared->access == "exposedField")) {
        if (auto c = iface.connections.find(std::string(bare)); c != iface.connections.end()) return c->second;
        return Ends{};
      }
    }
    if (auto d = ns.defs.find(node); d != ns.defs.end()) return Ends{{d->second, field}};
    found = false;
    return Ends{};
  };
  for (Route& r : ns.routes) {
    bool fromFound = false, toFound = false;
    Ends from = ends(r.fromNode, r.fromField, fromFound);
    Ends to = ends(r.toNode, r.toField, toFound);
    if (!fromFound || !toFound) {
      // In the main file the animation reports it, as it always has; elsewhere the name
      // must not be looked up again among the main file's DEFs.
      if (ns.top) resolved_.push_back(r);
      else
        diag_.warning(r.loc, std::string("ROUTE ") + (fromFound ? "toNode" : "fromNode") + " '" +
                                 (fromFound ? r.toNode : r.fromNode) +
                                 "' names no DEF in this " +
                                 (ns.proto ? "prototype body" : "file") + "; ROUTE ignored");
      continue;
    }
    for (const Connection& f : from)
      for (const Connection& t : to) {
        Route out = r;
        out.from = f.node, out.fromField = f.field;
        out.to = t.node, out.toField = t.field;
        resolved_.push_back(std::move(out));
      }
  }
}

NodePtr SceneBuilder::resolveUse(const syntax::Element& e, const char* use) {
  auto it = ns_->defs.find(use);
  if (it == ns_->defs.end() && importAhead(use)) it = ns_->defs.find(use);
  if (it == ns_->defs.end()) {
    warn(e, "USE '" + std::string(use) + "' names no earlier DEF; ignored");
    return nullptr;
  }
  if (ancestors_.count(it->second.get())) {
    warn(e, "USE '" + std::string(use) + "' inside its own DEF would make a cycle; ignored");
    return nullptr;
  }
  // A ProtoInstance USE names the instance's first node, whatever its type.
  if (it->second->typeName != e.name && std::string_view(e.name) != "ProtoInstance" &&
      !isQuiet(*it->second))
    warn(e, "USE '" + std::string(use) + "' is a <" + std::string(it->second->typeName) +
                ">, not a <" + e.name + ">");
  for (const syntax::Attribute& a : e.attributes)
    // A ProtoInstance's name is the prototype's, which a USE may repeat.
    if (!isStructuralAttribute(a.name) && !(std::string_view(e.name) == "ProtoInstance" && std::string_view(a.name) == "name"))
      warn(e, "field '" + std::string(a.name) + "' on a USE node is ignored");
  return it->second;
}

namespace {

// A front end's binary numbers (syntax::Numbers) as a value of `type`, or nullopt when they do
// not make one (a count that is not a whole number of tuples, floats for an MFInt32).
std::optional<FieldValue> fieldValueOf(FieldType type, const syntax::Numbers& n) {
  auto tuples = [&](auto tag, size_t width) -> std::optional<FieldValue> {
    using T = decltype(tag);
    if (!n.floats || n.count % width != 0) return std::nullopt;
    std::vector<T> out(n.count / width);
    if (n.count > 0) std::memcpy(out.data(), n.floats, n.count * sizeof(float));  // (out.data() may be null)
    return FieldValue(std::move(out));
  };
  switch (type) {
    case FieldType::MFInt32:
      if (!n.ints) return std::nullopt;
      return FieldValue(std::vector<int32_t>(n.ints, n.ints + n.count));
    case FieldType::MFFloat: return tuples(float{}, 1);
    case FieldType::MFVec2f: return tuples(glm::vec2{}, 2);
    case FieldType::MFVec3f:
    case FieldType::MFColor: return tuples(glm::vec3{}, 3);
    case FieldType::MFColorRGBA:
    case FieldType::MFRotation: return tuples(glm::vec4{}, 4);
    default: return std::nullopt;
  }
}

}  // namespace

void SceneBuilder::parseFields(const syntax::Element& e, const NodeType& type, Node& node) {
  for (const syntax::Attribute& a : e.attributes) {
    std::string_view name = a.name;
    if (isStructuralAttribute(name)) continue;
    auto binding = std::find_if(type.fields.begin(), type.fields.end(),
                                [&](const FieldBinding& f) { return f.name == name; });
    if (binding != type.fields.end() && !binding->parse) {
      warn(e, "field '" + std::string(name) + "' of <" + e.name + "> is " +
                  (binding->access == Access::OutputOnly ? "outputOnly" : "inputOnly") +
                  ": only events set it; ignored");
    } else if (binding != type.fields.end() && a.numbers.given()) {
      if (std::optional<FieldValue> value = fieldValueOf(binding->type, a.numbers); value && binding->set)
        binding->set(node, *value);
      else
        warn(e, "field '" + std::string(name) + "' of <" + e.name + ">: " + std::to_string(a.numbers.count) +
                    " numbers do not make a " + std::string(fieldTypeName(binding->type)) + "; default kept");
    } else if (binding != type.fields.end()) {
      std::string scaled;
      std::string err = binding->parse(node, inDefaultUnits(type, *binding, a.value, scaled));
      if (err.starts_with(kValueKept))
        warn(e, "field '" + std::string(name) + "' of <" + e.name +
                    ">: " + err.substr(kValueKept.size()));
      else if (!err.empty())
        warn(e, "field '" + std::string(name) + "' of <" + e.name + ">: " + err +
                    "; default kept");
    } else if (std::find(type.inertFields.begin(), type.inertFields.end(), name) ==
                   type.inertFields.end() &&
               name != "metadata") {
      warn(e, "unknown field '" + std::string(name) + "' of <" + e.name + ">; ignored");
    }
  }
}

bool SceneBuilder::assignValue(const syntax::Element& where, const NodeType& type, Node& node,
                         std::string_view name, const ProtoValue& value) {
  if (value.isNodes) {
    auto slot = std::find_if(type.slots.begin(), type.slots.end(),
                             [&](const SlotBinding& s) { return s.name == name; });
    if (slot == type.slots.end()) return false;
    if (slot->clear) slot->clear(node);
    for (const NodePtr& child : value.nodes)
      if (!slot->assign(node, child))
        warn(where, "field '" + std::string(name) + "' of <" + std::string(type.name) +
                        "> cannot hold a <" + std::string(child->typeName) + ">; ignored");
    return true;
  }
  const FieldBinding* binding = nullptr;
  for (const FieldBinding& f : type.fields)
    if (f.name == name) binding = &f;
  if (!binding) binding = findField(type, name);
  if (!binding) return false;
  if (!binding->parse || value.text.empty()) return true;  // events only, or nothing to set
  std::string scaled;
  std::string err = binding->parse(node, inDefaultUnits(type, *binding, value.text, scaled));
  if (!err.empty() && !err.starts_with(kValueKept))
    warn(where, "field '" + std::string(name) + "' of <" + std::string(type.name) + ">: " + err +
                    "; default kept");
  return true;
}

// Returns the height of `node`'s subgraph: 1 plus the tallest child kept.
int SceneBuilder::parseChildren(const syntax::Element& e, const NodeType& type, Node& node) {
  int height = 1;
  for (const syntax::Element* c : e.each()) {
    // X3D allows a ROUTE wherever a node may be (19776-1, 4.3.7); where it is changes nothing.
    if (statement(*c)) continue;
    if (std::string_view(c->name) == "IS") continue;  // applyIs() reads it
    NodePtr child = parseNode(*c);
    if (!child || isQuiet(*child)) continue;
    int childHeight = heightOf(*child);
    if (childHeight >= kMaxSceneDepth) {
      warn(*c, "<" + std::string(c->name) + "> would make the scene graph deeper than " +
                   std::to_string(kMaxSceneDepth) + " levels (through USE); ignored");
      continue;
    }
    height = std::max(height, childHeight + 1);
    std::string_view container = containerFieldOf(*c, *child);
    auto slot = std::find_if(type.slots.begin(), type.slots.end(),
                             [&](const SlotBinding& s) { return s.name == container; });
    if (slot == type.slots.end())
      warn(*c, "<" + std::string(e.name) + "> has no field '" + std::string(container) +
                   "' to hold <" + c->name + ">; ignored");
    else if (!slot->assign(node, child))
      warn(*c, "field '" + std::string(container) + "' of <" + e.name + "> cannot hold a <" +
                   c->name + ">; ignored");
  }
  return height;
}

int SceneBuilder::heightOf(const Node& node) const {
  auto it = height_.find(&node);
  return it == height_.end() ? 1 : it->second;
}

void SceneBuilder::registerDef(const syntax::Element& e, const NodePtr& node) {
  const char* def = e.attribute("DEF");
  if (!def) return;
  node->defName = def;
  if (ns_->defs.count(def)) warn(e, "DEF '" + std::string(def) + "' redefined; later USEs see this one");
  ns_->defs[def] = node;
}

// The warning policy: an unsupported node type is reported once per file, at its first
// instance, with how many there are; each instance (and its children) is skipped, the rest of
// the scene kept. A DEF on one still names a stand-in, so ROUTEs to it (a Script's, say) are
// dropped without a second warning.
void SceneBuilder::defineStandIn(const syntax::Element& e, std::string_view typeName) {
  if (!e.attribute("DEF")) return;
  auto standIn = std::make_shared<Node>();
  standIn->typeName = internTypeName(typeName);
  standIn->loc = at(e.line);
  registerDef(e, standIn);
}

void SceneBuilder::noteUnsupported(const syntax::Element& e) {
  auto it = std::find_if(unsupported_.begin(), unsupported_.end(), [&](const Unsupported& u) {
    return u.file == ns_->file && u.type == e.name;
  });
  if (it == unsupported_.end()) unsupported_.push_back({ns_->file, e.name, e.line, 1});
  else ++it->count;
  defineStandIn(e, e.name);
}

void SceneBuilder::reportUnsupported() {
  for (const Unsupported& u : unsupported_) {
    std::string many = u.count > 1 ? " (" + std::to_string(u.count) + " in this file)" : "";
    if (u.count > 1)
      diag_.warning({u.file, u.line}, "unknown node <" + u.type + ">" + many +
                                          "; they and their children are ignored");
    else
      diag_.warning({u.file, u.line},
                    "unknown node <" + u.type + ">; it and its children are ignored");
  }
}

NodePtr SceneBuilder::parseNode(const syntax::Element& e) {
  if (const char* use = e.attribute("USE")) return resolveUse(e, use);
  if (std::string_view(e.name) == "ProtoInstance") return parseProtoInstance(e);
  const NodeType* type = findNodeType(e.name);
  if (!type) {
    noteUnsupported(e);
    return nullptr;
  }
  if (type->kind() == NodeKind::Script) return parseScript(e, *type);
  NodePtr node = type->create();
  node->loc = at(e.line);
  node->version = ns_->version;
  if (protoNesting_ > 0) ++protoNodes_;
  registerDef(e, node);
  if (type->noPicture) {
    // Its fields and children show nothing, but a DEF among the children may be USEd
    // elsewhere (editors keep nodes inside MetadataSets): parse them, keep none.
    for (const syntax::Element* c : e.each())
      if (!statement(*c) && std::string_view(c->name) != "IS") parseNode(*c);
    return node;
  }
  parseFields(e, *type, *node);
  ancestors_.insert(node.get());
  int height = parseChildren(e, *type, *node);
  applyIs(e, *type, node);
  ancestors_.erase(node.get());
  if (node->kind == NodeKind::Inline) {
    auto* inlined = static_cast<Inline*>(node.get());
    loadInline(e, *inlined);
    if (auto it = inlineOf_.find(inlined); it != inlineOf_.end())
      height = std::max(height, it->second->height + 1);
  }
  height_[node.get()] = height;
  return node;
}

}  // namespace x3d::detail
