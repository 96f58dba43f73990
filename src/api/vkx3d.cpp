// libvkx3d's public API (include/vkx3d/vkx3d.h) over the layers: scene::World for a loaded
// scene, gpu::Device and gpu::OffscreenContext for the Renderer. Thin on purpose: what the
// command line does with the same pieces (app/sequence.cpp) gives the same pixels.
#include "vkx3d/vkx3d.h"

#include <exception>
#include <stdexcept>
#include <utility>

#include "gpu/device.h"
#include "gpu/gpu_scene.h"
#include "gpu/offscreen.h"
#include "image/compare.h"
#include "image/png.h"
#include "scene/probe.h"
#include "scene/world.h"

namespace vkx3d {
namespace {

Diagnostic toPublic(const x3d::Diagnostic& d) {
  return {.severity = d.severity == x3d::Severity::Error ? Diagnostic::Severity::Error
                                                         : Diagnostic::Severity::Warning,
          .file = d.loc.file,
          .line = d.loc.line,
          .message = d.message};
}

std::optional<Diagnostic> errorOf(const scene::WorldUpdate& update) {
  if (!update.error) return std::nullopt;
  return toPublic(*update.error);
}

image::Image toRgb(const Image& in) {
  if (in.rgba.size() != size_t(in.width) * in.height * 4)
    throw std::invalid_argument("vkx3d: an Image's rgba holds width * height * 4 bytes");
  image::Image out{in.width, in.height, std::vector<uint8_t>(size_t(in.width) * in.height * 3)};
  for (size_t i = 0, n = size_t(in.width) * in.height; i < n; ++i)
    for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = in.rgba[i * 4 + c];
  return out;
}

Image toRgba(const image::Image& in) {
  Image out{in.width, in.height, std::vector<uint8_t>(size_t(in.width) * in.height * 4, 255)};
  for (size_t i = 0, n = size_t(in.width) * in.height; i < n; ++i)
    for (int c = 0; c < 3; ++c) out.rgba[i * 4 + c] = in.rgb[i * 3 + c];
  return out;
}

}  // namespace

const char* version() { return VKX3D_VERSION; }

std::string Diagnostic::format() const {
  return x3d::Diagnostic{.loc = {file, line},
                         .severity = severity == Severity::Error ? x3d::Severity::Error : x3d::Severity::Warning,
                         .message = message}
      .format();
}

// --- World --------------------------------------------------------------------------------

struct World::Impl {
  std::unique_ptr<scene::World> world;
  std::vector<Diagnostic> diagnostics;
};

namespace {

scene::WorldSettings settingsOf(const LoadOptions& o) {
  return {.headlight = o.headlight,
          .maxTriangles = o.maxTriangles,
          .maxInstances = o.maxInstances,
          .time = o.time,
          .flattensAgain = true,  // a library user may render again after goTo or setField
          .urls = o.root.empty() ? base::UrlResolver() : base::UrlResolver(o.root)};
}

}  // namespace

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
  for (const x3d::Diagnostic& d : impl_->world->diagnostics().items) impl_->diagnostics.push_back(toPublic(d));
}
World::~World() = default;

std::unique_ptr<World> World::loadFile(const std::string& path, const LoadOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->world = scene::World::loadFile(path, settingsOf(options));
  return std::unique_ptr<World>(new World(std::move(impl)));
}

std::unique_ptr<World> World::loadString(std::string_view x3d, const std::string& fileName,
                                         const LoadOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->world = scene::World::loadString(x3d, fileName, settingsOf(options));
  return std::unique_ptr<World>(new World(std::move(impl)));
}

bool World::ok() const { return impl_->world->ok(); }
const std::vector<Diagnostic>& World::diagnostics() const { return impl_->diagnostics; }
bool World::animates() const { return impl_->world->animates(); }
std::optional<Diagnostic> World::goTo(double t) { return errorOf(impl_->world->goTo(t)); }
std::optional<Diagnostic> World::setField(const std::string& def, const std::string& field,
                                          const std::string& value) {
  return errorOf(impl_->world->setField(def, field, value));
}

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
        .nameFilter = options.device, .validation = options.validation, .printValidation = false});
    impl_->context = std::make_unique<gpu::OffscreenContext>(*impl_->device);
  } catch (const gpu::Error& e) {
    throw Error(e.what());
  }
}

Renderer::~Renderer() = default;

std::string Renderer::deviceName() const { return impl_->device->name(); }
uint32_t Renderer::validationMessages() const { return impl_->device->validationMessages(); }
const std::vector<std::string>& Renderer::notes() const { return impl_->notes; }

Image Renderer::render(const World& world, const RenderOptions& options) {
  const gpu::Device& device = *impl_->device;
  const scene::DrawList& drawList = world.impl().world->drawList();
  const uint32_t limit = device.properties.limits.maxImageDimension2D;
  if (options.width == 0 || options.height == 0 || options.width > limit || options.height > limit)
    throw Error("image size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                " is outside 1.." + std::to_string(limit));
  const VkSampleCountFlagBits samples = device.supportedSamples(options.msaa);
  if (uint32_t(samples) < options.msaa)
    impl_->notes.push_back(device.name() + " offers no " + std::to_string(options.msaa) + "x MSAA; used " +
                           std::to_string(uint32_t(samples)) + "x");
  try {
    gpu::GpuScene gpuScene = gpu::createGpuScene(device, impl_->context->pipelines(), drawList,
                                                 {.textureFilter = options.textureFilter});
    image::Image picture;
    try {
      picture = impl_->context->render(
          gpuScene, {.camera = drawList.camera, .headlight = drawList.headlight, .shading = options.shading},
          {.width = options.width,
           .height = options.height,
           .shading = options.shading,
           .samples = samples,
           .textureFilter = options.textureFilter});
    } catch (...) {
      gpu::destroyGpuScene(device, gpuScene);
      throw;
    }
    gpu::destroyGpuScene(device, gpuScene);
    return toRgba(picture);
  } catch (const gpu::Error& e) {
    throw Error(e.what());
  }
}

// --- Images, diff, probe ------------------------------------------------------------------

bool writePng(const std::string& path, const Image& image) {
  if (image.rgba.size() != size_t(image.width) * image.height * 4) return false;
  return image::writePng(path, toRgb(image));
}

std::optional<Image> readPng(const std::string& path) {
  std::optional<image::Image> read = image::readPng(path);
  if (!read) return std::nullopt;
  return toRgba(*read);
}

Difference compare(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("vkx3d::compare: images of different sizes");
  image::Difference d = image::compare(toRgb(a), toRgb(b), threshold);
  return {.meanAbsoluteError = d.meanAbsoluteError,
          .shareOver = d.shareOver,
          .maxDifference = d.maxDifference,
          .psnr = d.psnr,
          .bias = d.bias};
}

std::string probeJson(const World& world, const Image& image, uint32_t x, uint32_t y, Shading shading) {
  if (x >= image.width || y >= image.height) throw std::invalid_argument("vkx3d::probeJson: pixel outside the image");
  return probe::formatJson({probe::probe(world.impl().world->drawList(), toRgb(image), shading, x, y)});
}

}  // namespace vkx3d
