// RFC 2397 data: urls ("data:image/png;base64,iVBOR..."), the one kind of url with no file
// behind it that vkx3d reads: X3D files embed textures this way, and the glTF front end hands
// the images inside a .glb to ImageTexture as data: urls.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace base {

inline bool isDataUrl(std::string_view url) {
  return url.size() >= 5 && (url[0] | 0x20) == 'd' && (url[1] | 0x20) == 'a' && (url[2] | 0x20) == 't' &&
         (url[3] | 0x20) == 'a' && url[4] == ':';
}

// The bytes a data: url holds (base64, or percent-encoded text without ";base64"), or nullopt
// with `why` set when it is malformed. `mediaType` (may be null) gets what precedes the data,
// "image/png" for example ("" when the url names none).
std::optional<std::vector<uint8_t>> decodeDataUrl(std::string_view url, std::string* mediaType,
                                                  std::string* why);

// The data: url of `bytes` as base64, for `mediaType`.
std::string encodeDataUrl(std::string_view mediaType, const uint8_t* bytes, size_t size);

}  // namespace base
