#pragma once
// Internal to the mesh readers: splitting a text file held in memory into lines and tokens,
// and parsing numbers without locale or allocation. Numbers use std::from_chars where the
// standard library has it for double (libstdc++ 11+); Emscripten's libc++ 13 does not, so
// there a token is copied to a NUL-terminated buffer for strtod. Both accept nan/inf tokens
// (validation reports non-finite coordinates, so the readers keep them).
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <system_error>

namespace bcs::detail {

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Parses the whole token as a double (a leading '+' is allowed). False if it is not a number.
inline bool parse_double(std::string_view tok, double& out) {
  if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
  if (tok.empty() || tok[0] == '+') return false;
#if defined(__cpp_lib_to_chars)
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  // Out-of-range values (1e999) are errors for from_chars; strtod gives +-inf. Keep inf so
  // both builds agree and validation reports the coordinate.
  if (r.ec == std::errc::result_out_of_range && r.ptr == tok.data() + tok.size()) {
    out = std::strtod(std::string(tok).c_str(), nullptr);
    return true;
  }
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
#else
  char buf[64];
  std::string long_tok;
  const char* s = buf;
  if (tok.size() < sizeof buf) {
    tok.copy(buf, tok.size());
    buf[tok.size()] = '\0';
  } else {
    long_tok = std::string(tok);
    s = long_tok.c_str();
  }
  // strtod also reads hexadecimal floats; from_chars (general format) does not.
  if (tok.find_first_of("xX") != std::string_view::npos) return false;
  char* end = nullptr;
  out = std::strtod(s, &end);
  return end == s + tok.size();
#endif
}

// Parses the whole token as a decimal integer. False if it is not one or does not fit.
inline bool parse_int(std::string_view tok, std::int64_t& out) {
  if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
  if (tok.empty() || tok[0] == '+') return false;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

// The whitespace-separated tokens of one line.
struct Tokens {
  std::string_view rest;

  bool next(std::string_view& tok) {
    std::size_t i = 0;
    while (i < rest.size() && is_space(rest[i])) ++i;
    if (i == rest.size()) {
      rest = {};
      return false;
    }
    std::size_t j = i;
    while (j < rest.size() && !is_space(rest[j])) ++j;
    tok = rest.substr(i, j - i);
    rest.remove_prefix(j);
    return true;
  }
  bool empty() const {
    for (char c : rest)
      if (!is_space(c)) return false;
    return true;
  }
};

// Splits text into lines (LF, CRLF or lone CR), counting them from 1. With `continuations`, a
// line ending in a backslash is joined with the next one (OBJ), unless it is a `#` comment;
// the joined line is reported with the number of its first physical line.
class LineScanner {
 public:
  explicit LineScanner(std::string_view text, bool continuations = false)
      : text_(text), continuations_(continuations) {}

  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    line_ = next_physical_;
    std::string_view physical = take_physical();
    if (!continuations_ || !ends_with_backslash(physical) || is_comment(physical)) {
      line = physical;
      return true;
    }
    joined_.clear();
    while (ends_with_backslash(physical)) {
      joined_.append(strip_backslash(physical));
      joined_.push_back(' ');
      if (pos_ >= text_.size()) break;
      physical = take_physical();
      if (!ends_with_backslash(physical)) joined_.append(physical);
    }
    line = joined_;
    return true;
  }
  // Number (from 1) of the first physical line of the line last returned.
  std::size_t line_number() const { return line_; }
  // Byte offset just after the line last returned.
  std::size_t offset() const { return pos_; }

 private:
  std::string_view take_physical() {
    std::size_t end = pos_;
    while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
    std::string_view physical = text_.substr(pos_, end - pos_);
    if (end < text_.size() && text_[end] == '\r') ++end;
    if (end < text_.size() && text_[end] == '\n') ++end;
    pos_ = end;
    ++next_physical_;
    return physical;
  }
  static std::string_view trim_right(std::string_view s) {
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
  }
  // A comment ending in a backslash (a Windows path) does not swallow the next line.
  static bool is_comment(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size() && is_space(s[i])) ++i;
    return i < s.size() && s[i] == '#';
  }
  static bool ends_with_backslash(std::string_view s) {
    s = trim_right(s);
    return !s.empty() && s.back() == '\\';
  }
  static std::string_view strip_backslash(std::string_view s) {
    s = trim_right(s);
    s.remove_suffix(1);
    return s;
  }

  std::string_view text_;
  bool continuations_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  std::size_t next_physical_ = 1;
  std::string joined_;
};

// Tokens across line breaks (formats whose data is whitespace-separated, e.g. ASCII PLY),
// with the line number of the token last returned; `#`-comments are not skipped.
class TokenStream {
 public:
  TokenStream(std::string_view text, std::size_t first_line)
      : text_(text), line_(first_line) {}

  bool next(std::string_view& tok) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
      } else if (c == '\r') {
        if (pos_ + 1 >= text_.size() || text_[pos_ + 1] != '\n') ++line_;
      } else if (!is_space(c)) {
        break;
      }
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    tok = text_.substr(start, pos_ - start);
    return true;
  }
  std::size_t line_number() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_;
};

}  // namespace bcs::detail
