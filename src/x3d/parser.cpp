#include "x3d/parser.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "base/huge_pages.h"
#include "x3d/fields.h"
#include "x3d/long_attributes.h"
#include "x3d/node_types.h"
#include "x3d/parser_impl.h"

namespace x3d::detail {
namespace {

// Attributes of every element that are not fields.
bool isStructuralAttribute(std::string_view name) {
  return name == "DEF" || name == "USE" || name == "containerField" || name == "class" ||
         name == "id";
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

void Parser::parseDocument(const XmlFile& file, Scene& scene) {
  const tinyxml2::XMLDocument& doc = file.document;
  registerFile(file);
  Namespace top{.file = scene.file, .top = true};
  ns_ = &top;
  std::error_code ec;
  std::filesystem::path canonical = std::filesystem::weakly_canonical(scene.file, ec);
  fileChain_.push_back(ec ? scene.file : canonical.string());
  relativeNames_ = std::filesystem::path(scene.file).is_relative();
  const XMLElement* root = doc.RootElement();
  if (!root || std::string_view(root->Name()) != "X3D") {
    diag_.error(at(root ? root->GetLineNum() : 1),
                "the root element must be <X3D>, found <" + std::string(root ? root->Name() : "") +
                    ">");
    return;
  }
  const XMLElement* sceneElement = root->FirstChildElement("Scene");
  if (!sceneElement) {
    diag_.error(at(root->GetLineNum()), "<X3D> has no <Scene>");
    return;
  }
  warnUnappliedUnits(*root);
  parseSceneChildren(*sceneElement, scene.roots);
  resolveRoutes(top);
  reportUnsupported();
  scene.defs = std::move(top.defs);
  scene.routes = std::move(resolved_);  // in document order per namespace
  scene.undrawn = std::move(undrawn_);
  ns_ = nullptr;
}

// X3D 4.3.6: a UNIT statement scales every value of its category (length, angle, mass, force)
// in the file. vkx3d reads values in the default units; a file whose lengths are in km would
// otherwise render wrong without a word.
void Parser::warnUnappliedUnits(const XMLElement& root) {
  const XMLElement* head = root.FirstChildElement("head");
  for (const XMLElement* u = head ? head->FirstChildElement("unit") : nullptr; u;
       u = u->NextSiblingElement("unit")) {
    double factor = u->DoubleAttribute("conversionFactor", 1.0);
    if (factor == 1.0) continue;
    const char* category = u->Attribute("category");
    warn(*u, std::string("UNIT ") + (category ? category : "?") + " (conversionFactor " +
                 (u->Attribute("conversionFactor") ? u->Attribute("conversionFactor") : "") +
                 ") is not applied: values are read in the default units");
  }
}

void Parser::parseSceneChildren(const XMLElement& sceneElement, std::vector<NodePtr>& roots) {
  for (const XMLElement* e = sceneElement.FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (statement(*e)) continue;
    NodePtr node = parseNode(*e);
    if (!node || isQuiet(*node)) continue;
    std::string_view container = containerFieldOf(*e, *node);
    if (container != "children")
      warn(*e, "<" + std::string(e->Name()) + "> with containerField '" + std::string(container) +
                   "' cannot be a child of <Scene>; ignored");
    else
      roots.push_back(std::move(node));
  }
}

bool Parser::statement(const XMLElement& e) {
  std::string_view name = e.Name();
  if (name == "ROUTE") ns_->routes.push_back(parseRoute(e));
  else if (name == "ProtoDeclare") declareProto(e);
  else if (name == "ExternProtoDeclare") declareExternProto(e);
  else if (name == "IMPORT") importDef(e);
  else if (name == "EXPORT") exportDef(e);
  else return false;
  return true;
}

std::string_view Parser::containerFieldOf(const XMLElement& e, const Node& node) const {
  if (const char* explicitField = e.Attribute("containerField")) return explicitField;
  const NodeType* type = findNodeType(node.typeName);
  return type ? type->containerField : "children";
}

Route Parser::parseRoute(const XMLElement& e) {
  Route route{.loc = at(e.GetLineNum())};
  auto get = [&](const char* name, std::string& out) {
    if (const char* value = e.Attribute(name)) out = value;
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
void Parser::resolveRoutes(Namespace& ns) {
  using Ends = std::vector<Connection>;
  auto ends = [&](const std::string& node, const std::string& field, bool& found) {
    found = true;
    if (auto inst = ns.instances.find(node); inst != ns.instances.end()) {
      const Interface& iface = *inst->second;
      if (auto c = iface.connections.find(field); c != iface.connections.end()) return c->second;
      if (iface.decl && iface.decl->field(field)) return Ends{};  // declared, connected to nothing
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

NodePtr Parser::resolveUse(const XMLElement& e, const char* use) {
  auto it = ns_->defs.find(use);
  if (it == ns_->defs.end()) {
    warn(e, "USE '" + std::string(use) + "' names no earlier DEF; ignored");
    return nullptr;
  }
  if (ancestors_.count(it->second.get())) {
    warn(e, "USE '" + std::string(use) + "' inside its own DEF would make a cycle; ignored");
    return nullptr;
  }
  // A ProtoInstance USE names the instance's first node, whatever its type.
  if (it->second->typeName != e.Name() && std::string_view(e.Name()) != "ProtoInstance" &&
      !isQuiet(*it->second))
    warn(e, "USE '" + std::string(use) + "' is a <" + std::string(it->second->typeName) +
                ">, not a <" + e.Name() + ">");
  for (const XMLAttribute* a = e.FirstAttribute(); a; a = a->Next())
    if (!isStructuralAttribute(a->Name()))
      warn(e, "field '" + std::string(a->Name()) + "' on a USE node is ignored");
  return it->second;
}

void Parser::parseFields(const XMLElement& e, const NodeType& type, Node& node) {
  for (const XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    std::string_view name = a->Name();
    if (isStructuralAttribute(name)) continue;
    auto binding = std::find_if(type.fields.begin(), type.fields.end(),
                                [&](const FieldBinding& f) { return f.name == name; });
    if (binding != type.fields.end() && !binding->parse) {
      warn(e, "field '" + std::string(name) + "' of <" + e.Name() + "> is " +
                  (binding->access == Access::OutputOnly ? "outputOnly" : "inputOnly") +
                  ": only events set it; ignored");
    } else if (binding != type.fields.end()) {
      std::string err = binding->parse(node, fieldText(e, *a));
      if (err.starts_with(kValueKept))
        warn(e, "field '" + std::string(name) + "' of <" + e.Name() +
                    ">: " + err.substr(kValueKept.size()));
      else if (!err.empty())
        warn(e, "field '" + std::string(name) + "' of <" + e.Name() + ">: " + err +
                    "; default kept");
    } else if (std::find(type.inertFields.begin(), type.inertFields.end(), name) ==
                   type.inertFields.end() &&
               name != "metadata") {
      warn(e, "unknown field '" + std::string(name) + "' of <" + e.Name() + ">; ignored");
    }
  }
}

std::string_view Parser::fieldText(const XMLElement& e, const tinyxml2::XMLAttribute& a) const {
  if (a.Value()[0] != kPlaceholder) return a.Value();
  auto it = liftedOf_.find(e.GetDocument());
  return it == liftedOf_.end() ? std::string_view(a.Value()) : attributeValue(*it->second, a);
}

bool Parser::assignValue(const XMLElement& where, const NodeType& type, Node& node,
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
  std::string err = binding->parse(node, value.text);
  if (!err.empty() && !err.starts_with(kValueKept))
    warn(where, "field '" + std::string(name) + "' of <" + std::string(type.name) + ">: " + err +
                    "; default kept");
  return true;
}

// Returns the height of `node`'s subgraph: 1 plus the tallest child kept.
int Parser::parseChildren(const XMLElement& e, const NodeType& type, Node& node) {
  int height = 1;
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    // X3D allows a ROUTE wherever a node may be (19776-1, 4.3.7); where it is changes nothing.
    if (statement(*c)) continue;
    if (std::string_view(c->Name()) == "IS") continue;  // applyIs() reads it
    NodePtr child = parseNode(*c);
    if (!child || isQuiet(*child)) continue;
    int childHeight = heightOf(*child);
    if (childHeight >= kMaxSceneDepth) {
      warn(*c, "<" + std::string(c->Name()) + "> would make the scene graph deeper than " +
                   std::to_string(kMaxSceneDepth) + " levels (through USE); ignored");
      continue;
    }
    height = std::max(height, childHeight + 1);
    std::string_view container = containerFieldOf(*c, *child);
    auto slot = std::find_if(type.slots.begin(), type.slots.end(),
                             [&](const SlotBinding& s) { return s.name == container; });
    if (slot == type.slots.end())
      warn(*c, "<" + std::string(e.Name()) + "> has no field '" + std::string(container) +
                   "' to hold <" + c->Name() + ">; ignored");
    else if (!slot->assign(node, child))
      warn(*c, "field '" + std::string(container) + "' of <" + e.Name() + "> cannot hold a <" +
                   c->Name() + ">; ignored");
  }
  return height;
}

int Parser::heightOf(const Node& node) const {
  auto it = height_.find(&node);
  return it == height_.end() ? 1 : it->second;
}

void Parser::registerDef(const XMLElement& e, const NodePtr& node) {
  const char* def = e.Attribute("DEF");
  if (!def) return;
  node->defName = def;
  if (ns_->defs.count(def)) warn(e, "DEF '" + std::string(def) + "' redefined; later USEs see this one");
  ns_->defs[def] = node;
}

// The warning policy: an unsupported node type is reported once per file, at its first
// instance, with how many there are; each instance (and its children) is skipped, the rest of
// the scene kept. A DEF on one still names a stand-in, so ROUTEs to it (a Script's, say) are
// dropped without a second warning.
void Parser::defineStandIn(const XMLElement& e, std::string_view typeName) {
  if (!e.Attribute("DEF")) return;
  auto standIn = std::make_shared<Node>();
  standIn->typeName = internTypeName(typeName);
  standIn->loc = at(e.GetLineNum());
  registerDef(e, standIn);
}

void Parser::noteUnsupported(const XMLElement& e) {
  auto it = std::find_if(unsupported_.begin(), unsupported_.end(), [&](const Unsupported& u) {
    return u.file == ns_->file && u.type == e.Name();
  });
  if (it == unsupported_.end()) unsupported_.push_back({ns_->file, e.Name(), e.GetLineNum(), 1});
  else ++it->count;
  defineStandIn(e, e.Name());
}

void Parser::reportUnsupported() {
  for (const Unsupported& u : unsupported_) {
    std::string many = u.count > 1 ? " (" + std::to_string(u.count) + " in this file)" : "";
    if (u.type == "Script")
      diag_.warning({u.file, u.line}, "<Script>" + many +
                                          " is not run: vkx3d has no scripting; ignored");
    else if (u.count > 1)
      diag_.warning({u.file, u.line}, "unknown node <" + u.type + ">" + many +
                                          "; they and their children are ignored");
    else
      diag_.warning({u.file, u.line},
                    "unknown node <" + u.type + ">; it and its children are ignored");
  }
}

NodePtr Parser::parseNode(const XMLElement& e) {
  if (const char* use = e.Attribute("USE")) return resolveUse(e, use);
  if (std::string_view(e.Name()) == "ProtoInstance") return parseProtoInstance(e);
  const NodeType* type = findNodeType(e.Name());
  if (!type) {
    noteUnsupported(e);
    return nullptr;
  }
  NodePtr node = type->create();
  node->loc = at(e.GetLineNum());
  if (protoNesting_ > 0) ++protoNodes_;
  registerDef(e, node);
  if (type->noPicture) {
    // Its fields and children show nothing, but a DEF among the children may be USEd
    // elsewhere (editors keep nodes inside MetadataSets): parse them, keep none.
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
      if (!statement(*c) && std::string_view(c->Name()) != "IS") parseNode(*c);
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

// --- Reading files ------------------------------------------------------------------------------

namespace {

// The long values that Parser::parseFields reads (through fieldText) stay in the file: the
// non-structural attributes of elements that are nodes. Any other element or attribute is
// read from tinyxml2 and gets its value back.
bool keepInFile(const XMLElement& e, const char* attribute) {
  return !isStructuralAttribute(attribute) && findNodeType(e.Name()) != nullptr;
}

}  // namespace

bool loadXml(XmlFile& file, const std::string& fileName, Diagnostics& diagnostics,
             Severity severity) {
  file.lifted = liftLongAttributes(file.text);
  const std::string_view text = file.lifted.lifted() ? std::string_view(file.lifted.text) : file.text;
  tinyxml2::XMLDocument& doc = file.document;
  if (doc.Parse(text.data(), text.size()) == tinyxml2::XML_SUCCESS) {
    restoreLongAttributes(doc, file.lifted, keepInFile);
    return true;
  }
  auto report = [&](int line, std::string message) {
    if (severity == Severity::Error) diagnostics.error({fileName, line}, std::move(message));
    else diagnostics.warning({fileName, line}, std::move(message));
  };
  // tinyxml2's ErrorStr() repeats the line; ErrorName() plus our own wording reads better.
  if (doc.ErrorID() == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED) {
    report(doc.ErrorLineNum(), "elements nested deeper than " +
                                   std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) +
                                   " levels: the limit of the XML reader (tinyxml2)");
    return false;
  }
  std::string detail = doc.ErrorName();
  if (const char* str = doc.ErrorStr()) {
    std::string_view s = str;
    if (auto p = s.find(": "); p != std::string_view::npos) detail = std::string(s.substr(p + 2));
  }
  // tinyxml2's own words ("XMLElement name=Shape") say little to a user; name the usual causes.
  std::string element;
  if (detail.starts_with("XMLElement name=")) element = detail.substr(16);
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      detail = "the file has no XML element (is it empty?)";
      break;
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      detail = "text where an element should be (is this an XML file?)";
      break;
    default:
      if (!element.empty()) detail = "<" + element + "> is broken or not closed (a truncated file?)";
      break;
  }
  report(doc.ErrorLineNum(), "malformed XML: " + detail);
  return false;
}

bool readSceneFile(const std::string& path, std::string& text, Diagnostics& diagnostics,
                   Severity severity) {
  auto report = [&](std::string message) {
    if (severity == Severity::Error) diagnostics.error({path, 0}, std::move(message));
    else diagnostics.warning({path, 0}, std::move(message));
    return false;
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return report("cannot open file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return report(std::string("cannot open file: ") + std::strerror(errno));
  // Bounded reads: a regular file up to 1 GiB (its size known up front), anything else (a
  // pipe, /dev/zero) up to 64 MiB, so an endless stream cannot eat the memory.
  const bool regular = std::filesystem::is_regular_file(path, ec);
  const size_t limit = regular ? size_t(1) << 30 : size_t(64) << 20;
  auto tooLarge = [&] {
    return report(std::string("the file is larger than ") +
                  (regular ? "1 GiB" : "64 MiB (not a regular file)") + "; not read");
  };
  text.clear();
  if (regular) {
    uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > limit) return tooLarge();
    if (!ec) {
      text.reserve(static_cast<size_t>(size));
      adviseHugePages(text.data(), text.capacity());
    }
  }
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (text.size() > limit) return tooLarge();
  }
  return true;
}

}  // namespace x3d::detail

namespace x3d {

namespace {

// `text` is used up (loadXml).
ParseResult parseText(std::string&& text, const std::string& fileName, const ParseOptions& options) {
  ParseResult result;
  result.scene.file = fileName;
  detail::XmlFile file;  // (not {.text = ...}: GCC 12 then warns of lifted.text as maybe uninitialized)
  file.text = std::move(text);
  if (!detail::loadXml(file, fileName, result.diagnostics, Severity::Error)) return result;
  detail::Parser(result.diagnostics, options.urls).parseDocument(file, result.scene);
  return result;
}

}  // namespace

ParseResult parseString(std::string_view xml, const std::string& fileName, const ParseOptions& options) {
  return parseText(std::string(xml), fileName, options);
}

ParseResult parseFile(const std::string& path, const ParseOptions& options) {
  std::string text;
  ParseResult failed;
  failed.scene.file = path;
  if (!detail::readSceneFile(path, text, failed.diagnostics, Severity::Error)) return failed;
  return parseText(std::move(text), path, options);
}

}  // namespace x3d
