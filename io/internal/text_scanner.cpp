#include "io/internal/text_scanner.h"

#include <algorithm>

#include "kernel/core/error.h"

namespace gestalt::internal {

std::string QuoteForMessage(std::string_view text) {
  constexpr std::size_t kMaxBytes = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kMaxBytes; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\' && c != '\'') {
      out += static_cast<char>(c);
    } else {
      static const char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (text.size() > kMaxBytes) out += "...";
  return out + "'";
}

void TextScanner::FailAt(const char* at, const std::string& message) const {
  FileLocation where;
  where.file = name_;
  where.line = line_;
  const char* lineStart = lineStart_;
  if (at < lineStart_) {  // a position on an earlier line: count back to it
    where.line -= static_cast<std::uint64_t>(std::count(at, lineStart_, '\n'));
    lineStart = at;
    while (lineStart > begin_ && lineStart[-1] != '\n') --lineStart;
  }
  where.column = static_cast<std::uint64_t>(at - lineStart) + 1;
  where.byteOffset = static_cast<std::uint64_t>(at - begin_);
  throw ParseError(where, message);
}

std::string TextScanner::Describe(const char* at) const {
  if (at == end_) return "end of file";
  if (*at == '\n') return "end of line";
  if (IsBlank(*at)) return "a blank";
  const char* stop = at;
  while (stop != end_ && !IsBlank(*stop) && *stop != '\n') ++stop;
  return QuoteForMessage(Span(at, stop));
}

void TextScanner::FailExtraToken(const char* context) const {
  FailAt(p_, "unexpected " + Describe(p_) + " after " + context);
}

void TextScanner::FailNumber(const char* at, const char* what, bool outOfRange, bool integer) const {
  const std::string kind = integer ? "an integer" : "a number";
  if (outOfRange) FailAt(at, std::string(what) + " " + Describe(at) + " is out of range");
  FailAt(at, std::string("expected ") + what + " (" + kind + "), found " + Describe(at));
}

}  // namespace gestalt::internal
