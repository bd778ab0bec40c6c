// Parametric, conditional and context-sensitive L-systems (lecture 8.3.2, remarks 8.7.3-8.7.5 and
// the "angles and branch lengths stored in the derivation strings"; the rule forms of
// Prusinkiewicz and Lindenmayer, "The Algorithmic Beauty of Plants", 1990, 1.8 and 1.10).
//
// A word is a sequence of modules: a symbol with zero or more real parameters, written
// F(1.5,2) (or, with parenBranches, the lecture's zK grammar where '(' and ')' are branch
// symbols and modules carry no parameters). A rule is written
//     left < A(x, y) > right : condition -> successor
// where left and right (optional) are context module lists with formal parameters, condition
// (optional) an expression (internal/lsystem_expr.h: arithmetic, comparisons, && || !,
// functions), and the successor a module list whose arguments are expressions of the formal
// parameters of the predecessor and its contexts. Example: "A(x): x > 1 -> F(x)[+A(x/2)]".
//
// A generation rewrites every module in parallel. A module is rewritten by the rules whose
// predecessor has its symbol and parameter count, whose contexts match and whose condition holds;
// with one such rule it applies, with several one is chosen with probability proportional to the
// weights by a hash of (seed, the module's path in the derivation), as in LSystem. A module no
// rule matches stays. Context (1.8): the left context is matched on the modules before the
// predecessor, the right context on those after it, skipping the symbols of `ignore`; the
// left context skips whole branches to the left ([...]) and leaves the predecessor's own branch
// through its '['; the right context skips whole branches to the right and never leaves the
// predecessor's branch (a ']' ends the match). Brackets (and, with parenBranches, parentheses)
// must balance in the axiom and every successor.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kernel/procedural/lsystem.h"  // kMaxLSystemIterations, kDefaultMaxLSystemLength

namespace gestalt {

struct Module {
  char symbol = 'F';
  std::vector<double> params;
  friend bool operator==(const Module&, const Module&) = default;
};
using ModuleWord = std::vector<Module>;

struct ParametricRule {
  std::string text;     // "left < A(x) > right : condition -> successor"
  double weight = 1.0;  // among rules that match the same module (> 0)
};

struct ParametricOptions {
  std::string ignore;          // symbols the context match skips (e.g. "+-F")
  bool parenBranches = false;  // '(' ')' are branch symbols (zK grammar), not parameter lists
  std::uint64_t seed = 0;
};

// A word's text: modules with numeric parameters. Throws InvalidInput naming `what` and the
// column for a bad number, an unclosed '(' or unbalanced brackets.
ModuleWord ParseModuleWord(const std::string& text, bool parenBranches = false, const std::string& what = "word");
// The word as text, parameters in the shortest form that reads back exactly: "F(1.5)[+A(0.75)]".
std::string ToString(const ModuleWord& word);

class ParametricLSystem {
 public:
  // Throws InvalidInput naming the rule (its index and text) and the column of a syntax error,
  // an unknown name, a repeated formal parameter, a missing "->", a non-positive weight or
  // unbalanced brackets; and the axiom's errors as ParseModuleWord.
  ParametricLSystem(const std::string& axiom, const std::vector<ParametricRule>& rules, ParametricOptions options = {});
  ~ParametricLSystem();
  ParametricLSystem(ParametricLSystem&&) noexcept;
  ParametricLSystem& operator=(ParametricLSystem&&) noexcept;

  const ModuleWord& Axiom() const { return axiom_; }
  const ParametricOptions& Options() const { return options_; }
  std::size_t RuleCount() const;

  // The word after `iterations` generations (0: the axiom). Throws InvalidInput for iterations
  // outside [0, kMaxLSystemIterations], for a word longer than maxLength modules (naming the
  // generation) and for a non-finite parameter a rule computes (naming the rule).
  ModuleWord Derive(int iterations, std::size_t maxLength = kDefaultMaxLSystemLength) const;

 private:
  struct Compiled;
  ModuleWord axiom_;
  ParametricOptions options_;
  std::unique_ptr<Compiled> compiled_;
};

}  // namespace gestalt
