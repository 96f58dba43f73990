// What the parts of the script runtime share (script_runtime.cpp: heaps and calls;
// script_browser.cpp: the Browser object; script_nodes.cpp: the nodes of SFNode fields): a
// heap's state and the call running in it. Not part of the interface.
#pragma once
#include <duktape.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <vector>

#include "scene/script_runtime.h"

namespace scene {

// The CPU time of the calling thread, as a std::chrono clock: a script's time limit counts the
// work it does, not the time it waits for a core on a loaded machine (two test processes on two
// cores stopped scripts that finish in 0.4 s alone).
struct ThreadCpuClock {
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<ThreadCpuClock>;
  static constexpr bool is_steady = true;
  static time_point now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return time_point(duration(int64_t(t.tv_sec) * 1'000'000'000 + t.tv_nsec));
  }
};

// One Script's engine: the heap, what it may spend, and the nodes its SFNode fields reach
// (their ids in the heap are indices into `nodes`).
struct ScriptRuntime::Heap {
  duk_context* ctx = nullptr;
  size_t bytes = 0;
  int64_t rounds = 0;     // interrupt rounds of this call (256 Ki instructions each)
  // The time limit of this call (thread CPU time), for work that runs few instructions (native calls on
  // big strings and arrays): checked at each round and at allocations (checkClock).
  ThreadCpuClock::time_point deadline = ThreadCpuClock::time_point::max(), lastDeadline;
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
    if (outOfTime || deadline == ThreadCpuClock::time_point::max()) return outOfTime;
    const auto now = ThreadCpuClock::now();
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
    const auto now = ThreadCpuClock::now();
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


namespace script {

using Heap = ScriptRuntime::Heap;

// The heap of a context (its memory functions' udata), and the call running in it.
Heap& heapOf(duk_context* ctx);
inline ScriptCall& callOf(duk_context* ctx) { return *heapOf(ctx).call; }

// script_browser.cpp: the globals Browser, print and console.
void defineBrowser(duk_context* ctx);

// script_nodes.cpp: an SFNode object for `node` (null for none), and the prelude's natives
// store.read(id, name), store.write(id, name, value), store.nodeName(id) and store.nodeXml(id).
void pushNode(duk_context* ctx, Heap& heap, const x3d::NodePtr& node);
duk_ret_t nodeRead(duk_context* ctx);
duk_ret_t nodeWrite(duk_context* ctx);
duk_ret_t nodeName(duk_context* ctx);
duk_ret_t nodeXml(duk_context* ctx);  // store.nodeXml(id): SFNode.toXMLString()
// The node an SFNode object stands for (its __id), or a TypeError naming `what`.
x3d::Node& nodeOf(duk_context* ctx, Heap& heap, duk_idx_t i, const char* what);
// The body node fields a prototype instance's interface field is connected to (IS), when
// `node` stands for an instance that has a field `name` (or its set_/_changed form).
std::vector<std::pair<x3d::NodePtr, std::string>> instanceTargets(const x3d::Node& node, std::string_view name);

}  // namespace script
}  // namespace scene
