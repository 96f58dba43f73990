// The compact GPU vertex (gpu_vertex.h): what the shaders decode is the DrawList's vertex to
// within a precision the pictures cannot show, and an upload written in staging-sized pieces
// gives the same bytes as one written whole.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "gpu/gpu_vertex.h"

namespace {

// mesh.vert's unpackNormal and GLSL's unpackSnorm2x16, in C++.
glm::vec3 unpackNormal(uint32_t packed) {
  auto snorm = [](uint32_t bits) {
    return std::clamp(float(int16_t(uint16_t(bits))) / 32767.0f, -1.0f, 1.0f);
  };
  glm::vec2 e(snorm(packed & 0xffffu), snorm(packed >> 16));
  glm::vec3 n(e, 1.0f - std::abs(e.x) - std::abs(e.y));
  if (n.z < 0.0f)
    n = glm::vec3((1.0f - glm::abs(glm::vec2(n.y, n.x))) *
                      glm::vec2(e.x >= 0.0f ? 1.0f : -1.0f, e.y >= 0.0f ? 1.0f : -1.0f),
                  n.z);
  return glm::normalize(n);
}

TEST(GpuVertex, NormalsSurviveTheOctahedralEncodingWithin1e4) {
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    // Directions over the whole sphere (a spiral), the axes and the octahedron's folds.
    float z = 1.0f - 2.0f * (i + 0.5f) / 20000.0f, r = std::sqrt(1.0f - z * z), a = 2.39996f * i;
    glm::vec3 n(r * std::cos(a), r * std::sin(a), z);
    worst = std::max(worst, double(glm::length(unpackNormal(gpu::packNormal(n)) - n)));
  }
  for (glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0),
                      glm::vec3(0, -1, 0), glm::vec3(0, 0, 1), glm::vec3(0, 0, -1),
                      glm::normalize(glm::vec3(1, -1, -1)), glm::normalize(glm::vec3(-1, 1, 0))})
    worst = std::max(worst, double(glm::length(unpackNormal(gpu::packNormal(n)) - n)));
  EXPECT_LT(worst, 1e-4);
  EXPECT_EQ(unpackNormal(gpu::packNormal(glm::vec3(0.0f))), glm::vec3(0, 0, 1));
}

TEST(GpuVertex, ColoursKeepSixteenBitsAndPositionsTheirFloats) {
  scene::Vertex v{.position = {1.25f, -3.0e5f, 7.0e-3f},
                  .normal = {0, 1, 0},
                  .faceNormal = {0, 0, -1},
                  .color = {0.2f, 0.4f, 1.0f, 0.5f},
                  .texCoord = {12.345f, -0.001f}};
  gpu::GpuVertex g = gpu::gpuVertex(v);
  EXPECT_EQ(g.position, v.position);
  EXPECT_EQ(g.texCoord, v.texCoord);
  const float channels[4] = {float(g.color[0] & 0xffffu), float(g.color[0] >> 16),
                             float(g.color[1] & 0xffffu), float(g.color[1] >> 16)};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(channels[k] / 65535.0f, v.color[k], 0.5f / 65535.0f);
  EXPECT_LT(glm::length(unpackNormal(g.normal) - v.normal), 1e-4);
  EXPECT_LT(glm::length(unpackNormal(g.faceNormal) - v.faceNormal), 1e-4);
}

TEST(GpuVertex, AnUploadWrittenInPiecesEqualsOneWrittenWhole) {
  scene::Mesh in;
  for (size_t i = 0; i < 1001; ++i)
    in.addVertex({.position = glm::vec3(float(i), 0.5f * i, -1.0f),
                  .normal = glm::normalize(glm::vec3(1.0f, float(i % 7) - 3.0f, 0.25f)),
                  .faceNormal = glm::vec3(0, 0, 1),
                  .color = glm::vec4(float(i % 256) / 255.0f),
                  .texCoord = glm::vec2(float(i) / 1000.0f)});
  const size_t bytes = in.vertexCount() * sizeof(gpu::GpuVertex);
  std::vector<char> whole(bytes), pieces(bytes);
  gpu::writeGpuVertices(whole.data(), &in, 0, bytes);
  // As uploadBuffers cuts it: pieces starting at multiples of kUploadAlignment, the last shorter.
  for (size_t done = 0; done < bytes;) {
    size_t piece = std::min<size_t>(bytes - done, 3 * gpu::kUploadAlignment);
    gpu::writeGpuVertices(pieces.data() + done, &in, done, piece);
    done += piece;
  }
  EXPECT_EQ(std::memcmp(whole.data(), pieces.data(), bytes), 0);
  gpu::GpuVertex last;
  std::memcpy(&last, whole.data() + bytes - sizeof last, sizeof last);
  EXPECT_EQ(last.position, in.vertices.back().position);
}

// A mesh that stores only positions and normals (and maybe texture coordinates) is written by a
// shorter loop: its bytes must be those of the full vertices it stands for.
TEST(GpuVertex, AMeshWithoutFaceNormalsOrColoursIsWrittenAsItsFullVertices) {
  for (bool withTexCoords : {false, true}) {
    scene::Mesh mesh;
    for (size_t i = 0; i < 300; ++i) {
      mesh.vertices.push_back({.position = glm::vec3(float(i), 1.0f, -0.5f * i),
                               .normal = glm::normalize(glm::vec3(float(i % 5) - 2.0f, -1.0f, 0.5f))});
      if (withTexCoords) mesh.texCoords.push_back(glm::vec2(0.25f * i, -1.0f));
    }
    std::vector<gpu::GpuVertex> written(mesh.vertexCount());
    gpu::writeGpuVertices(written.data(), &mesh, 0, written.size() * sizeof(gpu::GpuVertex));
    for (size_t i = 0; i < mesh.vertexCount(); ++i) {
      const gpu::GpuVertex expected = gpu::gpuVertex(mesh.vertex(i));
      ASSERT_EQ(std::memcmp(&written[i], &expected, sizeof expected), 0) << i << " " << withTexCoords;
    }
    EXPECT_EQ(written[7].texCoord, withTexCoords ? glm::vec2(1.75f, -1.0f) : glm::vec2(0.0f));
  }
}

}  // namespace

TEST(GpuVertex, ShortcutsForFacetedAndWhiteVerticesGiveTheFullEncoding) {
  // gpuVertex skips the second encoding when the two normals are equal and the colour's
  // when it is white; the bytes must be what the full encodings give.
  for (glm::vec3 n : {glm::vec3(0, 0, -1), glm::normalize(glm::vec3(-0.3f, 0.2f, -0.9f)),
                      glm::vec3(-0.0f, 0.0f, -0.0f)}) {
    scene::Vertex v{.position = {1, 2, 3}, .normal = n, .faceNormal = n, .color = glm::vec4(1.0f)};
    gpu::GpuVertex g = gpu::gpuVertex(v);
    EXPECT_EQ(g.normal, gpu::packNormal(n));
    EXPECT_EQ(g.faceNormal, gpu::packNormal(n));
    const std::array<uint32_t, 2> white = gpu::packUnorm16x4(glm::vec4(1.0f));
    EXPECT_EQ(g.color[0], white[0]);
    EXPECT_EQ(g.color[1], white[1]);
  }
}
