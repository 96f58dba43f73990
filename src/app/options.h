// The command line: options, exit codes and the help text.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/render_modes.h"
#include "gpu/script.h"  // window commands: no Vulkan
#include "scene/world.h"

// Exit codes (also in --help and README.md).
enum ExitCode : int {
  kExitOk = 0,           // success, warnings allowed
  kExitUsage = 1,        // bad command line
  kExitSceneError = 2,   // the scene could not be read
  kExitDeviceError = 3,  // no usable Vulkan device, or Vulkan failed
  kExitOutputError = 4,  // the output file could not be written
  kExitInternal = 5,     // an exception nothing else caught: a bug
};

struct Options {
  std::string scene;
  std::string output;  // PNG path, with --offscreen
  bool offscreen = false;
  uint32_t width = 800, height = 600;
  vkx3d::Shading shading = vkx3d::Shading::Phong;
  uint32_t msaa = 4;
  std::optional<bool> headlight;  // --headlight on|off overrides NavigationInfo
  bool viewAll = false;           // --view-all: the camera frames the scene's bounds
  vkx3d::ToneMapping toneMapping = vkx3d::ToneMapping::None;  // --tone-mapping
  float exposure = 1.0f;                                      // --exposure
  bool transparentBackground = false;  // --background transparent: RGBA PNGs, alpha 0 where no surface
  bool oit = false;  // --oit: transparency order-independently (gpu/oit.h)
  vkx3d::TextureFilter textureFilter = vkx3d::TextureFilter::Trilinear;
  std::string device;             // substring of the Vulkan device name
  std::string root;  // --root: the folder every file a scene names must lie in; empty: anywhere
  bool quiet = false;
  bool validation = false;
  bool verbose = false;  // also the validation layer's performance and loader notes
  uint64_t maxTriangles = 50'000'000, maxInstances = 2'000'000;  // FlattenOptions' limits
  // Window: close after this many frames (0: when the user closes it). Offscreen: render this
  // many frames of the animation (0: one picture), `fps` apart, from `time` on.
  uint32_t frames = 0;
  double time = 0.0;  // simulation time (seconds) of the picture, or of the first frame
  double fps = 30.0;
  double step = 1.0 / 60.0;  // the stepped event runtime's (--step)
  std::vector<gpu::ScriptCommand> script;  // window: --script, one command before each frame
  std::string screenshot;                  // window: --screenshot, the last picture at exit
  bool help = false, version = false;
  bool shadingAll = false;  // --shading all: flat, Gouraud and Phong side by side (offscreen)
  std::vector<std::pair<uint32_t, uint32_t>> probes;  // --probe X,Y (pixels of one panel)
  bool probeJson = false;                             // --probe-json: the probes as JSON
  bool stats = false;     // --stats: phase times on stderr (stats.h has the format)
  // Batch mode (offscreen): --batch LIST ("-": stdin), or more than one SCENE OUT pair on the
  // command line (`jobs`, in order; o.scene/o.output hold the first).
  std::string batchList;
  std::vector<std::pair<std::string, std::string>> jobs;
  bool skipExisting = false;  // --skip-existing: outputs already written whole are not rendered
  bool batch() const { return !batchList.empty() || jobs.size() > 1; }
};

struct ParsedOptions {
  Options options;
  std::string error;  // empty when the command line is valid
};

ParsedOptions parseOptions(int argc, const char* const* argv);
// One line of a batch LIST, already split into words: SCENE OUT and the options that make sense
// per scene (size, shading, msaa, headlight, texture filter, tone mapping, exposure, time,
// frames, fps, limits), applied on top of `base` (the command line's). Anything else is an
// error naming the option.
ParsedOptions parseBatchLine(const Options& base, const std::vector<std::string>& words);
// What every flatten of the scene uses: the headlight override, the limits, the time of the
// first picture, and whether later frames (a sequence, the window) flatten it again.
scene::WorldSettings worldSettings(const Options& o);
bool isFramePattern(const std::string& output);  // has %d, %4d or %04d
bool isVideoOutput(const std::string& output);   // ends in .mp4 or .webm
std::string helpText();
