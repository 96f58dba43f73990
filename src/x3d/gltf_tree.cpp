#include "x3d/gltf_tree.h"

#include <cctype>

#include "x3d/number_text.h"

namespace x3d::detail::gltf {
namespace {

template <typename T>
std::string joined(const std::vector<T>& values) {
  std::string out;
  out.reserve(values.size() * 10);
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out += ' ';
    appendNumber(out, values[i]);
  }
  return out;
}

}  // namespace

std::string numbers(const std::vector<float>& values) { return joined(values); }
std::string numbers(const std::vector<double>& values) { return joined(values); }
std::string numbers(std::initializer_list<double> values) { return joined(std::vector<double>(values)); }

// X_ITE's sanitizeName (X3DParser.js), so that content written for X_ITE finds a glTF node
// by the DEF name X_ITE gives it: characters that may not be in an X3D name become '-', runs
// of white space, '_' and '-' one '-', and what may not start a name is dropped.
std::string sanitizedName(const std::string& name) {
  auto invalid = [](unsigned char c) {
    return c <= 0x20 || c == '"' || c == '#' || c == '\'' || c == ',' || c == '.' || c == '[' || c == '\\' ||
           c == ']' || c == '{' || c == '}' || c == 0x7f;
  };
  std::string out;
  for (unsigned char c : name) {
    const bool separator = invalid(c) || c == '_' || c == '-';
    if (separator) {
      if (!out.empty() && out.back() != '-') out += '-';
    } else {
      out += char(c);
    }
  }
  size_t start = 0;  // a name starts with neither a digit nor '+' or '-'
  while (start < out.size() && (std::isdigit(static_cast<unsigned char>(out[start])) || out[start] == '+' || out[start] == '-'))
    ++start;
  out.erase(0, start);
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

std::string TreeWriter::defName(const std::string& name) {
  std::string base = sanitizedName(name);
  if (base.empty()) return "";
  std::string candidate = base;
  for (int n = 1; defs_.count(candidate); ++n) candidate = base + "_" + std::to_string(n);
  defs_.insert(candidate);
  return candidate;
}

}  // namespace x3d::detail::gltf
