#include "x3d/long_attributes.h"

#include <cstdlib>
#include <cstring>

#include "x3d/bit_count.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace x3d::detail {
namespace {

// A small cursor over the file: every search fails to nullptr, which stops the lifting.
struct Cursor {
  const char* end;
  const char* find(const char* from, char c) const {
    return static_cast<const char*>(std::memchr(from, c, static_cast<size_t>(end - from)));
  }
  const char* find(const char* from, std::string_view what) const {
    std::string_view rest(from, static_cast<size_t>(end - from));
    size_t at = rest.find(what);
    return at == std::string_view::npos ? nullptr : from + at + what.size();  // past `what`
  }
  bool at(const char* p, std::string_view what) const {
    return std::string_view(p, static_cast<size_t>(end - p)).starts_with(what);
  }
};

// Past the '>' of a DOCTYPE declaration whose quoted ids may hold '>'; nullptr for an internal
// subset ('['), whose declarations this scanner does not follow.
const char* pastDoctype(const Cursor& c, const char* p) {
  for (; p < c.end; ++p) {
    if (*p == '"' || *p == '\'') {
      p = c.find(p + 1, *p);
      if (!p) return nullptr;
    } else if (*p == '[') {
      return nullptr;
    } else if (*p == '>') {
      return p + 1;
    }
  }
  return nullptr;
}

// One pass over an attribute value from `value`: where its closing `quote` is (nullptr: none),
// whether tinyxml2 would leave the value as it is (no '&', no '\r'), and its line breaks. The
// values lifted are most of a big file, so this reads 16 bytes at a time where SSE2 exists.
struct ValueScan {
  const char* close = nullptr;
  bool plain = true;
  size_t newlines = 0;
};

ValueScan scanValue(const char* value, const char* end, char quote) {
  ValueScan scan;
  const char* p = value;
#if defined(__SSE2__)
  const __m128i q = _mm_set1_epi8(quote), amp = _mm_set1_epi8('&'), ret = _mm_set1_epi8('\r'),
                newline = _mm_set1_epi8('\n');
  for (; p + 16 <= end; p += 16) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const unsigned closes = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(x, q)));
    // Only the bytes before the closing quote count.
    const unsigned inside = closes ? (closes & -closes) - 1 : 0xffffu;
    const __m128i odd = _mm_or_si128(_mm_cmpeq_epi8(x, amp), _mm_cmpeq_epi8(x, ret));
    scan.plain &= (static_cast<unsigned>(_mm_movemask_epi8(odd)) & inside) == 0;
    scan.newlines +=
        countBits16(static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(x, newline))) & inside);
    if (closes) {
      scan.close = p + __builtin_ctz(closes);
      return scan;
    }
  }
#endif
  for (; p < end; ++p) {
    if (*p == quote) {
      scan.close = p;
      return scan;
    }
    scan.plain &= *p != '&' && *p != '\r';
    scan.newlines += *p == '\n';
  }
  return scan;
}

}  // namespace

LiftedXml liftLongAttributes(std::string& xml) {
  LiftedXml out;
  if (xml.size() < kLongAttribute) return out;
  const Cursor c{xml.data() + xml.size()};
  const char* p = xml.data();
  const char* copied = p;  // xml before this is in out.text already
  std::vector<char*> closes;  // where the NULs go, once the whole file is known to be followed
  while (const char* open = c.find(p, '<')) {
    if (open + 1 == c.end) return {};
    if (c.at(open, "<!--")) p = c.find(open + 4, "-->");
    else if (c.at(open, "<![CDATA[")) p = c.find(open + 9, "]]>");
    else if (c.at(open, "<?")) p = c.find(open + 2, "?>");
    else if (c.at(open, "<!DOCTYPE")) p = pastDoctype(c, open + 9);
    else if (c.at(open, "<!")) p = nullptr;  // no other declaration belongs outside a DTD
    else if (c.at(open, "</")) p = c.find(open + 2, ">");
    else p = open + 1;  // a start tag: its quoted values below, up to its '>'
    if (!p) return {};
    if (open[1] == '!' || open[1] == '?' || open[1] == '/') continue;
    for (;;) {
      while (p < c.end && *p != '"' && *p != '\'' && *p != '>') ++p;
      if (p == c.end) return {};
      if (*p == '>') {
        ++p;
        break;
      }
      const char* value = p + 1;
      const ValueScan scan = scanValue(value, c.end, *p);
      if (!scan.close) return {};
      const size_t length = static_cast<size_t>(scan.close - value);
      if (length >= kLongAttribute && scan.plain) {
        out.text.append(copied, value);
        out.text += kPlaceholder;
        out.text += std::to_string(out.values.size());
        out.text.append(scan.newlines, '\n');
        out.text += *p;  // the closing quote, which becomes the value's NUL
        out.values.emplace_back(value, length);
        closes.push_back(xml.data() + (scan.close - xml.data()));
        copied = scan.close + 1;
      } else if (length > 0 && (value[0] == kPlaceholder || value[0] == '&')) {
        return {};  // tinyxml2 could make it look like a placeholder (&#1;)
      }
      p = scan.close + 1;
    }
  }
  if (!out.lifted()) return {};
  out.text.append(copied, c.end);
  for (char* close : closes) *close = '\0';
  return out;
}

namespace {

// The index of the lifted value that attribute text `text` stands for, or -1 if it is a value.
long placeholderIndex(const LiftedXml& lifted, const char* text) {
  if (text[0] != kPlaceholder) return -1;
  // An index beyond the values cannot be: a short value that starts like a placeholder stops
  // the lifting.
  const size_t index = std::strtoul(text + 1, nullptr, 10);
  return index < lifted.values.size() ? long(index) : -1;
}

}  // namespace

void restoreLongAttributes(tinyxml2::XMLDocument& doc, const LiftedXml& lifted, KeepLifted keep) {
  if (!lifted.lifted()) return;
  std::vector<tinyxml2::XMLElement*> pending;
  for (auto* e = doc.FirstChildElement(); e; e = e->NextSiblingElement()) pending.push_back(e);
  while (!pending.empty()) {
    tinyxml2::XMLElement* e = pending.back();
    pending.pop_back();
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const long index = placeholderIndex(lifted, a->Value());
      if (index < 0 || (keep && keep(*e, a->Name()))) continue;
      // NUL-terminated in the file (liftLongAttributes), as SetAttribute needs.
      const_cast<tinyxml2::XMLAttribute*>(a)->SetAttribute(lifted.values[index].data());
    }
    for (auto* child = e->FirstChildElement(); child; child = child->NextSiblingElement())
      pending.push_back(child);
  }
}

std::string_view attributeValue(const LiftedXml& lifted, const tinyxml2::XMLAttribute& a) {
  const long index = placeholderIndex(lifted, a.Value());
  return index < 0 ? std::string_view(a.Value()) : lifted.values[index];
}

}  // namespace x3d::detail
