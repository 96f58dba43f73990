#include "x3d/xml_front_end.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <deque>

#include "x3d/long_attributes.h"

namespace x3d::detail {
namespace {

// What the tree's views point into: the file (where the long values stay), its copy with
// placeholders, and tinyxml2's document (which holds the names and the other values).
struct XmlFile {
  std::string text;
  LiftedXml lifted;
  tinyxml2::XMLDocument document;
  std::string declaredVersion;  // see versionFromDoctype
  std::deque<std::string> made;  // a Script's code and its line (syntax.h: "#sourceCode")
};

// The text inside a Script (its CDATA sections and any plain text, in order) as "#sourceCode"
// and "#sourceLine"; nothing when it is only white space.
void addSourceCode(const tinyxml2::XMLElement& e, syntax::Element& out, XmlFile& file) {
  std::string code;
  int line = 0;
  for (const tinyxml2::XMLNode* c = e.FirstChild(); c; c = c->NextSibling()) {
    const tinyxml2::XMLText* text = c->ToText();
    if (!text) continue;
    std::string_view value = text->Value();
    if (line == 0 && value.find_first_not_of(" \t\r\n") == std::string_view::npos) continue;
    if (line == 0) line = text->GetLineNum();
    code += value;
  }
  if (line == 0) return;
  out.attributes.push_back({"#sourceCode", file.made.emplace_back(std::move(code))});
  out.attributes.push_back({"#sourceLine", file.made.emplace_back(std::to_string(line))});
}

syntax::Element elementOf(const tinyxml2::XMLElement& e, XmlFile& file) {
  const LiftedXml& lifted = file.lifted;
  syntax::Element out{.name = e.Name(), .line = e.GetLineNum()};
  // Counted first so each vector is allocated once (a scene of 50k nodes is 100k vectors).
  size_t attributes = 0, children = 0;
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) ++attributes;
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) ++children;
  out.attributes.reserve(attributes);
  out.children.reserve(children);
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    // A placeholder's value is read from the file where it stayed (no copy of a mesh's numbers).
    std::string_view value = lifted.lifted() && a->Value()[0] == kPlaceholder ? attributeValue(lifted, *a)
                                                                              : std::string_view(a->Value());
    out.attributes.push_back({a->Name(), value});
  }
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
    out.children.push_back(elementOf(*c, file));
  if (out.is("Script")) addSourceCode(e, out, file);
  return out;
}

// tinyxml2's error, in words that say what is wrong with the file.
std::string describeError(const tinyxml2::XMLDocument& doc) {
  if (doc.ErrorID() == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED)
    return "elements nested deeper than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) +
           " levels: the limit of the XML reader (tinyxml2)";
  // tinyxml2's ErrorStr() repeats the line; ErrorName() plus our own wording reads better.
  std::string detail = doc.ErrorName();
  if (const char* str = doc.ErrorStr()) {
    std::string_view s = str;
    if (auto p = s.find(": "); p != std::string_view::npos) detail = std::string(s.substr(p + 2));
  }
  // tinyxml2's own words ("XMLElement name=Shape") say little to a user; name the usual causes.
  std::string element;
  if (detail.starts_with("XMLElement name=")) element = detail.substr(16);
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      return "malformed XML: the file has no XML element (is it empty?)";
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      return "malformed XML: text where an element should be (is this an XML file?)";
    default:
      if (!element.empty()) return "malformed XML: <" + element + "> is broken or not closed (a truncated file?)";
      return "malformed XML: " + detail;
  }
}

// XML forbids "--" inside a comment (XML 1.0, 2.5). tinyxml2 reads such a file; the XML parsers
// of web browsers, X_ITE's among them, refuse it whole: worth a word to the file's author.
// The first such comment, by its line; 0 when there is none. CDATA (a Script's code) is skipped.
int firstCommentWithDoubleHyphen(std::string_view text) {
  constexpr auto npos = std::string_view::npos;
  size_t comment = text.find("<!--"), cdata = text.find("<![CDATA[");
  while (comment != npos) {
    size_t at;
    if (cdata < comment) {  // a CDATA section first: a "<!--" inside it is its text
      size_t end = text.find("]]>", cdata);
      if (end == npos) return 0;
      at = end + 3;
    } else {
      size_t end = text.find("-->", comment + 4);
      if (end == npos) return 0;
      if (text.substr(comment + 4, end - comment - 4).find("--") != npos)
        return 1 + int(std::count(text.begin(), text.begin() + comment, '\n'));
      at = end + 3;
    }
    if (comment < at) comment = text.find("<!--", at);
    if (cdata < at) cdata = text.find("<![CDATA[", at);
  }
  return 0;
}

// The version a file without a version attribute declares by its DOCTYPE ("ISO//Web3D//DTD X3D
// 3.0//EN") or its schema ("x3d-3.0.xsd"). The X3D DTDs fix the version attribute to their own
// number, so a validating parser supplies it; tinyxml2 does not read DTDs, so it is read here.
// Empty when the file names neither (the builder then takes X3D 4).
std::string versionFromDoctype(std::string_view text) {
  size_t root = text.find("<X3D");
  if (root == std::string_view::npos) return {};
  size_t rootEnd = text.find('>', root);
  std::string_view head = text.substr(0, rootEnd == std::string_view::npos ? text.size() : rootEnd);
  auto versionAfter = [&](std::string_view marker) -> std::string {
    size_t at = head.find(marker);
    if (at == std::string_view::npos) return {};
    at += marker.size();
    if (at + 3 > head.size() || !std::isdigit((unsigned char)head[at]) || head[at + 1] != '.' ||
        !std::isdigit((unsigned char)head[at + 2]))
      return {};
    return std::string(head.substr(at, 3));
  };
  std::string version = versionAfter("DTD X3D ");
  if (version.empty()) version = versionAfter("specifications/x3d-");
  return version;
}

}  // namespace

std::optional<syntax::Document> readXml(std::string&& text, const std::string& fileName,
                                        Diagnostics& diagnostics, Severity severity) {
  auto file = std::make_shared<XmlFile>();
  file->text = std::move(text);
  file->lifted = liftLongAttributes(file->text);
  const std::string_view xml = file->lifted.lifted() ? std::string_view(file->lifted.text) : file->text;
  tinyxml2::XMLDocument& doc = file->document;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    diagnostics.add({fileName, doc.ErrorLineNum()}, severity, describeError(doc));
    return std::nullopt;
  }
  file->lifted.text = {};  // tinyxml2 parsed a copy of it
  if (int line = firstCommentWithDoubleHyphen(file->text))
    diagnostics.warning({fileName, line}, "this XML comment holds \"--\", which XML forbids: vkx3d reads the file, "
                                          "web browsers' XML parsers (X_ITE's) refuse it");
  // Well-formed XML with no element at all (a declaration and a stray end tag, say) is an
  // unnamed root: the builder then says the root must be <X3D>.
  const tinyxml2::XMLElement* root = doc.RootElement();
  syntax::Document out{.root = root ? elementOf(*root, *file) : syntax::Element{.line = 1}, .storage = file};
  if (out.root.is("X3D") && !out.root.attribute("version")) {
    file->declaredVersion = versionFromDoctype(file->text);
    if (!file->declaredVersion.empty()) out.root.attributes.push_back({"version", file->declaredVersion.c_str()});
  }
  return out;
}

}  // namespace x3d::detail
