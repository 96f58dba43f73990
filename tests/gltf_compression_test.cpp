// glTF's compressed geometry (x3d/gltf_decompress.cpp): a mesh compressed here with the real
// encoders (Draco's and meshoptimizer's), written as KHR_draco_mesh_compression and
// EXT_meshopt_compression files, must come out of the front end as the mesh that went in; and
// compressed data that is broken must be an error naming its JSON path, never a crash.
#include <gtest/gtest.h>

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <optional>
#include <tuple>

#include "base/data_url.h"
#include "scene/flatten.h"
#include "test_support.h"
#include "x3d/parser.h"

using testing_support::allDiagnostics;

namespace {

// A triangle and a second one sharing an edge: 4 corners, 6 indices.
const std::vector<float> kPositions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0.5f};
const std::vector<uint32_t> kIndices = {0, 1, 2, 2, 1, 3};

std::string dataUri(const std::vector<uint8_t>& bytes) {
  return base::encodeDataUrl("application/octet-stream", bytes.data(), bytes.size());
}

std::string modelAround(const std::string& primitive, const std::string& buffers, const std::string& views,
                        const std::string& accessors, const std::string& extension) {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "extensionsUsed": [")" + extension + R"("], "extensionsRequired": [")" + extension + R"("],
    "meshes": [{"primitives": [{)" + primitive + R"(}]}],
    "buffers": [)" + buffers + R"(], "bufferViews": [)" + views + R"(], "accessors": [)" + accessors + "]}";
}

struct Drawn {
  x3d::ParseResult parsed;
  scene::DrawList list;
};

Drawn drawn(const std::string& text) {
  Drawn d{x3d::parseString(text, "model.gltf"), {}};
  if (d.parsed.ok()) d.list = scene::flatten(d.parsed.scene, {}, d.parsed.diagnostics);
  return d;
}

// The positions of the mesh's corners, in the order of its indices.
std::vector<glm::vec3> cornersOf(const scene::Mesh& mesh) {
  std::vector<glm::vec3> corners;
  for (uint32_t index : mesh.indices) corners.push_back(mesh.vertices.at(index).position);
  return corners;
}

std::vector<glm::vec3> expectedCorners() {
  std::vector<glm::vec3> corners;
  for (uint32_t index : kIndices)
    corners.emplace_back(kPositions[index * 3], kPositions[index * 3 + 1], kPositions[index * 3 + 2]);
  return corners;
}

// The triangles of `corners`, each turned to start at its least corner, in sorted order: the
// same triangles with the same winding compare equal, whatever order an encoder chose.
std::vector<std::array<glm::vec3, 3>> trianglesOf(const std::vector<glm::vec3>& corners) {
  auto less = [](const glm::vec3& a, const glm::vec3& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  };
  std::vector<std::array<glm::vec3, 3>> triangles;
  for (size_t i = 0; i + 2 < corners.size(); i += 3) {
    std::array<glm::vec3, 3> t{corners[i], corners[i + 1], corners[i + 2]};
    while (less(t[1], t[0]) || less(t[2], t[0])) std::rotate(t.begin(), t.begin() + 1, t.end());
    triangles.push_back(t);
  }
  std::sort(triangles.begin(), triangles.end(), [&](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), less);
  });
  return triangles;
}

// --- EXT_meshopt_compression ---------------------------------------------------------------

// One view of EXT_meshopt_compression: the bytes it decodes to (already filtered by the
// encoder's filter, if any), compressed by meshoptimizer's encoder for `mode`.
struct MeshoptView {
  std::vector<uint8_t> decoded;
  size_t stride, count;
  std::string mode = "ATTRIBUTES", filter = "NONE";
};

template <typename T>
std::vector<uint8_t> bytesOf(const std::vector<T>& values) {
  std::vector<uint8_t> out(values.size() * sizeof(T));
  std::memcpy(out.data(), values.data(), out.size());
  return out;
}

// A model whose views are compressed into buffer 0 and decode into buffer 1, the fallback,
// one after another; `claimedCount`, when set, replaces the first view's count.
std::string meshoptModel(const std::vector<MeshoptView>& views, const std::string& primitive,
                         const std::string& accessors, std::optional<size_t> claimedCount = {}) {
  std::vector<uint8_t> compressed;
  std::string viewJson;
  size_t fallbackSize = 0;
  for (const MeshoptView& v : views) {
    std::vector<uint8_t> encoded;
    if (v.mode == "ATTRIBUTES") {
      encoded.resize(meshopt_encodeVertexBufferBound(v.count, v.stride));
      encoded.resize(meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), v.decoded.data(), v.count, v.stride));
    } else {  // TRIANGLES, of the 32-bit indices meshoptimizer's encoder takes
      std::vector<uint32_t> indices(v.count);
      for (size_t i = 0; i < v.count; ++i)
        indices[i] = v.stride == 2 ? reinterpret_cast<const uint16_t*>(v.decoded.data())[i]
                                   : reinterpret_cast<const uint32_t*>(v.decoded.data())[i];
      encoded.resize(meshopt_encodeIndexBufferBound(v.count, 4));
      encoded.resize(meshopt_encodeIndexBuffer(encoded.data(), encoded.size(), indices.data(), v.count));
    }
    const size_t count = &v == &views[0] && claimedCount ? *claimedCount : v.count;
    viewJson += std::string(viewJson.empty() ? "" : ",") + R"({"buffer": 1, "byteOffset": )" + std::to_string(fallbackSize) +
                R"(, "byteLength": )" + std::to_string(v.decoded.size()) +
                (v.mode == "ATTRIBUTES" ? R"(, "byteStride": )" + std::to_string(v.stride) : std::string()) +
                R"(, "extensions": {"EXT_meshopt_compression": {"buffer": 0, "byteOffset": )" +
                std::to_string(compressed.size()) + R"(, "byteLength": )" + std::to_string(encoded.size()) +
                R"(, "byteStride": )" + std::to_string(v.stride) + R"(, "mode": ")" + v.mode + R"(", "filter": ")" +
                v.filter + R"(", "count": )" + std::to_string(count) + "}}}";
    compressed.insert(compressed.end(), encoded.begin(), encoded.end());
    compressed.resize((compressed.size() + 3) & ~size_t(3));
    fallbackSize += (v.decoded.size() + 3) & ~size_t(3);
  }
  return modelAround(primitive,
                     R"({"byteLength": )" + std::to_string(compressed.size()) + R"(, "uri": ")" + dataUri(compressed) +
                         R"("}, {"byteLength": )" + std::to_string(fallbackSize) +
                         R"(, "extensions": {"EXT_meshopt_compression": {"fallback": true}}})",
                     viewJson, accessors, "EXT_meshopt_compression");
}

// The two triangles: float positions (12-byte stride) and 16-bit indices.
std::string meshoptTriangles(std::optional<size_t> claimedCount = {}) {
  std::vector<uint16_t> indices(kIndices.begin(), kIndices.end());
  return meshoptModel({{bytesOf(kPositions), 12, 4}, {bytesOf(indices), 2, 6, "TRIANGLES"}},
                      R"("attributes": {"POSITION": 0}, "indices": 1)",
                      R"({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                         {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"})",
                      claimedCount);
}

TEST(GltfCompression, MeshoptViewsDecodeIntoTheirFallbackBuffer) {
  Drawn d = drawn(meshoptTriangles());
  ASSERT_TRUE(d.parsed.ok()) << allDiagnostics(d.parsed.diagnostics);
  EXPECT_TRUE(d.parsed.diagnostics.items.empty()) << allDiagnostics(d.parsed.diagnostics);
  ASSERT_EQ(d.list.draws.size(), 1u);
  EXPECT_EQ(cornersOf(d.list.meshes[d.list.draws[0].mesh]), expectedCorners());
}

TEST(GltfCompression, AMeshoptViewLargerThanItsBufferViewIsAnErrorNamingIt) {
  Drawn d = drawn(meshoptTriangles(/*claimedCount=*/1000000));
  EXPECT_FALSE(d.parsed.ok());
  EXPECT_NE(allDiagnostics(d.parsed.diagnostics)
                .find("bufferViews[0].extensions.EXT_meshopt_compression: 1000000 elements of 12 bytes do not fit"),
            std::string::npos)
      << allDiagnostics(d.parsed.diagnostics);
}

TEST(GltfCompression, AMeshoptViewPastItsFallbackBufferIsAnErrorNamingTheView) {
  // The fallback buffer holds 48 bytes of positions and 12 of indices: cut to 50, the index
  // view (bytes 48 to 60) no longer fits.
  std::string model = meshoptTriangles();
  const std::string fallback = R"({"byteLength": 60, "extensions")";
  const size_t at = model.find(fallback);
  ASSERT_NE(at, std::string::npos) << model;
  model.replace(at, fallback.size(), R"({"byteLength": 50, "extensions")");
  Drawn d = drawn(model);
  EXPECT_FALSE(d.parsed.ok());
  EXPECT_NE(allDiagnostics(d.parsed.diagnostics).find("bufferViews[1]: does not fit in its fallback buffer (50 bytes)"),
            std::string::npos)
      << allDiagnostics(d.parsed.diagnostics);
}

// Positions through the EXPONENTIAL filter and normals through OCTAHEDRAL (8-bit, in 4-byte
// elements as KHR_mesh_quantization's normalized bytes), as gltfpack writes them.
TEST(GltfCompression, MeshoptFiltersAreUndone) {
  const std::vector<float> normals = {0, 0, 1, 0, 0.6f, 0, 0.8f, 0, 0, 0.6f, 0.8f, 0, 0.48f, 0.6f, 0.64f, 0};
  std::vector<uint8_t> exponential(4 * 12), octahedral(4 * 4);
  meshopt_encodeFilterExp(exponential.data(), 4, 12, 15, kPositions.data());
  meshopt_encodeFilterOct(octahedral.data(), 4, 4, 8, normals.data());
  std::vector<uint16_t> indices(kIndices.begin(), kIndices.end());
  Drawn d = drawn(meshoptModel(
      {{exponential, 12, 4, "ATTRIBUTES", "EXPONENTIAL"}, {octahedral, 4, 4, "ATTRIBUTES", "OCTAHEDRAL"},
       {bytesOf(indices), 2, 6, "TRIANGLES"}},
      R"("attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2)",
      R"({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
         {"bufferView": 1, "componentType": 5120, "normalized": true, "count": 4, "type": "VEC3"},
         {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"})"));
  ASSERT_TRUE(d.parsed.ok()) << allDiagnostics(d.parsed.diagnostics);
  EXPECT_TRUE(d.parsed.diagnostics.items.empty()) << allDiagnostics(d.parsed.diagnostics);
  ASSERT_EQ(d.list.draws.size(), 1u);
  const scene::Mesh& mesh = d.list.meshes[d.list.draws[0].mesh];
  ASSERT_EQ(mesh.indices.size(), kIndices.size());
  for (size_t i = 0; i < kIndices.size(); ++i) {
    const uint32_t corner = kIndices[i];
    const glm::vec3 position(kPositions[corner * 3], kPositions[corner * 3 + 1], kPositions[corner * 3 + 2]);
    const glm::vec3 normal(normals[corner * 4], normals[corner * 4 + 1], normals[corner * 4 + 2]);
    const scene::PointNormal& v = mesh.vertices[mesh.indices[i]];
    EXPECT_LT(glm::length(v.position - position), 1e-4f) << "corner " << i;
    // 8 bits of octahedral encoding: within about 1/127 of the unit vector.
    EXPECT_LT(glm::length(v.normal - normal), 0.02f) << "corner " << i;
  }
}

// --- KHR_draco_mesh_compression ------------------------------------------------------------

// The two triangles Draco-encoded (positions as they are, no quantization); `positionId` is
// the unique id of the Draco attribute the extension names.
std::string dracoModel(std::vector<uint8_t> bytes, uint32_t positionId) {
  return modelAround(
      R"("attributes": {"POSITION": 0}, "indices": 1, "extensions": {"KHR_draco_mesh_compression":
         {"bufferView": 0, "attributes": {"POSITION": )" + std::to_string(positionId) + "}}}",
      R"({"byteLength": )" + std::to_string(bytes.size()) + R"(, "uri": ")" + dataUri(bytes) + R"("})",
      R"({"buffer": 0, "byteLength": )" + std::to_string(bytes.size()) + "}",
      R"({"componentType": 5126, "count": 4, "type": "VEC3"},
         {"componentType": 5123, "count": 6, "type": "SCALAR"})",
      "KHR_draco_mesh_compression");
}

std::vector<uint8_t> dracoEncoded(uint32_t* positionId) {
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(2);
  const int position = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  for (uint32_t face = 0; face < 2; ++face) {
    const float* corner[3];
    for (int c = 0; c < 3; ++c) corner[c] = &kPositions[kIndices[face * 3 + c] * 3];
    builder.SetAttributeValuesForFace(position, draco::FaceIndex(face), corner[0], corner[1], corner[2]);
  }
  std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
  *positionId = mesh->attribute(position)->unique_id();
  draco::Encoder encoder;
  draco::EncoderBuffer out;
  const draco::Status status = encoder.EncodeMeshToBuffer(*mesh, &out);
  EXPECT_TRUE(status.ok()) << status.error_msg();
  return {out.data(), out.data() + out.size()};
}

TEST(GltfCompression, DracoPrimitivesDecodeIntoTheirAccessors) {
  uint32_t positionId = 0;
  Drawn d = drawn(dracoModel(dracoEncoded(&positionId), positionId));
  ASSERT_TRUE(d.parsed.ok()) << allDiagnostics(d.parsed.diagnostics);
  EXPECT_TRUE(d.parsed.diagnostics.items.empty()) << allDiagnostics(d.parsed.diagnostics);
  ASSERT_EQ(d.list.draws.size(), 1u);
  // Draco renumbers the corners and may reorder the triangles; each one, with its winding,
  // is what went in.
  EXPECT_EQ(trianglesOf(cornersOf(d.list.meshes[d.list.draws[0].mesh])), trianglesOf(expectedCorners()));
}

TEST(GltfCompression, BrokenDracoDataIsAnErrorNamingThePrimitive) {
  uint32_t positionId = 0;
  std::vector<uint8_t> bytes = dracoEncoded(&positionId);
  for (auto [name, broken, id, message] :
       {std::tuple{"garbage", std::vector<uint8_t>(40, 0x5a), positionId, "its data is not Draco"},
        std::tuple{"truncated", std::vector<uint8_t>(bytes.begin(), bytes.begin() + bytes.size() / 2), positionId,
                   "its data does not decode"},
        std::tuple{"unknown attribute", bytes, positionId + 7, "names no attribute of the Draco data"}}) {
    Drawn d = drawn(dracoModel(broken, id));
    EXPECT_FALSE(d.parsed.ok()) << name;
    const std::string all = allDiagnostics(d.parsed.diagnostics);
    EXPECT_NE(all.find("meshes[0].primitives[0].extensions.KHR_draco_mesh_compression"), std::string::npos) << name << all;
    EXPECT_NE(all.find(message), std::string::npos) << name << all;
  }
}

}  // namespace
