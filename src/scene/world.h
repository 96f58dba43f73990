// One loaded scene: the parsed graph, its animation, the flatten cache and the current
// DrawList, with the settings every flatten of it uses. The command line, a batch, a sequence
// and the window all hold their scenes as Worlds, so a later frame, a moved viewer or a
// reload flattens with the same limits and overrides as the first picture did.
//
// Diagnostics are data: load() keeps what parsing, the animation and the first flatten said;
// a later flatten's warnings repeat those and are dropped, and its error (a limit exceeded) is
// returned. Printing is the caller's job.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include "base/url_resolver.h"
#include "scene/animation.h"
#include "scene/flatten.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"
#include "x3d/parser.h"

namespace scene {

struct WorldSettings {
  std::optional<bool> headlight;  // overrides NavigationInfo.headlight when set
  uint64_t maxTriangles = 50'000'000, maxInstances = 2'000'000;  // FlattenOptions' limits
  double time = 0.0;  // simulation time of the first flatten
  // The stepped event runtime's step in seconds (scene/animation.h), for scenes with state.
  double step = 1.0 / 60.0;
  // The picture's size in pixels: the view a VisibilitySensor's box is seen in.
  Viewport viewport;
  // Keep a copy of every mesh for later flattens (frames, a moving viewer). One still picture
  // flattens once, and a big mesh would cost twice its memory.
  bool flattensAgain = true;
  // Where the files the scene names (Inline, textures, fonts...) may be read from (--root).
  base::UrlResolver urls;
  bool viewAll = false;  // FlattenOptions::viewAll (--view-all)
};

// What a flatten after the first did.
struct WorldUpdate {
  bool changed = false;           // the DrawList is new (nothing changed: it is as it was)
  std::vector<uint32_t> rebuilt;  // meshes of the new DrawList whose contents differ
  std::optional<x3d::Diagnostic> error;  // a limit exceeded: the DrawList is then empty
};

class World {
 public:
  // Parses, prepares the animation, animates to settings.time and flattens. Never throws on
  // bad input (std::bad_alloc aside): ok() is false and diagnostics() says why.
  static std::unique_ptr<World> loadFile(const std::string& path, const WorldSettings& settings);
  static std::unique_ptr<World> loadString(std::string_view xml, const std::string& fileName,
                                           const WorldSettings& settings);

  bool ok() const { return !diagnostics_.hasErrors(); }
  const x3d::Diagnostics& diagnostics() const { return diagnostics_; }
  const WorldSettings& settings() const { return settings_; }
  x3d::Scene& scene() { return scene_; }
  const x3d::Scene& scene() const { return scene_; }
  DrawList& drawList() { return drawList_; }
  const DrawList& drawList() const { return drawList_; }
  bool animates() const { return animation_.animates(); }
  double parseSeconds() const { return parseSeconds_; }
  double flattenSeconds() const { return flattenSeconds_; }  // animating to the time included

  // The scene at simulation time t: the animation runs, and a DrawList is made again when a
  // field changed (meshes from the cache: only those whose geometry changed are rebuilt).
  WorldUpdate goTo(double t);
  // Where LOD, Billboard and the environmental sensors see from (the window's moved camera;
  // none: the bound Viewpoint): flattens again. The sensors see it from the next goTo().
  WorldUpdate viewFrom(const std::optional<Camera>& viewer);
  const std::optional<Camera>& viewer() const { return viewer_; }
  // The pointer at pixel (x, y) of a width x height view through `camera` (the window's
  // navigated camera; none: the bound Viewpoint's), its button down or not: what is under it is
  // picked now, and the pointing device sensors see it at the next timestamp after the last
  // goTo() (one input per timestamp, pointing_sensors.h). True when it is over geometry a
  // sensor senses, where the window lets the sensor have the drag instead of turning the camera.
  bool pointer(uint32_t x, uint32_t y, uint32_t width, uint32_t height, bool pressed,
               const std::optional<Camera>& camera);
  // What a click on an Anchor's children asks for (9.4.1): its first url that is a local file
  // that exists (relative to the Anchor's file; `file` empty: this scene) and the Viewpoint
  // after '#' to bind; or `error` when none of its urls can be opened. Taken once.
  struct Link {
    std::string file, viewpoint, error;
  };
  std::optional<Link> takeLink() { return std::exchange(link_, std::nullopt); }
  // A key going down or up, for the scene's KeySensors and StringSensors: they see it at the
  // next timestamp after the last goTo(), as the pointer's inputs. True when the scene has an
  // enabled one, where the window leaves the character keys to the scene.
  bool key(KeyInput input);
  // Sets a field of the node named `defName` from its text in the file's encoding, as the
  // file could have set it, and flattens again. An unknown name, a field that cannot be set or
  // a bad value is an error, and the scene stays as it was.
  WorldUpdate setField(const std::string& defName, std::string_view field, std::string_view value);
  // The value a ROUTE from that field would carry now, with the field's X3D type; an error
  // for an unknown name or a field that cannot be read (a node field, a non-routable one).
  struct FieldRead {
    x3d::FieldType type = x3d::FieldType::SFString;
    x3d::FieldValue value;
    std::optional<x3d::Diagnostic> error;
  };
  FieldRead getField(const std::string& defName, std::string_view field) const;
  // The Viewpoints and OrthoViewpoints of the scene graph, in the order of the file (each
  // once, however often it is USEd).
  std::vector<const x3d::Node*> viewpoints() const;

 private:
  World() = default;
  void load(x3d::ParseResult parsed, const WorldSettings& settings, double parseSeconds);
  FlattenOptions flattenOptions(const std::unordered_set<const x3d::Node*>* changed);
  WorldUpdate flattenAgain(const std::unordered_set<const x3d::Node*>* changed);

  WorldSettings settings_;
  x3d::Scene scene_;
  x3d::Diagnostics diagnostics_;
  Animation animation_;  // holds pointers into scene_'s nodes (heap), so World is not copied
  FlattenCache cache_;
  DrawList drawList_;
  std::optional<Camera> viewer_;
  const x3d::Node* pressedAnchor_ = nullptr;  // the Anchor the left button went down over
  bool pointerDown_ = false;
  std::optional<Link> link_;
  double time_ = 0.0;  // of the last goTo()
  double parseSeconds_ = 0, flattenSeconds_ = 0;
};

}  // namespace scene
