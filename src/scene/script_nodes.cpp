// The nodes of a Script's SFNode fields as the script sees them: SFNode objects whose fields
// read the node's values and whose sets are events into it (directOutput), node fields set at
// once (children, addChildren...), without cycles.
#include <algorithm>
#include <cstdlib>
#include <string>
#include <unordered_set>

#include "scene/script_heap.h"
#include "scene/script_values.h"
#include "x3d/xml_writer.h"

namespace scene::script {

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

// --- Nodes of SFNode fields ----------------------------------------------------------------
x3d::Node& nodeArgument(duk_context* ctx, Heap& heap) {
  duk_int_t id = duk_require_int(ctx, 0);
  if (id < 0 || size_t(id) >= heap.nodes.size()) (void)duk_error(ctx, DUK_ERR_RANGE_ERROR, "no such node");
  return *heap.nodes[size_t(id)];
}

duk_ret_t nodeXml(duk_context* ctx) {
  std::string xml = x3d::nodeToXml(nodeArgument(ctx, heapOf(ctx)));
  return duk_push_lstring(ctx, xml.data(), xml.size()), 1;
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

// Interface fields connected to interface fields of instances inside the body, deeper than
// this, are not followed (the builder refuses deeper nesting anyway).
constexpr int kMaxInstanceDepth = 64;

// What a prototype instance's interface field `name` (or its set_/_changed form, for an
// inputOutput field) is connected to in the instance's body; none when `node` stands for no
// instance or the instance has no such field.
std::vector<std::pair<x3d::NodePtr, std::string>> instanceTargets(const x3d::Node& node, std::string_view name) {
  std::vector<std::pair<x3d::NodePtr, std::string>> out;
  if (!node.instanceFields) return out;
  std::string_view bare = name;
  if (bare.starts_with("set_")) bare.remove_prefix(4);
  else if (bare.ends_with("_changed")) bare.remove_suffix(8);
  for (const x3d::InstanceField& f : *node.instanceFields) {
    bool inputOutput = f.access == "inputOutput" || f.access == "exposedField";
    if (f.name != name && !(inputOutput && f.name == bare)) continue;
    for (const auto& [weak, field] : f.targets)
      if (x3d::NodePtr target = weak.lock(); target && target->type) out.emplace_back(std::move(target), field);
    break;
  }
  return out;
}

// A field of `node` read for the script: a value, or a node field's node(s).
duk_ret_t readField(duk_context* ctx, Heap& heap, x3d::Node& node, const std::string& name, int depth = 0) {
  // (An interface field IS-connected to the same field of the node itself is that field.)
  if (auto targets = instanceTargets(node, name); !targets.empty() && depth < kMaxInstanceDepth)
    if (const auto& [target, field] = targets.front(); target.get() != &node || field != name)
      return readField(ctx, heap, *target, field, depth + 1);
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

// store.read(id, name): a field's value, or a slot's node(s).
duk_ret_t nodeRead(duk_context* ctx) {
  Heap& heap = heapOf(ctx);
  x3d::Node& node = nodeArgument(ctx, heap);
  return readField(ctx, heap, node, duk_require_string(ctx, 1));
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

// An event from the script into a field of `node` (directOutput); into each body field an
// instance's interface field is connected to.
duk_ret_t writeField(duk_context* ctx, ScriptCall& call, x3d::Node& node, const std::string& name, int depth = 0) {
  if (auto targets = instanceTargets(node, name); !targets.empty() && depth < kMaxInstanceDepth) {
    for (const auto& [target, field] : targets) {
      bool itself = target.get() == &node && field == name;  // the node's own field, not followed again
      writeField(ctx, call, *target, field, itself ? kMaxInstanceDepth : depth + 1);
    }
    return 0;
  }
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

// store.write(id, name, value)
duk_ret_t nodeWrite(duk_context* ctx) {
  ScriptCall& call = callOf(ctx);
  x3d::Node& node = nodeArgument(ctx, call.heap);
  return writeField(ctx, call, node, duk_require_string(ctx, 1));
}

void pushNode(duk_context* ctx, Heap& heap, const x3d::NodePtr& node) {
  if (!node || !node->type) return duk_push_null(ctx);
  auto [it, added] = heap.nodeIds.try_emplace(node.get(), int(heap.nodes.size()));
  if (added) heap.nodes.push_back(node);
  duk_get_global_string(ctx, "__vkx3d");
  duk_get_prop_string(ctx, -1, "node");
  duk_push_int(ctx, it->second);
  duk_push_lstring(ctx, node->typeName.data(), node->typeName.size());
  // Its field names, once each: an instance's interface fields before its body node's own.
  // An interface field connected to nothing in the body holds no value vkx3d keeps: not there.
  std::vector<std::string_view> names;
  std::unordered_set<std::string_view> named;
  auto add = [&](std::string_view name) {
    if (named.insert(name).second) names.push_back(name);
  };
  if (node->instanceFields)
    for (const x3d::InstanceField& f : *node->instanceFields)
      if (!instanceTargets(*node, f.name).empty()) add(f.name);
  for (const x3d::FieldBinding& f : node->type->fields) add(f.name);
  for (const x3d::SlotBinding& s : node->type->slots) {
    add(s.name);
    if (s.name == "children")  // a grouping node's events (10.3.1)
      for (const char* event : {"addChildren", "removeChildren"}) add(event);
  }
  duk_push_array(ctx);
  for (size_t i = 0; i < names.size(); ++i) {
    duk_push_lstring(ctx, names[i].data(), names[i].size());
    duk_put_prop_index(ctx, -2, duk_uarridx_t(i));
  }
  duk_call(ctx, 3);  // inside a protected call: an error here is the script's
  duk_remove(ctx, -2);
}

}  // namespace scene::script
