#include "x3d/fields.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "base/huge_pages.h"
#include "base/parallel.h"
#include "x3d/bit_count.h"

namespace x3d {
namespace {

// X3D's separators, white space and commas, as a table: the number lists of a big mesh are
// tens of megabytes, and these loops run once per character.
struct SeparatorTable {
  bool is[256] = {};
  constexpr SeparatorTable() {
    for (char c : {' ', ',', '\t', '\n', '\r'}) is[static_cast<unsigned char>(c)] = true;
  }
};
constexpr SeparatorTable kSeparators;
inline bool separator(char c) { return kSeparators.is[static_cast<unsigned char>(c)]; }

// Reads white-space/comma separated tokens one at a time.
struct Tokens {
  std::string_view text;
  size_t pos = 0;

  bool next(std::string_view& token) {
    while (pos < text.size() && separator(text[pos])) ++pos;
    if (pos == text.size()) return false;
    size_t start = pos;
    while (pos < text.size() && !separator(text[pos])) ++pos;
    token = text.substr(start, pos - start);
    return true;
  }
  // Past the token that starts at pos (after a fast path declined it).
  std::string_view rest() {
    size_t start = pos;
    while (pos < text.size() && !separator(text[pos])) ++pos;
    return text.substr(start, pos - start);
  }
  // Skips separators; false at the end of the text.
  bool skip() {
    while (pos < text.size() && separator(text[pos])) ++pos;
    return pos < text.size();
  }
};

// One bit (the high bit of each byte) per separator among 8 bytes of text, exact: x ^ pattern
// has a zero byte where x matches, and ~((y & 0x7f..) + 0x7f.. | y | 0x7f..) flags exactly
// the zero bytes of y, with no carries between bytes.
uint64_t separatorBits(uint64_t x) {
  constexpr uint64_t kOnes = 0x0101010101010101ull, kLow7 = 0x7f7f7f7f7f7f7f7full;
  auto zeroBytes = [](uint64_t y) { return ~(((y & kLow7) + kLow7) | y | kLow7); };
  return zeroBytes(x ^ (kOnes * ' ')) | zeroBytes(x ^ (kOnes * ',')) |
         zeroBytes(x ^ (kOnes * '\t')) | zeroBytes(x ^ (kOnes * '\n')) |
         zeroBytes(x ^ (kOnes * '\r'));
}

// How many tokens `text` holds: one cheap pass, so that a field of millions of numbers is
// allocated once at its exact size (no growth, no copy, no slack). A token starts wherever a
// non-separator follows a separator (or the start); 16 bytes at a time with SSE2 (every x86-64
// has it), else 8 at a time in a 64-bit word.
size_t countTokens(std::string_view text) {
  constexpr uint64_t kHigh = 0x8080808080808080ull;
  size_t count = 0, i = 0;
  uint64_t previousSeparator = 0x80;  // the byte before the text counts as a separator
#if defined(__SSE2__)
  {
    const __m128i space = _mm_set1_epi8(' '), comma = _mm_set1_epi8(','),
                  tab = _mm_set1_epi8('\t'), newline = _mm_set1_epi8('\n'),
                  ret = _mm_set1_epi8('\r');
    unsigned previous = 1;  // bit 0: whether the byte before this block is a separator
    for (; i + 16 <= text.size(); i += 16) {
      const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(text.data() + i));
      const __m128i sep = _mm_or_si128(
          _mm_or_si128(_mm_cmpeq_epi8(x, space), _mm_cmpeq_epi8(x, comma)),
          _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(x, tab), _mm_cmpeq_epi8(x, newline)),
                       _mm_cmpeq_epi8(x, ret)));
      const unsigned bits = static_cast<unsigned>(_mm_movemask_epi8(sep));  // 1: separator
      const unsigned starts = ~bits & ((bits << 1) | previous) & 0xffffu;
      count += detail::countBits16(starts);
      previous = bits >> 15;
    }
    previousSeparator = previous ? 0x80 : 0;
  }
#endif
  for (; i + 8 <= text.size(); i += 8) {
    uint64_t word;
    std::memcpy(&word, text.data() + i, 8);
    if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap64(word);
    const uint64_t sep = separatorBits(word);
    // Each byte's predecessor: this word shifted by one byte, the last word's top byte first.
    const uint64_t before = (sep << 8) | previousSeparator;
    // The flags are the bytes' high bits: the multiply sums the eight 0/1 bytes into the top one
    // (std::popcount is a library call without a popcnt instruction in the target).
    count += static_cast<size_t>((((~sep & before & kHigh) >> 7) * 0x0101010101010101ull) >> 56);
    previousSeparator = sep >> 56;
  }
  bool previous = previousSeparator != 0;
  for (; i < text.size(); ++i) {
    bool s = separator(text[i]);
    count += previous & !s;
    previous = s;
  }
  return count;
}

// The common case of an MFInt32 token, an optional '-' and up to 9 decimal digits, read in
// place without from_chars' generality: at tokens.pos (a token's first character); on success
// pos is left after the token. False (hex, '+', overflow...) leaves pos for toNumber.
bool plainDecimalAt(Tokens& tokens, int32_t& out) {
  const char* begin = tokens.text.data() + tokens.pos;
  const char* end = tokens.text.data() + tokens.text.size();
  const char* p = begin;
  bool negative = *p == '-';
  p += negative;
  const char* digits = p;
  int64_t value = 0;
  while (p < end && p - digits < 10) {
    unsigned digit = static_cast<unsigned char>(*p) - '0';
    if (digit > 9) break;
    value = value * 10 + digit;
    ++p;
  }
  if (p == digits || p - digits > 9 || (p < end && !separator(*p))) return false;
  out = static_cast<int32_t>(negative ? -value : value);
  tokens.pos = static_cast<size_t>(p - tokens.text.data());
  return true;
}

// A float token such as -0.25, 12.5e-3 or 3, read exactly as from_chars would read it (the
// nearest float) but faster. When the decimal digits make an integer m below 2^24 and the power
// of ten k is within +-10, both m and 10^|k| are exact floats, so the one IEEE division or
// multiplication is correctly rounded: the same float from_chars gives. (Clinger's fast path;
// the coordinates of real meshes have 6 or 7 digits.) Anything else, including a token that
// does not end at a separator, returns false with pos unchanged, for from_chars.
bool plainFloatAt(Tokens& tokens, float& out) {
  static constexpr float kPowers[] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f,
                                      1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
  const char* p = tokens.text.data() + tokens.pos;
  const char* end = tokens.text.data() + tokens.text.size();
  bool negative = *p == '-';
  p += negative || *p == '+';
  uint64_t m = 0;
  int digits = 0, fraction = 0;
  auto digit = [&](unsigned& d) {
    return p < end && (d = static_cast<unsigned char>(*p) - '0') <= 9;
  };
  unsigned d;
  for (; digit(d); ++p) m = m * 10 + d, ++digits;
  if (p < end && *p == '.')
    for (++p; digit(d); ++p) m = m * 10 + d, ++digits, ++fraction;
  if (digits == 0 || digits > 18) return false;
  int exponent = 0;
  if (p < end && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negativeExponent = p < end && *p == '-';
    p += p < end && (*p == '-' || *p == '+');
    int exponentDigits = 0;
    for (; digit(d) && exponentDigits < 4; ++p) exponent = exponent * 10 + int(d), ++exponentDigits;
    if (exponentDigits == 0 || exponentDigits == 4) return false;
    if (negativeExponent) exponent = -exponent;
  }
  if (p < end && !separator(*p)) return false;
  const int k = exponent - fraction;
  if (m >= (uint64_t(1) << 24) || k < -10 || k > 10) return false;
  float value = static_cast<float>(m);
  value = k < 0 ? value / kPowers[-k] : value * kPowers[k];
  out = negative ? -value : value;
  tokens.pos = static_cast<size_t>(p - tokens.text.data());
  return true;
}

std::string quoted(std::string_view token) {
  constexpr size_t kMax = 24;
  return "'" + std::string(token.substr(0, kMax)) + (token.size() > kMax ? "...'" : "'");
}

// from_chars rejects a leading '+', which X3D allows.
std::string_view withoutPlus(std::string_view t) {
  return (t.size() > 1 && t[0] == '+') ? t.substr(1) : t;
}

template <class T>
bool toNumber(std::string_view token, T& out) {
  token = withoutPlus(token);
  const char* end = token.data() + token.size();
  if constexpr (std::is_integral_v<T>) {
    int base = 10;
    bool negative = false;
    std::string_view digits = token;
    if (!digits.empty() && digits[0] == '-') negative = true, digits.remove_prefix(1);
    if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
      base = 16;
      digits.remove_prefix(2);
      // Parsed unsigned so 0xFFFFFFFF (a common way to write -1's bits) is not an overflow;
      // anything wider than 32 bits is out of range rather than silently truncated.
      uint64_t value = 0;
      auto [p, ec] = std::from_chars(digits.data(), end, value, base);
      if (ec != std::errc() || p != end || value > 0xFFFFFFFFull) return false;
      int64_t v = negative ? -static_cast<int64_t>(value) : static_cast<int64_t>(value);
      if (v > std::numeric_limits<T>::max()) v = static_cast<T>(static_cast<uint32_t>(v));
      if (v < std::numeric_limits<T>::min()) return false;
      out = static_cast<T>(v);
      return true;
    }
    auto [p, ec] = std::from_chars(token.data(), end, out, base);
    return ec == std::errc() && p == end;
  } else {
    // nan and inf parse, but no X3D float field can use them.
    auto [p, ec] = std::from_chars(token.data(), end, out);
    return ec == std::errc() && p == end && std::isfinite(out);
  }
}

// Reads every token of `piece` as a float into out[0...]; the first bad token's message.
std::string floatsInto(std::string_view piece, float* out) {
  Tokens tokens{piece};
  while (tokens.skip()) {
    if (plainFloatAt(tokens, *out)) {
      ++out;
      continue;
    }
    std::string_view token = tokens.rest();
    if (!toNumber(token, *out++)) return "expected a finite number, got " + quoted(token);
  }
  return {};
}

// Parses every token of `text` as a number into `values` (empty before).
template <class T>
std::string numbers(std::string_view text, std::vector<T>& values) {
  const size_t count = countTokens(text);
  reserveHuge(values, count);
  if constexpr (std::is_same_v<T, float>) {
    values.resize(count);
    return floatsInto(text, values.data());
  } else {
    Tokens tokens{text};
    while (tokens.skip()) {
      T value{};
      std::string_view token = tokens.rest();
      if (!toNumber(token, value)) return "expected a finite number, got " + quoted(token);
      values.push_back(value);
    }
    return {};
  }
}

// Fixed-size values (SFVec3f etc.): exactly N numbers.
template <int N>
std::string fixed(std::string_view text, float* out) {
  std::vector<float> values;
  if (auto err = numbers(text, values); !err.empty()) return err;
  if (values.size() != N)
    return "expected " + std::to_string(N) + " numbers, got " + std::to_string(values.size());
  std::copy(values.begin(), values.end(), out);
  return {};
}

// Texts at least this long (a big mesh's coordinates and indices) are read in pieces, in
// parallel: a piece per core, each ending at a separator so that no token is cut. Shorter ones
// take a few milliseconds on this thread, while the device starts on the other core (a
// 1.3 MB list of coelho's read in two pieces then took twice as long).
constexpr size_t kParallelText = size_t(4) << 20;

std::vector<std::string_view> piecesOf(std::string_view text) {
  const unsigned count = text.size() >= kParallelText ? parallelPieces() : 1;
  std::vector<std::string_view> pieces;
  size_t start = 0;
  for (unsigned i = 1; i <= count; ++i) {
    size_t cut = i == count ? text.size() : std::max(start, text.size() / count * i);
    while (cut < text.size() && !separator(text[cut])) ++cut;
    pieces.push_back(text.substr(start, cut - start));
    start = cut;
  }
  return pieces;
}

// The tokens of each piece, and where each piece's values start: offsets[i], offsets.back() in
// all.
std::vector<size_t> pieceOffsets(const std::vector<std::string_view>& pieces) {
  std::vector<size_t> offsets(pieces.size() + 1, 0);
  runPieces(static_cast<unsigned>(pieces.size()),
            [&](unsigned i) { offsets[i + 1] = countTokens(pieces[i]); });
  for (size_t i = 1; i < offsets.size(); ++i) offsets[i] += offsets[i - 1];
  return offsets;
}

// MF vectors: a multiple of N numbers, read straight into the vectors' floats.
template <int N, class Vec>
std::string tuples(std::string_view text, std::vector<Vec>& out) {
  static_assert(sizeof(Vec) == N * sizeof(float));
  const std::vector<std::string_view> pieces = piecesOf(text);
  const std::vector<size_t> offsets = pieceOffsets(pieces);
  const size_t count = offsets.back();
  std::vector<Vec> result;
  reserveHuge(result, (count + N - 1) / N);
  result.resize((count + N - 1) / N);
  float* values = result.empty() ? nullptr : &result[0][0];
  std::vector<std::string> errors(pieces.size());
  runPieces(static_cast<unsigned>(pieces.size()),
            [&](unsigned i) { errors[i] = floatsInto(pieces[i], values + offsets[i]); });
  for (const std::string& error : errors)
    if (!error.empty()) return error;
  if (count % N != 0)
    return "expected a multiple of " + std::to_string(N) + " numbers, got " +
           std::to_string(count);
  out = std::move(result);
  return {};
}

// One piece of an MFInt32 into out[0...]: a bad token becomes kBadInt32, counted in *bad, the
// first one quoted in *first.
void integersInto(std::string_view piece, int32_t* out, size_t* bad, std::string* first) {
  Tokens tokens{piece};
  while (tokens.skip()) {
    if (plainDecimalAt(tokens, *out)) {
      ++out;
      continue;
    }
    std::string_view token = tokens.rest();
    if (!toNumber(token, *out)) {
      if (!(*bad)++) *first = quoted(token);
      *out = kBadInt32;
    }
    ++out;
  }
}

}  // namespace

std::string parseField(std::string_view text, bool& out) {
  Tokens tokens{text};
  std::string_view token, extra;
  if (!tokens.next(token)) return "expected TRUE or FALSE, got nothing";
  if (tokens.next(extra)) return "expected one value, got more";
  if (token == "TRUE" || token == "true") return out = true, std::string{};
  if (token == "FALSE" || token == "false") return out = false, std::string{};
  return "expected TRUE or FALSE, got " + quoted(token);
}

std::string parseBools(std::string_view text, std::vector<int32_t>& out) {
  std::vector<int32_t> values;
  Tokens tokens{text};
  for (std::string_view token; tokens.next(token);) {
    if (token == "TRUE" || token == "true") values.push_back(1);
    else if (token == "FALSE" || token == "false") values.push_back(0);
    else return "expected TRUE or FALSE, got " + quoted(token);
  }
  out = std::move(values);
  return {};
}

std::string parseImage(std::string_view text, std::vector<int32_t>& out) {
  std::vector<int32_t> values;
  Tokens tokens{text};
  for (std::string_view token; tokens.next(token);) {
    // Pixels are unsigned 32-bit numbers (0xFF0000FF, 4278190335): read wider, kept as bits.
    int64_t value = 0;
    if (!toNumber(token, value) || value < std::numeric_limits<int32_t>::min() || value > 0xFFFFFFFFll)
      return "expected an integer of at most 32 bits, got " + quoted(token);
    values.push_back(static_cast<int32_t>(static_cast<uint32_t>(value)));
  }
  out = std::move(values);
  return {};
}

std::string parseField(std::string_view text, float& out) {
  std::vector<float> values;
  if (auto err = numbers(text, values); !err.empty()) return err;
  if (values.size() != 1) return "expected one number, got " + std::to_string(values.size());
  out = values[0];
  return {};
}

// SFTime is a double: seconds since 1970 need more than a float's 24 bits.
std::string parseField(std::string_view text, double& out) {
  std::vector<double> values;
  if (auto err = numbers(text, values); !err.empty()) return err;
  if (values.size() != 1) return "expected one number, got " + std::to_string(values.size());
  out = values[0];
  return {};
}

std::string parseField(std::string_view text, int32_t& out) {
  std::vector<int32_t> values;
  if (auto err = numbers(text, values); !err.empty()) return err;
  if (values.size() != 1) return "expected one integer, got " + std::to_string(values.size());
  out = values[0];
  return {};
}

std::string parseField(std::string_view text, glm::vec2& out) { return fixed<2>(text, &out.x); }
std::string parseField(std::string_view text, glm::vec3& out) { return fixed<3>(text, &out.x); }
std::string parseField(std::string_view text, glm::vec4& out) { return fixed<4>(text, &out.x); }

std::string parseField(std::string_view text, std::vector<float>& out) {
  std::vector<float> values;
  if (auto err = numbers(text, values); !err.empty()) return err;
  out = std::move(values);
  return {};
}

// One bad number must not cost the whole field (an index list of a million faces): it becomes
// kBadInt32, which no index or count accepts, so only the faces that use it are dropped.
std::string parseField(std::string_view text, std::vector<int32_t>& out) {
  const std::vector<std::string_view> pieces = piecesOf(text);
  const std::vector<size_t> offsets = pieceOffsets(pieces);
  std::vector<int32_t> values;
  reserveHuge(values, offsets.back());
  values.resize(offsets.back());
  std::vector<size_t> bads(pieces.size(), 0);
  std::vector<std::string> firsts(pieces.size());
  runPieces(static_cast<unsigned>(pieces.size()), [&](unsigned i) {
    integersInto(pieces[i], values.data() + offsets[i], &bads[i], &firsts[i]);
  });
  size_t bad = 0;
  std::string first;
  for (size_t i = 0; i < pieces.size(); ++i) {
    if (!bad && bads[i]) first = firsts[i];
    bad += bads[i];
  }
  out = std::move(values);
  if (!bad) return {};
  return std::string(kValueKept) + std::to_string(bad) +
         " value(s) not a 32-bit integer (the first " + first +
         "); the faces or items using them are dropped";
}

std::string parseField(std::string_view text, std::vector<glm::vec2>& out) {
  return tuples<2>(text, out);
}
std::string parseField(std::string_view text, std::vector<glm::vec3>& out) {
  return tuples<3>(text, out);
}
std::string parseField(std::string_view text, std::vector<glm::vec4>& out) {
  return tuples<4>(text, out);
}

// SFString in an XML attribute is the attribute text itself, not quoted (19776-1, 5.3.13).
std::string parseField(std::string_view text, std::string& out) {
  out = std::string(text);
  return "";
}

std::string parseField(std::string_view text, std::vector<std::string>& out) {
  std::vector<std::string> items;
  size_t i = 0;
  auto skipSpace = [&] { while (i < text.size() && separator(text[i])) ++i; };
  skipSpace();
  if (i < text.size() && text[i] != '"') {  // a single unquoted string, as browsers accept
    size_t end = text.find_last_not_of(" \t\r\n");
    out = {std::string(text.substr(i, end - i + 1))};
    return {};
  }
  while (i < text.size()) {
    if (text[i] != '"') return "expected a quoted string, got " + quoted(text.substr(i));
    std::string item;
    for (++i; i < text.size() && text[i] != '"'; ++i) {
      if (text[i] == '\\' && i + 1 < text.size()) ++i;  // \" and \\ escapes
      item += text[i];
    }
    if (i == text.size()) return "unterminated quoted string";
    ++i;
    items.push_back(std::move(item));
    skipSpace();
  }
  out = std::move(items);
  return {};
}

}  // namespace x3d
