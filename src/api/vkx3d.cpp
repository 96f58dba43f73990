// libvkx3d's public API (include/vkx3d/vkx3d.h) over the layers: scene::World for a loaded
// scene, gpu::Device and gpu::OffscreenContext for the Renderer. Thin on purpose: what the
// command line does with the same pieces (app/sequence.cpp) gives the same pixels.
#include "vkx3d/vkx3d.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <glm/glm.hpp>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <variant>

#include "gpu/device.h"
#include "gpu/gpu_scene.h"
#include "gpu/offscreen.h"
#include "image/compare.h"
#include "image/png.h"
#include "scene/camera.h"
#include "scene/probe.h"
#include "scene/world.h"
#include "x3d/node_types.h"

namespace vkx3d {
namespace {

Diagnostic toPublic(const x3d::Diagnostic& d) {
  return {.severity = d.severity == x3d::Severity::Error ? Diagnostic::Severity::Error
                                                         : Diagnostic::Severity::Warning,
          .file = d.loc.file,
          .line = d.loc.line,
          .column = d.loc.column,
          .message = d.message};
}

std::optional<Diagnostic> errorOf(const scene::WorldUpdate& update) {
  if (!update.error) return std::nullopt;
  return toPublic(*update.error);
}

// The library's images to the layers' RGB ones and back.
image::Image rgbOf(const Image& in) {
  if ((in.channels != 3 && in.channels != 4) || in.pixels.size() != size_t(in.width) * in.height * in.channels)
    throw std::invalid_argument("vkx3d: an Image has 3 or 4 channels and width * height * channels bytes");
  if (in.channels == 3) return image::Image{in.width, in.height, in.pixels};
  image::Image out{in.width, in.height, std::vector<uint8_t>(size_t(in.width) * in.height * 3)};
  for (size_t i = 0, n = size_t(in.width) * in.height; i < n; ++i)
    for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = in.pixels[i * 4 + c];
  return out;
}

Image publicOf(image::Image in) {
  return Image{.width = in.width, .height = in.height, .channels = 3, .pixels = std::move(in.rgb)};
}

// The mapped readback (bottom-up RGBA) to the caller's image, in one pass: the only copy.
Image imageOf(const gpu::Readback& read, uint32_t channels) {
  const uint32_t w = read.extent.width, h = read.extent.height;
  Image out{.width = w, .height = h, .channels = channels, .pixels = std::vector<uint8_t>(size_t(w) * h * channels)};
  gpu::copyUpright(read, channels, out.pixels.data());
  return out;
}

// The depth buffer (reversed, 0 where nothing was drawn) to view-space distances. For the
// perspective and the orthographic projection alike, view z depends on the buffer's depth d
// only: z = (a d + b) / (c d + e) from the inverse projection, in double precision.
DepthImage depthOf(const gpu::Readback& read, const glm::mat4& clipFromView) {
  const glm::dmat4 viewFromClip = glm::inverse(glm::dmat4(clipFromView));
  const double a = viewFromClip[2][2], b = viewFromClip[3][2];
  const double c = viewFromClip[2][3], e = viewFromClip[3][3];
  const uint32_t w = read.extent.width, h = read.extent.height;
  DepthImage out{.width = w, .height = h, .distance = std::vector<float>(size_t(w) * h)};
  for (uint32_t y = 0; y < h; ++y) {
    const float* src = read.depth + size_t(h - 1 - y) * w;
    float* dst = out.distance.data() + size_t(y) * w;
    for (uint32_t x = 0; x < w; ++x) {
      const double d = src[x];
      dst[x] = d <= 0.0 ? std::numeric_limits<float>::infinity() : float(-(a * d + b) / (c * d + e));
    }
  }
  return out;
}

}  // namespace

const char* version() { return VKX3D_VERSION; }

std::string Diagnostic::format() const {
  return x3d::Diagnostic{.loc = {file, line, column},
                         .severity = severity == Severity::Error ? x3d::Severity::Error : x3d::Severity::Warning,
                         .message = message}
      .format();
}

// --- World --------------------------------------------------------------------------------

struct World::Impl {
  std::unique_ptr<scene::World> world;
  std::vector<Diagnostic> diagnostics;
  double time = 0;
};

namespace {

scene::WorldSettings settingsOf(const LoadOptions& o) {
  return {.headlight = o.headlight,
          .maxTriangles = o.maxTriangles,
          .maxInstances = o.maxInstances,
          .time = o.time,
          .step = o.step,
          .flattensAgain = true,  // a library user may render again after goTo or setField
          .urls = o.root.empty() ? base::UrlResolver() : base::UrlResolver(o.root),
          .viewAll = o.viewAll};
}

}  // namespace

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
  for (const x3d::Diagnostic& d : impl_->world->diagnostics().items) impl_->diagnostics.push_back(toPublic(d));
}
World::~World() = default;

std::unique_ptr<World> World::loadFile(const std::string& path, const LoadOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->world = scene::World::loadFile(path, settingsOf(options));
  impl->time = options.time;
  return std::unique_ptr<World>(new World(std::move(impl)));
}

std::unique_ptr<World> World::loadString(std::string_view x3d, const std::string& fileName,
                                         const LoadOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->world = scene::World::loadString(x3d, fileName, settingsOf(options));
  impl->time = options.time;
  return std::unique_ptr<World>(new World(std::move(impl)));
}

bool World::ok() const { return impl_->world->ok(); }
const std::vector<Diagnostic>& World::diagnostics() const { return impl_->diagnostics; }
bool World::animates() const { return impl_->world->animates(); }
std::optional<Diagnostic> World::goTo(double t) {
  impl_->time = t;
  return errorOf(impl_->world->goTo(t));
}
std::optional<Diagnostic> World::setField(const std::string& def, const std::string& field,
                                          const std::string& value) {
  return errorOf(impl_->world->setField(def, field, value));
}

namespace {

// A field's typed value as numbers or strings (FieldValue says which X3D type it is).
struct FieldFlattener {
  FieldValue& out;
  void add(bool v) { out.numbers.push_back(v ? 1.0 : 0.0); }
  void add(float v) { out.numbers.push_back(v); }
  void add(double v) { out.numbers.push_back(v); }
  void add(int32_t v) { out.numbers.push_back(v); }
  template <int N>
  void add(const glm::vec<N, float>& v) {
    out.components = N;
    for (int i = 0; i < N; ++i) out.numbers.push_back(v[i]);
  }
  void add(const std::string& v) { out.strings.push_back(v); }
  template <class T>
  void operator()(const std::vector<T>& values) {
    out.multiple = true;
    if constexpr (std::is_same_v<T, glm::vec2>) out.components = 2;
    else if constexpr (std::is_same_v<T, glm::vec3>) out.components = 3;
    else if constexpr (std::is_same_v<T, glm::vec4>) out.components = 4;
    for (const T& v : values) add(v);
  }
  template <class T>
  void operator()(const T& value) { add(value); }
};

}  // namespace

std::optional<FieldValue> World::getField(const std::string& def, const std::string& field,
                                          Diagnostic* error) const {
  scene::World::FieldRead read = impl_->world->getField(def, field);
  if (read.error) {
    if (error) *error = toPublic(*read.error);
    return std::nullopt;
  }
  FieldValue out{.type = std::string(x3d::fieldTypeName(read.type))};
  std::visit(FieldFlattener{out}, read.value);
  return out;
}

std::vector<std::string> World::viewpoints() const {
  std::vector<std::string> names;
  for (const x3d::Node* node : impl_->world->viewpoints())
    // A Viewpoint or OrthoViewpoint (viewpoints() returns nothing else): the struct they share.
    names.push_back(!node->defName.empty() ? node->defName : x3d::as<x3d::Viewpoint>(*node).description);
  return names;
}

double World::time() const { return impl_->time; }

// --- Renderer -----------------------------------------------------------------------------

struct Renderer::Impl {
  std::unique_ptr<gpu::Device> device;
  std::unique_ptr<gpu::OffscreenContext> context;
  std::vector<std::string> notes;
};

Renderer::Renderer() : Renderer(Options{}) {}

Renderer::Renderer(const Options& options) : impl_(std::make_unique<Impl>()) {
  try {
    impl_->device = std::make_unique<gpu::Device>(gpu::DeviceOptions{
        .nameFilter = options.device, .validation = options.validation});  // counted, not printed
    impl_->context = std::make_unique<gpu::OffscreenContext>(*impl_->device);
  } catch (const gpu::Error& e) {
    throw Error(e.what());
  }
}

Renderer::~Renderer() = default;

std::string Renderer::deviceName() const { return impl_->device->name(); }
uint32_t Renderer::validationMessages() const { return impl_->device->validationMessages(); }
const std::vector<std::string>& Renderer::notes() const { return impl_->notes; }

Image Renderer::render(const World& world, const RenderOptions& options, DepthImage* depth) {
  const gpu::Device& device = *impl_->device;
  const scene::DrawList& drawList = world.impl().world->drawList();
  const uint32_t limit = device.properties.limits.maxImageDimension2D;
  if (options.width == 0 || options.height == 0 || options.width > limit || options.height > limit)
    throw Error("image size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                " is outside 1.." + std::to_string(limit));
  const VkSampleCountFlagBits samples = device.supportedSamples(options.msaa);
  if (std::string note = gpu::samplesNote(device, options.msaa);
      !note.empty() && std::find(impl_->notes.begin(), impl_->notes.end(), note) == impl_->notes.end())
    impl_->notes.push_back(std::move(note));  // once per level asked for
  try {
    gpu::GpuScene gpuScene = gpu::createGpuScene(device, impl_->context->pipelines(), drawList,
                                                 {.textureFilter = options.textureFilter});
    Image picture;
    try {
      impl_->context->renderRaw(
          gpuScene,
          {.camera = drawList.camera,
           .headlight = options.headlight.value_or(drawList.headlight),
           .shading = options.shading,
           .transparentBackground = options.alpha,
           .toneMapping = options.toneMapping,
           .exposure = options.exposure,
           .oit = options.oit},
          {.width = options.width,
           .height = options.height,
           .shading = options.shading,
           .samples = samples,
           .textureFilter = options.textureFilter,
           .keepDepth = depth != nullptr,
           .oit = options.oit},
          [&](const gpu::Readback& read) {
            picture = imageOf(read, options.alpha ? 4 : 3);
            if (depth)
              *depth = depthOf(read, scene::clipFromView(drawList.camera, options.width, options.height));
          });
    } catch (...) {
      gpu::destroyGpuScene(device, gpuScene);
      throw;
    }
    gpu::destroyGpuScene(device, gpuScene);
    return picture;
  } catch (const gpu::Error& e) {
    throw Error(e.what());
  }
}

// --- Images, diff, probe ------------------------------------------------------------------

bool writePng(const std::string& path, const Image& image) {
  if ((image.channels != 3 && image.channels != 4) ||
      image.pixels.size() != size_t(image.width) * image.height * image.channels)
    return false;
  return image::writePng(path, rgbOf(image));
}

std::optional<Image> readPng(const std::string& path) {
  std::optional<image::Image> read = image::readPng(path);
  if (!read) return std::nullopt;
  return publicOf(std::move(*read));
}

Difference compare(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("vkx3d::compare: images of different sizes");
  image::Difference d = image::compare(rgbOf(a), rgbOf(b), threshold);
  return {.meanAbsoluteError = d.meanAbsoluteError,
          .shareOver = d.shareOver,
          .maxDifference = d.maxDifference,
          .psnr = d.psnr,
          .bias = d.bias};
}

std::string probeJson(const World& world, const Image& image, uint32_t x, uint32_t y, Shading shading) {
  if (x >= image.width || y >= image.height) throw std::invalid_argument("vkx3d::probeJson: pixel outside the image");
  return probe::formatJson({probe::probe(world.impl().world->drawList(), rgbOf(image), shading, x, y)});
}

}  // namespace vkx3d
