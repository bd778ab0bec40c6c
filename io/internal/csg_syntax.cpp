// A hand-written scanner and recursive-descent parser for the .csg syntax (csg_syntax.h).
#include "io/internal/csg_syntax.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "io/internal/text_scanner.h"
#include "kernel/core/error.h"
#include "kernel/core/limits.h"

namespace gestalt::internal {
namespace {

class Parser {
 public:
  Parser(std::string_view text, const std::string& name, std::uint32_t maxDepth) : text_(text), name_(name), maxDepth_(maxDepth) {}

  std::vector<CsgNode> File() {
    std::vector<CsgNode> nodes;
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    for (;;) {
      Skip();
      if (pos_ >= text_.size()) return nodes;
      nodes.push_back(Statement(0));
    }
  }

 private:
  [[noreturn]] void Fail(const CsgPlace& at, const std::string& message) const {
    throw ParseError(FileLocation{.file = name_, .line = at.line, .column = at.column}, message);
  }
  CsgPlace Here() const { return {line_, pos_ - lineStart_ + 1}; }
  std::string DescribeHere() const {
    if (pos_ >= text_.size()) return "end of file";
    std::size_t end = pos_ + 1;
    if (IsIdent(text_[pos_]))
      while (end < text_.size() && IsIdent(text_[end])) ++end;
    return QuoteForMessage(text_.substr(pos_, end - pos_));
  }
  [[noreturn]] void Expected(const std::string& what) const {
    Fail(Here(), "expected " + what + ", found " + DescribeHere());
  }
  static bool IsIdent(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$'; }

  // Skips blanks, line ends and comments.
  void Skip() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++pos_;
        ++line_;
        lineStart_ = pos_;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f') {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        const CsgPlace start = Here();
        pos_ += 2;
        for (;;) {
          if (pos_ + 1 >= text_.size()) Fail(start, "unterminated comment");
          if (text_[pos_] == '*' && text_[pos_ + 1] == '/') {
            pos_ += 2;
            break;
          }
          if (text_[pos_] == '\n') {
            ++line_;
            lineStart_ = pos_ + 1;
          }
          ++pos_;
        }
      } else {
        return;
      }
    }
  }
  bool Accept(char c) {
    Skip();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void Require(char c, const char* what) {
    if (!Accept(c)) Expected(what);
  }
  std::string Identifier(const char* what) {
    Skip();
    const std::size_t start = pos_;
    if (pos_ < text_.size() && (std::isalpha(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_' || text_[pos_] == '$')) {
      while (pos_ < text_.size() && IsIdent(text_[pos_])) ++pos_;
    }
    if (pos_ == start) Expected(what);
    return std::string(text_.substr(start, pos_ - start));
  }

  CsgNode Statement(int depth) {
    if (std::uint32_t(depth) >= maxDepth_) Fail(Here(), "nesting " + std::to_string(depth + 1) + " levels deep" + LimitHint(maxDepth_, "levels", "--max-depth", "depth"));
    CsgNode node;
    Skip();
    node.place = Here();
    // Modifiers: '*' (disable) wins over '%' (background), which wins over '!' and '#'.
    auto rank = [](char m) { return m == '*' ? 4 : m == '%' ? 3 : m == '!' ? 2 : m == '#' ? 1 : 0; };
    while (pos_ < text_.size() && rank(text_[pos_]) > 0) {
      if (rank(text_[pos_]) > rank(node.modifier)) node.modifier = text_[pos_];
      ++pos_;
      Skip();
    }
    node.place = Here();
    node.name = Identifier("a module name such as cube or union");
    Require('(', "'(' after the module name");
    Skip();
    if (!Accept(')')) {
      for (;;) {
        node.arguments.push_back(Argument(depth));
        if (Accept(')')) break;
        Require(',', "',' or ')' in the argument list");
      }
    }
    if (Accept(';')) return node;
    if (!Accept('{')) Expected("';' or '{' after the arguments of " + node.name + "()");
    for (;;) {
      Skip();
      if (pos_ >= text_.size()) Expected("'}' closing " + node.name + "() { ... } opened at line " + std::to_string(node.place.line));
      if (Accept('}')) break;
      node.children.push_back(Statement(depth + 1));
    }
    return node;
  }

  CsgArgument Argument(int depth) {
    CsgArgument arg;
    Skip();
    arg.place = Here();
    // name = value, or a positional value
    const std::size_t save = pos_, saveLine = line_, saveStart = lineStart_;
    if (pos_ < text_.size() && (std::isalpha(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_' || text_[pos_] == '$')) {
      std::string id = Identifier("an argument");
      if (Accept('=')) {
        arg.name = std::move(id);
      } else {
        pos_ = save;
        line_ = saveLine;
        lineStart_ = saveStart;
      }
    }
    arg.value = Value(depth);
    return arg;
  }

  CsgValue Value(int depth) {
    if (std::uint32_t(depth) >= maxDepth_) Fail(Here(), "nesting " + std::to_string(depth + 1) + " levels deep" + LimitHint(maxDepth_, "levels", "--max-depth", "depth"));
    Skip();
    CsgValue v;
    v.place = Here();
    if (pos_ >= text_.size()) Expected("a value");
    const char c = text_[pos_];
    if (c == '[') {
      ++pos_;
      v.kind = CsgValue::Kind::kVector;
      if (Accept(']')) return v;
      for (;;) {
        v.items.push_back(Value(depth + 1));
        if (Accept(']')) return v;
        Require(',', "',' or ']' in a vector");
      }
    }
    if (c == '"') {
      ++pos_;
      v.kind = CsgValue::Kind::kString;
      for (;;) {
        if (pos_ >= text_.size() || text_[pos_] == '\n') Fail(v.place, "unterminated string");
        const char d = text_[pos_++];
        if (d == '"') return v;
        if (d == '\\' && pos_ < text_.size()) {
          const char e = text_[pos_++];
          v.text += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;
        } else {
          v.text += d;
        }
      }
    }
    if (c == '-' || c == '+' || c == '.' || std::isdigit(static_cast<unsigned char>(c))) {
      const char* begin = text_.data() + pos_ + (c == '+' ? 1 : 0);
      const char* end = text_.data() + text_.size();
      double value = 0.0;
      const auto [ptr, ec] = std::from_chars(begin, end, value);
      // OpenSCAD writes a computed infinity or NaN as inf, -inf, nan or -nan.
      if (ec != std::errc() || ptr == begin || (ptr < end && IsIdent(*ptr))) Expected("a number");
      pos_ = std::size_t(ptr - text_.data());
      v.kind = CsgValue::Kind::kNumber;
      v.number = value;
      return v;
    }
    if (IsIdent(c)) {
      const std::string id = Identifier("a value");
      if (id == "true" || id == "false") {
        v.kind = CsgValue::Kind::kBool;
        v.boolean = id == "true";
        return v;
      }
      if (id == "undef") return v;
      if (id == "inf" || id == "nan") {
        v.kind = CsgValue::Kind::kNumber;
        v.number = id == "inf" ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
        return v;
      }
      Fail(v.place, "expected a value (number, true, false, undef, string or vector), found '" + id + "'");
    }
    Expected("a value (number, true, false, undef, string or vector)");
  }

  std::string_view text_;
  const std::string& name_;
  std::uint32_t maxDepth_;
  std::size_t pos_ = 0;
  std::uint64_t line_ = 1;
  std::size_t lineStart_ = 0;
};

}  // namespace

const char* ToString(CsgValue::Kind kind) {
  switch (kind) {
    case CsgValue::Kind::kNumber: return "a number";
    case CsgValue::Kind::kBool: return "a boolean";
    case CsgValue::Kind::kUndef: return "undef";
    case CsgValue::Kind::kString: return "a string";
    case CsgValue::Kind::kVector: return "a vector";
  }
  return "?";
}

std::vector<CsgNode> ParseCsg(std::string_view text, const std::string& name, std::uint32_t maxDepth) {
  return Parser(text, name, maxDepth).File();
}

}  // namespace gestalt::internal
