#include "scene/script_runtime.h"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unordered_set>

#include "scene/script_heap.h"
#include "scene/script_prelude.h"
#include "scene/script_values.h"
#include "x3d/parser.h"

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
}  // namespace

namespace script {

Heap& heapOf(duk_context* ctx) {
  duk_memory_functions functions;
  duk_get_memory_functions(ctx, &functions);
  return *static_cast<Heap*>(functions.udata);
}

}  // namespace script

namespace {

using script::defineBrowser;
using script::nodeName;
using script::nodeXml;
using script::nodeRead;
using script::nodeWrite;
using script::pushNode;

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
      {"read", nodeRead, 2}, {"write", nodeWrite, 3}, {"nodeName", nodeName, 1}, {"nodeXml", nodeXml, 1},
      {nullptr, nullptr, 0}};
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

ScriptRuntime::ScriptRuntime(std::vector<x3d::Script*> scripts, const x3d::Scene& scene)
    : scripts_(std::move(scripts)), scene_(scene), roots_(scene.roots) {
  roots_.insert(roots_.end(), scene.undrawn.begin(), scene.undrawn.end());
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
  heap.deadline = ThreadCpuClock::time_point::max();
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
  heap.deadline = ThreadCpuClock::time_point::max();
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
