// vkx3d._vkx3d: libvkx3d's public API (include/vkx3d/vkx3d.h) as Python sees it, and no more.
// Keyword checking, exceptions with file and line, warnings and field formatting are in
// python/vkx3d/__init__.py; pictures and depth are handed to numpy without a copy (the
// array owns the vector the library filled from the readback), and the GIL is released while
// a scene loads or renders.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/vector.h>

#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "vkx3d/vkx3d.h"

namespace nb = nanobind;
using namespace nb::literals;

namespace {

using DiagnosticTuple = std::tuple<std::string, std::string, int, int, std::string>;

DiagnosticTuple tupleOf(const vkx3d::Diagnostic& d) {
  return {d.severity == vkx3d::Diagnostic::Severity::Error ? "error" : "warning", d.file, d.line, d.column,
          d.message};
}

std::optional<DiagnosticTuple> tupleOf(const std::optional<vkx3d::Diagnostic>& d) {
  if (!d) return std::nullopt;
  return tupleOf(*d);
}

// A vector's storage as a numpy array of `shape`, owned by the array from now on.
template <class T>
nb::ndarray<nb::numpy, T> arrayOf(std::vector<T>&& values, std::initializer_list<size_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return nb::ndarray<nb::numpy, T>(owned->data(), shape, owner);
}

using PixelArray = nb::ndarray<const uint8_t, nb::c_contig, nb::device::cpu>;

// A (height, width, 3 or 4) uint8 array as the library's Image (a copy: the library owns its
// pixels).
vkx3d::Image imageOf(const PixelArray& a) {
  if (a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4))
    throw std::invalid_argument("an image is a (height, width, 3) or (height, width, 4) uint8 array");
  vkx3d::Image image{.width = uint32_t(a.shape(1)), .height = uint32_t(a.shape(0)), .channels = uint32_t(a.shape(2))};
  image.pixels.assign(a.data(), a.data() + a.size());
  return image;
}

nb::object arrayOfImage(vkx3d::Image&& image) {
  const size_t h = image.height, w = image.width, c = image.channels;
  return nb::cast(arrayOf(std::move(image.pixels), {h, w, c}));
}

vkx3d::LoadOptions loadOptions(double time, double step, std::optional<bool> headlight, uint64_t maxTriangles,
                               uint64_t maxInstances, const std::string& root, bool viewAll) {
  return {.time = time, .step = step, .headlight = headlight, .maxTriangles = maxTriangles,
          .maxInstances = maxInstances, .root = root, .viewAll = viewAll};
}

}  // namespace

NB_MODULE(_vkx3d, m) {
  m.doc() = "libvkx3d's API; use the vkx3d package, which wraps it.";
  m.def("version", &vkx3d::version);
  nb::exception<vkx3d::Error>(m, "DeviceError", PyExc_RuntimeError);

  nb::class_<vkx3d::World>(m, "World")
      .def_static(
          "load_file",
          [](const std::string& path, double time, double step, std::optional<bool> headlight,
             uint64_t maxTriangles, uint64_t maxInstances, const std::string& root, bool viewAll) {
            nb::gil_scoped_release released;
            return vkx3d::World::loadFile(path,
                                          loadOptions(time, step, headlight, maxTriangles, maxInstances, root, viewAll));
          },
          "path"_a, "time"_a, "step"_a, "headlight"_a.none(), "max_triangles"_a, "max_instances"_a, "root"_a,
          "view_all"_a)
      .def_static(
          "load_string",
          [](const std::string& text, const std::string& fileName, double time, double step,
             std::optional<bool> headlight, uint64_t maxTriangles, uint64_t maxInstances, const std::string& root,
             bool viewAll) {
            nb::gil_scoped_release released;
            return vkx3d::World::loadString(
                text, fileName, loadOptions(time, step, headlight, maxTriangles, maxInstances, root, viewAll));
          },
          "text"_a, "file_name"_a, "time"_a, "step"_a, "headlight"_a.none(), "max_triangles"_a, "max_instances"_a, "root"_a,
          "view_all"_a)
      .def_prop_ro("ok", &vkx3d::World::ok)
      .def_prop_ro("animates", &vkx3d::World::animates)
      .def_prop_ro("time", &vkx3d::World::time)
      .def_prop_ro("diagnostics",
                   [](const vkx3d::World& w) {
                     std::vector<DiagnosticTuple> out;
                     for (const vkx3d::Diagnostic& d : w.diagnostics()) out.push_back(tupleOf(d));
                     return out;
                   })
      .def_prop_ro("viewpoints", &vkx3d::World::viewpoints)
      .def(
          "go_to",
          [](vkx3d::World& w, double t) {
            nb::gil_scoped_release released;
            return tupleOf(w.goTo(t));
          },
          "t"_a)
      .def(
          "set_field",
          [](vkx3d::World& w, const std::string& def, const std::string& field, const std::string& value) {
            nb::gil_scoped_release released;
            return tupleOf(w.setField(def, field, value));
          },
          "def_name"_a, "field"_a, "value"_a)
      // (type, components, multiple, numbers as float64, strings), or the error's tuple.
      .def(
          "get_field",
          [](const vkx3d::World& w, const std::string& def, const std::string& field) -> nb::object {
            vkx3d::Diagnostic error;
            std::optional<vkx3d::FieldValue> value = w.getField(def, field, &error);
            if (!value) return nb::cast(tupleOf(error));
            const size_t count = value->numbers.size();
            return nb::make_tuple(value->type, value->components, value->multiple,
                                  arrayOf(std::move(value->numbers), {count}), value->strings);
          },
          "def_name"_a, "field"_a);

  nb::class_<vkx3d::Renderer>(m, "Renderer")
      .def(
          "__init__",
          [](vkx3d::Renderer* self, const std::string& device, bool validation) {
            nb::gil_scoped_release released;
            new (self) vkx3d::Renderer(vkx3d::Renderer::Options{.device = device, .validation = validation});
          },
          "device"_a, "validation"_a)
      .def_prop_ro("device_name", &vkx3d::Renderer::deviceName)
      .def_prop_ro("validation_messages", &vkx3d::Renderer::validationMessages)
      .def_prop_ro("notes", &vkx3d::Renderer::notes)
      // The picture, or (picture, depth) with depth.
      .def(
          "render",
          [](vkx3d::Renderer& r, const vkx3d::World& world, uint32_t width, uint32_t height, int shading,
             uint32_t msaa, int textureFilter, std::optional<bool> headlight, bool alpha, bool depth,
             int toneMapping, float exposure, bool oit) -> nb::object {
            vkx3d::RenderOptions options{.width = width,
                                         .height = height,
                                         .shading = vkx3d::Shading(shading),
                                         .msaa = msaa,
                                         .textureFilter = vkx3d::TextureFilter(textureFilter),
                                         .headlight = headlight,
                                         .toneMapping = vkx3d::ToneMapping(toneMapping),
                                         .exposure = exposure,
                                         .alpha = alpha,
                                         .oit = oit};
            vkx3d::Image image;
            vkx3d::DepthImage depthImage;
            {
              nb::gil_scoped_release released;
              image = r.render(world, options, depth ? &depthImage : nullptr);
            }
            nb::object picture = arrayOfImage(std::move(image));
            if (!depth) return picture;
            const size_t h = depthImage.height, w = depthImage.width;
            return nb::make_tuple(picture, arrayOf(std::move(depthImage.distance), {h, w}));
          },
          "world"_a, "width"_a, "height"_a, "shading"_a, "msaa"_a, "texture_filter"_a, "headlight"_a.none(),
          "alpha"_a, "depth"_a, "tone_mapping"_a, "exposure"_a, "oit"_a);

  // (mae, max, share, (bias r, g, b), psnr)
  m.def(
      "compare",
      [](const PixelArray& a, const PixelArray& b, int threshold) {
        vkx3d::Image ia = imageOf(a), ib = imageOf(b);
        if (ia.width != ib.width || ia.height != ib.height)
          throw std::invalid_argument("the images differ in size: " + std::to_string(ia.width) + "x" +
                                      std::to_string(ia.height) + " and " + std::to_string(ib.width) + "x" +
                                      std::to_string(ib.height));
        vkx3d::Difference d = vkx3d::compare(ia, ib, threshold);
        return nb::make_tuple(d.meanAbsoluteError, d.maxDifference, d.shareOver,
                              nb::make_tuple(d.bias[0], d.bias[1], d.bias[2]), d.psnr);
      },
      "a"_a, "b"_a, "threshold"_a);
  m.def(
      "probe_json",
      [](const vkx3d::World& world, const PixelArray& image, uint32_t x, uint32_t y, int shading) {
        return vkx3d::probeJson(world, imageOf(image), x, y, vkx3d::Shading(shading));
      },
      "world"_a, "image"_a, "x"_a, "y"_a, "shading"_a);
  m.def(
      "read_png",
      [](const std::string& path) -> nb::object {
        std::optional<vkx3d::Image> image = vkx3d::readPng(path);
        if (!image) return nb::none();
        return arrayOfImage(std::move(*image));
      },
      "path"_a);
  m.def(
      "write_png", [](const std::string& path, const PixelArray& image) { return vkx3d::writePng(path, imageOf(image)); },
      "path"_a, "image"_a);
}
