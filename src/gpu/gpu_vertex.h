// The compact vertex the GPU reads (shared.h GpuVertex, 36 bytes) made from a scene::Mesh's
// vertex attributes while uploading: the DrawList keeps full floats for the CPU's own uses
// (probes, the lighting twin), the device buffer the packed form.
#pragma once
#include <array>
#include <cstdint>

#include "gpu/resources.h"
#include "scene/drawlist.h"
#include "shared.h"

namespace gpu {

// A direction as its octahedral encoding in two snorm16, x in the low half (mesh.vert's
// unpackNormal undoes it); a zero vector (lines, points) becomes +Z.
uint32_t packNormal(const glm::vec3& n);
// RG and BA as unorm16 pairs (R and B in the low halves).
std::array<uint32_t, 2> packUnorm16x4(const glm::vec4& c);
GpuVertex gpuVertex(const scene::Vertex& v);
// BufferUpload::write for a mesh's vertices (data: the scene::Mesh): `size` bytes of GpuVertex
// from byte `first` of the packed array, straight into the mapped or staging buffer.
void writeGpuVertices(void* out, const void* data, VkDeviceSize first, VkDeviceSize size);

}  // namespace gpu
