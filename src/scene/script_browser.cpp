// The Browser object of the ECMAScript binding (ISO/IEC 19777-1, 7.2), with print() and
// console as browsers offer them.
#include <string>

#include "scene/script_heap.h"
#include "x3d/parser.h"
#include "x3d/xml_writer.h"

namespace scene::script {
namespace {

std::string joinedArguments(duk_context* ctx) {
  std::string text;
  for (duk_idx_t i = 0, n = duk_get_top(ctx); i < n; ++i) text += (i ? " " : "") + std::string(duk_safe_to_string(ctx, i));
  return text;
}

// --- The Browser object (19777-1, 7.2) ---------------------------------------------------
duk_ret_t browserPrint(duk_context* ctx, bool newline) {
  ScriptCall& call = callOf(ctx);
  std::string text = joinedArguments(ctx) + (newline ? "\n" : "");
  if (call.runtime.printed) call.runtime.printed(text);
  return 0;
}
duk_ret_t browserPrintln(duk_context* ctx) { return browserPrint(ctx, true); }
duk_ret_t browserPrintNoNewline(duk_context* ctx) { return browserPrint(ctx, false); }
duk_ret_t browserTime(duk_context* ctx) { return duk_push_number(ctx, callOf(ctx).now), 1; }
duk_ret_t browserFrameRate(duk_context* ctx) { return duk_push_number(ctx, callOf(ctx).frameRate), 1; }
duk_ret_t browserName(duk_context* ctx) { return duk_push_string(ctx, "vkx3d"), 1; }
duk_ret_t browserVersion(duk_context* ctx) { return duk_push_string(ctx, VKX3D_VERSION), 1; }
duk_ret_t browserSpeed(duk_context* ctx) { return duk_push_number(ctx, 0.0), 1; }
duk_ret_t browserNothing(duk_context*) { return 0; }
duk_ret_t browserUnsupported(duk_context* ctx) {
  duk_push_current_function(ctx);
  duk_get_prop_string(ctx, -1, "unsupported");
  std::string name = duk_safe_to_string(ctx, -1);
  return duk_error(ctx, DUK_ERR_ERROR, "Browser.%s is not supported by vkx3d yet", name.c_str());
}

// Browser.addRoute(fromNode, fromField, toNode, toField) and deleteRoute (19777-1, 7.2).
duk_ret_t browserRoute(duk_context* ctx, bool add) {
  ScriptCall& call = callOf(ctx);
  const char* what = add ? "Browser.addRoute" : "Browser.deleteRoute";
  if (!call.events.route) return duk_error(ctx, DUK_ERR_TYPE_ERROR, "%s: no event runtime", what);
  // An end that is a prototype instance's interface field is the body fields it is connected
  // to: one ROUTE from the first, or to each.
  auto ends = [&](duk_idx_t node, duk_idx_t field) {
    x3d::Node& n = nodeOf(ctx, call.heap, node, what);
    std::string name = duk_require_string(ctx, field);
    std::vector<std::pair<x3d::Node*, std::string>> out;
    for (auto& [target, targetField] : instanceTargets(n, name)) out.emplace_back(target.get(), targetField);
    if (out.empty()) out.emplace_back(&n, name);
    return out;
  };
  auto from = ends(0, 1), to = ends(2, 3);
  for (auto& [toNode, toField] : to) {
    std::string why = call.events.route(*from.front().first, from.front().second, *toNode, toField, add);
    if (!why.empty()) return duk_error(ctx, DUK_ERR_TYPE_ERROR, "%s: %s", what, why.c_str());
  }
  return 0;
}
duk_ret_t browserAddRoute(duk_context* ctx) { return browserRoute(ctx, true); }
duk_ret_t browserDeleteRoute(duk_context* ctx) { return browserRoute(ctx, false); }

// Browser.createX3DFromString(text) and createVrmlFromString(text) (19777-1, 7.2): the nodes
// of a scene in any encoding vkx3d reads; a fragment (nodes without the <X3D> or header
// around them) is read as X3D 4. Its ROUTEs, TimeSensors and interpolators do not run.
duk_ret_t browserCreate(duk_context* ctx, bool x3dScene) {
  ScriptCall& call = callOf(ctx);
  std::string text = duk_require_string(ctx, 0);
  size_t start = text.find_first_not_of(" \t\r\n");
  std::string_view body = start == std::string::npos ? std::string_view() : std::string_view(text).substr(start);
  if (body.starts_with('<') && !body.starts_with("<?xml") && !body.starts_with("<X3D"))
    text = "<X3D version='4.0'><Scene>" + text + "</Scene></X3D>";
  else if (!body.starts_with('<') && !body.starts_with('{') && !body.starts_with('#'))
    text = "#X3D V4.0 utf8\n" + text;
  const char* what = x3dScene ? "Browser.createX3DFromString" : "Browser.createVrmlFromString";
  x3d::ParseResult parsed = x3d::parseString(text, call.script.sourceLoc.file);
  for (const x3d::Diagnostic& d : parsed.diagnostics.items)
    call.runtime.report(call.script.sourceLoc, std::string(what) + ": " + d.message);
  if (parsed.diagnostics.hasErrors()) return duk_error(ctx, DUK_ERR_SYNTAX_ERROR, "%s: the text is not a scene", what);
  if (x3dScene) duk_push_object(ctx);
  duk_push_array(ctx);
  duk_uarridx_t n = 0;
  for (const x3d::NodePtr& root : parsed.scene.roots) {
    pushNode(ctx, call.heap, root);
    duk_put_prop_index(ctx, -2, n++);
  }
  if (x3dScene) duk_put_prop_string(ctx, -2, "rootNodes");
  return 1;
}
// Browser.currentScene (19777-1, 7.8, X3DScene): the scene's root nodes, its nodes by DEF name
// and its XML. The rest of the scene access API (protos, routes, addRootNode...) is not there.
duk_ret_t sceneRootNodes(duk_context* ctx) {
  ScriptCall& call = callOf(ctx);
  duk_push_array(ctx);
  duk_uarridx_t n = 0;
  for (const x3d::NodePtr& root : call.runtime.scene().roots) {
    pushNode(ctx, call.heap, root);
    duk_put_prop_index(ctx, -2, n++);
  }
  return 1;
}
duk_ret_t sceneNamedNode(duk_context* ctx) {
  ScriptCall& call = callOf(ctx);
  std::string name = duk_require_string(ctx, 0);
  const auto& defs = call.runtime.scene().defs;
  auto it = defs.find(name);
  if (it == defs.end()) return duk_error(ctx, DUK_ERR_ERROR, "getNamedNode: no node is named '%s'", name.c_str());
  pushNode(ctx, call.heap, it->second);
  return 1;
}
duk_ret_t sceneXml(duk_context* ctx) {
  std::string xml = x3d::sceneToXml(callOf(ctx).runtime.scene());
  return duk_push_lstring(ctx, xml.data(), xml.size()), 1;
}
duk_ret_t sceneUrl(duk_context* ctx) {
  const std::string& file = callOf(ctx).runtime.scene().file;
  return duk_push_lstring(ctx, file.data(), file.size()), 1;
}

void defineCurrentScene(duk_context* ctx) {
  duk_push_object(ctx);
  struct Getter {
    const char* name;
    duk_c_function fn;
  };
  for (const Getter& getter : {Getter{"rootNodes", sceneRootNodes}, Getter{"worldURL", sceneUrl}}) {
    duk_push_string(ctx, getter.name);
    duk_push_c_function(ctx, getter.fn, 0);
    duk_def_prop(ctx, -3, DUK_DEFPROP_HAVE_GETTER | DUK_DEFPROP_SET_ENUMERABLE);
  }
  duk_push_c_function(ctx, sceneNamedNode, 1);
  duk_put_prop_string(ctx, -2, "getNamedNode");
  duk_push_c_function(ctx, sceneXml, 0);
  duk_put_prop_string(ctx, -2, "toXMLString");
  duk_put_prop_string(ctx, -2, "currentScene");
}

duk_ret_t browserCreateX3d(duk_context* ctx) { return browserCreate(ctx, true); }
duk_ret_t browserCreateVrml(duk_context* ctx) { return browserCreate(ctx, false); }

}  // namespace

void defineBrowser(duk_context* ctx) {
  duk_push_object(ctx);
  struct Entry {
    const char* name;
    duk_c_function fn;
    duk_idx_t args;
  };
  const Entry entries[] = {
      {"print", browserPrintNoNewline, DUK_VARARGS}, {"println", browserPrintln, DUK_VARARGS},
      {"getCurrentTime", browserTime, 0},          {"getCurrentFrameRate", browserFrameRate, 0},
      {"getName", browserName, 0},                 {"getVersion", browserVersion, 0},
      {"getCurrentSpeed", browserSpeed, 0},        {"setDescription", browserNothing, 1},
      // X_ITE's options (Shading, Antialiased...): vkx3d takes them from its command line.
      {"setBrowserOption", browserNothing, 2},     {"getBrowserOption", browserNothing, 1},
  };
  for (const Entry& e : entries) {
    duk_push_c_function(ctx, e.fn, e.args);
    duk_put_prop_string(ctx, -2, e.name);
  }
  duk_push_c_function(ctx, browserAddRoute, 4);
  duk_put_prop_string(ctx, -2, "addRoute");
  duk_push_c_function(ctx, browserDeleteRoute, 4);
  duk_put_prop_string(ctx, -2, "deleteRoute");
  duk_push_c_function(ctx, browserCreateX3d, 1);
  duk_put_prop_string(ctx, -2, "createX3DFromString");
  duk_push_c_function(ctx, browserCreateVrml, 1);
  duk_put_prop_string(ctx, -2, "createVrmlFromString");
  defineCurrentScene(ctx);
  for (const char* name : {"createX3DFromURL", "createVrmlFromURL", "loadURL", "replaceWorld"}) {
    duk_push_c_function(ctx, browserUnsupported, DUK_VARARGS);
    duk_push_string(ctx, name);
    duk_put_prop_string(ctx, -2, "unsupported");  // (a function's name cannot be set)
    duk_put_prop_string(ctx, -2, name);
  }
  duk_put_global_string(ctx, "Browser");
  // print() as VRML 97 browsers offer it, and console as X_ITE (a web page) does.
  duk_push_c_function(ctx, browserPrintln, DUK_VARARGS);
  duk_put_global_string(ctx, "print");
  duk_push_object(ctx);
  for (const char* name : {"log", "info", "warn", "error", "debug"}) {
    duk_push_c_function(ctx, browserPrintln, DUK_VARARGS);
    duk_put_prop_string(ctx, -2, name);
  }
  duk_put_global_string(ctx, "console");
}


}  // namespace scene::script
