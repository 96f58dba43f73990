// Script nodes run (ISO/IEC 19775-1, 29; the ECMAScript binding, ISO/IEC 19777-1): one
// duktape heap per Script, its fields as globals, its functions called by the stepped event
// runtime (event_stepping.cpp, event_cascade.h): initialize() at the world's first timestamp,
// prepareEvents() before each cascade, one function per event received, with (value,
// timestamp), and eventsProcessed() after the cascade. What a function assigns to an output
// field is sent when it returns; a node an SFNode field holds can be read and set, a set being
// an event into that node's field (directOutput).
//
// The sandbox: the heap offers no file, network or process access (duktape has none, and the
// Browser object gives none); each call has an instruction budget and a time limit (an endless
// loop is stopped with a warning and that Script runs no more); each heap has a memory cap; duktape's call
// stack limit stops deep recursion with a RangeError (a warning, the Script goes on).
//
// Holds raw pointers into the Scene, which must outlive it. Not part of the interface.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "x3d/diagnostics.h"
#include "x3d/script_node.h"

namespace scene {

struct ScriptCall;  // script_runtime.cpp: one call into a heap

// What one call may spend, and one heap hold. The instruction budget (duktape counts in rounds
// of 256 Ki) stops an endless loop at the same point on every machine; work that runs few
// instructions (native calls on huge strings and arrays) is stopped by the thread's CPU time
// (ScriptRuntime::Heap::pastDeadline says when).
struct ScriptLimits {
  int64_t instructions = 100 * 256 * 1024;  // 0.07-0.45 s here, by what the code does
  int seconds = 1;
  size_t bytes = size_t(256) << 20;
};

class ScriptRuntime {
 public:
  // Where the events a script makes go: an output of the Script itself, sent on its ROUTEs;
  // an event into a field of another node (an SFNode field's node, set by the script).
  struct Events {
    std::function<void(x3d::Node&, const x3d::FieldBinding&)> sent;
    std::function<void(x3d::Node&, const x3d::FieldBinding&, const x3d::FieldValue&)> deliver;
    // A node field of `node` (children...) was set: the graph below it changed.
    std::function<void(x3d::Node&)> reshaped;
    // Browser.addRoute and deleteRoute: "" or why the ROUTE cannot be made.
    std::function<std::string(x3d::Node& from, const std::string& fromField, x3d::Node& to, const std::string& toField,
                              bool add)>
        route;
  };

  // The Scripts with code to run, in document order, and their scene (Browser.currentScene;
  // its roots and undrawn nodes bound the depth of what scripts build).
  ScriptRuntime(std::vector<x3d::Script*> scripts, const x3d::Scene& scene);
  ~ScriptRuntime();
  ScriptRuntime(const ScriptRuntime&) = delete;
  ScriptRuntime& operator=(const ScriptRuntime&) = delete;

  // One timestamp: the heaps made and initialize() run at the first one, then prepareEvents().
  void beginTimestamp(double now, double frameRate, const Events& events);
  // `field` of `script` has just received an event (its value is set on the node).
  void input(x3d::Script& script, const x3d::FieldBinding& field, double now, const Events& events);
  // eventsProcessed() of each Script that received events since the last call; false when
  // none did.
  bool eventsProcessed(double now, const Events& events);
  // Back to the file's state: the heaps dropped (made again at the next timestamp) and every
  // field a script set on another node, or that a ROUTE it added reached, put back (the
  // caller drops the ROUTEs).
  void restart();

  // What went wrong in scripts since the last call (errors, stopped loops): warnings with the
  // Script's file:line.
  std::vector<x3d::Diagnostic> takeMessages();
  // What Browser.print and println wrote; by default to stderr.
  std::function<void(const std::string&)> printed;
  // Set before the first timestamp (the fuzz target lowers them).
  ScriptLimits limits;

  struct Heap;  // script_heap.h
  // Keeps the value in the file of a field a script is about to set on another node.
  void noteOriginal(x3d::Node& node, const x3d::FieldBinding& field);
  void noteOriginalSlot(x3d::Node& node, const x3d::SlotBinding& slot);
  // A warning at `loc`, once per text.
  void report(const x3d::FileLoc& loc, const std::string& text);
  const x3d::Scene& scene() const { return scene_; }

 private:
  bool makeHeap(size_t i, ScriptCall& call);
  bool protectedCall(ScriptCall& call, const std::string& what, int args);
  void callFunction(ScriptCall& call, const std::string& name, const x3d::ScriptField* argument);
  int graphDepth(int limit) const;
  std::vector<x3d::Script*> scripts_;
  const x3d::Scene& scene_;
  std::vector<x3d::NodePtr> roots_;
  std::vector<std::unique_ptr<Heap>> heaps_;  // parallel to scripts_; empty until a timestamp
  std::map<const x3d::Node*, size_t> index_;
  double frameRate_ = 60.0;
  x3d::Diagnostics messages_;
  std::set<std::string> reported_;  // each message once
  // The value in the file of each field a script set on another node.
  std::map<std::pair<x3d::Node*, const x3d::FieldBinding*>, x3d::FieldValue> originals_;
  std::map<std::pair<x3d::Node*, const x3d::SlotBinding*>, std::vector<x3d::NodePtr>> originalSlots_;
};

}  // namespace scene
