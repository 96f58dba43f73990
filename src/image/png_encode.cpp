#include "image/png_encode.h"

#include "base/parallel.h"
#include "image/deflate_runs.h"

#include <zlib.h>  // crc32 and adler32

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace image {
namespace {

void put32(std::vector<uint8_t>& out, uint32_t v) {
  const uint8_t bytes[4] = {uint8_t(v >> 24), uint8_t(v >> 16), uint8_t(v >> 8), uint8_t(v)};
  out.insert(out.end(), bytes, bytes + 4);
}

// Appends a chunk: length, type, data, and the CRC of type and data.
void putChunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t size) {
  put32(out, uint32_t(size));
  const size_t typeAt = out.size();
  out.insert(out.end(), type, type + 4);
  if (size) out.insert(out.end(), data, data + size);
  uLong crc = crc32(0L, out.data() + typeAt, uInt(4 + size));
  put32(out, uint32_t(crc));
}

uint8_t paeth(int a, int b, int c) {
  int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return uint8_t(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

// The pixels as the PNG stores them: RGB, or RGBA when the picture has alpha.
struct Samples {
  const uint8_t* data;
  size_t stride;  // bytes per row
  size_t bpp;     // bytes per pixel: 3 or 4
};

// Row y filtered into `out` (1 + stride bytes: the filter type, then the bytes).
void filterRow(const Samples& px, uint32_t y, int filter, uint8_t* out) {
  const size_t stride = px.stride, bpp = px.bpp;
  const uint8_t* row = px.data + y * stride;
  const uint8_t* up = y > 0 ? row - stride : nullptr;
  out[0] = uint8_t(filter);
  uint8_t* dst = out + 1;
  switch (filter) {
    case 1:
      for (size_t i = 0; i < stride; ++i) dst[i] = uint8_t(row[i] - (i >= bpp ? row[i - bpp] : 0));
      break;
    case 2:
      if (up)
        for (size_t i = 0; i < stride; ++i) dst[i] = uint8_t(row[i] - up[i]);
      else
        std::memcpy(dst, row, stride);
      break;
    case 4:
      for (size_t i = 0; i < stride; ++i) {
        int a = i >= bpp ? row[i - bpp] : 0, b = up ? up[i] : 0, c = up && i >= bpp ? up[i - bpp] : 0;
        dst[i] = uint8_t(row[i] - paeth(a, b, c));
      }
      break;
    default:
      out[0] = 0;
      std::memcpy(dst, row, stride);
  }
}

// Rows [begin, end) filtered and deflated; the last strip finishes the stream, the others end
// byte-aligned and not final, so the strips concatenate. Returns the adler32 of the filtered
// bytes, for combining.
uLong deflateStrip(const Samples& px, uint32_t begin, uint32_t end, bool last,
                   const PngEncodeOptions& o, std::vector<uint8_t>& out) {
  const size_t rowBytes = px.stride + 1;
  std::vector<uint8_t> filtered(rowBytes * (end - begin));
  for (uint32_t y = begin; y < end; ++y) filterRow(px, y, o.filter, filtered.data() + (y - begin) * rowBytes);
  uLong adler = adler32(1L, filtered.data(), uInt(filtered.size()));
  deflateRuns(filtered.data(), filtered.size(), last, out);
  return adler;
}

}  // namespace

std::vector<uint8_t> encodePng(const Image& img, const PngEncodeOptions& o) {
  const bool alpha = !img.alpha.empty();
  std::vector<uint8_t> rgba;  // RGB and alpha interleaved, for a picture with alpha
  if (alpha) {
    rgba.resize(size_t(img.width) * img.height * 4);
    for (size_t i = 0, n = size_t(img.width) * img.height; i < n; ++i) {
      std::memcpy(&rgba[i * 4], &img.rgb[i * 3], 3);
      rgba[i * 4 + 3] = img.alpha[i];
    }
  }
  const Samples px{alpha ? rgba.data() : img.rgb.data(), size_t(img.width) * (alpha ? 4 : 3), alpha ? 4u : 3u};
  const size_t rowBytes = px.stride + 1;
  const size_t rawBytes = rowBytes * img.height;
  // A strip per thread, none smaller than about 256 KiB: a small picture is one strip.
  unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = unsigned(std::clamp<size_t>(std::min<size_t>(threads, rawBytes / (256 << 10)), 1,
                                        std::max<uint32_t>(img.height, 1)));
  std::vector<std::vector<uint8_t>> strips(threads);
  std::vector<uLong> adlers(threads);
  std::vector<uint32_t> first(threads + 1);
  for (unsigned s = 0; s <= threads; ++s) first[s] = uint32_t(uint64_t(img.height) * s / threads);
  auto run = [&](unsigned s) {
    adlers[s] = deflateStrip(px, first[s], first[s + 1], s + 1 == threads, o, strips[s]);
  };
  // A strip per thread; each keeps its own failure (base/parallel.h), so no two threads
  // write the same exception_ptr.
  runPieces(threads, run);
  uLong adler = adlers[0];
  for (unsigned s = 1; s < threads; ++s) {
    size_t length = rowBytes * (first[s + 1] - first[s]);
    adler = adler32_combine(adler, adlers[s], z_off_t(length));
  }

  size_t compressed = 2 + 4;
  for (const auto& strip : strips) compressed += strip.size();
  const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> png(signature, signature + 8);
  png.reserve(compressed + 64);
  const uint8_t header[13] = {uint8_t(img.width >> 24),  uint8_t(img.width >> 16),  uint8_t(img.width >> 8),
                              uint8_t(img.width),        uint8_t(img.height >> 24), uint8_t(img.height >> 16),
                              uint8_t(img.height >> 8),  uint8_t(img.height),
                              8, uint8_t(alpha ? 6 : 2), 0, 0, 0};  // 8 bits, RGB(A), deflate, adaptive filters, no interlace
  putChunk(png, "IHDR", header, sizeof header);
  // The IDAT chunk is put together in place: the strips are its data's bulk.
  put32(png, uint32_t(compressed));
  const size_t typeAt = png.size();
  png.insert(png.end(), {'I', 'D', 'A', 'T'});
  png.push_back(0x78);  // deflate, 32 KiB window
  png.push_back(0x01);  // fastest, no dictionary; (0x78 * 256 + 0x01) % 31 == 0
  for (const auto& strip : strips) png.insert(png.end(), strip.begin(), strip.end());
  put32(png, uint32_t(adler));
  put32(png, uint32_t(crc32(0L, png.data() + typeAt, uInt(png.size() - typeAt))));
  putChunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace image
