// What the glTF front end's parts share while they write the neutral tree: the storage its
// views point into, elements and attributes, DEF names made from glTF names, and warnings
// that name the glTF object ("glTF meshes[0].primitives[1]: ...").
#pragma once
#include <deque>
#include <set>
#include <string>
#include <vector>

#include "x3d/diagnostics.h"
#include "x3d/syntax.h"

namespace x3d::detail::gltf {

struct Storage {
  std::deque<std::string> values;
  std::deque<std::vector<float>> floats;  // syntax::Numbers of the large arrays
  std::deque<std::vector<int32_t>> ints;
};

class TreeWriter {
 public:
  TreeWriter(const std::string& file, Diagnostics& diagnostics, Storage& storage)
      : file_(file), diag_(diagnostics), storage_(storage) {}

  syntax::Element element(const char* name) const {
    syntax::Element e;
    e.name = name;
    e.line = 1;  // glTF has no lines that mean anything to a reader; messages name the JSON path
    return e;
  }
  void set(syntax::Element& e, const char* name, std::string value) {
    e.attributes.push_back({name, storage_.values.emplace_back(std::move(value))});
  }
  // A large array (coordinates, indices) as binary numbers, not text (syntax::Numbers).
  void setFloats(syntax::Element& e, const char* name, std::vector<float> values) {
    const std::vector<float>& kept = storage_.floats.emplace_back(std::move(values));
    e.attributes.push_back({name, "", {.floats = kept.data(), .count = kept.size()}});
    if (kept.empty()) e.attributes.back().numbers.floats = &kEmptyFloat;  // given, and empty
  }
  void setInts(syntax::Element& e, const char* name, std::vector<int32_t> values) {
    const std::vector<int32_t>& kept = storage_.ints.emplace_back(std::move(values));
    e.attributes.push_back({name, "", {.ints = kept.data(), .count = kept.size()}});
    if (kept.empty()) e.attributes.back().numbers.ints = &kEmptyInt;
  }
  void warn(const std::string& path, const std::string& message) {
    diag_.warning({file_, 1}, "glTF " + path + ": " + message);
  }
  // One warning per topic per file, for what repeats on every primitive.
  void warnOnce(const std::string& topic, const std::string& path, const std::string& message) {
    if (warnedTopics_.insert(topic).second) warn(path, message);
  }
  // A DEF name made from a glTF name, unique in the file; "" for an unnamed object.
  std::string defName(const std::string& name);
  // For an object that is USEd or routed to: its own name, or `fallback` made unique.
  std::string defNameOr(const std::string& name, const std::string& fallback) {
    std::string def = defName(name);
    return def.empty() ? defName(fallback) : def;
  }

 private:
  static constexpr float kEmptyFloat = 0.0f;
  static constexpr int32_t kEmptyInt = 0;
  const std::string& file_;
  Diagnostics& diag_;
  Storage& storage_;
  std::set<std::string> defs_;
  std::set<std::string> warnedTopics_;
};

// Numbers as the XML encoding's text: shortest round trip, space separated.
std::string numbers(const std::vector<float>& values);
std::string numbers(const std::vector<double>& values);
std::string numbers(std::initializer_list<double> values);

// X_ITE's sanitizeName (X3DParser.js).
std::string sanitizedName(const std::string& name);

}  // namespace x3d::detail::gltf
