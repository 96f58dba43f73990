#include "scene/script_runtime.h"

#include <duktape.h>

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "scene/script_prelude.h"
#include "scene/script_values.h"

namespace scene {

// One Script's engine: the heap, what it may spend, and the nodes its SFNode fields reach
// (their ids in the heap are indices into `nodes`).
struct ScriptRuntime::Heap {
  duk_context* ctx = nullptr;
  size_t bytes = 0;
  int64_t rounds = 0;     // interrupt rounds of this call (256 Ki instructions each)
  // The wall-clock limit of this call, for work that runs few instructions (native calls on
  // big strings and arrays): checked at each round and at every 64th allocation.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  uint32_t allocations = 0;
  bool outOfMemory = false, outOfTime = false;
  bool stopped = false;   // over its budget or its memory: it runs no more
  bool received = false;  // an event since the last eventsProcessed()
  std::vector<x3d::Node*> nodes;
  std::map<const x3d::Node*, int> nodeIds;
  struct ScriptCall* call = nullptr;  // the call running now
  bool pastDeadline() {
    if (!outOfTime && std::chrono::steady_clock::now() > deadline) outOfTime = true;
    return outOfTime;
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
  if (++heap->rounds > scene::kScriptInstructionBudget / (256 * 1024)) return 1;
  return heap->pastDeadline();
}

namespace scene {
namespace {

using Heap = ScriptRuntime::Heap;

// The memory cap: every block carries its size ahead of it, so the heap's total is known.
constexpr size_t kHeader = 16;
void* allocate(void* udata, duk_size_t size) {
  auto* heap = static_cast<Heap*>(udata);
  if (heap->outOfTime || ((++heap->allocations & 63) == 0 && heap->pastDeadline())) return nullptr;
  if (size > kScriptMemoryCap - heap->bytes) return heap->outOfMemory = true, nullptr;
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
  if (heap->outOfTime || ((++heap->allocations & 63) == 0 && heap->pastDeadline())) return nullptr;
  if (size > old && size - old > kScriptMemoryCap - heap->bytes) return heap->outOfMemory = true, nullptr;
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
  for (const char* name : {"createX3DFromString", "createX3DFromURL", "createVrmlFromString", "createVrmlFromURL",
                           "addRoute", "deleteRoute", "loadURL", "replaceWorld"}) {
    duk_push_c_function(ctx, browserUnsupported, DUK_VARARGS);
    duk_push_string(ctx, name);
    duk_put_prop_string(ctx, -2, "unsupported");  // (a function's name cannot be set)
    duk_put_prop_string(ctx, -2, name);
  }
  duk_put_global_string(ctx, "Browser");
  // print() as VRML 97 browsers offer it.
  duk_push_c_function(ctx, browserPrintln, DUK_VARARGS);
  duk_put_global_string(ctx, "print");
}

// --- Nodes of SFNode fields ----------------------------------------------------------------
void pushNode(duk_context* ctx, Heap& heap, x3d::Node* node);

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
        else pushNode(ctx, heap, children[0].get());
        return 1;
      }
      duk_push_array(ctx);
      for (size_t i = 0; i < children.size(); ++i) {
        pushNode(ctx, heap, children[i].get());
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

// store.write(id, name, value): an event into the node's field (directOutput).
duk_ret_t nodeWrite(duk_context* ctx) {
  ScriptCall& call = callOf(ctx);
  x3d::Node& node = nodeArgument(ctx, call.heap);
  std::string name = duk_require_string(ctx, 1);
  const x3d::FieldBinding* field = x3d::findField(*node.type, name);
  if (!field || !field->set) {
    bool slot = false;
    for (const x3d::SlotBinding& s : node.type->slots) slot = slot || s.name == name;
    return duk_error(ctx, DUK_ERR_TYPE_ERROR,
                     slot ? "vkx3d cannot set the node field '%s' of <%s> from a script yet"
                          : "<%s> has no field '%s' that vkx3d can set",
                     slot ? name.c_str() : std::string(node.typeName).c_str(), slot ? std::string(node.typeName).c_str() : name.c_str());
  }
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

void pushNode(duk_context* ctx, Heap& heap, x3d::Node* node) {
  if (!node || !node->type) return duk_push_null(ctx);
  auto [it, added] = heap.nodeIds.try_emplace(node, int(heap.nodes.size()));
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
  }
  duk_call(ctx, 3);  // inside a protected call: an error here is the script's
  duk_remove(ctx, -2);
}

}  // namespace
}  // namespace scene

namespace scene {
namespace {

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
      pushNode(ctx, call.heap, f.nodes.empty() ? nullptr : f.nodes[0].get());
    } else if (f.typeName == "MFNode") {
      duk_push_array(ctx);
      for (size_t i = 0; i < f.nodes.size(); ++i) {
        pushNode(ctx, call.heap, f.nodes[i].get());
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

ScriptRuntime::ScriptRuntime(std::vector<x3d::Script*> scripts, double step) : scripts_(std::move(scripts)), step_(step) {
  for (size_t i = 0; i < scripts_.size(); ++i) index_[scripts_[i]] = i;
  printed = [](const std::string& text) { std::fputs(text.c_str(), stderr); };
}

ScriptRuntime::~ScriptRuntime() = default;

void ScriptRuntime::noteOriginal(x3d::Node& node, const x3d::FieldBinding& field) {
  originals_.try_emplace({&node, &field}, field.get(node));
}

void ScriptRuntime::restart() {
  heaps_.clear();
  for (auto& [key, value] : originals_) key.second->set(*key.first, value);
  originals_.clear();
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
  heap.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kScriptSecondsPerCall);
  bool ok = duk_pcall(ctx, args) == DUK_EXEC_SUCCESS;
  if (!ok) {
    x3d::FileLoc loc = call.script.sourceLoc;
    if (duk_is_error(ctx, -1)) {
      duk_get_prop_string(ctx, -1, "lineNumber");
      int line = duk_is_number(ctx, -1) ? duk_get_int(ctx, -1) : 0;
      duk_pop(ctx);
      if (line > 0) loc.line += line - 1;
    }
    std::string message = duk_safe_to_string(ctx, -1);
    if (heap.rounds > kScriptInstructionBudget / (256 * 1024)) {
      message = "stopped after " + withCommas(kScriptInstructionBudget) +
                " instructions, the budget of one call (an endless loop?); this Script runs no more";
      heap.stopped = true;
    } else if (heap.outOfTime) {
      message = "stopped after " + std::to_string(kScriptSecondsPerCall) +
                " s, the time limit of one call; this Script runs no more";
      heap.stopped = true;
    } else if (heap.outOfMemory) {
      message = "stopped: it needed more than its " + std::to_string(kScriptMemoryCap >> 20) +
                " MiB of memory; this Script runs no more";
      heap.stopped = true;
    }
    std::string text = scriptName(call.script) + " " + what + ": " + message;
    if (reported_.insert(text).second) messages_.warning(loc, text);
  }
  duk_pop(ctx);
  if (!heap.stopped) {
    Collected collected{call, {}};
    heap.rounds = 0;
    heap.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kScriptSecondsPerCall);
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
    for (size_t i = 0; i < scripts_.size(); ++i) heaps_.push_back(std::make_unique<Heap>());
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
