// Script nodes (ISO/IEC 19775-1, 29.4.1; XML encoding 19776-1, 4.6): the declared <field>s
// make the node's own type (script_node.h), then the node's attributes, the fields' values and
// nodes, and IS are read against it. The code is the url's or, written inside the node, the
// front end's "#sourceCode" (syntax.h).
#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "x3d/fields.h"
#include "x3d/scene_builder.h"
#include "x3d/script_node.h"

namespace x3d::detail {
namespace {

std::optional<Access> accessNamed(std::string_view name) {
  if (name == "initializeOnly" || name == "field") return Access::InitializeOnly;
  if (name == "inputOnly" || name == "eventIn") return Access::InputOnly;
  if (name == "outputOnly" || name == "eventOut") return Access::OutputOnly;
  if (name == "inputOutput" || name == "exposedField") return Access::InputOutput;
  return std::nullopt;
}

// What a url names: inline code after a scheme (29.2.2: "ecmascript:", and "javascript:" and
// "vrmlscript:" as browsers accept), or a file.
std::optional<std::string_view> inlineCode(std::string_view url) {
  for (std::string_view scheme : {"ecmascript:", "javascript:", "vrmlscript:"})
    if (url.size() >= scheme.size() &&
        std::equal(scheme.begin(), scheme.end(), url.begin(), [](char a, char b) { return a == std::tolower(b); }))
      return url.substr(scheme.size());
  return std::nullopt;
}

}  // namespace

// The code to run: written inside the node, else the first url that gives some (inline code,
// or a local .js file, relative to the scene, held to --root). None: a warning listing why.
void SceneBuilder::findCode(const syntax::Element& e, Script& script) {
  if (const char* code = e.attribute("#sourceCode")) {
    // The code inside the node often begins with its scheme, as a url would.
    std::string_view text = code;
    size_t start = text.find_first_not_of(" \t\r\n");
    std::optional<std::string_view> afterScheme =
        start == std::string_view::npos ? std::nullopt : inlineCode(text.substr(start));
    script.sourceCode = afterScheme ? std::string(text.substr(0, start)) + std::string(*afterScheme) : std::string(text);
    const char* line = e.attribute("#sourceLine");
    script.sourceLoc = at(line ? std::max(1, std::atoi(line)) : e.line);
    return;
  }
  std::vector<std::string> tried;
  for (const std::string& url : script.url) {
    if (std::optional<std::string_view> code = inlineCode(url)) {
      script.sourceCode = *code;
      script.sourceLoc = at(e.line);
      return;
    }
    base::ResolvedUrl resolved = localPath(url);
    if (!resolved.ok()) {
      tried.push_back(url + " (" + resolved.why(urls_.rootShown()) + ")");
      continue;
    }
    if (!resolved.path.ends_with(".js")) {
      tried.push_back(url + " (not ECMAScript: vkx3d runs .js files and inline ecmascript: code)");
      continue;
    }
    std::ifstream in(resolved.canonical, std::ios::binary);
    std::stringstream text;
    if (in) text << in.rdbuf();
    if (!in) {
      tried.push_back(url + " (could not be read)");
      continue;
    }
    script.sourceCode = text.str();
    script.sourceLoc = {resolved.path, 1};
    return;
  }
  std::string why;
  for (const std::string& t : tried) why += (why.empty() ? "" : ", ") + t;
  warn(e, "<Script> has no code vkx3d can run" + (why.empty() ? std::string(" (no url and nothing inside it)") : ": " + why) +
              "; it sends no events");
}

NodePtr SceneBuilder::parseScript(const syntax::Element& e, const NodeType& base) {
  NodePtr node = base.create();
  auto& script = static_cast<Script&>(*node);
  node->loc = at(e.line);
  node->version = ns_->version;
  if (protoNesting_ > 0) ++protoNodes_;
  registerDef(e, node);
  std::vector<const syntax::Element*> declarations;  // parallel to script.fields
  for (const syntax::Element* f : e.each("field")) {
    const char* name = f->attribute("name");
    const char* typeName = f->attribute("type");
    std::optional<Access> access = accessNamed(f->attribute("accessType") ? f->attribute("accessType") : "");
    if (!name || !*name || !typeName) {
      warn(*f, "<field> of <Script> without a name or a type; ignored");
      continue;
    }
    if (!access) {
      warn(*f, "<field> '" + std::string(name) + "' of <Script>: accessType must be initializeOnly, inputOnly, "
                                                     "outputOnly or inputOutput; ignored");
      continue;
    }
    if (std::any_of(script.fields.begin(), script.fields.end(), [&](const ScriptField& s) { return s.name == name; }) ||
        findField(base, name)) {
      warn(*f, "<Script> declares the field '" + std::string(name) + "' twice; the second is ignored");
      continue;
    }
    ScriptField field{.name = name, .typeName = typeName, .access = *access, .loc = at(f->line)};
    field.holdsNodes = field.typeName == "SFNode" || field.typeName == "MFNode";
    if (std::optional<FieldType> type = routableFieldType(typeName)) {
      field.routable = true;
      field.type = *type;
      field.value = defaultValue(*type);
    } else if (!field.holdsNodes) {
      warn(*f, "<Script> field '" + std::string(name) + "' of type " + typeName +
                   ": vkx3d does not hold this type yet; the field is ignored, and the script sees it undefined");
    }
    script.fields.push_back(std::move(field));
    declarations.push_back(f);
  }
  makeScriptType(script, base);
  const NodeType& type = *script.type;
  parseFields(e, type, script);
  for (size_t i = 0; i < script.fields.size(); ++i) {
    ScriptField& field = script.fields[i];
    const syntax::Element& f = *declarations[i];
    if (const char* value = f.attribute("value"); value && field.routable) {
      if (field.access == Access::InputOnly || field.access == Access::OutputOnly) {
        warn(f, "<Script> field '" + field.name + "' is " + (field.access == Access::InputOnly ? "inputOnly" : "outputOnly") +
                    ": it has no value in the file; ignored");
      } else if (std::string err = parseValue(field.type, value, field.value); !err.empty()) {
        warn(f, "<Script> field '" + field.name + "': " + err + (err.starts_with(kValueKept) ? "" : "; default kept"));
      }
    }
    if (!field.holdsNodes) continue;
    ancestors_.insert(node.get());
    for (const syntax::Element* c : f.each()) {
      if (statement(*c) || c->is("IS")) continue;
      // A USE of an ancestor (the Transform this Script moves, the Script itself) is no cycle
      // here: a Script's fields are not drawn. It is referred to, not owned.
      ScriptNodeRef ref;
      const char* use = c->attribute("USE");
      auto def = use ? ns_->defs.find(use) : ns_->defs.end();
      if (def != ns_->defs.end() && ancestors_.count(def->second.get())) ref.ancestor = def->second;
      else ref.owned = parseNode(*c);
      NodePtr child = ref.get();
      if (!child || !child->type) continue;  // a node vkx3d does not know (warned about)
      if (field.typeName == "SFNode" && !field.nodeRefs.empty()) {
        warn(*c, "<Script> field '" + field.name + "' is an SFNode and holds one node; the later one is kept");
        field.nodeRefs.clear();
      }
      field.nodeRefs.push_back(std::move(ref));
    }
    ancestors_.erase(node.get());
  }
  findCode(e, script);
  applyIs(e, type, node);
  height_[node.get()] = 1;
  return node;
}

}  // namespace x3d::detail
