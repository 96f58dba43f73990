// The ClassicVRML lexer (ISO/IEC 19776-2, 5.2), for classic_front_end.cpp: tokens of the
// classic syntax, and a bracketed value taken whole (a mesh's numbers are most of a big file).
// Not part of the x3d interface.
#pragma once
#include <algorithm>
#include <cstring>
#include <deque>
#include <string>
#include <string_view>

namespace x3d::detail::classic {

struct SyntaxError {
  int line = 0, column = 0;
  std::string message;
};

enum class Kind { End, Word, String, OpenBrace, CloseBrace, OpenBracket, CloseBracket };

struct Token {
  Kind kind = Kind::End;
  std::string_view text;  // a word, or a string with its quotes
  int line = 0, column = 0;
};

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ','; }
inline bool endsWord(char c) {
  return isSpace(c) || c == '"' || c == '#' || c == '[' || c == ']' || c == '{' || c == '}';
}
// A word that starts a number (SFImage's 0x... too) or is TRUE/FALSE: part of a field value.
inline bool isNumberStart(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.'; }
inline bool isValueWord(std::string_view w) {
  return !w.empty() && (isNumberStart(w[0]) || w == "TRUE" || w == "FALSE");
}

// Tokens of the classic syntax (19776-2, 5.2): commas are white space, '#' starts a comment
// to the end of the line, strings are "quoted" with \" and \\ escapes.
class Lexer {
 public:
  Lexer(char* begin, char* end) : p_(begin), end_(end), lineStart_(begin) {}

  const Token& peek() {
    if (!peeked_) token_ = scan(), peeked_ = true;
    return token_;
  }
  Token next() {
    peek();
    peeked_ = false;
    return token_;
  }
  int line() const { return line_; }
  int column(const char* at) const { return int(at - lineStart_) + 1; }

  // After a '[' of a value that is not nodes: everything up to the matching ']' as one view,
  // NUL-terminated in place of the ']'. Comments inside are taken out (into `scratch`).
  // A mesh's coordinates are most of a big file: strcspn (SSE4.2 in glibc) skips the plain
  // numbers between the characters that matter, and the lines are counted once at the end
  // (a byte-at-a-time loop made the 1M-triangle grid's parse 1.6x XML's).
  std::string_view rawBracketValue(const Token& open, std::deque<std::string>& scratch) {
    char* start = p_;
    bool comments = false;
    char* q = p_;
    for (;;) {
      q += std::strcspn(q, "]\"#[{}");  // the text is NUL-terminated (std::string)
      if (q >= end_)
        throw SyntaxError{open.line, open.column, "unbalanced brackets: this '[' is never closed"};
      const char c = *q;
      if (c == ']') break;
      if (c == '"') {
        for (++q; q < end_ && *q != '"'; ++q)
          if (*q == '\\' && q + 1 < end_) ++q;
        if (q >= end_)
          throw SyntaxError{open.line, open.column, "unbalanced brackets: this '[' is never closed"};
        ++q;
      } else if (c == '#') {
        comments = true;
        while (q < end_ && *q != '\n') ++q;
      } else if (c == '\0') {
        ++q;  // a NUL inside the file: not the end; the field's parser says it is not a number
      } else {  // '[', '{' or '}'
        countLines(start, q);
        throw SyntaxError{line_, column(q), std::string("'") + c + "' inside a field value (a missing ']'?)"};
      }
    }
    countLines(start, q);
    *q = '\0';
    p_ = q + 1;
    std::string_view value(start, size_t(q - start));
    return comments ? withoutComments(value, scratch) : value;
  }

  // The next word, or the first character of what comes next ("" at the end), skipping white
  // space and comments but consuming nothing; only between tokens (nothing peeked).
  std::string_view peekRaw() {
    skipSpace();
    char* q = p_;
    while (q < end_ && !endsWord(*q)) ++q;
    if (q == p_ && q < end_) ++q;
    return {p_, size_t(q - p_)};
  }

 private:
  void skipSpace() {
    while (p_ < end_) {
      char c = *p_;
      if (c == '\n') ++line_, lineStart_ = p_ + 1, ++p_;
      else if (isSpace(c)) ++p_;
      else if (c == '#') while (p_ < end_ && *p_ != '\n') ++p_;
      else break;
    }
  }

  Token scan() {
    skipSpace();
    Token t{.line = line_, .column = column(p_)};
    if (p_ >= end_) return t;
    char* start = p_;
    switch (*p_) {
      case '{': t.kind = Kind::OpenBrace; ++p_; break;
      case '}': t.kind = Kind::CloseBrace; ++p_; break;
      case '[': t.kind = Kind::OpenBracket; ++p_; break;
      case ']': t.kind = Kind::CloseBracket; ++p_; break;
      case '"':
        t.kind = Kind::String;
        for (++p_; p_ < end_ && *p_ != '"'; ++p_) {
          if (*p_ == '\\' && p_ + 1 < end_) ++p_;
          if (*p_ == '\n') ++line_, lineStart_ = p_ + 1;
        }
        if (p_ >= end_) throw SyntaxError{t.line, t.column, "a string that is never closed (a missing '\"')"};
        ++p_;
        break;
      default:
        t.kind = Kind::Word;
        while (p_ < end_ && !endsWord(*p_)) ++p_;
    }
    if (t.kind != Kind::Word || p_ > start) t.text = std::string_view(start, size_t(p_ - start));
    return t;
  }

  // The lines in [from, to), which the lexer has moved past without counting.
  void countLines(const char* from, const char* to) {
    line_ += int(std::count(from, to, '\n'));
    for (const char* c = to; c > from; --c)
      if (c[-1] == '\n') {
        lineStart_ = const_cast<char*>(c);
        break;
      }
  }

  static std::string_view withoutComments(std::string_view value, std::deque<std::string>& scratch) {
    std::string& out = scratch.emplace_back();
    out.reserve(value.size());
    for (size_t i = 0; i < value.size(); ++i) {
      char c = value[i];
      if (c == '"') {
        size_t j = i + 1;
        while (j < value.size() && value[j] != '"') j += value[j] == '\\' ? 2 : 1;
        out.append(value.substr(i, std::min(j, value.size() - 1) - i + 1));
        i = j;
      } else if (c == '#') {
        while (i + 1 < value.size() && value[i + 1] != '\n') ++i;
        out += ' ';
      } else {
        out += c;
      }
    }
    return out;
  }

  char* p_;
  char* end_;
  char* lineStart_;
  int line_ = 1;
  Token token_;
  bool peeked_ = false;
};

}  // namespace x3d::detail::classic
