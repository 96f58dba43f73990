#include "scene/script_runtime.h"

#include <duktape.h>

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unordered_set>

#include "scene/script_prelude.h"
#include "scene/script_values.h"
#include "x3d/parser.h"

namespace scene {

// One Script's engine: the heap, what it may spend, and the nodes its SFNode fields reach
// (their ids in the heap are indices into `nodes`).
struct ScriptRuntime::Heap {
  duk_context* ctx = nullptr;
  size_t bytes = 0;
  int64_t rounds = 0;     // interrupt rounds of this call (256 Ki instructions each)
  // The wall-clock limit of this call, for work that runs few instructions (native calls on
  // big strings and arrays): checked at each round and at allocations (checkClock).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max(), lastDeadline;
  int64_t windowRounds = 0;  // `rounds` when the current window of the time limit began
  uint32_t allocations = 0;
  ScriptLimits limits;
  bool outOfMemory = false, outOfTime = false;
  size_t slack = 0;  // bytes allowed past the cap, to read the error that the cap caused
  bool stopped = false;   // over its budget or its memory: it runs no more
  bool received = false;  // an event since the last eventsProcessed()
  std::vector<x3d::NodePtr> nodes;  // kept alive: a node a script made has no other owner
  std::map<const x3d::Node*, int> nodeIds;
  bool reshaped = false;  // a node field (children...) was set in this call
  std::map<std::pair<x3d::Node*, const x3d::SlotBinding*>, std::vector<x3d::NodePtr>> slotsBefore;  // this call's
  struct ScriptCall* call = nullptr;  // the call running now
  // Past the time limit, a call that is running bytecode (a twentieth of its budget in the
  // last window or more) gets one more second, so that it ends at its instruction budget, the
  // same point on every machine, fast or slow (ASan, TSan); one that runs few instructions
  // (native work) is stopped; any call at ten times the limit.
  bool pastDeadline() {
    if (outOfTime || deadline == std::chrono::steady_clock::time_point::max()) return outOfTime;
    const auto now = std::chrono::steady_clock::now();
    if (now <= deadline) return false;
    const int64_t budget = std::max<int64_t>(1, limits.instructions / (256 * 1024));
    if ((rounds - windowRounds) * 20 >= budget && now < lastDeadline) {
      windowRounds = rounds;
      deadline = now + std::chrono::seconds(1);
      return false;
    }
    outOfTime = true;
    return true;
  }
  // Whether an allocation of `size` bytes reads the clock: every 64th, and every big one
  // (native work on big strings and arrays allocates big blocks).
  bool checkClock(size_t size) { return (++allocations & 63) == 0 || size >= 65536; }
  // A new call: its time limit from now.
  void startClock() {
    const auto now = std::chrono::steady_clock::now();
    deadline = now + std::chrono::seconds(limits.seconds);
    lastDeadline = now + std::chrono::seconds(10 * limits.seconds);
    windowRounds = 0;
  }
  ~Heap() {
    if (ctx) duk_destroy_heap(ctx);
  }
};

// What a native function needs during a call.
struct ScriptCall {
  ScriptRuntime& runtime;
  ScriptRuntime::Heap& heap;
  x3d::Script& script;
  const ScriptRuntime::Events& events;
  double now, frameRate;
};

}  // namespace scene

// duktape's DUK_USE_EXEC_TIMEOUT_CHECK (CMakeLists.txt configures it): called every 256 Ki
// bytecode instructions; true stops the running call with a RangeError.
extern "C" int vkx3d_script_interrupt(void* udata) {
  auto* heap = static_cast<scene::ScriptRuntime::Heap*>(udata);
  if (++heap->rounds > heap->limits.instructions / (256 * 1024)) return 1;
  return heap->pastDeadline();
}

namespace scene {
namespace {

using Heap = ScriptRuntime::Heap;

constexpr size_t kScriptErrorSlack = size_t(4) << 20;

// The memory cap: every block carries its size ahead of it, so the heap's total is known.
constexpr size_t kHeader = 16;
bool fits(const Heap& heap, size_t more) {
  const size_t limit = heap.limits.bytes + heap.slack;
  return more <= limit && heap.bytes <= limit - more;
}
void* allocate(void* udata, duk_size_t size) {
  auto* heap = static_cast<Heap*>(udata);
  if (heap->outOfTime || (heap->checkClock(size) && heap->pastDeadline())) return nullptr;
  if (!fits(*heap, size)) return heap->outOfMemory = true, nullptr;
  auto* block = static_cast<unsigned char*>(std::malloc(size + kHeader));
  if (!block) return heap->outOfMemory = true, nullptr;
  std::memcpy(block, &size, sizeof size);
  heap->bytes += size;
  return block + kHeader;
}
void release(void* udata, void* ptr) {
  if (!ptr) return;
  auto* block = static_cast<unsigned char*>(ptr) - kHeader;
  size_t size;
  std::memcpy(&size, block, sizeof size);
  static_cast<Heap*>(udata)->bytes -= size;
  std::free(block);
}
void* reallocate(void* udata, void* ptr, duk_size_t size) {
  if (!ptr) return allocate(udata, size);
  if (size == 0) return release(udata, ptr), nullptr;
  auto* heap = static_cast<Heap*>(udata);
  auto* block = static_cast<unsigned char*>(ptr) - kHeader;
  size_t old;
  std::memcpy(&old, block, sizeof old);
  if (heap->outOfTime || (heap->checkClock(size) && heap->pastDeadline())) return nullptr;
  if (size > old && !fits(*heap, size - old)) return heap->outOfMemory = true, nullptr;
  auto* moved = static_cast<unsigned char*>(std::realloc(block, size + kHeader));
  if (!moved) return heap->outOfMemory = true, nullptr;
  std::memcpy(moved, &size, sizeof size);
  heap->bytes = heap->bytes - old + size;
  return moved + kHeader;
}
[[noreturn]] void fatal(void*, const char* message) {
  // Reached only by an error outside every protected call, which this file never makes.
  std::fprintf(stderr, "vkx3d: internal error in the script engine: %s\n", message ? message : "");
  std::abort();
}

Heap& heapOf(duk_context* ctx) {
  duk_memory_functions functions;
  duk_get_memory_functions(ctx, &functions);
  return *static_cast<Heap*>(functions.udata);
}
ScriptCall& callOf(duk_context* ctx) { return *heapOf(ctx).call; }

void pushNode(duk_context* ctx, Heap& heap, const x3d::NodePtr& node);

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

// The node an SFNode object stands for (its __id), or an error.
x3d::Node& nodeOf(duk_context* ctx, Heap& heap, duk_idx_t i, const char* what) {
  if (duk_is_object(ctx, i)) {
    duk_get_prop_string(ctx, i, "__id");
    if (duk_is_number(ctx, -1)) {
      duk_int_t id = duk_get_int(ctx, -1);
      duk_pop(ctx);
      if (id >= 0 && size_t(id) < heap.nodes.size()) return *heap.nodes[size_t(id)];
    } else {
      duk_pop(ctx);
    }
  }
  (void)duk_error(ctx, DUK_ERR_TYPE_ERROR, "%s: expected a node (an SFNode field's value)", what);
  std::abort();  // not reached: duk_error throws
}

// Browser.addRoute(fromNode, fromField, toNode, toField) and deleteRoute (19777-1, 7.2).
duk_ret_t browserRoute(duk_context* ctx, bool add) {
  ScriptCall& call = callOf(ctx);
  const char* what = add ? "Browser.addRoute" : "Browser.deleteRoute";
  x3d::Node& from = nodeOf(ctx, call.heap, 0, what);
  std::string fromField = duk_require_string(ctx, 1);
  x3d::Node& to = nodeOf(ctx, call.heap, 2, what);
  std::string toField = duk_require_string(ctx, 3);
  std::string why = call.events.route ? call.events.route(from, fromField, to, toField, add) : "no event runtime";
  if (!why.empty()) return duk_error(ctx, DUK_ERR_TYPE_ERROR, "%s: %s", what, why.c_str());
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
duk_ret_t browserCreateX3d(duk_context* ctx) { return browserCreate(ctx, true); }
duk_ret_t browserCreateVrml(duk_context* ctx) { return browserCreate(ctx, false); }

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

// --- Nodes of SFNode fields ----------------------------------------------------------------
x3d::Node& nodeArgument(duk_context* ctx, Heap& heap) {
  duk_int_t id = duk_require_int(ctx, 0);
  if (id < 0 || size_t(id) >= heap.nodes.size()) (void)duk_error(ctx, DUK_ERR_RANGE_ERROR, "no such node");
  return *heap.nodes[size_t(id)];
}

duk_ret_t nodeName(duk_context* ctx) {
  x3d::Node& node = nodeArgument(ctx, heapOf(ctx));
  return duk_push_lstring(ctx, node.defName.data(), node.defName.size()), 1;
}

void setCacheable(duk_context* ctx, bool cacheable) {
  duk_get_global_string(ctx, "__vkx3d");
  duk_push_boolean(ctx, cacheable);
  duk_put_prop_string(ctx, -2, "cacheable");
  duk_pop(ctx);
}

// store.read(id, name): a field's value, or a slot's node(s).
duk_ret_t nodeRead(duk_context* ctx) {
  Heap& heap = heapOf(ctx);
  x3d::Node& node = nodeArgument(ctx, heap);
  std::string name = duk_require_string(ctx, 1);
  const x3d::NodeType& type = *node.type;
  for (const x3d::SlotBinding& slot : type.slots)
    if (slot.name == name && slot.nodes) {
      std::vector<x3d::NodePtr> children = slot.nodes(node);
      setCacheable(ctx, false);
      bool single = name != "children" && name != "addChildren" && children.size() <= 1;
      if (single) {
        if (children.empty()) duk_push_null(ctx);
        else pushNode(ctx, heap, children[0]);
        return 1;
      }
      duk_push_array(ctx);
      for (size_t i = 0; i < children.size(); ++i) {
        pushNode(ctx, heap, children[i]);
        duk_put_prop_index(ctx, -2, duk_uarridx_t(i));
      }
      return 1;
    }
  const x3d::FieldBinding* field = x3d::findField(type, name);
  if (!field || !field->get)
    return duk_error(ctx, DUK_ERR_TYPE_ERROR, "<%s> has no field '%s' that vkx3d can read", std::string(node.typeName).c_str(),
                     name.c_str());
  pushValue(ctx, field->type, field->get(node));
  setCacheable(ctx, duk_is_object(ctx, -1));
  return 1;
}

// The nodes a script gives for a node field: null, an SFNode object, or an array of them.
std::vector<x3d::NodePtr> nodesArgument(duk_context* ctx, Heap& heap, duk_idx_t i, const std::string& field) {
  std::vector<x3d::NodePtr> out;
  auto one = [&](duk_idx_t at) {
    at = duk_normalize_index(ctx, at);
    if (duk_is_null_or_undefined(ctx, at)) return;
    duk_get_prop_string(ctx, at, "__id");
    bool ok = duk_is_object(ctx, at) && duk_is_number(ctx, -1) && duk_get_int(ctx, -1) >= 0 &&
              size_t(duk_get_int(ctx, -1)) < heap.nodes.size();
    size_t id = ok ? size_t(duk_get_int(ctx, -1)) : 0;
    duk_pop(ctx);
    if (!ok) (void)duk_error(ctx, DUK_ERR_TYPE_ERROR, "field '%s': expected nodes", field.c_str());
    out.push_back(heap.nodes[id]);
  };
  i = duk_normalize_index(ctx, i);
  if (duk_is_object(ctx, i) && !duk_has_prop_string(ctx, i, "__id")) {
    duk_get_prop_string(ctx, i, "length");
    duk_size_t n = duk_is_number(ctx, -1) ? duk_size_t(duk_get_number(ctx, -1)) : 0;
    duk_pop(ctx);
    for (duk_size_t k = 0; k < n; ++k) {
      duk_get_prop_index(ctx, i, duk_uarridx_t(k));
      one(-1);
      duk_pop(ctx);
    }
  } else {
    one(i);
  }
  return out;
}

// Whether `from` is `target` or holds it, through node fields.
bool reaches(const x3d::Node& from, const x3d::Node& target) {
  std::vector<const x3d::Node*> stack{&from};
  std::unordered_set<const x3d::Node*> seen;
  while (!stack.empty()) {
    const x3d::Node* n = stack.back();
    stack.pop_back();
    if (n == &target) return true;
    if (!seen.insert(n).second || !n->type) continue;
    for (const x3d::SlotBinding& slot : n->type->slots)
      if (slot.nodes)
        for (const x3d::NodePtr& c : slot.nodes(*n)) stack.push_back(c.get());
  }
  return false;
}

// A node field set by a script (children, appearance...; addChildren and removeChildren on
// a grouping node); false when `name` is not one.
bool writeSlot(duk_context* ctx, ScriptCall& call, x3d::Node& node, const std::string& name) {
  std::string slotName = name == "addChildren" || name == "removeChildren" || name == "set_children" ? "children" : name;
  const x3d::SlotBinding* slot = nullptr;
  for (const x3d::SlotBinding& s : node.type->slots)
    if (s.name == slotName) slot = &s;
  if (!slot) return false;
  if (!slot->assign || !slot->nodes || !slot->clear)
    (void)duk_error(ctx, DUK_ERR_TYPE_ERROR, "vkx3d cannot set the node field '%s' of <%s>", name.c_str(),
                    std::string(node.typeName).c_str());
  std::vector<x3d::NodePtr> given = nodesArgument(ctx, call.heap, 2, name);
  for (const x3d::NodePtr& child : given)
    if (reaches(*child, node))
      (void)duk_error(ctx, DUK_ERR_TYPE_ERROR, "field '%s' of <%s>: a node cannot hold itself (a cycle)", name.c_str(),
                      std::string(node.typeName).c_str());
  std::vector<x3d::NodePtr> now = slot->nodes(node);
  std::vector<x3d::NodePtr> next;
  if (name == "addChildren") {
    next = now;
    for (const x3d::NodePtr& c : given)
      if (std::find(next.begin(), next.end(), c) == next.end()) next.push_back(c);
  } else if (name == "removeChildren") {
    for (const x3d::NodePtr& c : now)
      if (std::find(given.begin(), given.end(), c) == given.end()) next.push_back(c);
  } else {
    next = given;
  }
  call.runtime.noteOriginalSlot(node, *slot);
  call.heap.slotsBefore.try_emplace({&node, slot}, now);
  slot->clear(node);
  for (const x3d::NodePtr& c : next)
    if (!slot->assign(node, c)) {
      std::string refused(c->typeName);
      slot->clear(node);
      for (const x3d::NodePtr& back : now) slot->assign(node, back);
      (void)duk_error(ctx, DUK_ERR_TYPE_ERROR, "field '%s' of <%s> cannot hold a <%s>", name.c_str(),
                      std::string(node.typeName).c_str(), refused.c_str());
    }
  call.heap.reshaped = true;
  call.events.reshaped(node);
  return true;
}

// store.write(id, name, value): an event into the node's field (directOutput).
duk_ret_t nodeWrite(duk_context* ctx) {
  ScriptCall& call = callOf(ctx);
  x3d::Node& node = nodeArgument(ctx, call.heap);
  std::string name = duk_require_string(ctx, 1);
  if (writeSlot(ctx, call, node, name)) return 0;
  const x3d::FieldBinding* field = x3d::findField(*node.type, name);
  if (!field || !field->set)
    return duk_error(ctx, DUK_ERR_TYPE_ERROR, "<%s> has no field '%s' that vkx3d can set", std::string(node.typeName).c_str(),
                     name.c_str());
  if (field->access != x3d::Access::InputOnly && field->access != x3d::Access::InputOutput)
    return duk_error(ctx, DUK_ERR_TYPE_ERROR, "field '%s' of <%s> cannot receive events", name.c_str(),
                     std::string(node.typeName).c_str());
  std::string why;
  std::optional<x3d::FieldValue> value = readValue(ctx, 2, field->type, why);
  if (!value) return duk_error(ctx, DUK_ERR_TYPE_ERROR, "field '%s' of <%s>: %s", name.c_str(), std::string(node.typeName).c_str(), why.c_str());
  call.runtime.noteOriginal(node, *field);
  call.events.deliver(node, *field, *value);
  return 0;
}

void pushNode(duk_context* ctx, Heap& heap, const x3d::NodePtr& node) {
  if (!node || !node->type) return duk_push_null(ctx);
  auto [it, added] = heap.nodeIds.try_emplace(node.get(), int(heap.nodes.size()));
  if (added) heap.nodes.push_back(node);
  duk_get_global_string(ctx, "__vkx3d");
  duk_get_prop_string(ctx, -1, "node");
  duk_push_int(ctx, it->second);
  duk_push_lstring(ctx, node->typeName.data(), node->typeName.size());
  duk_push_array(ctx);
  duk_uarridx_t n = 0;
  for (const x3d::FieldBinding& f : node->type->fields) {
    duk_push_lstring(ctx, f.name.data(), f.name.size());
    duk_put_prop_index(ctx, -2, n++);
  }
  for (const x3d::SlotBinding& s : node->type->slots) {
    duk_push_lstring(ctx, s.name.data(), s.name.size());
    duk_put_prop_index(ctx, -2, n++);
    if (s.name == "children")  // a grouping node's events (10.3.1)
      for (const char* event : {"addChildren", "removeChildren"}) {
        duk_push_string(ctx, event);
        duk_put_prop_index(ctx, -2, n++);
      }
  }
  duk_call(ctx, 3);  // inside a protected call: an error here is the script's
  duk_remove(ctx, -2);
}

}  // namespace
}  // namespace scene

namespace scene {
namespace {

// The line in the script's code where the error on the stack top was thrown: the innermost
// frame of its stack trace in the script's file (an error thrown inside the prelude or a native
// function, a node's setter say, is the script's line that called it); 0 if none.
int errorLine(duk_context* ctx, duk_idx_t error, const std::string& file) {
  if (!duk_is_error(ctx, error)) return 0;
  duk_get_prop_string(ctx, error, "stack");
  std::string stack = duk_is_string(ctx, -1) ? duk_get_string(ctx, -1) : "";
  duk_pop(ctx);
  const std::string frame = "(" + file + ":";
  if (size_t at = stack.find(frame); at != std::string::npos) return std::atoi(stack.c_str() + at + frame.size());
  duk_get_prop_string(ctx, error, "lineNumber");
  int line = duk_is_number(ctx, -1) ? duk_get_int(ctx, -1) : 0;
  duk_pop(ctx);
  return line;
}

// The error below a safe call's (empty) arguments: its line and text. Its getters may throw,
// hence the protected call.
struct ErrorText {
  std::string file;
  int line = 0;
  std::string message;
};
duk_ret_t describeError(duk_context* ctx, void* udata) {
  auto& out = *static_cast<ErrorText*>(udata);
  out.line = errorLine(ctx, -1, out.file);
  out.message = duk_safe_to_string(ctx, -1);
  return 0;
}

std::string scriptName(const x3d::Script& script) {
  return script.defName.empty() ? "<Script>" : "<Script> '" + script.defName + "'";
}

std::string withCommas(int64_t n) {
  std::string digits = std::to_string(n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

duk_ret_t runPrelude(duk_context* ctx, void*) {
  duk_eval_string_noresult(ctx, detail::kScriptPrelude);
  defineBrowser(ctx);
  duk_get_global_string(ctx, "__vkx3d");
  const duk_function_list_entry natives[] = {
      {"read", nodeRead, 2}, {"write", nodeWrite, 3}, {"nodeName", nodeName, 1}, {nullptr, nullptr, 0}};
  duk_put_function_list(ctx, -1, natives);
  duk_pop(ctx);
  return 0;
}

// The Script's fields as globals (inputOnly fields are functions the code declares).
duk_ret_t defineFields(duk_context* ctx, void* udata) {
  auto& call = *static_cast<ScriptCall*>(udata);
  duk_get_global_string(ctx, "__vkx3d");
  duk_get_prop_string(ctx, -1, "values");
  for (const x3d::ScriptField& f : call.script.fields) {
    if (f.access == x3d::Access::InputOnly) continue;
    duk_get_prop_string(ctx, -2, "define");
    duk_push_lstring(ctx, f.name.data(), f.name.size());
    duk_call(ctx, 1);
    duk_pop(ctx);
    if (f.routable) {
      pushValue(ctx, f.type, f.value);
    } else if (f.typeName == "SFNode") {
      std::vector<x3d::NodePtr> nodes = f.nodes();
      pushNode(ctx, call.heap, nodes.empty() ? nullptr : nodes[0]);
    } else if (f.typeName == "MFNode") {
      duk_push_array(ctx);
      std::vector<x3d::NodePtr> nodes = f.nodes();
      for (size_t i = 0; i < nodes.size(); ++i) {
        pushNode(ctx, call.heap, nodes[i]);
        duk_put_prop_index(ctx, -2, duk_uarridx_t(i));
      }
    } else {
      duk_push_undefined(ctx);
    }
    duk_put_prop_lstring(ctx, -2, f.name.data(), f.name.size());
  }
  duk_pop_2(ctx);
  return 0;
}

// After each call: what the script assigned (or changed in place) to its fields is set on the
// node and, for outputs, sent; what it changed in place in a node's field is an event to it.
struct Collected {
  ScriptCall& call;
  std::vector<std::pair<x3d::FileLoc, std::string>> problems;
};
duk_ret_t collectOutputs(duk_context* ctx, void* udata) {
  auto& collected = *static_cast<Collected*>(udata);
  ScriptCall& call = collected.call;
  x3d::Script& script = call.script;
  duk_get_global_string(ctx, "__vkx3d");
  duk_get_prop_string(ctx, -1, "values");
  duk_get_prop_string(ctx, -2, "dirty");
  for (x3d::ScriptField& f : script.fields) {
    if (!f.routable || f.access == x3d::Access::InputOnly) continue;
    bool assigned = duk_get_prop_lstring(ctx, -1, f.name.data(), f.name.size()) && duk_to_boolean(ctx, -1);
    duk_pop(ctx);
    duk_get_prop_lstring(ctx, -2, f.name.data(), f.name.size());
    std::string why;
    std::optional<x3d::FieldValue> value = readValue(ctx, -1, f.type, why);
    duk_pop(ctx);
    if (!value) {
      collected.problems.push_back({f.loc, "field '" + f.name + "' (" + f.typeName + "): " + why + "; not sent"});
      continue;
    }
    if (!assigned && *value == f.value) continue;
    f.value = std::move(*value);
    if (f.access == x3d::Access::InitializeOnly) continue;
    if (const x3d::FieldBinding* binding = x3d::findField(*script.type, f.name)) call.events.sent(script, *binding);
  }
  duk_pop(ctx);
  duk_push_object(ctx);
  duk_put_prop_string(ctx, -3, "dirty");
  duk_pop(ctx);
  // The node fields' objects read in this call.
  duk_get_prop_string(ctx, -1, "cache");
  duk_enum(ctx, -1, DUK_ENUM_OWN_PROPERTIES_ONLY);
  while (duk_next(ctx, -1, 1)) {
    std::string key = duk_get_string(ctx, -2);
    size_t dot = key.find('.');
    size_t id = size_t(std::strtoul(key.c_str(), nullptr, 10));
    if (dot != std::string::npos && id < call.heap.nodes.size()) {
      x3d::Node& node = *call.heap.nodes[id];
      const x3d::FieldBinding* field = x3d::findField(*node.type, key.substr(dot + 1));
      std::string why;
      std::optional<x3d::FieldValue> value = field ? readValue(ctx, -1, field->type, why) : std::nullopt;
      if (value && field->set && *value != field->get(node) &&
          (field->access == x3d::Access::InputOnly || field->access == x3d::Access::InputOutput)) {
        call.runtime.noteOriginal(node, *field);
        call.events.deliver(node, *field, *value);
      }
    }
    duk_pop_2(ctx);
  }
  duk_pop_2(ctx);
  duk_push_object(ctx);
  duk_put_prop_string(ctx, -2, "cache");
  duk_pop(ctx);
  return 0;
}

}  // namespace

ScriptRuntime::ScriptRuntime(std::vector<x3d::Script*> scripts, std::vector<x3d::NodePtr> roots, double step)
    : scripts_(std::move(scripts)), roots_(std::move(roots)), step_(step) {
  for (size_t i = 0; i < scripts_.size(); ++i) index_[scripts_[i]] = i;
  printed = [](const std::string& text) { std::fputs(text.c_str(), stderr); };
}

ScriptRuntime::~ScriptRuntime() = default;

void ScriptRuntime::noteOriginal(x3d::Node& node, const x3d::FieldBinding& field) {
  originals_.try_emplace({&node, &field}, field.get(node));
}

void ScriptRuntime::noteOriginalSlot(x3d::Node& node, const x3d::SlotBinding& slot) {
  originalSlots_.try_emplace({&node, &slot}, slot.nodes(node));
}

void ScriptRuntime::report(const x3d::FileLoc& loc, const std::string& text) {
  if (reported_.insert(text).second) messages_.warning(loc, text);
}

void ScriptRuntime::restart() {
  heaps_.clear();
  for (auto& [key, value] : originals_) key.second->set(*key.first, value);
  originals_.clear();
  for (auto& [key, nodes] : originalSlots_) {
    key.second->clear(*key.first);
    for (const x3d::NodePtr& n : nodes) key.second->assign(*key.first, n);
  }
  originalSlots_.clear();
}

// The scene graph's depth from its roots, iteratively (a script may have made it deep); more
// than `limit` stops early.
int ScriptRuntime::graphDepth(int limit) const {
  std::map<const x3d::Node*, int> height;
  int deepest = 0;
  for (const x3d::NodePtr& root : roots_) {
    // Post-order: a node's height once its children's are known.
    std::vector<std::pair<const x3d::Node*, bool>> stack{{root.get(), false}};
    while (!stack.empty()) {
      auto [n, childrenDone] = stack.back();
      stack.pop_back();
      if (!n || height.count(n)) continue;
      std::vector<x3d::NodePtr> children;
      if (n->type && n->kind != x3d::NodeKind::Script)  // a Script's fields are not drawn
        for (const x3d::SlotBinding& slot : n->type->slots)
          if (slot.nodes)
            for (const x3d::NodePtr& c : slot.nodes(*n)) children.push_back(c);
      if (!childrenDone) {
        stack.push_back({n, true});
        for (const x3d::NodePtr& c : children) stack.push_back({c.get(), false});
        if (stack.size() > size_t(limit) * 64 + 1024) return limit + 1;  // (a sure sign, and a bound)
        continue;
      }
      int h = 1;
      for (const x3d::NodePtr& c : children) {
        auto it = height.find(c.get());
        if (it != height.end()) h = std::max(h, it->second + 1);
      }
      height[n] = h;
      deepest = std::max(deepest, h);
      if (deepest > limit) return deepest;
    }
  }
  return deepest;
}

std::vector<x3d::Diagnostic> ScriptRuntime::takeMessages() {
  std::vector<x3d::Diagnostic> out = std::move(messages_.items);
  messages_.items.clear();
  return out;
}

// Runs what is on the stack (a function and its `args` arguments) as one call of `what`:
// budget reset, errors reported once each with the Script's file:line, outputs collected.
bool ScriptRuntime::protectedCall(ScriptCall& call, const std::string& what, int args) {
  Heap& heap = call.heap;
  duk_context* ctx = heap.ctx;
  heap.call = &call;
  heap.rounds = 0;
  heap.startClock();
  bool ok = duk_pcall(ctx, args) == DUK_EXEC_SUCCESS;
  // Reading the error allocates: the call's limits are lifted for that (a stopped script's
  // heap is not used again).
  const bool outOfTime = heap.outOfTime, outOfMemory = heap.outOfMemory;
  heap.outOfTime = heap.outOfMemory = false;
  heap.deadline = std::chrono::steady_clock::time_point::max();
  heap.slack = kScriptErrorSlack;
  if (!ok) {
    x3d::FileLoc loc = call.script.sourceLoc;
    ErrorText error{call.script.sourceLoc.file};
    if (duk_safe_call(ctx, describeError, &error, 0, 1) != DUK_EXEC_SUCCESS) error.message = "(an error that could not be read)";
    duk_pop(ctx);
    if (error.line > 0) loc.line += error.line - 1;
    std::string message = error.message;
    if (heap.rounds > heap.limits.instructions / (256 * 1024)) {
      message = "stopped after " + withCommas(heap.limits.instructions) +
                " instructions, the budget of one call (an endless loop?); this Script runs no more";
      heap.stopped = true;
    } else if (outOfTime) {
      message = "stopped after " + std::to_string(heap.limits.seconds) +
                " s, the time limit of one call; this Script runs no more";
      heap.stopped = true;
    } else if (outOfMemory) {
      message = "stopped: it needed more than its " + std::to_string(heap.limits.bytes >> 20) +
                " MiB of memory; this Script runs no more";
      heap.stopped = true;
    }
    std::string text = scriptName(call.script) + " " + what + ": " + message;
    if (reported_.insert(text).second) messages_.warning(loc, text);
  }
  duk_pop(ctx);
  heap.slack = 0;
  if (!heap.stopped) {
    Collected collected{call, {}};
    heap.rounds = 0;
    heap.startClock();
    if (duk_safe_call(ctx, collectOutputs, &collected, 0, 1) != DUK_EXEC_SUCCESS) {
      std::string text = scriptName(call.script) + " " + what + ": " + duk_safe_to_string(ctx, -1);
      if (reported_.insert(text).second) messages_.warning(call.script.sourceLoc, text);
    }
    duk_pop(ctx);
    for (const auto& [loc, problem] : collected.problems) {
      std::string text = scriptName(call.script) + " " + what + ": " + problem;
      if (reported_.insert(text).second) messages_.warning(loc, text);
    }
  }
  if (heap.reshaped) {  // node fields set: the graph must stay within the parser's depth
    heap.reshaped = false;
    if (int depth = graphDepth(x3d::kMaxSceneDepth); depth > x3d::kMaxSceneDepth) {
      for (auto& [key, nodes] : heap.slotsBefore) {
        key.second->clear(*key.first);
        for (const x3d::NodePtr& n : nodes) key.second->assign(*key.first, n);
      }
      report(call.script.sourceLoc, scriptName(call.script) + " " + what + ": the node fields it set made the scene graph deeper than " +
                                        std::to_string(x3d::kMaxSceneDepth) + " levels; they are put back");
    }
  }
  heap.slotsBefore.clear();
  heap.call = nullptr;
  heap.deadline = std::chrono::steady_clock::time_point::max();
  return ok;
}

// Calls the global function `name` if the script declares one.
void ScriptRuntime::callFunction(ScriptCall& call, const std::string& name, const x3d::ScriptField* argument) {
  Heap& heap = call.heap;
  if (heap.stopped) return;
  duk_context* ctx = heap.ctx;
  duk_get_global_lstring(ctx, name.data(), name.size());
  if (!duk_is_function(ctx, -1)) return duk_pop(ctx);
  int args = 0;
  if (argument) {
    pushValue(ctx, argument->type, argument->value);
    duk_push_number(ctx, call.now);
    args = 2;
  }
  protectedCall(call, name + "()", args);
}

bool ScriptRuntime::makeHeap(size_t i, ScriptCall& call) {
  Heap& heap = call.heap;
  x3d::Script& script = *scripts_[i];
  heap.ctx = duk_create_heap(allocate, reallocate, release, &heap, fatal);
  if (!heap.ctx) {
    messages_.warning(script.loc, scriptName(script) + ": the script engine could not start; it sends no events");
    return heap.stopped = true, false;
  }
  duk_context* ctx = heap.ctx;
  heap.call = &call;
  bool ok = duk_safe_call(ctx, runPrelude, nullptr, 0, 1) == DUK_EXEC_SUCCESS &&
            (duk_pop(ctx), duk_safe_call(ctx, defineFields, &call, 0, 1) == DUK_EXEC_SUCCESS);
  if (!ok) {
    messages_.warning(script.loc, scriptName(script) + ": the script engine could not start (" +
                                      duk_safe_to_string(ctx, -1) + "); it sends no events");
    return heap.stopped = true, false;
  }
  duk_pop(ctx);
  const std::string& file = script.sourceLoc.file;
  duk_push_lstring(ctx, file.data(), file.size());
  if (duk_pcompile_lstring_filename(ctx, 0, script.sourceCode.data(), script.sourceCode.size()) != 0) {
    // duktape's SyntaxError names the line in its message ("... (line 3)"), not in lineNumber.
    x3d::FileLoc loc = script.sourceLoc;
    std::string message = duk_safe_to_string(ctx, -1);
    if (size_t at = message.rfind("(line "); at != std::string::npos) {
      int line = std::atoi(message.c_str() + at + 6);
      if (line > 0) loc.line += line - 1;
      message.erase(message.find_last_not_of(' ', at - 1) + 1);
    }
    messages_.warning(loc, scriptName(script) + ": " + message + "; the script does not run");
    duk_pop(ctx);
    return heap.stopped = true, false;
  }
  return protectedCall(call, "(its top-level code)", 0);
}

void ScriptRuntime::beginTimestamp(double now, double frameRate, const Events& events) {
  frameRate_ = frameRate;
  if (heaps_.empty()) {
    for (size_t i = 0; i < scripts_.size(); ++i) {
      heaps_.push_back(std::make_unique<Heap>());
      heaps_.back()->limits = limits;
    }
    for (size_t i = 0; i < scripts_.size(); ++i) {
      ScriptCall call{*this, *heaps_[i], *scripts_[i], events, now, frameRate};
      if (makeHeap(i, call)) callFunction(call, "initialize", nullptr);
    }
  }
  for (size_t i = 0; i < scripts_.size(); ++i) {
    ScriptCall call{*this, *heaps_[i], *scripts_[i], events, now, frameRate};
    callFunction(call, "prepareEvents", nullptr);
  }
}

void ScriptRuntime::input(x3d::Script& script, const x3d::FieldBinding& field, double now, const Events& events) {
  auto it = index_.find(&script);
  if (it == index_.end() || heaps_.empty()) return;
  Heap& heap = *heaps_[it->second];
  if (heap.stopped) return;
  heap.received = true;
  const x3d::ScriptField* declared = nullptr;
  for (const x3d::ScriptField& f : script.fields)
    if (f.name == field.name) declared = &f;
  if (!declared) return;
  ScriptCall call{*this, heap, script, events, now, frameRate_};
  if (declared->access == x3d::Access::InputOutput) {  // the global holds the new value too
    duk_context* ctx = heap.ctx;
    duk_get_global_string(ctx, "__vkx3d");
    duk_get_prop_string(ctx, -1, "values");
    pushValue(ctx, declared->type, declared->value);
    duk_put_prop_lstring(ctx, -2, declared->name.data(), declared->name.size());
    duk_pop_2(ctx);
  }
  callFunction(call, declared->access == x3d::Access::InputOutput ? "set_" + declared->name : declared->name, declared);
}

bool ScriptRuntime::eventsProcessed(double now, const Events& events) {
  bool any = false;
  for (size_t i = 0; i < heaps_.size(); ++i) {
    Heap& heap = *heaps_[i];
    if (!heap.received) continue;
    heap.received = false;
    any = true;
    ScriptCall call{*this, heap, *scripts_[i], events, now, frameRate_};
    callFunction(call, "eventsProcessed", nullptr);
  }
  return any;
}

}  // namespace scene
