#include "x3d/classic_front_end.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <deque>
#include <memory>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "x3d/classic_lexer.h"
#include "x3d/front_end.h"
#include "x3d/node_types.h"

namespace x3d::detail {
namespace {

using namespace classic;

// What the tree's views point into: the file (bracketed values stay in it, their closing ']'
// overwritten by the NUL that ends them) and the names and short values made from it.
struct ClassicFile {
  std::string text;
  std::unordered_set<std::string> names;  // node and field names (a set: stable addresses)
  std::deque<std::string> values;          // values that had to be rewritten or joined
};

// Access names: X3D's and VRML 97's (field, exposedField, eventIn, eventOut).
const char* accessOf(std::string_view w) {
  if (w == "initializeOnly" || w == "field") return "initializeOnly";
  if (w == "inputOutput" || w == "exposedField") return "inputOutput";
  if (w == "inputOnly" || w == "eventIn") return "inputOnly";
  if (w == "outputOnly" || w == "eventOut") return "outputOnly";
  return nullptr;
}

// A field value as the classic text gave it: text in the XML encoding's syntax, or nodes.
struct Value {
  bool isNodes = false;
  std::string_view text;
  std::vector<syntax::Element> nodes;
};

using FieldTypes = std::unordered_map<std::string, std::string>;  // field name -> "SFVec3f"

class ClassicReader {
 public:
  ClassicReader(ClassicFile& file, bool vrml97, std::vector<Diagnostic>& warnings, const std::string& fileName)
      : file_(file),
        // After a UTF-8 byte order mark (the header itself is a comment to the lexer).
        lex_(file.text.data() + (file.text.starts_with("\xEF\xBB\xBF") ? 3 : 0), file.text.data() + file.text.size()),
        vrml97_(vrml97),
        warnings_(warnings),
        fileName_(fileName) {}

  syntax::Element read() {
    syntax::Element root{.name = "X3D", .line = 1};
    syntax::Element head{.name = "head", .line = 1};
    syntax::Element scene{.name = "Scene", .line = 1};
    readHeader(root);
    for (Token t = lex_.next(); t.kind != Kind::End; t = lex_.next()) {
      if (t.kind != Kind::Word) throw unexpected(t, "a node or a statement");
      if (t.text == "PROFILE") {
        root.attributes.push_back({"profile", name(expectWord("a profile name"))});
      } else if (t.text == "COMPONENT") {
        // "COMPONENT name:level", the colon a word of its own or not ("Geometry2D : 2").
        std::string c(expectWord("a component (name:level)").text);
        while (lex_.peek().kind == Kind::Word && (c.ends_with(':') || lex_.peek().text.starts_with(':')))
          c += lex_.next().text;
        size_t colon = c.find(':');
        syntax::Element e{.name = "component", .line = t.line};
        e.attributes.push_back({"name", name(std::string_view(c).substr(0, colon))});
        if (colon != std::string::npos) e.attributes.push_back({"level", name(std::string_view(c).substr(colon + 1))});
        head.children.push_back(std::move(e));
      } else if (t.text == "META") {
        syntax::Element e{.name = "meta", .line = t.line};
        e.attributes.push_back({"name", unquoted(expect(Kind::String, "the META name (a string)"))});
        e.attributes.push_back({"content", unquoted(expect(Kind::String, "the META content (a string)"))});
        head.children.push_back(std::move(e));
      } else if (t.text == "UNIT") {
        syntax::Element e{.name = "unit", .line = t.line};
        e.attributes.push_back({"category", name(expectWord("a UNIT category (angle, force, length, mass)").text)});
        e.attributes.push_back({"name", name(expectWord("a UNIT name").text)});
        Token factor = expectWord("a UNIT conversion factor");
        if (!isNumberStart(factor.text[0])) throw unexpected(factor, "a UNIT conversion factor (a number)");
        e.attributes.push_back({"conversionFactor", name(factor.text)});
        head.children.push_back(std::move(e));
      } else if (!statement(t, scene.children)) {
        scene.children.push_back(nodeStatement(t, {}));
      }
    }
    if (!head.children.empty()) root.children.push_back(std::move(head));
    root.children.push_back(std::move(scene));
    return root;
  }

 private:
  // "#X3D V3.3 utf8" or "#VRML V2.0 utf8": the version, as the XML encoding's version
  // attribute gives it (VRML 97 files are version 2.0).
  void readHeader(syntax::Element& root) {
    std::string_view text = file_.text;
    size_t start = text.find('#');
    if (start == std::string_view::npos) return;
    std::string_view header = text.substr(start, text.find_first_of("\r\n", start) - start);
    size_t v = header.find(" V");
    if (v == std::string_view::npos) return;
    std::string_view version = header.substr(v + 2);
    version = version.substr(0, version.find_first_of(" \t"));
    if (!version.empty()) root.attributes.push_back({"version", name(version)});
  }

  const char* name(std::string_view s) { return file_.names.emplace(s).first->c_str(); }
  std::string_view name(const Token& t) { return name(t.text); }
  std::string_view made(std::string s) { return file_.values.emplace_back(std::move(s)); }

  SyntaxError unexpected(const Token& t, std::string_view wanted) const {
    std::string found = t.kind == Kind::End ? "the end of the file" : "'" + std::string(t.text.substr(0, 40)) + "'";
    return {t.line, t.column, "expected " + std::string(wanted) + ", found " + found};
  }
  Token expect(Kind kind, std::string_view wanted) {
    Token t = lex_.next();
    if (t.kind != kind) throw unexpected(t, wanted);
    return t;
  }
  Token expectWord(std::string_view wanted) { return expect(Kind::Word, wanted); }

  // A string token without its quotes and escapes, as an SFString's XML text is.
  std::string_view unquoted(const Token& t) {
    std::string_view s = t.text.substr(1, t.text.size() - 2);
    if (s.find('\\') == std::string_view::npos) return made(std::string(s));
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) out += s[i] == '\\' && i + 1 < s.size() ? s[++i] : s[i];
    return made(std::move(out));
  }

  // ROUTE, PROTO, EXTERNPROTO, IMPORT, EXPORT (at the top or among a node's fields).
  bool statement(const Token& t, std::vector<syntax::Element>& out) {
    if (t.text == "ROUTE") out.push_back(route(t));
    else if (t.text == "PROTO") out.push_back(proto(t));
    else if (t.text == "EXTERNPROTO") out.push_back(externProto(t));
    else if (t.text == "IMPORT") out.push_back(importStatement(t));
    else if (t.text == "EXPORT") out.push_back(exportStatement(t));
    else return false;
    return true;
  }

  // "node.field" split at the dot.
  std::pair<std::string_view, std::string_view> nodeDotField(std::string_view wanted) {
    Token t = expectWord(wanted);
    size_t dot = t.text.rfind('.');
    if (dot == std::string_view::npos || dot == 0 || dot + 1 == t.text.size()) throw unexpected(t, wanted);
    return {name(t.text.substr(0, dot)), name(t.text.substr(dot + 1))};
  }

  syntax::Element route(const Token& at) {
    syntax::Element e{.name = "ROUTE", .line = at.line};
    auto [fromNode, fromField] = nodeDotField("the ROUTE's source (node.field)");
    Token to = expectWord("TO");
    if (to.text != "TO") throw unexpected(to, "TO");
    auto [toNode, toField] = nodeDotField("the ROUTE's destination (node.field)");
    e.attributes = {{"fromNode", fromNode}, {"fromField", fromField}, {"toNode", toNode}, {"toField", toField}};
    return e;
  }

  syntax::Element importStatement(const Token& at) {
    syntax::Element e{.name = "IMPORT", .line = at.line};
    auto [inlineDef, exported] = nodeDotField("the imported node (inlineDEF.exportedName)");
    e.attributes = {{"inlineDEF", inlineDef}, {"importedDEF", exported}};
    if (lex_.peek().kind == Kind::Word && lex_.peek().text == "AS") {
      lex_.next();
      e.attributes.push_back({"AS", name(expectWord("the name after AS").text)});
    }
    return e;
  }

  syntax::Element exportStatement(const Token& at) {
    syntax::Element e{.name = "EXPORT", .line = at.line};
    e.attributes = {{"localDEF", name(expectWord("the exported node's DEF name").text)}};
    if (lex_.peek().kind == Kind::Word && lex_.peek().text == "AS") {
      lex_.next();
      e.attributes.push_back({"AS", name(expectWord("the name after AS").text)});
    }
    return e;
  }

  // One interface declaration ("inputOutput SFVec3f position 0 0 0") as a <field>; `values`
  // says whether initializeOnly and inputOutput fields carry one (not in EXTERNPROTO).
  syntax::Element fieldDeclaration(const Token& accessWord, bool values, FieldTypes* types) {
    syntax::Element f{.name = "field", .line = accessWord.line};
    const char* access = accessOf(accessWord.text);
    std::string_view type = name(expectWord("a field type (SFVec3f, MFNode...)").text);
    std::string_view fieldName = name(expectWord("a field name").text);
    f.attributes = {{"name", fieldName}, {"type", type}, {"accessType", access}};
    if (types) (*types)[std::string(fieldName)] = std::string(type);
    bool hasValue = std::string_view(access) == "initializeOnly" || std::string_view(access) == "inputOutput";
    const Token& after = lex_.peek();
    // A declaration without its value (lenient: the type's default) is followed by the next one.
    bool omitted = after.kind == Kind::CloseBracket || after.kind == Kind::CloseBrace ||
                   (after.kind == Kind::Word && (accessOf(after.text) || after.text == "IS"));
    if (values && hasValue && !omitted) {
      Value v = value(type);
      if (v.isNodes) f.children = std::move(v.nodes);
      else f.attributes.push_back({"value", v.text});
    }
    return f;
  }

  // "Name [ declarations ]" of a PROTO (with values) or an EXTERNPROTO (without), its
  // <field>s into `fields`; the element has the name.
  syntax::Element declaration(const char* element, const Token& at, bool values, std::vector<syntax::Element>& fields) {
    const std::string what = values ? "PROTO" : "EXTERNPROTO";
    syntax::Element e{.name = element, .line = at.line};
    Token protoName = expectWord("the " + what + "'s name");
    e.attributes = {{"name", name(protoName.text)}};
    FieldTypes& types = declare(protoName);
    expect(Kind::OpenBracket, "'[' and the " + what + "'s interface");
    for (Token t = lex_.next(); t.kind != Kind::CloseBracket; t = lex_.next()) {
      if (t.kind != Kind::Word || !accessOf(t.text))
        throw unexpected(t, values ? "a field declaration (inputOutput SFVec3f name value) or ']'"
                                   : "a field declaration (inputOutput SFVec3f name) or ']'");
      fields.push_back(fieldDeclaration(t, values, &types));
    }
    return e;
  }

  syntax::Element proto(const Token& at) {
    syntax::Element iface{.name = "ProtoInterface", .line = at.line};
    syntax::Element e = declaration("ProtoDeclare", at, true, iface.children);
    Token open = expect(Kind::OpenBrace, "'{' and the PROTO's body");
    syntax::Element body{.name = "ProtoBody", .line = open.line};
    ++depth_;
    for (Token t = lex_.next(); t.kind != Kind::CloseBrace; t = lex_.next()) {
      if (t.kind != Kind::Word) throw unexpected(t, "a node, a statement or '}' ending the PROTO body");
      if (!statement(t, body.children)) body.children.push_back(nodeStatement(t, {}));
    }
    --depth_;
    e.children.push_back(std::move(iface));
    e.children.push_back(std::move(body));
    return e;
  }

  syntax::Element externProto(const Token& at) {
    std::vector<syntax::Element> fields;
    syntax::Element e = declaration("ExternProtoDeclare", at, false, fields);
    e.children = std::move(fields);
    Value urls = value("MFString");
    if (urls.isNodes) throw SyntaxError{at.line, at.column, "the EXTERNPROTO's url must be strings"};
    e.attributes.push_back({"url", urls.text});
    return e;
  }

  // A prototype declared here: its field types (for the values of its instances), and a word
  // if it was used before this point, where it was still an unknown node type.
  FieldTypes& declare(const Token& protoName) {
    std::string key(protoName.text);
    if (auto used = usedUndeclared_.find(key); used != usedUndeclared_.end())
    {
      Diagnostic warning;
      warning.loc = FileLoc{fileName_, used->second};
      warning.message = "'" + key + "' is used before its prototype is declared (line " +
                        std::to_string(protoName.line) + "); a PROTO must come before its instances";
      warnings_.push_back(std::move(warning));
    }
    FieldTypes& types = protos_[key];
    types.clear();
    return types;
  }

  // DEF name Node { }, USE name, or Node { }; `containerField` is the field it is the value of.
  syntax::Element nodeStatement(const Token& first, std::string_view containerField) {
    syntax::Element e;
    if (first.text == "USE") {
      Token use = expectWord("the name after USE");
      auto type = defTypes_.find(std::string(use.text));
      // A USE of a name with no DEF is reported by the builder; its element name does not matter.
      e = {.name = type == defTypes_.end() ? "ProtoInstance" : type->second, .line = first.line};
      e.attributes.push_back({"USE", name(use.text)});
    } else if (first.text == "DEF") {
      Token def = expectWord("the name after DEF");
      Token type = expectWord("a node type after DEF " + std::string(def.text));
      e = node(type, name(def.text));
      defTypes_[std::string(def.text)] = e.name;
    } else {
      e = node(first, {});
    }
    if (!containerField.empty()) e.attributes.push_back({"containerField", containerField});
    return e;
  }

  // Node { fields }: a built-in node as its element, a prototype's instance as <ProtoInstance>.
  syntax::Element node(const Token& type, std::string_view def) {
    if (type.kind != Kind::Word || !(std::isalpha(uint8_t(type.text[0])) || type.text[0] == '_'))
      throw unexpected(type, "a node type");
    if (++depth_ > kMaxNodeNesting)
      throw SyntaxError{type.line, type.column, "nodes nested deeper than " + std::to_string(kMaxNodeNesting) + " levels"};
    expect(Kind::OpenBrace, "'{' after " + std::string(type.text));
    auto proto = protos_.find(std::string(type.text));
    syntax::Element e = proto != protos_.end() ? protoInstance(type, def, proto->second) : builtIn(type, def);
    --depth_;
    return e;
  }

  syntax::Element protoInstance(const Token& type, std::string_view def, const FieldTypes& types) {
    syntax::Element e{.name = "ProtoInstance", .line = type.line};
    e.attributes.push_back({"name", name(type.text)});
    if (!def.empty()) e.attributes.push_back({"DEF", def});
    syntax::Element is{.name = "IS", .line = type.line};
    for (Token t = lex_.next(); t.kind != Kind::CloseBrace; t = lex_.next()) {
      if (t.kind != Kind::Word) throw unexpected(t, "a field name or '}'");
      if (statement(t, e.children)) continue;
      std::string_view field = name(t.text);
      if (connect(field, is)) continue;
      auto declared = types.find(std::string(field));
      syntax::Element v{.name = "fieldValue", .line = t.line};
      v.attributes.push_back({"name", field});
      Value value = this->value(declared == types.end() ? std::string_view() : declared->second);
      if (value.isNodes) v.children = std::move(value.nodes);
      else v.attributes.push_back({"value", value.text});
      e.children.push_back(std::move(v));
    }
    if (!is.children.empty()) e.children.push_back(std::move(is));
    return e;
  }

  syntax::Element builtIn(const Token& type, std::string_view def) {
    syntax::Element e{.name = name(type.text), .line = type.line};
    if (!def.empty()) e.attributes.push_back({"DEF", def});
    const NodeType* known = findNodeType(type.text);
    if (!known) usedUndeclared_.try_emplace(std::string(type.text), type.line);
    syntax::Element is{.name = "IS", .line = type.line};
    for (Token t = lex_.next(); t.kind != Kind::CloseBrace; t = lex_.next()) {
      if (t.kind != Kind::Word) throw unexpected(t, "a field name or '}' ending " + std::string(type.text));
      if (statement(t, e.children)) continue;
      // Script and shader nodes declare their own fields, as <field> children in XML.
      if (accessOf(t.text) && lex_.peek().kind == Kind::Word &&
          (lex_.peek().text.starts_with("SF") || lex_.peek().text.starts_with("MF"))) {
        syntax::Element f = fieldDeclaration(t, true, nullptr);
        connect(f.attributes[0].value, is);  // "inputOnly SFTime t IS start" in a body
        e.children.push_back(std::move(f));
        continue;
      }
      std::string_view field = name(x3dFieldName(e.name, t.text));
      if (connect(field, is)) continue;
      std::string_view fieldType;
      bool slot = false;
      if (known) {
        for (const FieldBinding& b : known->fields)
          if (b.name == field) fieldType = fieldTypeName(b.type);
        for (const SlotBinding& s : known->slots)
          if (s.name == field) slot = true;
      }
      Value v = value(fieldType, slot);
      if (!v.isNodes) {
        e.attributes.push_back({name(field), v.text});
        continue;
      }
      for (syntax::Element& child : v.nodes) {
        if (!syntax::isStatement(child.name)) child.attributes.push_back({"containerField", field});
        e.children.push_back(std::move(child));
      }
    }
    if (!is.children.empty()) e.children.push_back(std::move(is));
    return e;
  }

  // VRML 97 names X3D changed (19775-1, Annex; the VRML 97 nodes' fields in X3D).
  std::string_view x3dFieldName(std::string_view node, std::string_view field) const {
    if (!vrml97_) return field;
    if ((node == "Switch" && field == "choice") || (node == "LOD" && field == "level")) return "children";
    if (node == "Collision" && field == "collide") return "enabled";
    return field;
  }

  // "field IS protoField" inside a prototype body, as the XML encoding's <IS><connect>.
  bool connect(std::string_view field, syntax::Element& is) {
    if (lex_.peek().kind != Kind::Word || lex_.peek().text != "IS") return false;
    Token at = lex_.next();
    syntax::Element c{.name = "connect", .line = at.line};
    c.attributes = {{"nodeField", field}, {"protoField", name(expectWord("the interface field after IS").text)}};
    is.children.push_back(std::move(c));
    return true;
  }

  // A field's value. `type` (may be empty: not known) decides how a lone string reads: an
  // SFString's XML text is the string itself, an MFString's keeps its quotes. `slot`: the
  // field holds nodes, so "[]" is no nodes rather than an empty value.
  Value value(std::string_view type, bool slot = false) {
    if (type == "SFNode" || type == "MFNode") slot = true;
    Token t = lex_.next();
    Value v;
    switch (t.kind) {
      case Kind::OpenBracket: {
        std::string_view next = lex_.peekRaw();
        char c = next.empty() ? '\0' : next[0];
        if (c == ']') {
          lex_.next();
          v.isNodes = slot;
          v.text = "";
          return v;
        }
        if (c != '"' && c != '\0' && !isNumberStart(c) && next != "TRUE" && next != "FALSE") {
          v.isNodes = true;
          for (Token n = lex_.next(); n.kind != Kind::CloseBracket; n = lex_.next()) {
            if (n.kind == Kind::CloseBrace || n.kind == Kind::End)
              throw SyntaxError{t.line, t.column, "unbalanced brackets: this '[' is never closed (" +
                                                      std::string(n.kind == Kind::End ? "the file ends" : "'}'") +
                                                      " at " + std::to_string(n.line) + ":" +
                                                      std::to_string(n.column) + ")"};
            if (n.kind != Kind::Word) throw unexpected(n, "a node or ']'");
            if (n.text == "NULL") continue;
            // A ROUTE or PROTO among the nodes (as Castle reads it; 19776-2 has them between
            // nodes only): kept where it is, which changes nothing.
            if (statement(n, v.nodes)) continue;
            v.nodes.push_back(nodeStatement(n, {}));
          }
          return v;
        }
        v.text = lex_.rawBracketValue(t, file_.values);
        return v;
      }
      case Kind::String:
        v.text = type == "SFString" ? unquoted(t) : made(std::string(t.text));
        return v;
      case Kind::Word:
        if (t.text == "NULL") {
          v.isNodes = true;
          return v;
        }
        if (!isValueWord(t.text)) {
          v.isNodes = true;
          v.nodes.push_back(nodeStatement(t, {}));
          return v;
        }
        {
          // A value without brackets: its words up to the next field name or '}'.
          std::string text(t.text);
          while (lex_.peek().kind == Kind::Word && isValueWord(lex_.peek().text))
            (text += ' ') += lex_.next().text;
          v.text = made(std::move(text));
        }
        return v;
      default:
        throw unexpected(t, "a field value");
    }
  }

  ClassicFile& file_;
  Lexer lex_;
  bool vrml97_;
  std::vector<Diagnostic>& warnings_;
  const std::string& fileName_;
  int depth_ = 0;
  std::unordered_map<std::string, FieldTypes> protos_;         // declared so far, by name
  std::unordered_map<std::string, const char*> defTypes_;      // DEF name -> element name
  std::unordered_map<std::string, int> usedUndeclared_;        // unknown node type -> first line
};

}  // namespace

std::optional<syntax::Document> readClassic(std::string&& text, const std::string& fileName,
                                            Diagnostics& diagnostics, Severity severity, bool vrml97) {
  auto file = std::make_shared<ClassicFile>();
  file->text = std::move(text);
  std::vector<Diagnostic> warnings;
  ClassicReader reader(*file, vrml97, warnings, fileName);
  try {
    syntax::Document out{.root = reader.read(), .storage = file};
    for (Diagnostic& w : warnings) diagnostics.add(w.loc, Severity::Warning, std::move(w.message));
    return out;
  } catch (const SyntaxError& e) {
    diagnostics.add({fileName, e.line, e.column}, severity, e.message);
    return std::nullopt;
  }
}

}  // namespace x3d::detail
