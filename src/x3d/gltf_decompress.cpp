#include "x3d/gltf_decompress.h"

#include <draco/compression/decode.h>
#include <meshoptimizer.h>

#include <cstring>
#include <span>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "base/data_url.h"

namespace x3d::detail::gltf {
namespace {

// ordered_json keeps the file's key order, so that tinygltf reads what the file wrote.
using Json = nlohmann::ordered_json;
using Bytes = std::span<const uint8_t>;  // bytes that lie elsewhere (the .glb, a buffer read)

constexpr const char* kDraco = "KHR_draco_mesh_compression";
constexpr const char* kMeshopt = "EXT_meshopt_compression";

// A failure that ends the rewriting: its JSON path and why.
struct Refusal {
  std::string message;
};

[[noreturn]] void refuse(const std::string& path, const std::string& why) { throw Refusal{path + ": " + why}; }

// Draco's message, without its full stop (the diagnostic goes on after it).
std::string reason(const draco::Status& status) {
  std::string text = status.error_msg_string();
  while (!text.empty() && (text.back() == '.' || text.back() == ' ')) text.pop_back();
  return text;
}

// An unsigned integer member (glTF's indices, offsets and counts), or `fallback` when absent.
size_t member(const Json& object, const char* name, const std::string& path, std::optional<size_t> fallback = {}) {
  auto it = object.find(name);
  if (it == object.end()) {
    if (fallback) return *fallback;
    refuse(path, std::string("has no ") + name);
  }
  if (!it->is_number_unsigned()) refuse(path + "." + name, "is not a non-negative integer");
  return it->get<size_t>();
}

std::string at(const char* array, size_t index) { return std::string(array) + "[" + std::to_string(index) + "]"; }

size_t componentSize(size_t componentType, const std::string& path) {
  switch (componentType) {
    case 5120: case 5121: return 1;  // (unsigned) byte
    case 5122: case 5123: return 2;  // (unsigned) short
    case 5125: case 5126: return 4;  // unsigned int, float
  }
  refuse(path, "componentType " + std::to_string(componentType) + " is not one of glTF's");
}

size_t componentCount(const std::string& type, const std::string& path) {
  static const std::map<std::string, size_t> counts{{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
                                                    {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
  auto it = counts.find(type);
  if (it == counts.end()) refuse(path, "type '" + type + "' is not one of glTF's");
  return it->second;
}

void eraseExtension(Json& object, const char* name) {
  auto extensions = object.find("extensions");
  if (extensions == object.end() || !extensions->is_object()) return;
  extensions->erase(name);
  if (extensions->empty()) object.erase("extensions");
}

void eraseName(Json& gltf, const char* list, const char* name) {
  auto it = gltf.find(list);
  if (it == gltf.end() || !it->is_array()) return;
  for (size_t i = 0; i < it->size(); ++i)
    if ((*it)[i] == name) it->erase(i--);
  if (it->empty()) gltf.erase(list);
}

class Decompressor {
 public:
  Decompressor(Json& gltf, std::optional<Bytes> glbBinary, const BufferReader& readBuffer,
               DecodedBuffers& decoded)
      : gltf_(gltf), glbBinary_(glbBinary), readBuffer_(readBuffer), decodedBuffers_(decoded) {}

  void run() {
    if (!gltf_.is_object()) refuse("the file", "is not a JSON object");
    decodeMeshoptViews();
    decodeDracoPrimitives();
    eraseName(gltf_, "extensionsRequired", kDraco);
    eraseName(gltf_, "extensionsRequired", kMeshopt);
    eraseName(gltf_, "extensionsUsed", kDraco);
    eraseName(gltf_, "extensionsUsed", kMeshopt);
  }

 private:
  Json& array(const char* name) {
    auto it = gltf_.find(name);
    if (it == gltf_.end()) it = gltf_.emplace(name, Json::array()).first;
    if (!it->is_array()) refuse(name, "is not an array");
    return *it;
  }

  Json& element(const char* name, size_t index) {
    Json& list = array(name);
    if (index >= list.size()) refuse(at(name, index), "does not exist");
    if (!list[index].is_object()) refuse(at(name, index), "is not an object");
    return list[index];
  }

  // The bytes of buffers[index]: the .glb's BIN chunk (where it lies in the file, not
  // copied), a data: url, or a file.
  Bytes bufferBytes(size_t index) {
    if (auto it = bytes_.find(index); it != bytes_.end()) return it->second;
    const Json& buffer = element("buffers", index);
    const std::string path = at("buffers", index);
    std::vector<uint8_t> bytes;
    auto uri = buffer.find("uri");
    if (uri == buffer.end()) {
      if (!glbBinary_ || index != 0) refuse(path, "has no uri and no data");
      return *glbBinary_;
    } else if (!uri->is_string()) {
      refuse(path + ".uri", "is not a string");
    } else {
      std::string why;
      std::optional<std::vector<uint8_t>> read =
          base::isDataUrl(uri->get<std::string>()) ? base::decodeDataUrl(uri->get<std::string>(), nullptr, &why)
                                                   : readBuffer_(uri->get<std::string>(), &why);
      if (!read) refuse(path, why);
      bytes = std::move(*read);
    }
    return bytes_.emplace(index, std::move(bytes)).first->second;
  }

  // The `length` bytes at `offset` in buffers[buffer], checked against its end.
  const uint8_t* bufferRange(size_t buffer, size_t offset, size_t length, const std::string& path) {
    const Bytes bytes = bufferBytes(buffer);
    if (offset > bytes.size() || length > bytes.size() - offset)
      refuse(path, std::to_string(length) + " bytes at offset " + std::to_string(offset) + " do not fit in " +
                       at("buffers", buffer) + " (" + std::to_string(bytes.size()) + " bytes)");
    return bytes.data() + offset;
  }

  // Counts `bytes` more of decoded data against kMaxDecodedBytes.
  void addDecoded(size_t bytes, const std::string& path) {
    if (bytes > kMaxDecodedBytes - decoded_) tooLarge(path);
    decoded_ += bytes;
  }
  [[noreturn]] static void tooLarge(const std::string& path) {
    refuse(path, "decodes to more than " + std::to_string(kMaxDecodedBytes >> 20) + " MiB");
  }

  // The uri that names decoded bytes for buffers[index].
  std::string keep(size_t index, std::vector<uint8_t>&& bytes) {
    std::string uri = "vkx3d-decoded-buffer-" + std::to_string(index) + ".bin";
    decodedBuffers_[uri] = std::move(bytes);
    return uri;
  }

  // --- EXT_meshopt_compression ---------------------------------------------------------------

  // Whether buffers[index] holds no data of its own: the extension marks it a fallback, or it
  // has no uri (and is not a .glb's BIN chunk).
  bool isFallback(size_t index) {
    const Json& buffer = element("buffers", index);
    auto extensions = buffer.find("extensions");
    if (extensions != buffer.end() && extensions->is_object() && extensions->contains(kMeshopt)) {
      const Json& ext = (*extensions)[kMeshopt];
      if (ext.is_object() && ext.value("fallback", false)) return true;
    }
    return !buffer.contains("uri") && !(glbBinary_ && index == 0);
  }

  void decodeMeshoptViews() {
    Json& views = array("bufferViews");
    std::map<size_t, std::vector<uint8_t>> filled;  // fallback buffer -> its decoded bytes
    for (size_t v = 0; v < views.size(); ++v) {
      if (!views[v].is_object() || !views[v].contains("extensions")) continue;
      const Json& extensions = views[v]["extensions"];
      if (!extensions.is_object() || !extensions.contains(kMeshopt)) continue;
      const std::string viewPath = at("bufferViews", v);
      const std::string path = viewPath + ".extensions." + kMeshopt;
      const Json& ext = extensions[kMeshopt];
      if (!ext.is_object()) refuse(path, "is not an object");
      const size_t target = member(views[v], "buffer", viewPath);
      if (isFallback(target)) {
        size_t length = member(element("buffers", target), "byteLength", at("buffers", target));
        auto [it, added] = filled.try_emplace(target);
        if (added) {
          addDecoded(length, at("buffers", target));
          it->second.resize(length);
        }
        decodeMeshoptView(views[v], viewPath, ext, path, it->second);
      }
      // A view into a buffer with data of its own keeps that data: it is the same, uncompressed.
      eraseExtension(views[v], kMeshopt);
    }
    for (auto& [buffer, bytes] : filled) {
      Json& b = element("buffers", buffer);
      b["uri"] = keep(buffer, std::move(bytes));
      eraseExtension(b, kMeshopt);
    }
  }

  // Decodes one view into its place in the fallback buffer `into`; `path` names `ext`.
  void decodeMeshoptView(const Json& view, const std::string& viewPath, const Json& ext,
                         const std::string& path, std::vector<uint8_t>& into) {
    const size_t source = member(ext, "buffer", path);
    const size_t offset = member(ext, "byteOffset", path, 0);
    const size_t length = member(ext, "byteLength", path);
    const size_t stride = member(ext, "byteStride", path);
    const size_t count = member(ext, "count", path);
    const std::string mode = ext.value("mode", "");
    const std::string filter = ext.value("filter", "NONE");
    const uint8_t* compressed = bufferRange(source, offset, length, path);

    const size_t viewOffset = member(view, "byteOffset", viewPath, 0);
    const size_t viewLength = member(view, "byteLength", viewPath);
    if (stride == 0 || count > viewLength / stride)
      refuse(path, std::to_string(count) + " elements of " + std::to_string(stride) + " bytes do not fit in the " +
                       std::to_string(viewLength) + " bytes of its bufferView");
    if (viewOffset > into.size() || viewLength > into.size() - viewOffset)
      refuse(viewPath, "does not fit in its fallback buffer (" + std::to_string(into.size()) + " bytes)");
    uint8_t* out = into.data() + viewOffset;

    int result = -1;
    if (mode == "ATTRIBUTES") {
      if (stride % 4 != 0 || stride > 256) refuse(path + ".byteStride", "must be a multiple of 4, at most 256, for ATTRIBUTES");
      result = meshopt_decodeVertexBuffer(out, count, stride, compressed, length);
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
      if (stride != 2 && stride != 4) refuse(path + ".byteStride", "must be 2 or 4 for " + mode);
      if (mode == "TRIANGLES" && count % 3 != 0) refuse(path + ".count", "is not a multiple of 3 for TRIANGLES");
      result = mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(out, count, stride, compressed, length)
                                   : meshopt_decodeIndexSequence(out, count, stride, compressed, length);
    } else {
      refuse(path + ".mode", "'" + mode + "' is not ATTRIBUTES, TRIANGLES or INDICES");
    }
    if (result != 0) refuse(path, "its data does not decode (meshoptimizer error " + std::to_string(result) + ")");

    if (filter == "NONE") return;
    if (mode != "ATTRIBUTES") refuse(path + ".filter", "applies to ATTRIBUTES only");
    if (filter == "OCTAHEDRAL" && (stride == 4 || stride == 8)) {
      meshopt_decodeFilterOct(out, count, stride);
    } else if (filter == "QUATERNION" && stride == 8) {
      meshopt_decodeFilterQuat(out, count, stride);
    } else if (filter == "EXPONENTIAL") {
      meshopt_decodeFilterExp(out, count, stride);
    } else {
      refuse(path + ".filter", "'" + filter + "' with byteStride " + std::to_string(stride) +
                                   " is not one of the extension's filters");
    }
  }

  // --- KHR_draco_mesh_compression ------------------------------------------------------------

  void decodeDracoPrimitives() {
    Json& meshes = array("meshes");
    for (size_t m = 0; m < meshes.size(); ++m) {
      if (!meshes[m].is_object() || !meshes[m].contains("primitives") || !meshes[m]["primitives"].is_array()) continue;
      Json& primitives = meshes[m]["primitives"];
      for (size_t p = 0; p < primitives.size(); ++p) {
        Json& primitive = primitives[p];
        if (!primitive.is_object() || !primitive.contains("extensions")) continue;
        const Json& extensions = primitive["extensions"];
        if (!extensions.is_object() || !extensions.contains(kDraco)) continue;
        const std::string path = at("meshes", m) + "." + at("primitives", p);
        decodeDraco(primitive, extensions[kDraco], path);
        eraseExtension(primitive, kDraco);
      }
    }
    if (!dracoBuffer_.empty()) {
      Json buffer = Json::object();
      buffer["byteLength"] = dracoBuffer_.size();
      buffer["uri"] = keep(array("buffers").size(), std::move(dracoBuffer_));
      array("buffers").push_back(std::move(buffer));
    }
  }

  void decodeDraco(Json& primitive, const Json& ext, const std::string& primitivePath) {
    const std::string path = primitivePath + ".extensions." + kDraco;
    if (!ext.is_object()) refuse(path, "is not an object");
    const size_t viewIndex = member(ext, "bufferView", path);
    const Json& view = element("bufferViews", viewIndex);
    const std::string viewPath = at("bufferViews", viewIndex);
    const size_t length = member(view, "byteLength", viewPath);
    const uint8_t* data = bufferRange(member(view, "buffer", viewPath), member(view, "byteOffset", viewPath, 0), length, viewPath);

    draco::DecoderBuffer input;
    input.Init(reinterpret_cast<const char*>(data), length);
    auto type = draco::Decoder::GetEncodedGeometryType(&input);
    if (!type.ok()) refuse(path, "its data is not Draco: " + reason(type.status()));
    draco::Decoder decoder;
    std::unique_ptr<draco::PointCloud> points;
    const draco::Mesh* mesh = nullptr;
    if (type.value() == draco::TRIANGULAR_MESH) {
      auto decodedMesh = decoder.DecodeMeshFromBuffer(&input);
      if (!decodedMesh.ok()) refuse(path, "its data does not decode: " + reason(decodedMesh.status()));
      mesh = decodedMesh.value().get();
      points = std::move(decodedMesh).value();
    } else {
      auto decodedPoints = decoder.DecodePointCloudFromBuffer(&input);
      if (!decodedPoints.ok()) refuse(path, "its data does not decode: " + reason(decodedPoints.status()));
      points = std::move(decodedPoints).value();
    }

    const Json& dracoIds = ext.contains("attributes") ? ext["attributes"] : Json::object();
    if (!dracoIds.is_object()) refuse(path + ".attributes", "is not an object");
    if (!primitive.contains("attributes") || !primitive["attributes"].is_object())
      refuse(primitivePath, "has no attributes");
    for (auto& [semantic, accessorIndex] : primitive["attributes"].items()) {
      if (!dracoIds.contains(semantic)) continue;  // stored uncompressed, in its own bufferView
      const std::string idPath = path + ".attributes." + semantic;
      if (!dracoIds[semantic].is_number_unsigned()) refuse(idPath, "is not a non-negative integer");
      const draco::PointAttribute* attribute = points->GetAttributeByUniqueId(dracoIds[semantic].get<uint32_t>());
      if (!attribute) refuse(idPath, "names no attribute of the Draco data");
      if (!accessorIndex.is_number_unsigned()) refuse(primitivePath + ".attributes." + semantic, "is not an accessor index");
      writeAttribute(accessorIndex.get<size_t>(), *attribute, points->num_points(), idPath);
    }
    if (primitive.contains("indices")) {
      if (!mesh) refuse(path, "holds points, but the primitive has indices");
      if (!primitive["indices"].is_number_unsigned()) refuse(primitivePath + ".indices", "is not an accessor index");
      writeIndices(primitive["indices"].get<size_t>(), *mesh, path);
    }
  }

  // A new bufferView of `bytes` bytes at the end of the Draco buffer, 4-byte aligned; returns
  // where its bytes go.
  uint8_t* newView(Json& accessor, size_t bytes, size_t byteStride, const std::string& path) {
    addDecoded(bytes + 3, path);
    dracoBuffer_.resize((dracoBuffer_.size() + 3) & ~size_t(3));
    const size_t offset = dracoBuffer_.size();
    dracoBuffer_.resize(offset + bytes);
    Json view = Json::object();
    view["buffer"] = array("buffers").size();  // the buffer decodeDracoPrimitives() appends
    view["byteOffset"] = offset;
    view["byteLength"] = bytes;
    if (byteStride) view["byteStride"] = byteStride;
    Json& views = array("bufferViews");
    accessor["bufferView"] = views.size();
    accessor["byteOffset"] = 0;
    accessor.erase("sparse");
    views.push_back(std::move(view));
    return dracoBuffer_.data() + offset;
  }

  template <typename T>
  void convertAll(const draco::PointAttribute& attribute, size_t points, size_t components, size_t stride,
                  uint8_t* out, const std::string& path) {
    std::vector<T> element(components);
    for (size_t i = 0; i < points; ++i) {
      draco::AttributeValueIndex value = attribute.mapped_index(draco::PointIndex(uint32_t(i)));
      if (!attribute.ConvertValue<T>(value, int8_t(components), element.data()))
        refuse(path, "its values cannot be converted to the accessor's component type");
      std::memcpy(out + i * stride, element.data(), components * sizeof(T));
    }
  }

  void writeAttribute(size_t accessorIndex, const draco::PointAttribute& attribute, size_t points,
                      const std::string& path) {
    Json& accessor = element("accessors", accessorIndex);
    const std::string accessorPath = at("accessors", accessorIndex);
    const size_t componentType = member(accessor, "componentType", accessorPath);
    const size_t size = componentSize(componentType, accessorPath);
    const size_t components = componentCount(accessor.value("type", ""), accessorPath);
    if (components > 4 || size_t(attribute.num_components()) < components)
      refuse(path, "the Draco attribute has " + std::to_string(attribute.num_components()) + " components, the accessor " +
                       std::to_string(components));
    // glTF 3.6.2.4: each element of a vertex attribute starts on a 4-byte boundary.
    const size_t stride = (components * size + 3) & ~size_t(3);
    if (points > kMaxDecodedBytes / stride) tooLarge(path);
    accessor["count"] = points;
    uint8_t* out = newView(accessor, points * stride, stride, path);
    switch (componentType) {
      case 5120: convertAll<int8_t>(attribute, points, components, stride, out, path); break;
      case 5121: convertAll<uint8_t>(attribute, points, components, stride, out, path); break;
      case 5122: convertAll<int16_t>(attribute, points, components, stride, out, path); break;
      case 5123: convertAll<uint16_t>(attribute, points, components, stride, out, path); break;
      case 5125: convertAll<uint32_t>(attribute, points, components, stride, out, path); break;
      default: convertAll<float>(attribute, points, components, stride, out, path); break;
    }
  }

  void writeIndices(size_t accessorIndex, const draco::Mesh& mesh, const std::string& path) {
    Json& accessor = element("accessors", accessorIndex);
    const size_t count = size_t(mesh.num_faces()) * 3;
    if (count > kMaxDecodedBytes / 4) tooLarge(path);
    // Unsigned int indices whatever the accessor said: the decoded points may outnumber a
    // short's range.
    accessor["componentType"] = 5125;
    accessor["count"] = count;
    accessor["type"] = "SCALAR";
    uint8_t* out = newView(accessor, count * 4, 0, path);
    for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
      const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(f));
      for (int corner = 0; corner < 3; ++corner) {
        uint32_t index = face[corner].value();
        std::memcpy(out + (size_t(f) * 3 + size_t(corner)) * 4, &index, 4);
      }
    }
  }

  Json& gltf_;
  std::optional<Bytes> glbBinary_;
  const BufferReader& readBuffer_;
  DecodedBuffers& decodedBuffers_;
  std::map<size_t, std::vector<uint8_t>> bytes_;  // buffers read so far
  std::vector<uint8_t> dracoBuffer_;              // every decoded Draco attribute and index
  size_t decoded_ = 0;
};

bool mayBeCompressed(std::string_view json) {
  return json.find(kDraco) != std::string_view::npos || json.find(kMeshopt) != std::string_view::npos;
}

std::optional<std::string> decompress(std::string_view json, std::optional<Bytes> glbBinary,
                                      const BufferReader& readBuffer, DecodedBuffers* decoded, std::string* error) {
  Json gltf = Json::parse(json, nullptr, /*allow_exceptions=*/false);
  if (gltf.is_discarded()) {
    *error = "the file: is not JSON";
    return std::nullopt;
  }
  try {
    Decompressor(gltf, glbBinary, readBuffer, *decoded).run();
    return gltf.dump();
  } catch (const Refusal& refusal) {
    *error = refusal.message;
    return std::nullopt;
  } catch (const nlohmann::json::exception& e) {  // a member of the wrong JSON type
    *error = std::string("the file: ") + e.what();
    return std::nullopt;
  }
}

uint32_t readUint32(std::string_view bytes, size_t at) {
  uint32_t value;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;  // little-endian, as the hosts vkx3d builds for
}

void appendUint32(std::string& out, uint32_t value) { out.append(reinterpret_cast<const char*>(&value), 4); }

constexpr uint32_t kJsonChunk = 0x4E4F534A, kBinChunk = 0x004E4942;  // "JSON", "BIN\0"

}  // namespace

bool decompressFile(std::string& file, bool binary, const BufferReader& readBuffer, DecodedBuffers* decoded,
                    std::string* error) {
  if (!binary) {
    if (!mayBeCompressed(file)) return true;
    std::optional<std::string> json = decompress(file, std::nullopt, readBuffer, decoded, error);
    if (!json) return false;
    file = std::move(*json);
    return true;
  }
  // glTF 4.4: a 12-byte header, the JSON chunk, then an optional BIN chunk; each chunk is its
  // length, its type and its data.
  if (file.size() < 20) return true;
  const size_t jsonLength = readUint32(file, 12);
  if (readUint32(file, 16) != kJsonChunk || jsonLength > file.size() - 20) return true;
  const std::string_view json = std::string_view(file).substr(20, jsonLength);
  if (!mayBeCompressed(json)) return true;
  size_t next = 20 + ((jsonLength + 3) & ~size_t(3));
  std::optional<Bytes> bin;  // in `file`, which is replaced only at the end
  if (next <= file.size() && file.size() - next >= 8 && readUint32(file, next + 4) == kBinChunk) {
    const size_t binLength = readUint32(file, next);
    if (binLength > file.size() - next - 8) return true;
    const auto* data = reinterpret_cast<const uint8_t*>(file.data()) + next + 8;
    bin.emplace(data, binLength);
  }
  std::optional<std::string> rewritten = decompress(json, bin, readBuffer, decoded, error);
  if (!rewritten) return false;
  rewritten->resize((rewritten->size() + 3) & ~size_t(3), ' ');  // chunks end on 4 bytes
  std::string out = file.substr(0, 8);
  const size_t binChunk = bin ? 8 + ((bin->size() + 3) & ~size_t(3)) : 0;
  appendUint32(out, uint32_t(12 + 8 + rewritten->size() + binChunk));
  appendUint32(out, uint32_t(rewritten->size()));
  appendUint32(out, kJsonChunk);
  out += *rewritten;
  if (bin) {
    appendUint32(out, uint32_t((bin->size() + 3) & ~size_t(3)));
    appendUint32(out, kBinChunk);
    out.append(reinterpret_cast<const char*>(bin->data()), bin->size());
    out.resize(out.size() + ((4 - bin->size() % 4) % 4), '\0');
  }
  file = std::move(out);
  return true;
}

}  // namespace x3d::detail::gltf
