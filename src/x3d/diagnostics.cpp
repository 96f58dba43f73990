#include "x3d/diagnostics.h"

#include <algorithm>

namespace x3d {

std::string Diagnostic::format() const {
  std::string column = loc.column > 0 ? ":" + std::to_string(loc.column) : "";
  return loc.file + ":" + std::to_string(loc.line) + column + ": " +
         (severity == Severity::Error ? "error: " : "warning: ") + message;
}

void Diagnostics::warning(const FileLoc& loc, std::string message) {
  items.push_back({loc, Severity::Warning, std::move(message)});
}

void Diagnostics::error(const FileLoc& loc, std::string message) {
  items.push_back({loc, Severity::Error, std::move(message)});
}

void Diagnostics::add(const FileLoc& loc, Severity severity, std::string message) {
  items.push_back({loc, severity, std::move(message)});
}

bool Diagnostics::hasErrors() const { return count(Severity::Error) > 0; }

size_t Diagnostics::count(Severity severity) const {
  return std::count_if(items.begin(), items.end(),
                       [&](const Diagnostic& d) { return d.severity == severity; });
}

}  // namespace x3d
