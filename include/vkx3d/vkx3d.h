// libvkx3d: X3D scenes rendered with Vulkan, headless, from C++.
//
//   auto world = vkx3d::World::loadFile("scene.x3d", {.time = 1.5});
//   for (const vkx3d::Diagnostic& d : world->diagnostics()) std::cout << d.format() << "\n";
//   vkx3d::Renderer renderer;                       // the device (lavapipe without a GPU)
//   vkx3d::Image image = renderer.render(*world, {.width = 400, .height = 300});  // RGB
//   vkx3d::writePng("out.png", image);
//
// The library never prints, never exits the process and never tunes malloc: what it has to say
// comes back as Diagnostics, notes or a vkx3d::Error. Link it with find_package(vkx3d) and
// vkx3d::vkx3d, or pkg-config vkx3d.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "vkx3d/render_modes.h"

#define VKX3D_API __attribute__((visibility("default")))

namespace vkx3d {

VKX3D_API const char* version();

// Thrown when there is no usable Vulkan device or Vulkan fails; never for a bad scene.
class VKX3D_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A message about the input, with the place it refers to (line 0: the file as a whole).
struct Diagnostic {
  enum class Severity { Warning, Error } severity = Severity::Warning;
  std::string file;
  int line = 0;
  int column = 0;  // 1-based where it is known (a ClassicVRML or JSON syntax error); 0: not said
  std::string message;
  VKX3D_API std::string format() const;  // "file:line: warning: message" (file:line:column)
};

// 8-bit RGB or RGBA (channels 3 or 4), rows top to bottom, channels interleaved.
struct Image {
  uint32_t width = 0, height = 0;
  uint32_t channels = 3;
  std::vector<uint8_t> pixels;  // width * height * channels bytes
};

// Per pixel, the distance from the viewer along the view direction (view-space depth) to the
// nearest opaque surface, in scene units; +infinity where none was drawn. Rows top to bottom.
// With MSAA it is the depth at each pixel's first sample. Blended (transparent) surfaces
// write no depth and are not in it. It comes from the float32 depth buffer: about 1e-6 of the
// distance in perspective; an OrthoViewpoint's depth is linear out to 1e5, so within ~0.01.
struct DepthImage {
  uint32_t width = 0, height = 0;
  std::vector<float> distance;
};

// A field's value as a ROUTE from it would carry it.
struct FieldValue {
  std::string type;                  // its X3D type: "SFVec3f", "MFString"...
  uint32_t components = 1;           // numbers per value: 3 for SFVec3f and MFVec3f, 4 for SFRotation
  bool multiple = false;             // an MF field: numbers hold one value after another
  std::vector<double> numbers;       // every number of it (SFBool: 0 or 1); empty for strings
  std::vector<std::string> strings;  // SFString (one) and MFString
};

struct LoadOptions {
  double time = 0.0;              // simulation time of the scene, in seconds
  // For a scene whose state builds up over events (a BooleanToggle...): the event runtime's
  // step from time 0, in seconds, from 0.0001 to 1 (outside: the scene does not load).
  double step = 1.0 / 60.0;
  std::optional<bool> headlight;  // overrides NavigationInfo.headlight when set
  // Past either limit the scene does not load (or a later time draws nothing), with an error.
  uint64_t maxTriangles = 50'000'000, maxInstances = 2'000'000;
  std::string root;  // when set, no file outside this folder is read for the scene's urls
  // Frame the scene by its bounds, seen from the bound Viewpoint's direction (--view-all).
  bool viewAll = false;
};

// One loaded scene: the node graph, its animation and what the renderer draws of it.
class VKX3D_API World {
 public:
  // Never throw on bad input: ok() is false, and diagnostics() says why.
  static std::unique_ptr<World> loadFile(const std::string& path, const LoadOptions& options = {});
  // `fileName` names the text in messages; relative urls are relative to it.
  static std::unique_ptr<World> loadString(std::string_view x3d, const std::string& fileName,
                                           const LoadOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  bool ok() const;
  const std::vector<Diagnostic>& diagnostics() const;  // of loading
  bool animates() const;  // a TimeSensor or a follower drives something through a ROUTE
  // The scene at simulation time t. An error when a limit is exceeded (nothing is drawn).
  std::optional<Diagnostic> goTo(double t);
  // Sets a field of the node DEF'd `def` from its XML attribute text ("1 0 0"); an error,
  // and no change, when there is no such node or field or the value is bad.
  std::optional<Diagnostic> setField(const std::string& def, const std::string& field,
                                     const std::string& value);
  // The field's value now; nullopt, with the reason in *error when given, when there is no
  // such node or field or it cannot be read (a node-valued field).
  std::optional<FieldValue> getField(const std::string& def, const std::string& field,
                                     Diagnostic* error = nullptr) const;
  // The Viewpoints in file order: each one's DEF name, else its description, else "".
  std::vector<std::string> viewpoints() const;
  double time() const;  // the simulation time last gone to

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  explicit World(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

struct RenderOptions {
  uint32_t width = 800, height = 600;
  Shading shading = Shading::Phong;
  uint32_t msaa = 4;  // 1, 2, 4 or 8; lowered to what the device offers (see notes())
  TextureFilter textureFilter = TextureFilter::Trilinear;
  std::optional<bool> headlight;  // overrides the World's (NavigationInfo, LoadOptions) when set
  ToneMapping toneMapping = ToneMapping::None;  // as --tone-mapping (render_modes.h)
  float exposure = 1.0f;                        // as --exposure
  // RGBA instead of RGB: alpha is 0 where no surface was drawn (the Background's colour stays
  // in R, G and B, which are the same as without alpha), the coverage at edges, and
  // transparent surfaces blended over.
  bool alpha = false;
  // As --oit: transparent surfaces order-independently (weighted blended), not sorted.
  bool oit = false;
};

// A Vulkan device with its pipelines and render target, reused from render to render.
class VKX3D_API Renderer {
 public:
  struct Options {
    std::string device;       // a substring of the device name; empty: a GPU, else lavapipe
    bool validation = false;  // VK_LAYER_KHRONOS_validation; see validationMessages()
  };
  Renderer();  // throws Error
  explicit Renderer(const Options& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  std::string deviceName() const;
  // Throws Error. With `depth`, the depth of the same frame is written there too.
  Image render(const World& world, const RenderOptions& options = {}, DepthImage* depth = nullptr);
  uint32_t validationMessages() const;
  const std::vector<std::string>& notes() const;  // what the device changed (MSAA lowered)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// PNG files; false when the file cannot be written (or read).
VKX3D_API bool writePng(const std::string& path, const Image& image);
VKX3D_API std::optional<Image> readPng(const std::string& path);

// `vkx3d diff`: levels of 255 over R, G and B (alpha is not compared); images of one size.
struct Difference {
  double meanAbsoluteError = 0;
  double shareOver = 0;  // fraction of pixels with a channel off by more than the threshold
  int maxDifference = 0;
  double psnr = 0;
  std::array<double, 3> bias{0, 0, 0};  // mean signed a - b over the surfaces' interiors
};
VKX3D_API Difference compare(const Image& a, const Image& b, int threshold = 16);

// `--probe-json`: why pixel (x, y) of `image`, rendered from `world` in `shading`, has its
// colour, as a JSON array of one object. Throws std::invalid_argument for a pixel outside.
VKX3D_API std::string probeJson(const World& world, const Image& image, uint32_t x, uint32_t y,
                                Shading shading);

}  // namespace vkx3d
