// Numbers as text for the scenes vkx3d writes (the XML writer, glTF's field values): the
// shortest text that reads back as the same float or double (std::to_chars), so a value
// survives a round trip exactly and the text stays short.
#pragma once
#include <charconv>
#include <string>
#include <system_error>

namespace x3d {

template <class T>
void appendNumber(std::string& out, T v) {
  char buffer[32];  // the longest shortest double, "-2.2250738585072014e-308", is 24
  auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, error == std::errc() ? end : buffer);
}

}  // namespace x3d
