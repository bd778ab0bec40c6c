// A small pull parser for the XML parts of 3MF and for SVG (namespace gestalt::internal):
// elements and their attributes, in order; text, comments, processing instructions and CDATA
// are skipped, a DOCTYPE is refused unless `allowDoctype` (SVG: skipped with its internal
// subset, whose entities are not defined). Well-formedness is checked (matching end tags, one root, quoted
// attributes, no duplicates); every failure is a ParseError at the part's line:column.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gestalt::internal {

class XmlScanner {
 public:
  enum class Event { kStart, kEnd, kDone };

  // `text` must outlive the scanner; `name` is the file in error messages.
  XmlScanner(std::string_view text, std::string name, bool allowDoctype = false);

  // The next start or end of an element (an empty element gives both), or kDone after the root.
  Event Next();
  // The qualified name of the element just started or ended.
  std::string_view Name() const { return name_; }
  // Its local name (after any "prefix:") and whether it had a prefix.
  std::string_view LocalName() const;
  bool HasPrefix() const { return name_.find(':') != std::string_view::npos; }
  // The raw value of the current start element's attribute `name` (entities not decoded).
  std::optional<std::string_view> Attribute(std::string_view name) const;
  // The value with the five predefined entities and character references decoded.
  std::optional<std::string> AttributeText(std::string_view name) const;
  // Attribute `name` as a finite double / an unsigned 32-bit integer; ParseError when it is
  // missing (and no fallback given) or malformed.
  double Double(std::string_view name) const;
  std::uint32_t Unsigned(std::string_view name) const;
  // The raw character data after the start element just read, up to the next markup ('<');
  // empty for an empty element. Entities are not decoded.
  std::string_view Text() const;
  // Skips the rest of the element just started (its children and its end).
  void SkipElement();

  // A ParseError at the current element / at the value of attribute `attribute`.
  [[noreturn]] void Fail(const std::string& message) const;
  [[noreturn]] void FailAttribute(std::string_view attribute, const std::string& message) const;

 private:
  struct Attr {
    std::string_view name, value;
  };
  [[noreturn]] void FailAt(const char* at, const std::string& message) const;
  void SkipPast(std::string_view terminator, const char* what);
  std::string_view ReadName();
  void SkipSpace();
  const Attr* Find(std::string_view name) const;

  std::string_view text_;
  std::string file_;
  const char* cur_;
  const char* end_;
  const char* elementAt_ = nullptr;  // '<' of the current element
  std::string_view name_;
  std::vector<Attr> attrs_;
  std::vector<std::string_view> open_;  // names of the open elements
  Event event_ = Event::kDone;
  bool pendingEnd_ = false;  // an empty element's end comes next
  bool rootSeen_ = false;
  bool allowDoctype_ = false;
};

}  // namespace gestalt::internal
