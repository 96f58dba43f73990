#include "image/icc.h"

#include <lcms2.h>
#include <stb_image.h>  // stbi_zlib_decode_malloc (the implementation is in png.cpp)

#include <cstring>
#include <string>

namespace image {
namespace {

uint32_t bigEndian32(const uint8_t* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

// PNG: the iCCP chunk holds a name, a 0 byte, the compression method (0) and zlib data. An
// sRGB chunk says the data is sRGB whatever else is there.
std::vector<uint8_t> pngProfile(std::span<const uint8_t> f) {
  size_t at = 8;
  std::vector<uint8_t> profile;
  while (at + 12 <= f.size()) {
    uint32_t length = bigEndian32(&f[at]);
    if (length > f.size() - at - 12) break;
    std::string type(reinterpret_cast<const char*>(&f[at + 4]), 4);
    const uint8_t* data = &f[at + 8];
    if (type == "sRGB") return {};
    if (type == "iCCP") {
      const uint8_t* nameEnd = static_cast<const uint8_t*>(std::memchr(data, 0, length));
      if (nameEnd && size_t(nameEnd - data) + 2 <= length && nameEnd[1] == 0) {
        int inflated = 0;
        const char* zlib = reinterpret_cast<const char*>(nameEnd + 2);
        int zlibLength = int(length - (nameEnd + 2 - data));
        if (char* out = stbi_zlib_decode_malloc(zlib, zlibLength, &inflated)) {
          profile.assign(out, out + inflated);
          stbi_image_free(out);
        }
      }
    }
    if (type == "IDAT" || type == "IEND") break;  // iCCP and sRGB come before the image data
    at += 12 + length;
  }
  return profile;
}

// JPEG: APP2 segments "ICC_PROFILE\0" + sequence number + count + a piece of the profile.
std::vector<uint8_t> jpegProfile(std::span<const uint8_t> f) {
  std::vector<uint8_t> profile;
  size_t at = 2;
  while (at + 4 <= f.size() && f[at] == 0xFF) {
    uint8_t marker = f[at + 1];
    if (marker == 0xDA || marker == 0xD9) break;  // start of scan, end of image
    size_t length = size_t(f[at + 2]) << 8 | f[at + 3];
    if (length < 2 || at + 2 + length > f.size()) break;
    const uint8_t* data = &f[at + 4];
    if (marker == 0xE2 && length >= 16 && std::memcmp(data, "ICC_PROFILE", 12) == 0)
      profile.insert(profile.end(), data + 14, data + length - 2);
    at += 2 + length;
  }
  return profile;
}

}  // namespace

std::vector<uint8_t> embeddedIccProfile(std::span<const uint8_t> file) {
  static const uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (file.size() > 8 && std::memcmp(file.data(), kPng, 8) == 0) return pngProfile(file);
  if (file.size() > 4 && file[0] == 0xFF && file[1] == 0xD8) return jpegProfile(file);
  return {};
}

bool convertToSrgb(const std::vector<uint8_t>& profileBytes, std::vector<uint8_t>& rgba) {
  if (profileBytes.empty()) return false;
  cmsHPROFILE source = cmsOpenProfileFromMem(profileBytes.data(),
                                             static_cast<cmsUInt32Number>(profileBytes.size()));
  if (!source) return false;
  bool converted = false;
  if (cmsGetColorSpace(source) == cmsSigRgbData) {
    cmsHPROFILE srgb = cmsCreate_sRGBProfile();
    cmsHTRANSFORM transform = cmsCreateTransform(source, TYPE_RGBA_8, srgb, TYPE_RGBA_8,
                                                 INTENT_PERCEPTUAL, cmsFLAGS_COPY_ALPHA);
    if (transform) {
      cmsDoTransform(transform, rgba.data(), rgba.data(),
                     static_cast<cmsUInt32Number>(rgba.size() / 4));
      cmsDeleteTransform(transform);
      converted = true;
    }
    cmsCloseProfile(srgb);
  }
  cmsCloseProfile(source);
  return converted;
}

}  // namespace image
