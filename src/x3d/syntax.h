// The neutral tree: X3D's abstract syntax as every encoding's front end hands it to the one
// SceneBuilder (scene_builder*.cpp), which never sees the encoding. Its shape is the XML
// encoding's (ISO/IEC 19776-1), the one the others are defined against: an element per node
// (its name the node type, or ProtoInstance) and per statement or part of one (ROUTE,
// ProtoDeclare, ProtoInterface, field, ProtoBody, fieldValue, IS, connect, ExternProtoDeclare,
// IMPORT, EXPORT, head, unit, meta); fields and the structural words (DEF, USE,
// containerField) are attributes whose values are the field's text in the XML encoding's
// syntax; nodes of SFNode and MFNode fields are child elements. A front end for another
// encoding (ClassicVRML, JSON) makes the same elements of its own syntax. Code written inside a
// Script (XML's CDATA, JSON's "#sourceCode") is the attribute "#sourceCode", and the line it
// starts on "#sourceLine" (decimal digits).
#pragma once
#include <cstdint>
#include <cstring>
#include <memory>
#include <string_view>
#include <vector>

namespace x3d::syntax {

// Numbers a front end holds already, as binary (glTF's accessors): the value of an MF field
// of floats (MFFloat, MFVec2f, MFVec3f, MFColor, MFColorRGBA, MFRotation: `floats`, every
// component in order) or of MFInt32 (`ints`), given without a round trip through text,
// which would cost more than the rest of reading a large mesh. The attribute's text is then
// empty. Only for files without UNIT statements (the SceneBuilder scales text, not these).
struct Numbers {
  const float* floats = nullptr;
  const int32_t* ints = nullptr;
  size_t count = 0;
  bool given() const { return floats || ints; }
};

struct Attribute {
  const char* name = "";
  std::string_view value;  // NUL-terminated: value.data()[value.size()] == '\0'
  Numbers numbers;         // given by a front end instead of the text (see above)
};

struct Element;

// An element's children (those named `name`, when it is not empty) as pointers, in order:
// for (const Element* field : e.each("field")).
struct Children {
  const Element* first;
  const Element* last;
  std::string_view name;
  struct iterator {
    const Element* at;
    const Element* last;
    std::string_view name;
    void skip();
    const Element* operator*() const { return at; }
    iterator& operator++();
    bool operator!=(const iterator& other) const { return at != other.at; }
  };
  iterator begin() const {
    iterator i{first, last, name};
    i.skip();
    return i;
  }
  iterator end() const { return {last, last, name}; }
};

struct Element {
  const char* name = "";  // NUL-terminated
  int line = 0;           // where it starts in its file (1-based)
  std::vector<Attribute> attributes;
  std::vector<Element> children;

  bool is(std::string_view n) const { return n == name; }
  // The value of the attribute `n`, or null when there is none.
  const char* attribute(std::string_view n) const {
    for (const Attribute& a : attributes)
      if (n == a.name) return a.value.data();
    return nullptr;
  }
  const Element* firstChild(std::string_view n) const {
    for (const Element& c : children)
      if (c.is(n)) return &c;
    return nullptr;
  }
  Children each(std::string_view n = {}) const {
    return {children.data(), children.data() + children.size(), n};
  }
};

inline void Children::iterator::skip() {
  while (at != last && !name.empty() && !at->is(name)) ++at;
}

inline Children::iterator& Children::iterator::operator++() {
  ++at;
  skip();
  return *this;
}

// The statements a front end puts among nodes (ROUTE, ProtoDeclare, ExternProtoDeclare,
// IMPORT, EXPORT): elements that are not nodes, and so have no containerField.
inline bool isStatement(std::string_view name) {
  return name == "ROUTE" || name == "ProtoDeclare" || name == "ExternProtoDeclare" || name == "IMPORT" ||
         name == "EXPORT";
}

// One file's tree. The names and values are views into `storage` (the file's text and
// whatever the front end made of it), which lives as long as the Document.
struct Document {
  Element root;  // <X3D>
  std::shared_ptr<const void> storage;
  // A model that brings no camera of its own (glTF without one in its scene): opened by
  // itself, it is framed by its bounds rather than seen from X3D's default Viewpoint.
  bool frameByBounds = false;
};

}  // namespace x3d::syntax
