// A .csg node's arguments by name, each read once (the reader's helper, shared by the files
// that build nodes). Names the node does not know are reported through the warning sink and
// ignored, as OpenSCAD ignores them (its exports carry e.g. `timestamp`).
#pragma once

#include <cmath>
#include <functional>
#include <initializer_list>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "io/internal/csg_syntax.h"
#include "kernel/core/error.h"
#include "kernel/mesh/openscad_primitives.h"

namespace gestalt::internal {

// Where and what: a warning about the .csg file at `place`.
using CsgWarn = std::function<void(const CsgPlace& place, const std::string& message)>;

class CsgArguments {
 public:
  using Kind = CsgValue::Kind;
  CsgArguments(const CsgNode& node, const std::string& file, const CsgWarn& warn, std::initializer_list<const char*> known,
               std::initializer_list<const char*> positional = {})
      : node_(node), file_(file) {
    std::set<std::string> names(known.begin(), known.end());
    std::vector<std::string> order(positional.begin(), positional.end());
    std::size_t nextPositional = 0;
    for (const CsgArgument& a : node.arguments) {
      std::string name = a.name;
      if (name.empty()) {
        if (nextPositional >= order.size()) {
          warn(a.place, node.name + "() takes no further positional argument: ignored");
          continue;
        }
        name = order[nextPositional++];
      }
      if (!names.count(name)) {
        warn(a.place, "unknown argument '" + name + "' for " + node.name + "(): ignored");
        continue;
      }
      if (byName_.count(name)) Fail(a.place, "argument '" + name + "' given twice");
      byName_[name] = &a;
    }
  }
  [[noreturn]] void Fail(const CsgPlace& at, const std::string& message) const {
    throw ParseError(FileLocation{.file = file_, .line = at.line, .column = at.column}, message);
  }
  const CsgValue* Find(const char* name) const {
    auto it = byName_.find(name);
    if (it == byName_.end() || it->second->value.kind == Kind::kUndef) return nullptr;
    return &it->second->value;
  }
  [[noreturn]] void WrongType(const CsgValue& v, const char* name, const char* expected) const {
    Fail(v.place, "argument '" + std::string(name) + "' of " + node_.name + "(): expected " + expected + ", found " +
                      ToString(v.kind));
  }
  double Number(const char* name, double fallback) const {
    const CsgValue* v = Find(name);
    if (!v) return fallback;
    if (v->kind != Kind::kNumber) WrongType(*v, name, "a number");
    return v->number;
  }
  bool Has(const char* name) const { return Find(name) != nullptr; }
  // A boolean; OpenSCAD also takes numbers (non-zero is true), as its exports write auto = [1, 0, 0].
  bool Bool(const char* name, bool fallback) const {
    const CsgValue* v = Find(name);
    if (!v) return fallback;
    return Truth(*v, name);
  }
  bool Truth(const CsgValue& v, const char* name) const {
    if (v.kind == Kind::kNumber) return v.number != 0.0;
    if (v.kind != Kind::kBool) WrongType(v, name, "true or false");
    return v.boolean;
  }
  std::string String(const char* name) const {
    const CsgValue* v = Find(name);
    if (!v) return {};
    if (v->kind != Kind::kString) WrongType(*v, name, "a string");
    return v->text;
  }
  // A vector of `n` numbers (any length for n = 0), or a number repeated (when `scalarOk`).
  std::vector<double> Numbers(const CsgValue& v, const char* name, std::size_t n, bool scalarOk) const {
    if (v.kind == Kind::kNumber && scalarOk) return std::vector<double>(n, v.number);
    if (v.kind != Kind::kVector || (n > 0 && v.items.size() != n)) {
      WrongType(v, name, n == 2 ? "a vector of 2 numbers" : n == 3 ? "a vector of 3 numbers" : n == 4 ? "a vector of 4 numbers" : "a vector of numbers");
    }
    std::vector<double> out;
    for (const CsgValue& item : v.items) {
      if (item.kind != Kind::kNumber) Fail(item.place, "argument '" + std::string(name) + "': expected a number, found " + ToString(item.kind));
      out.push_back(item.number);
    }
    return out;
  }
  // $fn, $fa, $fs. A $fn of +inf gives 3 fragments, as OpenSCAD 2021.01's integer conversion
  // of it does; a NaN is no $fn.
  OpenScadFragments Fragments() const {
    OpenScadFragments f;
    f.fn = Number("$fn", 0.0);
    f.fa = Number("$fa", 12.0);
    f.fs = Number("$fs", 2.0);
    if (std::isinf(f.fn)) f.fn = f.fn > 0 ? 3.0 : 0.0;
    if (std::isnan(f.fn)) f.fn = 0.0;
    if (!std::isfinite(f.fa)) f.fa = 12.0;
    if (!std::isfinite(f.fs)) f.fs = 2.0;
    return f;
  }
  const CsgPlace& Place() const { return node_.place; }

 private:
  const CsgNode& node_;
  const std::string& file_;
  std::map<std::string, const CsgArgument*> byName_;
};

}  // namespace gestalt::internal
