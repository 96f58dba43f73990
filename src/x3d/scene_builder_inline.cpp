// Inline (ISO/IEC 19775-1, 9.4.2) and IMPORT/EXPORT (4.4.6).
//
// An Inline is loaded while the including file is parsed: its urls are tried in order,
// relative to the including file; the first local file that reads as X3D is parsed in a DEF
// namespace of its own, and its Scene's root nodes become the Inline's children. Web urls are
// skipped (vkx3d reads no network). A file is parsed once however many Inlines name it (they
// share its nodes, as USE does), which also keeps a DAG of Inlines from growing exponentially;
// a file that includes itself through any chain of Inlines is refused with the chain named.
// Problems inside an inlined file are warnings with that file's name and line, and the Inline
// is left empty where the file cannot be used: the including scene still renders.
#include <algorithm>
#include <filesystem>

#include "x3d/front_end.h"
#include "x3d/scene_builder.h"

namespace x3d::detail {

std::string SceneBuilder::shownPath(const std::string& canonical) const {
  if (!relativeNames_) return canonical;
  std::error_code ec;
  std::filesystem::path cwd = std::filesystem::current_path(ec);
  return ec ? canonical : std::filesystem::path(canonical).lexically_proximate(cwd).string();
}

std::string SceneBuilder::chainTo(const std::string& path) const {
  std::string chain;
  for (const std::string& f : fileChain_) chain += std::filesystem::path(f).filename().string() + " -> ";
  return chain + std::filesystem::path(path).filename().string();
}

const syntax::Element* SceneBuilder::loadDocument(const syntax::Element& from, const std::string& path,
                                                  const char* what) {
  std::string text;
  if (!readSceneFile(path, text, diag_, Severity::Warning)) {
    warn(from, std::string(what) + ": '" + path + "' could not be read");
    return nullptr;
  }
  std::optional<syntax::Document> document = readDocument(std::move(text), path, urls_, diag_, Severity::Warning);
  if (!document) {
    warn(from, std::string(what) + ": '" + path + "' is not a scene vkx3d can read");
    return nullptr;
  }
  const syntax::Element& root = document->root;
  if (!root.is("X3D") || !root.firstChild("Scene")) {
    diag_.warning({path, root.line}, "not an X3D scene (the root must be <X3D> with a <Scene>); not used");
    return nullptr;
  }
  documents_.push_back(std::make_unique<syntax::Document>(std::move(*document)));
  return &documents_.back()->root;
}

const InlinedFile* SceneBuilder::inlinedFile(const syntax::Element& e, const std::string& path) {
  if (auto it = inlined_.find(path); it != inlined_.end()) return &it->second;
  const syntax::Element* root = loadDocument(e, path, "Inline");
  if (!root) return nullptr;
  InlinedFile file;
  Namespace theirs{.file = shownPath(path)};
  theirs.scene = root->firstChild("Scene");
  Namespace* outer = ns_;
  ns_ = &theirs;
  fileChain_.push_back(path);
  readUnits(*root);
  readVersion(*root);
  parseSceneChildren(*root->firstChild("Scene"), file.roots);
  resolveRoutes(theirs);
  fileChain_.pop_back();
  ns_ = outer;
  file.exports = std::move(theirs.exports);
  for (const NodePtr& root : file.roots) file.height = std::max(file.height, heightOf(*root));
  return &inlined_.emplace(path, std::move(file)).first->second;
}

void SceneBuilder::loadInline(const syntax::Element& e, Inline& node) {
  if (!node.load) return;
  std::vector<std::string> tried;
  for (const std::string& url : node.url) {
    base::ResolvedUrl resolved = localPath(url);
    if (!resolved.ok()) {
      tried.push_back(url + " (" + resolved.why(urls_.rootShown()) + ")");
      continue;
    }
    const std::string& path = resolved.canonical;
    if (std::find(fileChain_.begin(), fileChain_.end(), path) != fileChain_.end()) {
      warn(e, "Inline cycle: " + chainTo(path) + "; not loaded");
      return;
    }
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried.push_back(url + " (no such file)");
      continue;
    }
    const InlinedFile* file = inlinedFile(e, path);
    if (!file) return;  // it exists but is unusable: said so, with its own file:line
    if (file->height >= kMaxSceneDepth) {
      warn(e, "<Inline> '" + url + "' would make the scene graph deeper than " +
                  std::to_string(kMaxSceneDepth) + " levels; not loaded");
      return;
    }
    node.children = file->roots;
    inlineOf_[&node] = file;
    return;
  }
  std::string list;
  for (const std::string& t : tried) list += (list.empty() ? "" : ", ") + t;
  warn(e, "<Inline>: none of its urls could be loaded" + (list.empty() ? "" : ": " + list) +
              "; nothing inlined");
}

// <IMPORT inlineDEF='I' importedDEF='X' AS='Y'/>: Y names, here, what I's file EXPORTs as X.
void SceneBuilder::importDef(const syntax::Element& e) {
  const char* inlineDef = e.attribute("inlineDEF");
  // X3D 3 spelled importedDEF exportedDEF; files of both ages are common.
  const char* imported = e.attribute("importedDEF") ? e.attribute("importedDEF") : e.attribute("exportedDEF");
  if (!inlineDef || !imported) return warn(e, "<IMPORT> needs inlineDEF and importedDEF; ignored");
  const char* as = e.attribute("AS") ? e.attribute("AS") : imported;
  auto it = ns_->defs.find(inlineDef);
  auto* node = it == ns_->defs.end() || it->second->kind != NodeKind::Inline
                   ? nullptr
                   : static_cast<Inline*>(it->second.get());
  if (!node) return warn(e, "IMPORT: '" + std::string(inlineDef) + "' names no earlier Inline; ignored");
  auto file = inlineOf_.find(node);
  if (file == inlineOf_.end()) {
    if (node->load) return;  // the Inline's own warning said why it is empty
    return warn(e, "IMPORT from '" + std::string(inlineDef) + "', an Inline with load FALSE; ignored");
  }
  auto exported = file->second->exports.find(imported);
  if (exported == file->second->exports.end())
    return warn(e, "IMPORT: the file of Inline '" + std::string(inlineDef) + "' EXPORTs no '" +
                       imported + "'; ignored");
  if (ns_->defs.count(as)) warn(e, "IMPORT AS '" + std::string(as) + "' redefines a DEF name");
  ns_->defs[as] = exported->second;
}

bool SceneBuilder::importAhead(const std::string& name) {
  if (!ns_->scene) return false;
  for (const syntax::Element* e : ns_->scene->each("IMPORT")) {
    const char* imported = e->attribute("importedDEF") ? e->attribute("importedDEF") : e->attribute("exportedDEF");
    const char* as = e->attribute("AS") ? e->attribute("AS") : imported;
    if (!as || name != as || importedEarly_.count(e)) continue;
    importedEarly_.insert(e);
    importDef(*e);
    return ns_->defs.count(name) > 0;
  }
  return false;
}

// <EXPORT localDEF='X' AS='Z'/>: a file including this one may IMPORT X as Z.
void SceneBuilder::exportDef(const syntax::Element& e) {
  const char* local = e.attribute("localDEF");
  if (!local) return warn(e, "<EXPORT> needs localDEF; ignored");
  const char* as = e.attribute("AS") ? e.attribute("AS") : local;
  auto it = ns_->defs.find(local);
  if (it == ns_->defs.end()) return warn(e, "EXPORT: '" + std::string(local) + "' names no earlier DEF; ignored");
  ns_->exports[as] = it->second;
}

}  // namespace x3d::detail
