#include "scene/world.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <numeric>
#include <unordered_set>

#include "x3d/fields.h"
#include "x3d/nodes_grouping.h"
#include "x3d/node_types.h"

namespace scene {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::unique_ptr<World> World::loadFile(const std::string& path, const WorldSettings& settings) {
  auto start = std::chrono::steady_clock::now();
  x3d::ParseResult parsed = x3d::parseFile(path, {.urls = settings.urls});
  std::unique_ptr<World> world(new World);
  world->load(std::move(parsed), settings, secondsSince(start));
  return world;
}

std::unique_ptr<World> World::loadString(std::string_view xml, const std::string& fileName,
                                         const WorldSettings& settings) {
  auto start = std::chrono::steady_clock::now();
  x3d::ParseResult parsed = x3d::parseString(xml, fileName, {.urls = settings.urls});
  std::unique_ptr<World> world(new World);
  world->load(std::move(parsed), settings, secondsSince(start));
  return world;
}

void World::load(x3d::ParseResult parsed, const WorldSettings& settings, double parseSeconds) {
  settings_ = settings;
  scene_ = std::move(parsed.scene);
  diagnostics_ = std::move(parsed.diagnostics);
  parseSeconds_ = parseSeconds;
  if (!(settings.step >= 0.0001 && settings.step <= 1.0))
    diagnostics_.error({scene_.file, 0}, "the event step must be from 0.0001 to 1 seconds, got " +
                                             std::to_string(settings.step));
  if (!ok()) return;
  auto start = std::chrono::steady_clock::now();
  animation_ = prepareAnimation(scene_, diagnostics_);
  animation_.step = settings_.step;
  animation_.viewport = settings_.viewport;
  time_ = settings_.time;
  AnimateResult first = animate(animation_, settings_.time);
  if (!first.warning.empty()) diagnostics_.warning({scene_.file, 0}, first.warning);
  for (x3d::Diagnostic& d : first.messages) diagnostics_.items.push_back(std::move(d));
  drawList_ = flatten(scene_, flattenOptions(nullptr), diagnostics_);
  flattenSeconds_ = secondsSince(start);
}

FlattenOptions World::flattenOptions(const std::unordered_set<const x3d::Node*>* changed) {
  return {.headlight = settings_.headlight,
          .cache = settings_.flattensAgain ? &cache_ : nullptr,
          .changed = changed,
          .viewer = viewer_,
          .maxTriangles = settings_.maxTriangles,
          .maxInstances = settings_.maxInstances,
          .urls = settings_.urls,
          .viewAll = settings_.viewAll};
}

WorldUpdate World::flattenAgain(const std::unordered_set<const x3d::Node*>* changed) {
  x3d::Diagnostics again;  // its warnings repeat the first flatten's
  drawList_ = flatten(scene_, flattenOptions(changed), again);
  WorldUpdate update{.changed = true};
  if (settings_.flattensAgain) {
    update.rebuilt = cache_.rebuilt;
  } else {  // no cache: every mesh is new
    update.rebuilt.resize(drawList_.meshes.size());
    std::iota(update.rebuilt.begin(), update.rebuilt.end(), 0u);
  }
  for (const x3d::Diagnostic& d : again.items)
    if (d.severity == x3d::Severity::Error) {
      update.error = d;
      break;
    }
  return update;
}

WorldUpdate World::goTo(double t) {
  if (!ok() || !animation_.animates()) return {};
  time_ = t;
  AnimateResult changes = animate(animation_, t);
  for (x3d::Diagnostic& d : changes.messages) diagnostics_.items.push_back(std::move(d));
  if (changes.changed.empty()) return {};
  return flattenAgain(&changes.changed);
}

namespace {

// The link of an Anchor's first url that can be opened here.
World::Link linkOf(const x3d::Anchor& anchor, const base::UrlResolver& urls) {
  std::string why;
  for (const std::string& url : anchor.url) {
    const size_t hash = url.find('#');
    const std::string file = url.substr(0, hash), viewpoint = hash == std::string::npos ? "" : url.substr(hash + 1);
    if (file.empty()) return {.viewpoint = viewpoint};
    const base::ResolvedUrl resolved = urls.resolve(file, anchor.loc.file);
    if (resolved.ok() && std::filesystem::is_regular_file(resolved.path)) return {.file = resolved.path, .viewpoint = viewpoint};
    why += (why.empty() ? "" : "; ") + url + ": " + (resolved.ok() ? "no such file" : resolved.why(urls.rootShown()));
  }
  const x3d::Diagnostic warning{anchor.loc, x3d::Severity::Warning,
                                "Anchor: no url to open (" + (why.empty() ? "none given" : why) + ")"};
  return {.error = warning.format()};
}

}  // namespace

bool World::pointer(uint32_t x, uint32_t y, uint32_t width, uint32_t height, bool pressed,
                    const std::optional<Camera>& camera) {
  if (!ok() || drawList_.pointingGroups.empty()) return false;
  PointerInput input = pick(drawList_, camera.value_or(drawList_.camera), width, height, x, y);
  input.pressed = pressed;
  // An Anchor is followed on a release over the one the press was over.
  const auto anchorAt = std::find_if(input.over.begin(), input.over.end(),
                                     [](const x3d::Node* n) { return n->kind == x3d::NodeKind::Anchor; });
  const x3d::Node* anchor = anchorAt == input.over.end() ? nullptr : *anchorAt;
  if (pressed && !pointerDown_) pressedAnchor_ = anchor;
  if (!pressed && pointerDown_ && anchor && anchor == pressedAnchor_)
    link_ = linkOf(static_cast<const x3d::Anchor&>(*anchor), settings_.urls);
  if (!pressed) pressedAnchor_ = nullptr;
  pointerDown_ = pressed;
  if (animation_.pointingSensors.empty()) return anchor != nullptr;
  // Just after the last time shown: the next timestamp delivers it, now and when the world is
  // stepped again from 0.
  input.time = std::max(time_ + 1e-6, animation_.pointerInputs.empty() ? 0.0 : animation_.pointerInputs.back().time);
  const bool over = anchor || std::any_of(input.over.begin(), input.over.end(), [](const x3d::Node* n) {
    return x3d::isPointingSensor(n->kind) && static_cast<const x3d::PointingSensor*>(n)->enabled;
  });
  animation_.pointerInputs.push_back(std::move(input));
  return over;
}

bool World::key(KeyInput input) {
  if (!ok() || animation_.keySensors.empty()) return false;
  input.time = std::max(time_ + 1e-6, animation_.keyInputs.empty() ? 0.0 : animation_.keyInputs.back().time);
  animation_.keyInputs.push_back(std::move(input));
  return std::any_of(animation_.keySensors.begin(), animation_.keySensors.end(), [](const x3d::Node* n) {
    return n->kind == x3d::NodeKind::KeySensor ? static_cast<const x3d::KeySensor*>(n)->enabled
                                               : static_cast<const x3d::StringSensor*>(n)->enabled;
  });
}

WorldUpdate World::viewFrom(const std::optional<Camera>& viewer) {
  if (!ok()) return {};
  viewer_ = viewer;
  animation_.viewer = viewer;
  return flattenAgain(nullptr);
}

namespace {

x3d::Diagnostic errorAbout(const x3d::Scene& scene, std::string message) {
  return {.loc = {scene.file, 0}, .severity = x3d::Severity::Error, .message = std::move(message)};
}

// The node named `defName` and its field `field`, when it can be set (`settable`) or read;
// else why not.
struct FieldFound {
  x3d::Node* node = nullptr;
  const x3d::FieldBinding* binding = nullptr;
  std::string why;
};

// (The graph's nodes are reached through shared_ptr<Node>: a const Scene still gives them.)
FieldFound findField(const World& world, const x3d::Scene& scene, const std::string& defName,
                     std::string_view field, bool settable) {
  if (!world.ok()) return {.why = "the scene did not load"};
  auto found = scene.defs.find(defName);
  if (found == scene.defs.end()) return {.why = "no node is named '" + defName + "'"};
  x3d::Node& node = *found->second;
  const x3d::FieldBinding* binding = node.type ? x3d::findField(*node.type, field) : nullptr;
  if (!binding || !(settable ? bool(binding->parse) : bool(binding->get)))
    return {.why = std::string(node.typeName) + " '" + defName + "' has no field '" + std::string(field) +
                   (settable ? "' that can be set" : "' that can be read")};
  return {.node = &node, .binding = binding};
}

}  // namespace

WorldUpdate World::setField(const std::string& defName, std::string_view field, std::string_view value) {
  auto fail = [&](std::string message) { return WorldUpdate{.error = errorAbout(scene_, std::move(message))}; };
  FieldFound found = findField(*this, scene_, defName, field, true);
  if (!found.node) return fail(std::move(found.why));
  x3d::Node& node = *found.node;
  const x3d::FieldBinding* binding = found.binding;
  std::string error = binding->parse(node, value);
  if (!error.empty() && !error.starts_with(x3d::kValueKept))
    return fail(std::string(node.typeName) + " '" + defName + "' " + std::string(field) + ": " + error);
  const std::unordered_set<const x3d::Node*> changed{&node};
  return flattenAgain(&changed);
}

World::FieldRead World::getField(const std::string& defName, std::string_view field) const {
  FieldFound found = findField(*this, scene_, defName, field, false);
  if (!found.node) return {.error = errorAbout(scene_, std::move(found.why))};
  return {.type = found.binding->type, .value = found.binding->get(*found.node)};
}

std::vector<const x3d::Node*> World::viewpoints() const {
  std::vector<const x3d::Node*> found;
  std::unordered_set<const x3d::Node*> seen;
  // Every slot of every node, so Viewpoints inside Switch, LOD, Inline or a prototype's body
  // are found as well; a stack, not recursion, for deeply nested files.
  std::vector<const x3d::Node*> stack;
  for (auto root = scene_.roots.rbegin(); root != scene_.roots.rend(); ++root)
    if (*root) stack.push_back(root->get());
  while (!stack.empty()) {
    const x3d::Node& node = *stack.back();
    stack.pop_back();
    if (!seen.insert(&node).second) continue;
    if (x3d::isViewpoint(node.kind)) found.push_back(&node);
    if (!node.type) continue;
    std::vector<const x3d::Node*> children;
    for (const x3d::SlotBinding& slot : node.type->slots)
      if (slot.nodes)
        for (const x3d::NodePtr& child : slot.nodes(node))
          if (child) children.push_back(child.get());
    stack.insert(stack.end(), children.rbegin(), children.rend());  // the first on top
  }
  return found;
}

}  // namespace scene
