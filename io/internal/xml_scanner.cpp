#include "io/internal/xml_scanner.h"

#include <charconv>
#include <cmath>
#include <cstring>

#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool IsNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ':' || c == '-' ||
         c == '.' || static_cast<unsigned char>(c) >= 0x80;
}

void AppendUtf8(std::string& out, std::uint32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

}  // namespace

XmlScanner::XmlScanner(std::string_view text, std::string name, bool allowDoctype)
    : text_(text), file_(std::move(name)), cur_(text.data()), end_(text.data() + text.size()), allowDoctype_(allowDoctype) {
  if (text_.starts_with("\xEF\xBB\xBF")) cur_ += 3;  // UTF-8 byte order mark
}

void XmlScanner::FailAt(const char* at, const std::string& message) const {
  FileLocation where{.file = file_, .line = 1, .column = 1};
  for (const char* p = text_.data(); p < at && p < end_; ++p) {
    if (*p == '\n') ++where.line, where.column = 1;
    else ++where.column;
  }
  throw ParseError(where, message);
}

void XmlScanner::Fail(const std::string& message) const { FailAt(elementAt_ ? elementAt_ : cur_, message); }

void XmlScanner::FailAttribute(std::string_view attribute, const std::string& message) const {
  const Attr* a = Find(attribute);
  FailAt(a ? a->name.data() : elementAt_, message);
}

void XmlScanner::SkipSpace() {
  while (cur_ < end_ && IsSpace(*cur_)) ++cur_;
}

void XmlScanner::SkipPast(std::string_view terminator, const char* what) {
  const char* start = cur_;
  const std::string_view rest(cur_, static_cast<std::size_t>(end_ - cur_));
  const std::size_t at = rest.find(terminator);
  if (at == std::string_view::npos) FailAt(start, std::string("unterminated ") + what);
  cur_ += at + terminator.size();
}

std::string_view XmlScanner::ReadName() {
  const char* start = cur_;
  while (cur_ < end_ && IsNameChar(*cur_)) ++cur_;
  if (cur_ == start) FailAt(start, cur_ < end_ ? std::string("expected a name, found '") + *cur_ + "'" : "expected a name, found the end of the part");
  return {start, static_cast<std::size_t>(cur_ - start)};
}

XmlScanner::Event XmlScanner::Next() {
  if (pendingEnd_) {
    pendingEnd_ = false;
    return event_ = Event::kEnd;
  }
  if (event_ == Event::kEnd) open_.pop_back();
  attrs_.clear();
  while (true) {
    const char* lt = static_cast<const char*>(std::memchr(cur_, '<', static_cast<std::size_t>(end_ - cur_)));
    if (lt == nullptr) {
      if (!open_.empty()) FailAt(end_, "the part ends inside <" + std::string(open_.back()) + ">");
      if (!rootSeen_) FailAt(end_, "the part has no root element");
      cur_ = end_;
      return event_ = Event::kDone;
    }
    if (open_.empty() && rootSeen_) {
      cur_ = lt;
      const std::string_view rest(cur_, static_cast<std::size_t>(end_ - cur_));
      if (!rest.starts_with("<!--") && !rest.starts_with("<?")) FailAt(lt, "content after the root element");
    }
    cur_ = lt;
    const std::string_view rest(cur_, static_cast<std::size_t>(end_ - cur_));
    if (rest.starts_with("<!--")) {
      cur_ += 4;
      SkipPast("-->", "comment");
    } else if (rest.starts_with("<?")) {
      cur_ += 2;
      SkipPast("?>", "processing instruction");
    } else if (rest.starts_with("<![CDATA[")) {
      cur_ += 9;
      SkipPast("]]>", "CDATA section");
    } else if (allowDoctype_ && !rootSeen_ && rest.starts_with("<!DOCTYPE")) {
      // Up to the '>' that is not inside the internal subset [...] or a quoted literal.
      char quote = 0;
      int depth = 0;
      for (cur_ += 9; cur_ < end_; ++cur_) {
        const char c = *cur_;
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '[') {
          ++depth;
        } else if (c == ']') {
          --depth;
        } else if (c == '>' && depth <= 0) {
          break;
        }
      }
      if (cur_ >= end_) FailAt(lt, "the DOCTYPE declaration is not closed");
      ++cur_;
    } else if (rest.starts_with("<!")) {
      FailAt(lt, allowDoctype_ ? "a declaration other than one DOCTYPE before the root element"
                               : "DOCTYPE and other declarations are not accepted in 3MF");
    } else if (rest.starts_with("</")) {
      elementAt_ = lt;
      cur_ += 2;
      name_ = ReadName();
      SkipSpace();
      if (cur_ >= end_ || *cur_ != '>') FailAt(cur_, "expected '>' to close </" + std::string(name_));
      ++cur_;
      if (open_.empty() || open_.back() != name_) {
        std::string open = "any open element";
        if (!open_.empty()) open = std::string("<").append(open_.back()).append(">");
        FailAt(lt, "</" + std::string(name_) + "> does not match " + open);
      }
      return event_ = Event::kEnd;
    } else {
      elementAt_ = lt;
      ++cur_;
      name_ = ReadName();
      while (true) {
        const char* before = cur_;
        SkipSpace();
        if (cur_ >= end_) FailAt(lt, "the part ends inside the tag <" + std::string(name_));
        if (*cur_ == '>' || *cur_ == '/') break;
        if (cur_ == before) FailAt(cur_, "expected a space before the next attribute of <" + std::string(name_) + ">");
        const char* nameAt = cur_;
        const std::string_view attr = ReadName();
        SkipSpace();
        if (cur_ >= end_ || *cur_ != '=') FailAt(cur_, "expected '=' after the attribute " + std::string(attr));
        ++cur_;
        SkipSpace();
        if (cur_ >= end_ || (*cur_ != '"' && *cur_ != '\'')) FailAt(cur_, "expected a quoted value for the attribute " + std::string(attr));
        const char quote = *cur_++;
        const char* value = cur_;
        const char* close = static_cast<const char*>(std::memchr(cur_, quote, static_cast<std::size_t>(end_ - cur_)));
        if (close == nullptr) FailAt(value - 1, "unterminated value of the attribute " + std::string(attr));
        if (std::memchr(value, '<', static_cast<std::size_t>(close - value))) FailAt(value, "'<' inside the value of " + std::string(attr));
        cur_ = close + 1;
        if (Find(attr)) FailAt(nameAt, "attribute " + std::string(attr) + " given twice");
        attrs_.push_back({attr, {value, static_cast<std::size_t>(close - value)}});
      }
      const bool empty = *cur_ == '/';
      if (empty && (cur_ + 1 >= end_ || cur_[1] != '>')) FailAt(cur_, "expected '/>'");
      cur_ += empty ? 2 : 1;
      if (open_.empty() && rootSeen_) FailAt(lt, "a second root element");
      rootSeen_ = true;
      open_.push_back(name_);
      pendingEnd_ = empty;
      return event_ = Event::kStart;
    }
  }
}

std::string_view XmlScanner::LocalName() const {
  const std::size_t colon = name_.find(':');
  return colon == std::string_view::npos ? name_ : name_.substr(colon + 1);
}

const XmlScanner::Attr* XmlScanner::Find(std::string_view name) const {
  for (const Attr& a : attrs_) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

std::optional<std::string_view> XmlScanner::Attribute(std::string_view name) const {
  const Attr* a = Find(name);
  if (a == nullptr) return std::nullopt;
  return a->value;
}

std::optional<std::string> XmlScanner::AttributeText(std::string_view name) const {
  const Attr* a = Find(name);
  if (a == nullptr) return std::nullopt;
  std::string out;
  const std::string_view v = a->value;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] != '&') {
      out += v[i];
      continue;
    }
    const std::size_t semi = v.find(';', i);
    if (semi == std::string_view::npos) FailAt(v.data() + i, "'&' without ';' in the value of " + std::string(name));
    const std::string_view ref = v.substr(i + 1, semi - i - 1);
    if (ref == "amp") out += '&';
    else if (ref == "lt") out += '<';
    else if (ref == "gt") out += '>';
    else if (ref == "quot") out += '"';
    else if (ref == "apos") out += '\'';
    else if (ref.starts_with('#')) {
      const bool hex = ref.size() > 1 && ref[1] == 'x';
      std::uint32_t c = 0;
      const char* first = ref.data() + (hex ? 2 : 1);
      const auto [end, ec] = std::from_chars(first, ref.data() + ref.size(), c, hex ? 16 : 10);
      if (ec != std::errc() || end != ref.data() + ref.size() || first == end || c > 0x10FFFF) {
        FailAt(v.data() + i, "bad character reference &" + std::string(ref) + ";");
      }
      AppendUtf8(out, c);
    } else {
      FailAt(v.data() + i, "unknown entity &" + std::string(ref) + ";");
    }
    i = semi;
  }
  return out;
}

double XmlScanner::Double(std::string_view name) const {
  const Attr* a = Find(name);
  if (a == nullptr) Fail("<" + std::string(name_) + "> has no attribute " + std::string(name));
  std::string_view v = a->value;
  while (!v.empty() && IsSpace(v.front())) v.remove_prefix(1);
  while (!v.empty() && IsSpace(v.back())) v.remove_suffix(1);
  if (v.starts_with('+')) v.remove_prefix(1);
  double d = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && end == v.data() + v.size() && !std::isfinite(d))) {
    FailAt(a->value.data(), std::string(name) + "=\"" + std::string(a->value) + "\" is not a finite number");
  }
  if (ec != std::errc() || end != v.data() + v.size() || v.empty()) {
    FailAt(a->value.data(), "expected a number for " + std::string(name) + ", found \"" + std::string(a->value) + "\"");
  }
  return d;
}

std::uint32_t XmlScanner::Unsigned(std::string_view name) const {
  const Attr* a = Find(name);
  if (a == nullptr) Fail("<" + std::string(name_) + "> has no attribute " + std::string(name));
  const std::string_view v = a->value;
  std::uint32_t u = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), u);
  if (ec != std::errc() || end != v.data() + v.size() || v.empty()) {
    FailAt(v.data(), "expected a non-negative integer (below 2^32) for " + std::string(name) + ", found \"" + std::string(v) + "\"");
  }
  return u;
}

std::string_view XmlScanner::Text() const {
  if (event_ != Event::kStart || pendingEnd_) return {};
  const char* lt = static_cast<const char*>(std::memchr(cur_, '<', static_cast<std::size_t>(end_ - cur_)));
  return std::string_view(cur_, static_cast<std::size_t>((lt ? lt : end_) - cur_));
}

void XmlScanner::SkipElement() {
  const std::size_t depth = open_.size();
  while (true) {
    const Event e = Next();
    if (e == Event::kEnd && open_.size() == depth) return;
  }
}

}  // namespace gestalt::internal
