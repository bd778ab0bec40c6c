// The syntax of OpenSCAD .csg files (what `openscad -o x.csg` writes): a tree of module
// calls `[modifiers] name(arguments) { children }` or `... ;`, arguments `name = value` or
// positional, values numbers, true / false / undef, strings and vectors. Comments (// and
// /* */) are skipped. Every node and value keeps its line and column for error messages.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace gestalt::internal {

struct CsgPlace {
  std::uint64_t line = 0;
  std::uint64_t column = 0;
};

struct CsgValue {
  enum class Kind { kNumber, kBool, kUndef, kString, kVector };
  Kind kind = Kind::kUndef;
  double number = 0.0;
  bool boolean = false;
  std::string text;
  std::vector<CsgValue> items;
  CsgPlace place;
};
const char* ToString(CsgValue::Kind kind);

struct CsgArgument {
  std::string name;  // empty for a positional argument
  CsgValue value;
  CsgPlace place;
};

struct CsgNode {
  std::string name;
  char modifier = 0;  // one of % # ! * or 0
  std::vector<CsgArgument> arguments;
  std::vector<CsgNode> children;
  CsgPlace place;
};

// Parses a whole file into its top-level nodes; throws ParseError at file:line:column naming
// what was expected. Blocks or vectors nested `maxDepth` deep or deeper are refused (Limits::depth):
// the parser, the builder and the CSG tree's evaluation recurse, each level costing at most
// ~2 kB of stack, so the default 1000 levels need ~2 MB of the 8 MB main stack.
std::vector<CsgNode> ParseCsg(std::string_view text, const std::string& name, std::uint32_t maxDepth);

}  // namespace gestalt::internal
