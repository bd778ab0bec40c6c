// A scanner over text held in memory, shared by the OBJ, OFF, ASCII PLY and ASCII STL readers
// (namespace gestalt::internal). It tracks the line and the column (in bytes, from 1) so every
// error is a ParseError at "file:line:column". Numbers are parsed with std::from_chars.
//
// Blanks are space, tab, CR, VT and FF; a line ends at '\n' (so "\r\n" works). A token is a
// run of bytes that are neither blanks nor '\n'.
#pragma once

#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace gestalt::internal {

// Whether `c` separates tokens on a line.
inline bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// `text` for an error message: quoted, non-printable bytes as \xNN, at most about 40 bytes.
std::string QuoteForMessage(std::string_view text);

class TextScanner {
 public:
  // Scans `text` (which must outlive the scanner); `name` and `firstLine` place its errors.
  TextScanner(std::string_view text, std::string name, std::uint64_t firstLine = 1)
      : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()), lineStart_(text.data()),
        line_(firstLine), name_(std::move(name)) {}

  // True when all the text is consumed.
  bool AtEnd() const { return p_ == end_; }
  // The current line number.
  std::uint64_t Line() const { return line_; }
  // The cursor (for messages that point back at a token).
  const char* Position() const { return p_; }
  // Skips blanks and returns the cursor: where the next token starts (for messages).
  const char* Here() {
    SkipBlanks();
    return p_;
  }
  // The byte at the cursor; '\n' at the end of the text.
  char Peek() const { return p_ != end_ ? *p_ : '\n'; }

  // Skips a UTF-8 byte order mark at the cursor.
  void SkipBom() {
    if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;
  }
  // Skips blanks on the current line.
  void SkipBlanks() {
    while (p_ != end_ && IsBlank(*p_)) ++p_;
  }
  // Skips blanks, line ends and (when `comment` is not 0) comments that start with it.
  void SkipWhitespace(char comment = 0) {
    for (;;) {
      SkipBlanks();
      if (p_ == end_) return;
      if (*p_ == '\n') {
        NewLine();
      } else if (comment != 0 && *p_ == comment) {
        SkipLine();
      } else {
        return;
      }
    }
  }
  // True when only blanks (and a comment that starts with `comment`, if not 0) remain on the line.
  bool AtLineEnd(char comment = 0) {
    SkipBlanks();
    return p_ == end_ || *p_ == '\n' || (comment != 0 && *p_ == comment);
  }
  // Requires the end of the line (see AtLineEnd) and moves to the next line; otherwise a
  // ParseError "unexpected '<token>' after <context>".
  void EndLine(const char* context, char comment = 0) {
    if (!AtLineEnd(comment)) FailExtraToken(context);
    SkipLine();
  }
  // Moves to the start of the next line, whatever the rest of this one holds.
  void SkipLine() {
    const void* nl = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
    if (nl == nullptr) {
      p_ = end_;
      return;
    }
    p_ = static_cast<const char*>(nl);
    NewLine();
  }
  // The next token on this line; empty at the end of the line.
  std::string_view Token() {
    SkipBlanks();
    const char* start = p_;
    while (p_ != end_ && !IsBlank(*p_) && *p_ != '\n') ++p_;
    return std::string_view(start, static_cast<std::size_t>(p_ - start));
  }
  // Whether the byte at the cursor is `c`; consumes it if so.
  bool Consume(char c) {
    if (p_ != end_ && *p_ == c) {
      ++p_;
      return true;
    }
    return false;
  }

  // A number (a leading '+' is accepted; "inf" and "nan" too); `what` names it in errors.
  double Number(const char* what) {
    SkipBlanks();
    const char* start = p_;
    const char* q = (p_ != end_ && *p_ == '+') ? p_ + 1 : p_;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(q, end_, value);
    if (ec != std::errc() || ptr == q || (q != start && (*q == '-' || *q == '+')) || !AtDelimiter(ptr)) {
      FailNumber(start, what, ec == std::errc::result_out_of_range);
    }
    p_ = ptr;
    return value;
  }
  // A finite number: NaN and Inf are a ParseError.
  double Coordinate(const char* what) {
    const char* start = (SkipBlanks(), p_);
    const double value = Number(what);
    if (!(value - value == 0.0)) FailAt(start, std::string(what) + " is " + QuoteForMessage(Span(start, p_)) + ", not a finite number");
    return value;
  }
  // A decimal integer (a leading '+' or '-' is accepted) followed by a blank or the line end.
  std::int64_t Integer(const char* what) {
    SkipBlanks();
    const char* start = p_;
    const std::int64_t value = IntegerPrefix(what);
    if (!AtDelimiter(p_)) FailNumber(start, what, false, true);
    return value;
  }
  // A decimal integer that may be followed by anything (e.g. '/' in an OBJ face).
  std::int64_t IntegerPrefix(const char* what) {
    const char* start = p_;
    const char* q = (p_ != end_ && *p_ == '+') ? p_ + 1 : p_;
    std::int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(q, end_, value);
    if (ec != std::errc() || ptr == q || (q != start && *q == '-')) {
      FailNumber(start, what, ec == std::errc::result_out_of_range, true);
    }
    p_ = ptr;
    return value;
  }
  // Whether `at` ends a token.
  bool AtDelimiter(const char* at) const { return at == end_ || IsBlank(*at) || *at == '\n'; }

  // Throws ParseError at the cursor.
  [[noreturn]] void Fail(const std::string& message) const { FailAt(p_, message); }
  // Throws ParseError at `at` (a position already scanned) with its line and column.
  [[noreturn]] void FailAt(const char* at, const std::string& message) const;
  // "'<token>'", "end of line" or "end of file" for the text at `at`, for messages.
  std::string Describe(const char* at) const;

 private:
  void NewLine() {
    ++p_;
    ++line_;
    lineStart_ = p_;
  }
  std::string_view Span(const char* a, const char* b) const { return std::string_view(a, static_cast<std::size_t>(b - a)); }
  [[noreturn]] void FailExtraToken(const char* context) const;
  [[noreturn]] void FailNumber(const char* at, const char* what, bool outOfRange, bool integer = false) const;

  const char* begin_;
  const char* p_;
  const char* end_;
  const char* lineStart_;
  std::uint64_t line_;
  std::string name_;
};

}  // namespace gestalt::internal
