// Messages about the input, each with the place it refers to: "file:line: error: message" (or file:line:column).
#pragma once
#include <string>
#include <vector>

namespace x3d {

struct FileLoc {
  std::string file;
  int line = 0;  // 0: the file as a whole (it could not be opened, say)
  int column = 0;  // 1-based where a front end knows it (a syntax error); 0: not said
};

enum class Severity { Warning, Error };

struct Diagnostic {
  FileLoc loc;
  Severity severity = Severity::Warning;
  std::string message;

  std::string format() const;  // "file:line: warning: message"
};

struct Diagnostics {
  std::vector<Diagnostic> items;

  void warning(const FileLoc& loc, std::string message);
  void error(const FileLoc& loc, std::string message);
  void add(const FileLoc& loc, Severity severity, std::string message);
  bool hasErrors() const;
  size_t count(Severity severity) const;
};

}  // namespace x3d
