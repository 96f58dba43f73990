// Prototypes (ISO/IEC 19775-1, 4.4.4; XML encoding 19776-1, 4.4): ProtoDeclare, ProtoInstance
// with fieldValue, IS/connect, ExternProtoDeclare.
//
// An instance is expanded where it is met: its ProtoBody is parsed again, in a namespace of its
// own, with each IS-connected field set from the instance's fieldValue or the interface's
// default. What the instance stands for is the body's first node, so its type decides where
// the instance may go (a Material prototype in `material`...); the body's other nodes are kept
// undrawn (Scene::undrawn) for their TimeSensors, interpolators and ROUTEs. ROUTEs to or from
// the instance's interface fields reach the connected body fields (resolveRoutes()).
//
// X3D requires a prototype to be declared before it is used; an instance of a name not yet
// declared is refused with a warning, even when a declaration follows.
#include <algorithm>
#include <filesystem>

#include "x3d/fields.h"
#include "x3d/scene_builder.h"

namespace x3d::detail {

std::vector<ProtoField> SceneBuilder::interfaceFields(const syntax::Element& parent) {
  std::vector<ProtoField> fields;
  for (const syntax::Element* f : parent.each("field")) {
    ProtoField field{.element = f};
    if (const char* name = f->attribute("name")) field.name = name;
    if (const char* type = f->attribute("type")) field.type = type;
    if (const char* access = f->attribute("accessType")) field.access = access;
    if (field.name.empty()) {
      warn(*f, "<field> without a name; ignored");
      continue;
    }
    fields.push_back(std::move(field));
  }
  return fields;
}

void SceneBuilder::declareProto(const syntax::Element& e) {
  auto decl = std::make_shared<ProtoDecl>();
  if (const char* name = e.attribute("name")) decl->name = name;
  if (decl->name.empty()) return warn(e, "<ProtoDeclare> without a name; ignored");
  decl->file = ns_->file;
  decl->scope = ns_->protos;
  decl->units = ns_->units;
  decl->version = ns_->version;
  if (const syntax::Element* iface = e.firstChild("ProtoInterface"))
    decl->fields = interfaceFields(*iface);
  decl->body = e.firstChild("ProtoBody");
  if (!decl->body) return warn(e, "<ProtoDeclare> '" + decl->name + "' has no <ProtoBody>; ignored");
  if (ns_->protos.count(decl->name))
    warn(e, "prototype '" + decl->name + "' declared again; later instances use this one");
  ns_->protos[decl->name] = std::move(decl);
}

// The prototypes a file declares at its top level, by name (for ExternProtoDeclare urls).
const ProtoMap* SceneBuilder::externProtos(const std::string& path) {
  if (auto it = externFiles_.find(path); it != externFiles_.end()) return &it->second;
  return nullptr;
}

void SceneBuilder::declareExternProto(const syntax::Element& e) {
  std::string name = e.attribute("name") ? e.attribute("name") : "";
  if (name.empty()) return warn(e, "<ExternProtoDeclare> without a name; ignored");
  std::vector<std::string> urls;
  if (const char* url = e.attribute("url")) parseField(url, urls);
  for (const std::string& url : urls) {
    size_t hash = url.find('#');
    std::string file = url.substr(0, hash);
    std::string protoName = hash == std::string::npos ? name : url.substr(hash + 1);
    base::ResolvedUrl resolved = localPath(file);
    if (resolved.kind == base::ResolvedUrl::Kind::Outside) {
      warn(e, "ExternProtoDeclare '" + name + "': url '" + url + "' is " + resolved.why(urls_.rootShown()));
      continue;
    }
    const std::string& path = resolved.canonical;
    std::error_code ec;
    if (!resolved.ok() || !std::filesystem::exists(path, ec)) continue;  // the next url, then
    if (std::find(fileChain_.begin(), fileChain_.end(), path) != fileChain_.end()) {
      warn(e, "ExternProtoDeclare '" + name + "' would include a file being read: " +
                  chainTo(path) + "; url skipped");
      continue;
    }
    if (!externProtos(path)) {
      // Read the file's own declarations (and its ExternProtoDeclares) in a namespace of its own.
      ProtoMap& protos = externFiles_[path];
      const syntax::Element* root = loadDocument(e, path, "ExternProtoDeclare");
      const syntax::Element* scene = root ? root->firstChild("Scene") : nullptr;
      if (scene) {
        Namespace theirs{.file = shownPath(path)};
        Namespace* outer = ns_;
        ns_ = &theirs;
        fileChain_.push_back(path);
        readUnits(*root);
        readVersion(*root);
        for (const syntax::Element* c : scene->each()) {
          std::string_view n = c->name;
          if (n == "ProtoDeclare") declareProto(*c);
          else if (n == "ExternProtoDeclare") declareExternProto(*c);
        }
        fileChain_.pop_back();
        ns_ = outer;
        protos = std::move(theirs.protos);
      }
    }
    const ProtoMap& protos = *externProtos(path);
    if (auto it = protos.find(protoName); it != protos.end()) {
      ns_->protos[name] = it->second;
      return;
    }
  }
  warn(e, "ExternProtoDeclare '" + name +
              "': none of its urls names a readable X3D file that declares the prototype; its "
              "instances are not drawn");
  auto unresolved = std::make_shared<ProtoDecl>();
  unresolved->name = name;
  unresolved->unresolved = true;
  ns_->protos[name] = std::move(unresolved);
}

NodePtr SceneBuilder::parseProtoInstance(const syntax::Element& e) {
  std::string name = e.attribute("name") ? e.attribute("name") : "";
  auto it = ns_->protos.find(name);
  if (it == ns_->protos.end()) {
    warn(e, "<ProtoInstance> of '" + name +
                "': no ProtoDeclare or ExternProtoDeclare before it declares that name (X3D "
                "requires declaration before use); ignored");
    defineStandIn(e, "ProtoInstance");
    return nullptr;
  }
  const ProtoDecl& decl = *it->second;
  if (decl.unresolved) {  // its ExternProtoDeclare said so once
    defineStandIn(e, "ProtoInstance");
    return nullptr;
  }
  if (protoNesting_ >= kMaxProtoNesting) {
    warn(e, "prototype instances nested deeper than " + std::to_string(kMaxProtoNesting) +
                " levels; '" + name + "' ignored");
    return nullptr;
  }
  if (protoNodes_ > kMaxProtoNodes) {
    if (!warnedProtoNodes_)
      warn(e, "prototype instances have made more than " + std::to_string(kMaxProtoNodes) +
                  " nodes (instances of instances?); this and later instances are ignored");
    warnedProtoNodes_ = true;
    return nullptr;
  }
  ProtoContext context{.decl = &decl};
  for (const syntax::Element* v : e.each("fieldValue")) {
    std::string field = v->attribute("name") ? v->attribute("name") : "";
    const ProtoField* declared = decl.field(field);
    if (!declared) {
      warn(*v, "prototype '" + name + "' has no field '" + field + "'; fieldValue ignored");
      continue;
    }
    ProtoValue value;
    if (const char* text = v->attribute("value"); text || !declared->holdsNodes()) {
      value.text = text ? text : "";
    } else {
      value.isNodes = true;
      for (const syntax::Element* c : v->each())
        if (NodePtr node = parseNode(*c); node && node->type)
          value.nodes.push_back(std::move(node));
    }
    context.values[field] = std::move(value);
  }
  // Inside a body, the instance's own IS hands the outer instance's values on.
  std::vector<std::pair<std::string, std::string>> forwarded;  // (this field, outer field)
  for (const syntax::Element* is : e.each("IS")) {
    for (const syntax::Element* c : is->each("connect")) {
      const char* nodeField = c->attribute("nodeField");
      const char* protoField = c->attribute("protoField");
      if (!nodeField || !protoField || !ns_->proto) {
        warn(*c, ns_->proto ? "<connect> needs nodeField and protoField; ignored"
                            : "<IS> outside a ProtoBody; ignored");
        continue;
      }
      if (auto outer = ns_->proto->values.find(protoField); outer != ns_->proto->values.end())
        context.values[nodeField] = outer->second;
      forwarded.emplace_back(nodeField, protoField);
    }
  }
  NodePtr first = instantiate(e, decl, context);
  if (!first) return nullptr;
  const Interface& iface = *context.interface;
  keepInstanceFields(*first, decl, iface);
  if (ns_->proto)
    for (const auto& [mine, outer] : forwarded) {
      auto& to = ns_->proto->interface->connections[outer];
      if (auto from = iface.connections.find(mine); from != iface.connections.end())
        to.insert(to.end(), from->second.begin(), from->second.end());
    }
  if (const char* def = e.attribute("DEF")) {
    // The DEF names the first node for USE; ROUTEs to it go through the interface.
    if (ns_->defs.count(def)) warn(e, "DEF '" + std::string(def) + "' redefined; later USEs see this one");
    ns_->defs[def] = first;
    ns_->instances[def] = context.held;
  }
  return first;
}

// The instance's interface fields on the node that stands for it, for scripts. A body whose
// first node is itself an instance stands for both: the outer instance's fields come first.
void SceneBuilder::keepInstanceFields(Node& first, const ProtoDecl& decl, const Interface& iface) {
  auto fields = std::make_shared<std::vector<InstanceField>>();
  for (const ProtoField& f : decl.fields) {
    InstanceField kept{.name = f.name, .access = f.access};
    if (auto c = iface.connections.find(f.name); c != iface.connections.end())
      for (const Connection& to : c->second) kept.targets.emplace_back(to.node, to.field);
    fields->push_back(std::move(kept));
  }
  if (first.instanceFields)
    for (const InstanceField& inner : *first.instanceFields)
      if (!decl.field(inner.name)) fields->push_back(inner);
  first.instanceFields = std::move(fields);
}

NodePtr SceneBuilder::instantiate(const syntax::Element& e, const ProtoDecl& decl, ProtoContext& context) {
  context.held = std::make_shared<Interface>(Interface{.decl = &decl});
  context.interface = context.held.get();
  Namespace body{.file = decl.file, .protos = decl.scope, .units = decl.units, .version = decl.version, .proto = &context};
  Namespace* outer = ns_;
  ns_ = &body;
  ++protoNesting_;
  // Defaults for fields the instance left out; node defaults are parsed per instance.
  for (const ProtoField& f : decl.fields) {
    if (context.values.count(f.name)) continue;
    ProtoValue value;
    if (f.holdsNodes()) {  // its children, or none: NULL, which IS hands on too
      value.isNodes = true;
      for (const syntax::Element* c : f.element->each())
        if (NodePtr node = parseNode(*c); node && node->type)
          value.nodes.push_back(std::move(node));
    } else if (const char* text = f.element->attribute("value")) {
      value.text = text;
    } else {
      continue;  // no value given anywhere: the body field keeps its own default
    }
    context.values[f.name] = std::move(value);
  }
  NodePtr first;
  for (const syntax::Element* c : decl.body->each()) {
    if (statement(*c)) continue;
    NodePtr node = parseNode(*c);
    if (!node || !node->type) continue;
    if (!first) first = std::move(node);
    else undrawn_.push_back(std::move(node));
  }
  resolveRoutes(body);
  --protoNesting_;
  ns_ = outer;
  if (!first) warn(e, "prototype '" + decl.name + "' has no node in its ProtoBody; ignored");
  return first;
}

// IS (19776-1, 4.4.3): each <connect> sets the body node's field from the instance's value
// for the interface field, and records the pair for ROUTEs to the instance.
void SceneBuilder::applyIs(const syntax::Element& e, const NodeType& type, const NodePtr& node) {
  // Exporters write one <IS> per connection as often as one for all.
  for (const syntax::Element* is : e.each("IS"))
    if (!ns_->proto) return warn(*is, "<IS> outside a ProtoBody; ignored");
  for (const syntax::Element* is : e.each("IS"))
    applyConnects(*is, type, node);
}

void SceneBuilder::applyConnects(const syntax::Element& is, const NodeType& type, const NodePtr& node) {
  const ProtoDecl& decl = *ns_->proto->decl;
  for (const syntax::Element* c : is.each("connect")) {
    const char* nodeField = c->attribute("nodeField");
    const char* protoField = c->attribute("protoField");
    if (!nodeField || !protoField) {
      warn(*c, "<connect> needs nodeField and protoField; ignored");
      continue;
    }
    if (!decl.field(protoField)) {
      warn(*c, "prototype '" + decl.name + "' has no field '" + protoField + "'; connect ignored");
      continue;
    }
    ns_->proto->interface->connections[protoField].push_back({node, nodeField});
    auto value = ns_->proto->values.find(protoField);
    ProtoValue none;
    if (!assignValue(*c, type, *node, nodeField,
                     value == ns_->proto->values.end() ? none : value->second))
      warn(*c, "<" + std::string(type.name) + "> has no field '" + nodeField + "'; connect ignored");
  }
}

}  // namespace x3d::detail
