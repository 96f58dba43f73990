// Part of the XML front end (xml_front_end.cpp), hence tinyxml2 here and nowhere else past it.
// Long attribute values (the number lists of a big mesh, most of its file) kept away from
// tinyxml2, which reads each value twice, once to find its end and once to normalize it in
// place, at a few hundred MB/s. liftLongAttributes() copies the file with each long value
// replaced by a short placeholder that keeps its line breaks, so every line number tinyxml2
// reports stays right; restoreLongAttributes() puts the values back into the parsed document,
// or leaves them in the file for attributeValue(). The result is the document tinyxml2 would
// have made of the whole file.
#pragma once
#include <tinyxml2.h>

#include <string>
#include <string_view>
#include <vector>

namespace x3d::detail {

// Values at least this long are lifted.
inline constexpr size_t kLongAttribute = 4096;
// The first byte of each placeholder (never the first of a value that is kept as it is).
inline constexpr char kPlaceholder = '\x01';

struct LiftedXml {
  std::string text;  // the file with placeholders; empty when nothing was lifted
  // The lifted values: views into the original file, each followed by a NUL written over its
  // closing quote, so that tinyxml2 can take them as they are.
  std::vector<std::string_view> values;
  bool lifted() const { return !values.empty(); }
};

// Finds the long attribute values with a small scanner of XML's markup (comments, CDATA,
// processing instructions, a DOCTYPE without an internal subset, tags and quoted values). A
// value is lifted only when tinyxml2 would not change it: no entity reference ('&') and no
// carriage return. Anything the scanner does not follow (unterminated markup, an internal DTD
// subset, a short value that starts like a placeholder, with the byte 0x01 or an entity) lifts
// nothing, and tinyxml2 reads the file as it is, reporting its errors itself. When something
// is lifted, `xml` is changed (the NULs) and only the result should be parsed.
LiftedXml liftLongAttributes(std::string& xml);

// Which lifted values stay in the file, read through attributeValue(), rather than being
// copied back into the document (a 1M-triangle mesh's 36 MB of numbers: 20 ms).
using KeepLifted = bool (*)(const tinyxml2::XMLElement& element, const char* attribute);

// Replaces each placeholder attribute of `doc` with its value, except those `keep` keeps
// (none when it is null). The file (`xml` of liftLongAttributes) must outlive the kept ones.
void restoreLongAttributes(tinyxml2::XMLDocument& doc, const LiftedXml& lifted,
                           KeepLifted keep = nullptr);

// An attribute's value: the one in the file where tinyxml2 holds a kept placeholder for it.
// NUL-terminated either way.
std::string_view attributeValue(const LiftedXml& lifted, const tinyxml2::XMLAttribute& a);

}  // namespace x3d::detail
