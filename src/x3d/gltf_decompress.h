// glTF's two compression extensions, undone before tinygltf reads the file: tinygltf 2.7 knows
// neither, and refuses such files outright (an accessor without a bufferView, a fallback
// buffer without data). So the JSON is rewritten into a plain glTF file:
// - KHR_draco_mesh_compression: each compressed primitive is decoded with Draco
//   (libdraco-dev) and its accessors get bufferViews into a new buffer of decoded data;
// - EXT_meshopt_compression: each compressed bufferView is decoded with meshoptimizer
//   (libmeshoptimizer-dev, with its filters) into the fallback buffer it names.
// The rewritten file names each decoded buffer by a uri of its own, which the front end's file
// callbacks answer from memory, so tinygltf and everything after it see an ordinary file.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace x3d::detail::gltf {

// The bytes of the buffer a uri names (a file beside the glTF file, through --root), or
// nullopt with `why` set.
using BufferReader = std::function<std::optional<std::vector<uint8_t>>(const std::string& uri, std::string* why)>;

// Decoded buffers, by the uri the rewritten file gives each.
using DecodedBuffers = std::map<std::string, std::vector<uint8_t>>;

// At most this much decoded data per file: a small file can claim gigabytes.
constexpr size_t kMaxDecodedBytes = size_t(256) << 20;

// Rewrites `file` (a .gltf file's JSON, or a whole .glb when `binary`) in place when it uses
// either extension: its compressed primitives and bufferViews decoded into `decoded`, the
// extensions gone.
// Other files are left as they are, at the cost of a substring search. false, with `error`
// ("JSON path: why"), when compressed data does not decode or does not match its accessors.
// A .glb whose chunks are malformed is left for tinygltf to refuse.
bool decompressFile(std::string& file, bool binary, const BufferReader& readBuffer, DecodedBuffers* decoded,
                    std::string* error);

}  // namespace x3d::detail::gltf
