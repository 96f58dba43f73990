#include "x3d/json_front_end.h"

#include <charconv>
#include <deque>
#include <memory>
#include <nlohmann/json.hpp>
#include <unordered_set>

#include "x3d/front_end.h"

namespace x3d::detail {
namespace {

// ordered_json keeps an object's keys in the file's order, which is the order of the
// elements (and what the line numbers are found by).
using Json = nlohmann::ordered_json;

// What the tree's views point into: the names and the values made from the JSON.
struct JsonFile {
  std::string text;
  std::unordered_set<std::string> names;
  std::deque<std::string> values;
};

struct JsonError {
  size_t offset = 0;  // into the text
  std::string message;
};

class JsonReader {
 public:
  explicit JsonReader(JsonFile& file) : file_(file) {}

  syntax::Element read(const Json& document) {
    if (!document.is_object() || !document.contains("X3D") || !document["X3D"].is_object())
      throw JsonError{0, "an X3D JSON document is an object with an \"X3D\" object; this one has none"};
    return element("X3D", document["X3D"], -1);  // -1: the Scene is 0, its nodes count from 1, as in classic
  }

 private:
  const char* name(std::string_view s) { return file_.names.emplace(s).first->c_str(); }

  // The line of the next "key": in the text after the last element's (keys come in the file's
  // order, so the search only moves forward).
  int lineOf(std::string_view key) {
    const std::string& text = file_.text;
    std::string quoted = "\"" + std::string(key) + "\"";
    for (size_t at = text.find(quoted, cursor_); at != std::string::npos; at = text.find(quoted, at + 1)) {
      size_t after = text.find_first_not_of(" \t\r\n", at + quoted.size());
      if (after == std::string::npos || text[after] != ':') continue;  // a string value, not a key
      for (size_t i = cursor_; i < at; ++i) line_ += text[i] == '\n';
      cursor_ = at;
      return line_;
    }
    return line_;
  }

  // A JSON value as the XML encoding's attribute text: numbers as written (shortest round
  // trip), booleans TRUE/FALSE, a string as itself (SFString), an array of strings quoted
  // ("a" "b": MFString), an array of numbers separated by spaces.
  std::string_view text(const Json& value, std::string_view field) {
    std::string out;
    appendValue(value, out, field);
    return file_.values.emplace_back(std::move(out));
  }

  void appendValue(const Json& value, std::string& out, std::string_view field) {
    switch (value.type()) {
      case Json::value_t::boolean: out += value.get<bool>() ? "TRUE" : "FALSE"; break;
      case Json::value_t::number_integer: out += std::to_string(value.get<int64_t>()); break;
      case Json::value_t::number_unsigned: out += std::to_string(value.get<uint64_t>()); break;
      case Json::value_t::number_float: {
        char buffer[32];
        auto written = std::to_chars(buffer, buffer + sizeof buffer, value.get<double>());
        out.append(buffer, written.ptr);
        break;
      }
      case Json::value_t::string: out += value.get_ref<const std::string&>(); break;
      case Json::value_t::array:
        for (const Json& item : value) {
          if (!out.empty()) out += ' ';
          if (item.is_string()) {
            out += '"';
            for (char c : item.get_ref<const std::string&>()) {
              if (c == '"' || c == '\\') out += '\\';
              out += c;
            }
            out += '"';
          } else if (item.is_object()) {
            throw JsonError{cursor_, "field '" + std::string(field) + "': an object where a value should be"};
          } else {
            appendValue(item, out, field);
          }
        }
        break;
      case Json::value_t::null: break;
      default: throw JsonError{cursor_, "field '" + std::string(field) + "': an object where a value should be"};
    }
  }

  // An element from its object: "@x" attributes, "-x" node fields, other objects (and arrays
  // of them) child elements named by their key; "#comment", "#sourceCode" and the document's
  // own strings ("encoding", "JSON schema") are not scene content.
  syntax::Element element(std::string_view elementName, const Json& body, int depth) {
    if (depth > kMaxNodeNesting)
      throw JsonError{cursor_, "nodes nested deeper than " + std::to_string(kMaxNodeNesting) + " levels"};
    syntax::Element e{.name = name(elementName), .line = line_};
    if (!body.is_object())
      throw JsonError{cursor_, "\"" + std::string(elementName) + "\" must be an object"};
    for (const auto& item : body.items()) {
      // Not a structured binding: clang 14 does not let the lambda below capture one.
      const std::string& key = item.key();
      const Json& value = item.value();
      if (key.starts_with('@')) {
        e.attributes.push_back({name(key.substr(1)), text(value, key.substr(1))});
      } else if (key.starts_with('-')) {
        std::string_view field = name(key.substr(1));
        // A Scene's and a ProtoBody's "-children" are top-level nodes, as XML's are.
        bool top = e.is("Scene") || e.is("ProtoBody");
        auto add = [&](const Json& wrapper) {
          if (!wrapper.is_object()) throw JsonError{cursor_, "\"" + key + "\" must hold node objects"};
          for (const auto& [type, nodeBody] : wrapper.items()) {
            if (type.starts_with('#')) continue;
            int line = lineOf(type);
            syntax::Element child = element(type, nodeBody, depth + 1);
            child.line = line;
            if (!top && !syntax::isStatement(type)) child.attributes.push_back({"containerField", field});
            e.children.push_back(std::move(child));
          }
        };
        if (value.is_array()) for (const Json& wrapper : value) add(wrapper);
        else add(value);
      } else if (key == "#sourceCode" && e.is("Script")) {
        // The X3D JSON encoding writes a Script's code as an array of lines (or one string).
        std::string code;
        if (value.is_string()) code = value.get<std::string>();
        else if (value.is_array())
          for (const Json& line : value)
            if (line.is_string()) code += line.get<std::string>() + "\n";
        int line = lineOf(key);
        e.attributes.push_back({"#sourceCode", file_.values.emplace_back(std::move(code))});
        e.attributes.push_back({"#sourceLine", file_.values.emplace_back(std::to_string(value.is_array() ? line + 1 : line))});
      } else if (value.is_object()) {
        int line = lineOf(key);
        syntax::Element child = element(key, value, depth + 1);
        child.line = line;
        e.children.push_back(std::move(child));
      } else if (value.is_array() && !value.empty() && value[0].is_object()) {
        int line = lineOf(key);
        for (const Json& item : value) {
          syntax::Element child = element(key, item, depth + 1);
          child.line = line;
          e.children.push_back(std::move(child));
        }
      }
    }
    return e;
  }

  JsonFile& file_;
  size_t cursor_ = 0;
  int line_ = 1;
};

// file:line:column of a byte offset.
std::pair<int, int> lineAndColumn(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  size_t lineStart = 0;
  for (size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') ++line, lineStart = i + 1;
  return {line, int(offset - lineStart) + 1};
}

}  // namespace

std::optional<syntax::Document> readJson(std::string&& text, const std::string& fileName,
                                         Diagnostics& diagnostics, Severity severity) {
  auto file = std::make_shared<JsonFile>();
  file->text = std::move(text);
  auto fail = [&](size_t offset, std::string message) -> std::optional<syntax::Document> {
    auto [line, column] = lineAndColumn(file->text, offset);
    diagnostics.add({fileName, line, column}, severity, std::move(message));
    return std::nullopt;
  };
  Json document;
  try {
    document = Json::parse(file->text);
  } catch (const Json::parse_error& e) {
    // nlohmann's text: "[json.exception.parse_error.101] parse error at line 3, column 5: why".
    std::string why = e.what();
    if (size_t colon = why.find(": "); colon != std::string::npos) why = why.substr(colon + 2);
    // Its byte is one past the offending character.
    return fail(e.byte > 0 ? e.byte - 1 : 0, "malformed JSON: " + why);
  } catch (const Json::out_of_range& e) {
    // A number past a double's range (1e400): nlohmann refuses the whole document and gives
    // no offset, but names the number ("number overflow parsing '1e400'"): found in the text.
    std::string why = e.what();
    size_t quote = why.find('\'');
    std::string number = quote == std::string::npos ? "" : why.substr(quote + 1, why.rfind('\'') - quote - 1);
    size_t at = number.empty() ? 0 : file->text.find(number);
    return fail(at == std::string::npos ? 0 : at,
                "malformed JSON: the number " + (number.empty() ? why : number) +
                    " is outside the range of a double");
  } catch (const Json::exception& e) {  // nothing else is documented to come from parse()
    return fail(0, std::string("malformed JSON: ") + e.what());
  }
  try {
    JsonReader reader(*file);
    syntax::Document out{.root = reader.read(document), .storage = file};
    return out;
  } catch (const JsonError& e) {
    return fail(e.offset, e.message);
  } catch (const Json::exception& e) {  // a type error inside a value nlohmann reports
    return fail(0, std::string("not an X3D JSON document: ") + e.what());
  }
}

}  // namespace x3d::detail
