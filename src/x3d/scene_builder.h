// The SceneBuilder: the neutral tree of a file (syntax.h, from any encoding's front end) to
// the node graph. Shared by scene_builder.cpp (nodes, fields, ROUTEs, the warning policy),
// scene_builder_protos.cpp (ProtoDeclare, ProtoInstance, IS, ExternProtoDeclare) and
// scene_builder_inline.cpp (Inline, IMPORT, EXPORT, whatever the included file's encoding).
// Not part of the x3d interface.
//
// Every file and every prototype instance is its own DEF namespace (X3D 4.4.7): a Namespace
// holds its DEFs, the prototypes declared so far, its ROUTEs (resolved to nodes when the
// namespace is done) and what it EXPORTs. Nodes are built once and shared, as USE shares them.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "base/url_resolver.h"
#include "x3d/diagnostics.h"
#include "x3d/node_types.h"
#include "x3d/nodes.h"
#include "x3d/nodes_grouping.h"
#include "x3d/parser.h"
#include "x3d/script_node.h"
#include "x3d/syntax.h"
#include "x3d/units.h"

namespace x3d::detail {

// Prototype instances inside prototype bodies, deeper than this, are refused (a runaway chain
// of nested prototypes; the XML itself is finite, so this bounds work, not correctness).
inline constexpr int kMaxProtoNesting = 64;
// Nodes made by expanding prototype instances, in all: a chain of prototypes each instancing
// the previous one twice is small XML but an exponential number of nodes.
inline constexpr size_t kMaxProtoNodes = 500'000;

struct ProtoField {
  std::string name, type, access;
  const syntax::Element* element = nullptr;  // <field>: its value attribute or node children
  bool holdsNodes() const { return type == "SFNode" || type == "MFNode"; }
};

struct ProtoDecl;
using ProtoMap = std::unordered_map<std::string, std::shared_ptr<const ProtoDecl>>;

struct ProtoDecl {
  std::string name;
  std::string file;  // where the body is: messages and relative urls inside it use this file
  std::vector<ProtoField> fields;
  const syntax::Element* body = nullptr;  // <ProtoBody>
  ProtoMap scope;                    // the prototypes declared before this one, in its file
  Units units;                       // its file's UNIT statements, which its body's values are in
  int version = 40;                  // its file's X3D version (Node::version)
  bool unresolved = false;  // an ExternProtoDeclare that found no body: instances draw nothing
  const ProtoField* field(std::string_view name) const {
    for (const ProtoField& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  }
};

// A value for an interface field: XML attribute text, or nodes (SFNode, MFNode).
struct ProtoValue {
  bool isNodes = false;
  std::string text;
  std::vector<NodePtr> nodes;
};

// Which body fields each interface field is connected to (IS), for ROUTEs to the instance.
struct Connection {
  NodePtr node;
  std::string field;
};
struct Interface {
  const ProtoDecl* decl = nullptr;
  std::unordered_map<std::string, std::vector<Connection>> connections;  // by interface field
};

// The instance whose body is being parsed: the values IS hands to body fields.
struct ProtoContext {
  const ProtoDecl* decl = nullptr;
  std::unordered_map<std::string, ProtoValue> values;
  std::shared_ptr<Interface> held;  // what ROUTEs by the instance's DEF go through
  Interface* interface = nullptr;   // == held.get()
};

struct Namespace {
  std::string file;
  std::unordered_map<std::string, NodePtr> defs;
  ProtoMap protos;
  std::unordered_map<std::string, std::shared_ptr<Interface>> instances;  // ProtoInstance DEFs
  std::vector<Route> routes;                                              // as written
  std::unordered_map<std::string, NodePtr> exports;                      // EXPORT AS name
  Units units;                    // the file's UNIT statements (a ProtoBody: its declaring file's)
  int version = 40;               // the file's X3D version, as Node::version
  const syntax::Element* scene = nullptr;  // the file's <Scene> (not for a ProtoBody)
  ProtoContext* proto = nullptr;  // set inside a ProtoBody
  bool top = false;               // the main file: unresolved ROUTEs are left to the animation
};

// What an Inline of one file gives, shared by every Inline of that file.
struct InlinedFile {
  std::vector<NodePtr> roots;
  std::unordered_map<std::string, NodePtr> exports;
  int height = 1;
};

class SceneBuilder {
 public:
  SceneBuilder(Diagnostics& diagnostics, const base::UrlResolver& urls) : diag_(diagnostics), urls_(urls) {}
  // Builds the main file's tree into `scene` (its file name is scene.file).
  void build(const syntax::Document& document, Scene& scene);

 private:
  // scene_builder.cpp
  FileLoc at(int line) const { return {ns_->file, line}; }
  void warn(const syntax::Element& e, std::string message) {
    diag_.warning(at(e.line), std::move(message));
  }
  std::string_view containerFieldOf(const syntax::Element& e, const Node& node) const;
  Route parseRoute(const syntax::Element& e);
  // ROUTE, ProtoDeclare, ExternProtoDeclare, IMPORT, EXPORT: true if `e` was one.
  bool statement(const syntax::Element& e);
  void parseSceneChildren(const syntax::Element& sceneElement, std::vector<NodePtr>& roots);
  // The UNIT statements of the file's <head>, into ns_->units; a warning for each that cannot be
  // applied (an unknown category, a factor that is not a positive number).
  void readUnits(const syntax::Element& root);
  // The root's version attribute into ns_->version: "3.3" is 33; none (or unreadable) is the
  // newest rules, X3D 4.
  void readVersion(const syntax::Element& root);
  // `text` for field `binding` of a `type` node, in X3D's default units (into `scratch`).
  std::string_view inDefaultUnits(const NodeType& type, const FieldBinding& binding, std::string_view text,
                                  std::string& scratch) const;
  NodePtr resolveUse(const syntax::Element& e, const char* use);
  void parseFields(const syntax::Element& e, const NodeType& type, Node& node);
  int parseChildren(const syntax::Element& e, const NodeType& type, Node& node);
  int heightOf(const Node& node) const;
  NodePtr parseNode(const syntax::Element& e);
  NodePtr parseScript(const syntax::Element& e, const NodeType& base);  // scene_builder_script.cpp
  void findCode(const syntax::Element& e, Script& script);
  void registerDef(const syntax::Element& e, const NodePtr& node);
  void noteUnsupported(const syntax::Element& e);
  // A DEF on a node that is not kept (unsupported, or an instance of a prototype that could
  // not be found) names a stand-in of a type no table knows: USE and ROUTEs of it are dropped
  // without a second warning.
  void defineStandIn(const syntax::Element& e, std::string_view typeName);
  void reportUnsupported();
  void resolveRoutes(Namespace& ns);
  // Sets a field or slot of `node` named `name` from a prototype value; false if it has none.
  bool assignValue(const syntax::Element& where, const NodeType& type, Node& node,
                   std::string_view name, const ProtoValue& value);

  // scene_builder_protos.cpp
  void declareProto(const syntax::Element& e);
  void declareExternProto(const syntax::Element& e);
  std::vector<ProtoField> interfaceFields(const syntax::Element& parent);
  NodePtr parseProtoInstance(const syntax::Element& e);
  NodePtr instantiate(const syntax::Element& e, const ProtoDecl& decl, ProtoContext& context);
  void keepInstanceFields(Node& first, const ProtoDecl& decl, const Interface& iface);
  void applyIs(const syntax::Element& e, const NodeType& type, const NodePtr& node);
  void applyConnects(const syntax::Element& is, const NodeType& type, const NodePtr& node);
  const ProtoMap* externProtos(const std::string& path);

  // scene_builder_inline.cpp
  void loadInline(const syntax::Element& e, Inline& node);
  const InlinedFile* inlinedFile(const syntax::Element& e, const std::string& path);
  void importDef(const syntax::Element& e);
  // A USE of `name` before the IMPORT that defines it (X_ITE writes every IMPORT after the
  // nodes): that IMPORT of the file's Scene, done now if its Inline is loaded; false if none.
  bool importAhead(const std::string& name);
  void exportDef(const syntax::Element& e);
  // `url` relative to the current file; its canonical path is the file's identity.
  base::ResolvedUrl localPath(const std::string& url) const { return urls_.resolve(url, ns_->file); }
  // How messages name an inlined file: as the main file is named (relative to the working
  // folder when it was given so), while `canonical` stays its identity.
  std::string shownPath(const std::string& canonical) const;
  std::string chainTo(const std::string& path) const;  // "a.x3d -> b.x3d -> path"
  // Reads an included file (any encoding the front ends read) into its tree, kept for the
  // builder's lifetime (prototype bodies are built again at each instance); problems are
  // warnings naming that file. Its root is an <X3D> with a <Scene>.
  const syntax::Element* loadDocument(const syntax::Element& from, const std::string& path,
                                      const char* what);

  Diagnostics& diag_;
  const base::UrlResolver& urls_;
  Namespace* ns_ = nullptr;
  std::vector<Route> resolved_;   // every ROUTE of every namespace, in the order resolved
  std::vector<NodePtr> undrawn_;  // ProtoBody nodes after the first
  std::unordered_set<const Node*> ancestors_;    // nodes being parsed: a USE of one is a cycle
  std::unordered_map<const Node*, int> height_;  // levels below and including each node
  std::vector<std::string> fileChain_;           // files being parsed, outermost first
  bool relativeNames_ = false;                   // the main file was named relative
  std::unordered_map<std::string, InlinedFile> inlined_;  // by canonical path
  std::unordered_map<std::string, ProtoMap> externFiles_;  // by canonical path
  std::unordered_map<const Node*, const InlinedFile*> inlineOf_;  // Inline node -> its file
  std::vector<std::unique_ptr<syntax::Document>> documents_;  // included files
  std::unordered_set<const syntax::Element*> importedEarly_;  // IMPORTs a USE before them made
  int protoNesting_ = 0;
  size_t protoNodes_ = 0;        // nodes made inside prototype bodies
  bool warnedProtoNodes_ = false;
  struct Unsupported {
    std::string file, type;
    int line = 0;
    size_t count = 0;
  };
  std::vector<Unsupported> unsupported_;  // one entry per node type per file
};

}  // namespace x3d::detail
