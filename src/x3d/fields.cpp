#include "x3d/fields.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

namespace x3d {
namespace {

bool isSeparator(char c) { return c == ' ' || c == ',' || c == '\t' || c == '\n' || c == '\r'; }

// Reads white-space/comma separated tokens one at a time.
struct Tokens {
  std::string_view text;
  size_t pos = 0;

  bool next(std::string_view& token) {
    while (pos < text.size() && isSeparator(text[pos])) ++pos;
    if (pos == text.size()) return false;
    size_t start = pos;
    while (pos < text.size() && !isSeparator(text[pos])) ++pos;
    token = text.substr(start, pos - start);
    return true;
  }
};

// How many tokens `text` holds: one cheap pass, so that a field of millions of numbers is
// allocated once at its exact size (no growth, no copy, no slack).
size_t countTokens(std::string_view text) {
  size_t count = 0;
  bool inToken = false;
  for (char c : text) {
    bool separator = isSeparator(c);
    count += !separator && !inToken;
    inToken = !separator;
  }
  return count;
}

// The common case of an MFInt32 token, an optional '-' and up to 9 decimal digits, without
// from_chars' generality; nullopt sends anything else (hex, '+', overflow) to toNumber.
std::optional<int32_t> plainDecimal(std::string_view t) {
  size_t i = t.size() > 1 && t[0] == '-';
  if (t.size() - i == 0 || t.size() - i > 9) return std::nullopt;
  int32_t value = 0;
  for (size_t k = i; k < t.size(); ++k) {
    unsigned digit = static_cast<unsigned char>(t[k]) - '0';
    if (digit > 9) return std::nullopt;
    value = value * 10 + static_cast<int32_t>(digit);
  }
  return i ? -value : value;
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

// Parses every token of `text` as a number into `values`.
template <class T>
std::string numbers(std::string_view text, std::vector<T>& values) {
  values.reserve(values.size() + countTokens(text));
  Tokens tokens{text};
  std::string_view token;
  while (tokens.next(token)) {
    T value{};
    if (!toNumber(token, value)) return "expected a finite number, got " + quoted(token);
    values.push_back(value);
  }
  return {};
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

// MF vectors: a multiple of N numbers, read straight into the vectors' floats.
template <int N, class Vec>
std::string tuples(std::string_view text, std::vector<Vec>& out) {
  static_assert(sizeof(Vec) == N * sizeof(float));
  const size_t count = countTokens(text);
  std::vector<Vec> result((count + N - 1) / N);
  float* value = result.empty() ? nullptr : &result[0][0];
  Tokens tokens{text};
  std::string_view token;
  while (tokens.next(token))
    if (!toNumber(token, *value++)) return "expected a finite number, got " + quoted(token);
  if (count % N != 0)
    return "expected a multiple of " + std::to_string(N) + " numbers, got " +
           std::to_string(count);
  out = std::move(result);
  return {};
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
  std::vector<int32_t> values;
  values.reserve(countTokens(text));
  Tokens tokens{text};
  std::string_view token;
  size_t bad = 0;
  std::string first;
  while (tokens.next(token)) {
    if (std::optional<int32_t> plain = plainDecimal(token)) {
      values.push_back(*plain);
      continue;
    }
    int32_t value = 0;
    if (!toNumber(token, value)) {
      if (!bad++) first = quoted(token);
      value = kBadInt32;
    }
    values.push_back(value);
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
  auto skipSpace = [&] { while (i < text.size() && isSeparator(text[i])) ++i; };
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
