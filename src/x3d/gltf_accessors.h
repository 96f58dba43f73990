// glTF 2.0 accessors (glTF 3.6.2) read into plain arrays, with every range checked against its
// buffer: an accessor is data from a file, and a count or an offset past its buffer view is a
// message, never a read past the end. Integer components are converted as the accessor says
// (normalized to [0, 1] or [-1, 1], or as they are: KHR_mesh_quantization), and sparse
// accessors (3.6.2.3) are applied.
#pragma once
#include "x3d/tiny_gltf.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace x3d::detail::gltf {

// The accessor's elements as floats, `components` to an element (its type's count: 3 for
// VEC3). nullopt with `why` set when the accessor is not one of that many components or does
// not fit its buffers.
std::optional<std::vector<float>> readFloats(const tinygltf::Model& model, int accessor, int components,
                                             std::string* why);

// An index accessor (SCALAR, unsigned byte, short or int), each index below `vertexCount`.
std::optional<std::vector<uint32_t>> readIndices(const tinygltf::Model& model, int accessor,
                                                 size_t vertexCount, std::string* why);

}  // namespace x3d::detail::gltf
