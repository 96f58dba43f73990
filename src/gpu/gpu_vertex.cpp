// A scene::Mesh's vertices -> the GPU's compact vertex (shared.h GpuVertex), written while uploading.
#include "gpu/gpu_vertex.h"

#include <algorithm>
#include <cmath>

namespace gpu {

// A direction as its octahedral encoding in two snorm16 (mesh.vert's unpackNormal undoes it);
// a zero vector (lines, points) becomes +Z.
uint32_t packNormal(const glm::vec3& n) {
  float l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  glm::vec2 e = l1 > 0.0f ? glm::vec2(n.x, n.y) / l1 : glm::vec2(0.0f);
  if (n.z < 0.0f)
    e = (1.0f - glm::abs(glm::vec2(e.y, e.x))) *
        glm::vec2(e.x >= 0.0f ? 1.0f : -1.0f, e.y >= 0.0f ? 1.0f : -1.0f);
  auto q = [](float x) {
    return uint32_t(int32_t(std::floor(std::clamp(x, -1.0f, 1.0f) * 32767.0f + 0.5f))) & 0xffffu;
  };
  return q(e.x) | q(e.y) << 16;
}

// RG and BA as unorm16 pairs.
std::array<uint32_t, 2> packUnorm16x4(const glm::vec4& c) {
  auto q = [](float x) { return uint32_t(std::clamp(x, 0.0f, 1.0f) * 65535.0f + 0.5f); };
  return {q(c.r) | q(c.g) << 16, q(c.b) | q(c.a) << 16};
}

GpuVertex gpuVertex(const scene::Vertex& v) {
  // Shortcuts for the common cases, same result: a faceted mesh's two normals are one, and a
  // mesh without colours is white.
  const std::array<uint32_t, 2> color =
      v.color == glm::vec4(1.0f) ? std::array<uint32_t, 2>{~0u, ~0u} : packUnorm16x4(v.color);
  const uint32_t normal = packNormal(v.normal);
  return {.position = v.position,
          .normal = normal,
          .faceNormal = v.faceNormal == v.normal ? normal : packNormal(v.faceNormal),
          .color = {color[0], color[1]},
          .texCoord = v.texCoord};
}

void writeGpuVertices(void* out, const void* data, VkDeviceSize first, VkDeviceSize size) {
  const auto& mesh = *static_cast<const scene::Mesh*>(data);
  auto* gpu = static_cast<GpuVertex*>(out);
  const size_t begin = first / sizeof(GpuVertex), n = size / sizeof(GpuVertex);
  // A mesh without colours or smooth normals (most big ones) skips those arrays.
  if (mesh.faceNormals.empty() && mesh.colors.empty()) {
    for (size_t i = 0; i < n; ++i) {
      const scene::PointNormal& v = mesh.vertices[begin + i];
      const uint32_t normal = packNormal(v.normal);
      gpu[i] = {.position = v.position,
                .normal = normal,
                .faceNormal = normal,
                .color = {~0u, ~0u},
                .texCoord = mesh.texCoords.empty() ? glm::vec2(0.0f) : mesh.texCoords[begin + i]};
    }
    return;
  }
  for (size_t i = 0; i < n; ++i) gpu[i] = gpuVertex(mesh.vertex(begin + i));
}

static_assert(kUploadAlignment % sizeof(GpuVertex) == 0);

}  // namespace gpu
