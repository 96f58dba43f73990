#include "x3d/gltf_accessors.h"

#include <algorithm>
#include <cstring>

namespace x3d::detail::gltf {
namespace {

int componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// One component at `at` as a float (glTF 3.11: the normalized integer conversions).
float component(const uint8_t* at, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, at, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      float v = float(int8_t(*at));
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *at / 255.0f : float(*at);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t s;
      std::memcpy(&s, at, 2);
      return normalized ? std::max(s / 32767.0f, -1.0f) : float(s);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t s;
      std::memcpy(&s, at, 2);
      return normalized ? s / 65535.0f : float(s);
    }
    default: {  // UNSIGNED_INT (never normalized for vertex data)
      uint32_t u;
      std::memcpy(&u, at, 4);
      return float(u);
    }
  }
}

uint32_t unsignedComponent(const uint8_t* at, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *at;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t s;
      std::memcpy(&s, at, 2);
      return s;
    }
    default: {
      uint32_t u;
      std::memcpy(&u, at, 4);
      return u;
    }
  }
}

// Where `count` elements of `elementBytes`, `stride` apart, start in buffer view `view` at
// `offset`: null (with `why`) when they run past the view or its buffer.
const uint8_t* viewData(const tinygltf::Model& model, int view, size_t offset, size_t count, size_t stride,
                        size_t elementBytes, std::string* why) {
  if (view < 0 || size_t(view) >= model.bufferViews.size()) {
    *why = "its bufferView " + std::to_string(view) + " does not exist";
    return nullptr;
  }
  const tinygltf::BufferView& v = model.bufferViews[size_t(view)];
  if (v.buffer < 0 || size_t(v.buffer) >= model.buffers.size()) {
    *why = "bufferViews[" + std::to_string(view) + "] names buffer " + std::to_string(v.buffer) + ", which does not exist";
    return nullptr;
  }
  const std::vector<unsigned char>& data = model.buffers[size_t(v.buffer)].data;
  if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset) {
    *why = "bufferViews[" + std::to_string(view) + "] runs past the end of its buffer (" +
           std::to_string(data.size()) + " bytes)";
    return nullptr;
  }
  if (count == 0) return data.data() + v.byteOffset;
  // The last element ends at offset + stride * (count - 1) + elementBytes; computed so that a
  // huge count cannot overflow.
  const size_t room = v.byteLength;
  if (offset > room || elementBytes > room - offset || (count - 1) > (room - offset - elementBytes) / stride) {
    *why = std::to_string(count) + " elements do not fit in bufferViews[" + std::to_string(view) + "] (" +
           std::to_string(v.byteLength) + " bytes)";
    return nullptr;
  }
  return data.data() + v.byteOffset + offset;
}

}  // namespace

std::optional<std::vector<float>> readFloats(const tinygltf::Model& model, int index, int components,
                                             std::string* why) {
  if (index < 0 || size_t(index) >= model.accessors.size()) {
    *why = "accessor " + std::to_string(index) + " does not exist";
    return std::nullopt;
  }
  const tinygltf::Accessor& a = model.accessors[size_t(index)];
  const int size = componentBytes(a.componentType);
  if (size == 0) {
    *why = "componentType " + std::to_string(a.componentType) + " is not one of glTF's";
    return std::nullopt;
  }
  if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) != components) {
    *why = "it has " + std::to_string(tinygltf::GetNumComponentsInType(uint32_t(a.type))) +
           " components, not the " + std::to_string(components) + " its use needs";
    return std::nullopt;
  }
  const size_t elementBytes = size_t(size) * size_t(components);
  std::vector<float> out;
  if (a.bufferView >= 0) {
    const tinygltf::BufferView& v =
        size_t(a.bufferView) < model.bufferViews.size() ? model.bufferViews[size_t(a.bufferView)] : tinygltf::BufferView{};
    const size_t stride = v.byteStride ? v.byteStride : elementBytes;
    const uint8_t* at = viewData(model, a.bufferView, a.byteOffset, a.count, stride, elementBytes, why);
    if (!at) return std::nullopt;
    out.resize(a.count * size_t(components));
    float* o = out.data();
    if (out.empty()) {
      // No elements: nothing to copy (memcpy may not be given out.data()'s null).
    } else if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && stride == elementBytes) {
      std::memcpy(o, at, out.size() * 4);
    } else {
      for (size_t i = 0; i < a.count; ++i, at += stride)
        for (int c = 0; c < components; ++c) *o++ = component(at + c * size, a.componentType, a.normalized);
    }
  } else {
    // No bufferView: zeros (3.6.2.3), which a sparse accessor then fills in. The count is
    // still bounded: a zero-filled accessor costs memory however small the file.
    if (!a.sparse.isSparse || a.count > (size_t(1) << 26)) {
      *why = "it has no bufferView" + std::string(a.sparse.isSparse ? " and more than 2^26 elements" : "");
      return std::nullopt;
    }
    out.assign(a.count * size_t(components), 0.0f);
  }
  if (a.sparse.isSparse) {
    const size_t count = size_t(std::max(a.sparse.count, 0));
    const int indexSize = componentBytes(a.sparse.indices.componentType);
    if (indexSize == 0 || a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) {
      *why = "its sparse indices are not unsigned integers";
      return std::nullopt;
    }
    const uint8_t* indices = viewData(model, a.sparse.indices.bufferView, size_t(std::max(a.sparse.indices.byteOffset, 0)),
                                      count, size_t(indexSize), size_t(indexSize), why);
    const uint8_t* values = indices ? viewData(model, a.sparse.values.bufferView, size_t(std::max(a.sparse.values.byteOffset, 0)),
                                               count, elementBytes, elementBytes, why)
                                    : nullptr;
    if (!values) {
      *why = "its sparse part: " + *why;
      return std::nullopt;
    }
    for (size_t i = 0; i < count; ++i) {
      const uint32_t target = unsignedComponent(indices + i * size_t(indexSize), a.sparse.indices.componentType);
      if (target >= a.count) {
        *why = "sparse index " + std::to_string(target) + " is past its " + std::to_string(a.count) + " elements";
        return std::nullopt;
      }
      for (int c = 0; c < components; ++c)
        out[size_t(target) * size_t(components) + size_t(c)] =
            component(values + i * elementBytes + size_t(c * size), a.componentType, a.normalized);
    }
  }
  return out;
}

std::optional<std::vector<uint32_t>> readIndices(const tinygltf::Model& model, int index, size_t vertexCount,
                                                 std::string* why) {
  if (index < 0 || size_t(index) >= model.accessors.size()) {
    *why = "accessor " + std::to_string(index) + " does not exist";
    return std::nullopt;
  }
  const tinygltf::Accessor& a = model.accessors[size_t(index)];
  const int t = a.componentType;
  if (a.type != TINYGLTF_TYPE_SCALAR ||
      (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) || a.sparse.isSparse || a.bufferView < 0) {
    *why = "indices are a SCALAR accessor of unsigned bytes, shorts or ints in a bufferView";
    return std::nullopt;
  }
  const size_t size = size_t(componentBytes(t));
  const tinygltf::BufferView* v =
      size_t(a.bufferView) < model.bufferViews.size() ? &model.bufferViews[size_t(a.bufferView)] : nullptr;
  const size_t stride = v && v->byteStride ? v->byteStride : size;
  const uint8_t* at = viewData(model, a.bufferView, a.byteOffset, a.count, stride, size, why);
  if (!at) return std::nullopt;
  std::vector<uint32_t> out(a.count);
  for (size_t i = 0; i < a.count; ++i, at += stride) {
    out[i] = unsignedComponent(at, t);
    if (out[i] >= vertexCount) {
      *why = "index " + std::to_string(out[i]) + " (element " + std::to_string(i) + ") is past the " +
             std::to_string(vertexCount) + " vertices";
      return std::nullopt;
    }
  }
  return out;
}

}  // namespace x3d::detail::gltf
