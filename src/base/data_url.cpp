// Base64 is written here rather than taken from a library: it is a few lines, and the Debian
// libraries that have it (OpenSSL, GLib) would be a large dependency for them.
#include "base/data_url.h"

#include <array>

namespace base {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

constexpr std::array<int8_t, 256> decodingTable() {
  std::array<int8_t, 256> table{};
  for (int8_t& v : table) v = -1;
  for (int i = 0; i < 64; ++i) table[uint8_t(kAlphabet[i])] = int8_t(i);
  table[uint8_t('-')] = 62;  // the url-safe alphabet too (RFC 4648 5)
  table[uint8_t('_')] = 63;
  return table;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if ((c | 0x20) >= 'a' && (c | 0x20) <= 'f') return (c | 0x20) - 'a' + 10;
  return -1;
}

bool endsWithBase64(std::string_view header) {
  constexpr std::string_view kSuffix = ";base64";
  if (header.size() < kSuffix.size()) return false;
  std::string_view tail = header.substr(header.size() - kSuffix.size());
  for (size_t i = 0; i < kSuffix.size(); ++i)
    if ((tail[i] | 0x20) != kSuffix[i]) return false;
  return true;
}

}  // namespace

std::optional<std::vector<uint8_t>> decodeDataUrl(std::string_view url, std::string* mediaType,
                                                  std::string* why) {
  auto fail = [&](const char* message) -> std::optional<std::vector<uint8_t>> {
    if (why) *why = message;
    return std::nullopt;
  };
  if (!isDataUrl(url)) return fail("not a data: url");
  const size_t comma = url.find(',');
  if (comma == std::string_view::npos) return fail("a data: url without the ',' before its data");
  std::string_view header = url.substr(5, comma - 5);
  std::string_view data = url.substr(comma + 1);
  const bool base64 = endsWithBase64(header);
  if (base64) header.remove_suffix(7);
  if (mediaType) *mediaType = std::string(header.substr(0, header.find(';')));
  std::vector<uint8_t> out;
  if (!base64) {  // percent-encoded
    out.reserve(data.size());
    for (size_t i = 0; i < data.size(); ++i) {
      if (data[i] != '%') {
        out.push_back(uint8_t(data[i]));
        continue;
      }
      int high = i + 2 < data.size() ? hexDigit(data[i + 1]) : -1;
      int low = high >= 0 ? hexDigit(data[i + 2]) : -1;
      if (low < 0) return fail("a data: url with a broken %-escape");
      out.push_back(uint8_t(high << 4 | low));
      i += 2;
    }
    return out;
  }
  static constexpr std::array<int8_t, 256> kTable = decodingTable();
  out.reserve(data.size() / 4 * 3);
  uint32_t bits = 0;
  int count = 0;
  bool padded = false;
  for (char c : data) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;  // wrapped lines
    if (c == '=') {
      padded = true;
      continue;
    }
    int8_t v = kTable[uint8_t(c)];
    if (v < 0 || padded) return fail("a data: url whose base64 has a character outside the alphabet");
    bits = bits << 6 | uint32_t(v);
    if (++count == 4) {
      out.push_back(uint8_t(bits >> 16));
      out.push_back(uint8_t(bits >> 8));
      out.push_back(uint8_t(bits));
      bits = 0;
      count = 0;
    }
  }
  if (count == 1) return fail("a data: url whose base64 is cut short");
  if (count == 2) out.push_back(uint8_t(bits >> 4));
  if (count == 3) {
    out.push_back(uint8_t(bits >> 10));
    out.push_back(uint8_t(bits >> 2));
  }
  return out;
}

std::string encodeDataUrl(std::string_view mediaType, const uint8_t* bytes, size_t size) {
  std::string out = "data:" + std::string(mediaType) + ";base64,";
  out.reserve(out.size() + (size + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];
    for (int shift = 18; shift >= 0; shift -= 6) out += kAlphabet[(v >> shift) & 63];
  }
  if (size - i == 1) {
    uint32_t v = uint32_t(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (size - i == 2) {
    uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

}  // namespace base
