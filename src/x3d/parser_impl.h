// The parser's insides, shared by parser.cpp (nodes, fields, ROUTEs, the warning policy),
// parser_protos.cpp (ProtoDeclare, ProtoInstance, IS, ExternProtoDeclare) and parser_inline.cpp
// (Inline, IMPORT, EXPORT). Not part of the x3d interface.
//
// Every file and every prototype instance is its own DEF namespace (X3D 4.4.7): a Namespace
// holds its DEFs, the prototypes declared so far, its ROUTEs (resolved to nodes when the
// namespace is done) and what it EXPORTs. Nodes are built once and shared, as USE shares them.
#pragma once
#include <tinyxml2.h>

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "base/url_resolver.h"
#include "x3d/diagnostics.h"
#include "x3d/long_attributes.h"
#include "x3d/node_types.h"
#include "x3d/nodes.h"
#include "x3d/nodes_grouping.h"
#include "x3d/parser.h"

namespace x3d::detail {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

// Prototype instances inside prototype bodies, deeper than this, are refused (a runaway chain
// of nested prototypes; the XML itself is finite, so this bounds work, not correctness).
inline constexpr int kMaxProtoNesting = 64;
// Nodes made by expanding prototype instances, in all: a chain of prototypes each instancing
// the previous one twice is small XML but an exponential number of nodes.
inline constexpr size_t kMaxProtoNodes = 500'000;

struct ProtoField {
  std::string name, type, access;
  const XMLElement* element = nullptr;  // <field>: its value attribute or node children
  bool holdsNodes() const { return type == "SFNode" || type == "MFNode"; }
};

struct ProtoDecl;
using ProtoMap = std::unordered_map<std::string, std::shared_ptr<const ProtoDecl>>;

struct ProtoDecl {
  std::string name;
  std::string file;  // where the body is: messages and relative urls inside it use this file
  std::vector<ProtoField> fields;
  const XMLElement* body = nullptr;  // <ProtoBody>
  ProtoMap scope;                    // the prototypes declared before this one, in its file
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
  ProtoContext* proto = nullptr;  // set inside a ProtoBody
  bool top = false;               // the main file: unresolved ROUTEs are left to the animation
};

// What an Inline of one file gives, shared by every Inline of that file.
struct InlinedFile {
  std::vector<NodePtr> roots;
  std::unordered_map<std::string, NodePtr> exports;
  int height = 1;
};

// A file's XML document, with the long field values that stay in the file's text
// (long_attributes.h): loadXml() makes it of `text`.
struct XmlFile {
  std::string text;
  LiftedXml lifted;
  tinyxml2::XMLDocument document;
};

class Parser {
 public:
  Parser(Diagnostics& diagnostics, const base::UrlResolver& urls) : diag_(diagnostics), urls_(urls) {}
  // Parses the main document into `scene` (its file name is scene.file).
  void parseDocument(const XmlFile& file, Scene& scene);

 private:
  // parser.cpp
  FileLoc at(int line) const { return {ns_->file, line}; }
  void warn(const XMLElement& e, std::string message) {
    diag_.warning(at(e.GetLineNum()), std::move(message));
  }
  std::string_view containerFieldOf(const XMLElement& e, const Node& node) const;
  Route parseRoute(const XMLElement& e);
  // ROUTE, ProtoDeclare, ExternProtoDeclare, IMPORT, EXPORT: true if `e` was one.
  bool statement(const XMLElement& e);
  void parseSceneChildren(const XMLElement& sceneElement, std::vector<NodePtr>& roots);
  // One warning per UNIT statement of <head> that would change a value: they are not applied.
  void warnUnappliedUnits(const XMLElement& root);
  NodePtr resolveUse(const XMLElement& e, const char* use);
  void parseFields(const XMLElement& e, const NodeType& type, Node& node);
  // A field's value, from its file where it was left there (keepInFile in parser.cpp).
  std::string_view fieldText(const XMLElement& e, const tinyxml2::XMLAttribute& a) const;
  int parseChildren(const XMLElement& e, const NodeType& type, Node& node);
  int heightOf(const Node& node) const;
  NodePtr parseNode(const XMLElement& e);
  void registerDef(const XMLElement& e, const NodePtr& node);
  void noteUnsupported(const XMLElement& e);
  // A DEF on a node that is not kept (unsupported, or an instance of a prototype that could
  // not be found) names a stand-in of a type no table knows: USE and ROUTEs of it are dropped
  // without a second warning.
  void defineStandIn(const XMLElement& e, std::string_view typeName);
  void reportUnsupported();
  void resolveRoutes(Namespace& ns);
  // Sets a field or slot of `node` named `name` from a prototype value; false if it has none.
  bool assignValue(const XMLElement& where, const NodeType& type, Node& node,
                   std::string_view name, const ProtoValue& value);

  // parser_protos.cpp
  void declareProto(const XMLElement& e);
  void declareExternProto(const XMLElement& e);
  std::vector<ProtoField> interfaceFields(const XMLElement& parent);
  NodePtr parseProtoInstance(const XMLElement& e);
  NodePtr instantiate(const XMLElement& e, const ProtoDecl& decl, ProtoContext& context);
  void applyIs(const XMLElement& e, const NodeType& type, const NodePtr& node);
  void applyConnects(const XMLElement& is, const NodeType& type, const NodePtr& node);
  const ProtoMap* externProtos(const std::string& path);

  // parser_inline.cpp
  void loadInline(const XMLElement& e, Inline& node);
  const InlinedFile* inlinedFile(const XMLElement& e, const std::string& path);
  void importDef(const XMLElement& e);
  void exportDef(const XMLElement& e);
  // `url` relative to the current file; its canonical path is the file's identity.
  base::ResolvedUrl localPath(const std::string& url) const { return urls_.resolve(url, ns_->file); }
  // How messages name an inlined file: as the main file is named (relative to the working
  // folder when it was given so), while `canonical` stays its identity.
  std::string shownPath(const std::string& canonical) const;
  std::string chainTo(const std::string& path) const;  // "a.x3d -> b.x3d -> path"
  // Reads and parses an included file's XML; problems are warnings naming that file.
  const tinyxml2::XMLDocument* loadDocument(const XMLElement& from, const std::string& path,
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
  std::vector<std::unique_ptr<XmlFile>> documents_;  // included files, kept for prototype bodies
  // The values left in each file that has any, by document.
  std::unordered_map<const tinyxml2::XMLDocument*, const LiftedXml*> liftedOf_;
  void registerFile(const XmlFile& file) {
    if (file.lifted.lifted()) liftedOf_[&file.document] = &file.lifted;
  }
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

// Shared with parser.cpp's public functions: file.text -> file.document, errors as diagnostics
// of `severity` naming `fileName`. The text is changed (long_attributes.h) and must stay.
bool loadXml(XmlFile& file, const std::string& fileName, Diagnostics& diagnostics,
             Severity severity);
// Reads a scene file within the size limits; false (with a diagnostic) if it cannot.
bool readSceneFile(const std::string& path, std::string& text, Diagnostics& diagnostics,
                   Severity severity);

}  // namespace x3d::detail
