// The preview window: GLFW + a swapchain. Each frame the renderer draws into its own
// RenderTarget (as offscreen does) and the result is blitted to the swapchain image. EXAMINE
// navigation (scene/navigation.h), live shading, headlight and MSAA switches, reload, and
// screenshots; a still scene is drawn only when something changes.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gpu/gpu_scene.h"
#include "gpu/renderer.h"
#include "gpu/script.h"
#include "scene/drawlist.h"
#include "scene/key_sensors.h"

namespace gpu {

struct WindowSettings {
  std::string title;  // the file, shown with the shading mode and the frame time
  uint32_t width = 800, height = 600;
  Shading shading = Shading::Phong;
  ToneMapping toneMapping = ToneMapping::None;
  float exposure = 1.0f;
  bool oit = false;  // --oit (oit.h)
  uint32_t msaa = 4;
  std::string deviceName;
  bool validation = false;
  bool quiet = false;
  GpuSceneOptions sceneOptions;
  // Close after this many frames and once `script` is done (0: when the user closes it).
  uint32_t maxFrames = 0;
  std::vector<ScriptCommand> script;  // run one command before each frame (script.h)
  std::string screenshot;             // at exit, write the last presented picture here (PNG)
  // Plays an animation: called before each frame with the animation's seconds since the window
  // opened (paused time left out); returns the DrawList of that moment when anything changed
  // (nullptr: draw as before) and fills `rebuiltMeshes` with the meshes to upload again.
  // Empty: a still scene.
  std::function<const scene::DrawList*(double seconds, std::vector<uint32_t>* rebuiltMeshes)> animate;
  // For a view-dependent scene (LOD, Billboard: DrawList::viewDependent), called when the
  // camera the list was made for is no longer the one shown: `viewer` is the navigated camera,
  // or nullopt for the scene's bound one. Returns the new DrawList (as `animate` does) and
  // keeps the viewer for later `animate` frames. Empty: such scenes do not follow the camera.
  std::function<const scene::DrawList*(const std::optional<scene::Camera>& viewer,
                                       std::vector<uint32_t>* rebuiltMeshes)>
      reflattenFor;
  // True while the scene has an animation to play (the animation may come or go with a
  // reload); empty: whenever `animate` is set.
  std::function<bool()> animated;
  // The pointer at pixel (x, y) of the width x height picture with the left button down
  // (pressed) or up, seen through `viewer` (the navigated camera; nullopt: the bound one), for
  // the scene's pointing device sensors: at each press, release and move. True when a sensor
  // senses what is there: a drag from there is the sensor's and does not turn the camera.
  // Empty: the pointer only navigates.
  std::function<bool(uint32_t x, uint32_t y, uint32_t width, uint32_t height, bool pressed,
                     const std::optional<scene::Camera>& viewer)>
      pointer;
  // After a click: the scene an Anchor opened (nullptr: none), and in `viewpoint` the DEF name
  // of the Viewpoint to bind (empty: the scene's own), in it or in the scene shown. Empty: an
  // Anchor opens nothing.
  std::function<const scene::DrawList*(std::string* viewpoint)> followLink;
  // A key down or up with its character, for the scene's KeySensors and StringSensors. True
  // when the scene has one enabled: it has the character keys (1 2 3 h m space r s q do not
  // act on the window; Escape, F1 and the paging keys still do). Empty: keys only act on the
  // window.
  std::function<bool(const scene::KeyInput& key)> keyboard;
  // Reads the scene again (R, or when `fileChanged`): the new DrawList, or nullptr after
  // printing why not (the last good scene stays). The parsing stays out of gpu/.
  std::function<const scene::DrawList*()> reload;
  // Polled a few times a second while the window waits: true when the file changed on disk.
  std::function<bool()> fileChanged;
};

// Runs until the window is closed (Escape, Q); returns an exit code. Throws gpu::Error when
// no window can be opened (no display) or Vulkan fails.
int runWindow(const scene::DrawList& drawList, const WindowSettings& settings);

// The key list that F1 and ? print.
const char* windowKeyHelp();

}  // namespace gpu
