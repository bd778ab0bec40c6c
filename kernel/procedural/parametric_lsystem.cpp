#include "kernel/procedural/parametric_lsystem.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "kernel/core/error.h"
#include "kernel/procedural/internal/hash.h"
#include "kernel/procedural/internal/lsystem_expr.h"

namespace gestalt {
namespace {

using internal::ExprPtr;

bool IsOpen(char c, bool paren) { return c == '[' || (paren && c == '('); }
bool IsClose(char c, bool paren) { return c == ']' || (paren && c == ')'); }

std::size_t SkipSpace(const std::string& s, std::size_t i) {
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return i;
}

// The index of the ')' closing the '(' at `open`, or npos.
std::size_t CloseParen(const std::string& s, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    if (s[i] == '(') ++depth;
    if (s[i] == ')' && --depth == 0) return i;
  }
  return std::string::npos;
}

// The comma-separated parts of s[begin, end) at parenthesis depth 0.
std::vector<std::string> SplitArgs(const std::string& s, std::size_t begin, std::size_t end) {
  std::vector<std::string> parts(1);
  int depth = 0;
  for (std::size_t i = begin; i < end; ++i) {
    if (s[i] == '(') ++depth;
    if (s[i] == ')') --depth;
    if (s[i] == ',' && depth == 0) {
      parts.emplace_back();
      continue;
    }
    parts.back() += s[i];
  }
  return parts;
}

// Brackets of a symbol sequence balance (both kinds, properly nested).
void CheckBalanced(const std::string& symbols, bool paren, const std::string& what) {
  std::string stack;
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    const char c = symbols[i];
    if (IsOpen(c, paren)) stack.push_back(c);
    if (IsClose(c, paren)) {
      const char want = c == ']' ? '[' : '(';
      if (stack.empty() || stack.back() != want) {
        throw InvalidInput(what + ": '" + std::string(1, c) + "' at module " + std::to_string(i) + " closes no '" +
                           std::string(1, want) + "'");
      }
      stack.pop_back();
    }
  }
  if (!stack.empty()) throw InvalidInput(what + ": a '" + std::string(1, stack.back()) + "' is never closed");
}

struct Pattern {
  char symbol = 0;
  std::size_t params = 0;
  std::size_t firstVar = 0;  // index of its first formal parameter among the rule's names
};

struct SuccessorModule {
  char symbol = 0;
  std::vector<ExprPtr> args;
};

struct Rule {
  std::vector<Pattern> left, right;
  Pattern pred;
  ExprPtr condition;  // null: always
  std::vector<SuccessorModule> successor;
  std::size_t varCount = 0;
  double weight = 1.0;
  std::string what;  // "rule <i> '<text>'"
};

// Parses a predecessor or context module list with formal parameters: "A(x,y) B C(z)".
std::vector<Pattern> ParsePatterns(const std::string& s, bool paren, std::vector<std::string>& names, const std::string& what) {
  std::vector<Pattern> out;
  for (std::size_t i = SkipSpace(s, 0); i < s.size(); i = SkipSpace(s, i)) {
    Pattern p;
    p.symbol = s[i++];
    if (!std::isprint(static_cast<unsigned char>(p.symbol))) throw InvalidInput(what + ": a symbol must be printable");
    if (IsOpen(p.symbol, paren) || IsClose(p.symbol, paren) || (!paren && (p.symbol == '(' || p.symbol == ')'))) {
      throw InvalidInput(what + ": a predecessor or context cannot hold '" + std::string(1, p.symbol) + "'");
    }
    p.firstVar = names.size();
    const std::size_t j = SkipSpace(s, i);
    if (!paren && j < s.size() && s[j] == '(') {
      const std::size_t close = CloseParen(s, j);
      if (close == std::string::npos) throw InvalidInput(what + ": '(' at column " + std::to_string(j + 1) + " is never closed");
      for (std::string name : SplitArgs(s, j + 1, close)) {
        const std::size_t a = name.find_first_not_of(" \t"), b = name.find_last_not_of(" \t");
        name = a == std::string::npos ? std::string() : name.substr(a, b - a + 1);
        const bool ok = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                        name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") ==
                            std::string::npos;
        if (!ok) throw InvalidInput(what + ": '" + name + "' is not a parameter name");
        for (const std::string& n : names)
          if (n == name) throw InvalidInput(what + ": the parameter '" + name + "' is named twice");
        names.push_back(name);
        ++p.params;
      }
      i = close + 1;
    }
    out.push_back(p);
  }
  return out;
}

std::vector<SuccessorModule> ParseSuccessor(const std::string& s, bool paren, const std::vector<std::string>& names,
                                            const std::string& what) {
  std::vector<SuccessorModule> out;
  std::string symbols;
  for (std::size_t i = SkipSpace(s, 0); i < s.size(); i = SkipSpace(s, i)) {
    SuccessorModule m;
    m.symbol = s[i++];
    if (!paren && m.symbol == ')') throw InvalidInput(what + ": ')' at column " + std::to_string(i) + " closes no '('");
    if (!paren && m.symbol == '(') throw InvalidInput(what + ": '(' at column " + std::to_string(i) + " follows no symbol");
    if (!paren && i < s.size() && s[i] == '(') {
      const std::size_t close = CloseParen(s, i);
      if (close == std::string::npos) throw InvalidInput(what + ": '(' at column " + std::to_string(i + 1) + " is never closed");
      for (const std::string& arg : SplitArgs(s, i + 1, close)) m.args.push_back(internal::ParseExpr(arg, names, what));
      i = close + 1;
    }
    symbols += m.symbol;
    out.push_back(std::move(m));
  }
  CheckBalanced(symbols, paren, what + " successor");
  return out;
}

Rule ParseRule(const ParametricRule& r, std::size_t index, bool paren) {
  Rule rule;
  rule.what = "rule " + std::to_string(index) + " '" + r.text + "'";
  if (!(r.weight > 0.0) || !std::isfinite(r.weight)) throw InvalidInput(rule.what + ": the weight must be positive");
  rule.weight = r.weight;
  const std::size_t arrow = r.text.find("->");
  if (arrow == std::string::npos) throw InvalidInput(rule.what + ": expected '->'");
  std::string head = r.text.substr(0, arrow);
  std::string condition;
  // ':' at depth 0 starts the condition.
  int depth = 0;
  for (std::size_t i = 0; i < head.size(); ++i) {
    if (!paren && head[i] == '(') ++depth;
    if (!paren && head[i] == ')') --depth;
    if (head[i] == ':' && depth == 0) {
      condition = head.substr(i + 1);
      head = head.substr(0, i);
      break;
    }
  }
  std::string left, right;
  depth = 0;
  std::size_t lt = std::string::npos, gt = std::string::npos;
  for (std::size_t i = 0; i < head.size(); ++i) {
    if (!paren && head[i] == '(') ++depth;
    if (!paren && head[i] == ')') --depth;
    if (depth == 0 && head[i] == '<' && lt == std::string::npos) lt = i;
    if (depth == 0 && head[i] == '>' && gt == std::string::npos) gt = i;
  }
  if (gt != std::string::npos && lt != std::string::npos && gt < lt) throw InvalidInput(rule.what + ": '>' before '<'");
  std::string pred = head;
  if (gt != std::string::npos) {
    right = pred.substr(gt + 1);
    pred = pred.substr(0, gt);
  }
  if (lt != std::string::npos) {
    left = pred.substr(0, lt);
    pred = pred.substr(lt + 1);
  }
  std::vector<std::string> names;
  rule.left = ParsePatterns(left, paren, names, rule.what);
  const std::vector<Pattern> preds = ParsePatterns(pred, paren, names, rule.what);
  if (preds.size() != 1) throw InvalidInput(rule.what + ": the predecessor must be one module");
  rule.pred = preds[0];
  rule.right = ParsePatterns(right, paren, names, rule.what);
  rule.varCount = names.size();
  if (condition.find_first_not_of(" \t") != std::string::npos) rule.condition = internal::ParseExpr(condition, names, rule.what);
  rule.successor = ParseSuccessor(r.text.substr(arrow + 2), paren, names, rule.what);
  return rule;
}

std::string Number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace

struct ParametricLSystem::Compiled {
  std::vector<Rule> rules;
  std::array<std::vector<std::uint32_t>, 256> bySymbol{};
};

ModuleWord ParseModuleWord(const std::string& text, bool paren, const std::string& what) {
  ModuleWord word;
  std::string symbols;
  for (std::size_t i = SkipSpace(text, 0); i < text.size(); i = SkipSpace(text, i)) {
    Module m;
    m.symbol = text[i++];
    if (!std::isprint(static_cast<unsigned char>(m.symbol))) {
      throw InvalidInput(what + ": a non-printable symbol at column " + std::to_string(i));
    }
    if (!paren && (m.symbol == '(' || m.symbol == ')')) {
      throw InvalidInput(what + ": '" + std::string(1, m.symbol) + "' at column " + std::to_string(i) +
                         " is not after a symbol (parameters are written A(1,2))");
    }
    if (!paren && i < text.size() && text[i] == '(') {
      const std::size_t close = CloseParen(text, i);
      if (close == std::string::npos) throw InvalidInput(what + ": '(' at column " + std::to_string(i + 1) + " is never closed");
      for (const std::string& arg : SplitArgs(text, i + 1, close)) {
        char* end = nullptr;
        const double v = std::strtod(arg.c_str(), &end);
        if (end == arg.c_str() || SkipSpace(arg, static_cast<std::size_t>(end - arg.c_str())) != arg.size() || !std::isfinite(v)) {
          throw InvalidInput(what + ": '" + arg + "' at column " + std::to_string(i + 2) + " is not a finite number");
        }
        m.params.push_back(v);
      }
      i = close + 1;
    }
    symbols += m.symbol;
    word.push_back(std::move(m));
  }
  CheckBalanced(symbols, paren, what);
  return word;
}

std::string ToString(const ModuleWord& word) {
  std::string out;
  for (const Module& m : word) {
    out += m.symbol;
    if (m.params.empty()) continue;
    out += '(';
    for (std::size_t i = 0; i < m.params.size(); ++i) {
      if (i > 0) out += ',';
      out += Number(m.params[i]);
    }
    out += ')';
  }
  return out;
}

ParametricLSystem::ParametricLSystem(const std::string& axiom, const std::vector<ParametricRule>& rules,
                                     ParametricOptions options)
    : axiom_(ParseModuleWord(axiom, options.parenBranches, "ParametricLSystem: axiom")),
      options_(std::move(options)),
      compiled_(std::make_unique<Compiled>()) {
  for (std::size_t i = 0; i < rules.size(); ++i) {
    Rule r = ParseRule(rules[i], i, options_.parenBranches);
    r.what = "ParametricLSystem: " + r.what;
    compiled_->bySymbol[static_cast<unsigned char>(r.pred.symbol)].push_back(static_cast<std::uint32_t>(i));
    compiled_->rules.push_back(std::move(r));
  }
}

ParametricLSystem::~ParametricLSystem() = default;
ParametricLSystem::ParametricLSystem(ParametricLSystem&&) noexcept = default;
ParametricLSystem& ParametricLSystem::operator=(ParametricLSystem&&) noexcept = default;
std::size_t ParametricLSystem::RuleCount() const { return compiled_->rules.size(); }

ModuleWord ParametricLSystem::Derive(int iterations, std::size_t maxLength) const {
  if (iterations < 0 || iterations > kMaxLSystemIterations) {
    throw InvalidInput("ParametricLSystem: iterations must be in [0, " + std::to_string(kMaxLSystemIterations) + "], not " +
                       std::to_string(iterations));
  }
  const bool paren = options_.parenBranches;
  std::array<bool, 256> ignored{};
  for (char c : options_.ignore) ignored[static_cast<unsigned char>(c)] = true;
  ModuleWord word = axiom_;
  std::vector<std::uint64_t> paths(word.size());
  const std::uint64_t root = internal::Mix64(options_.seed ^ 0x6c73797374656dULL);
  for (std::size_t i = 0; i < word.size(); ++i) paths[i] = internal::HashCombine(root, i);
  std::vector<double> vars;
  std::vector<std::uint32_t> matching;
  for (int gen = 1; gen <= iterations; ++gen) {
    // Matching brackets, for the context walks.
    std::vector<std::size_t> match(word.size(), 0), stack;
    for (std::size_t i = 0; i < word.size(); ++i) {
      if (IsOpen(word[i].symbol, paren)) stack.push_back(i);
      if (IsClose(word[i].symbol, paren)) {
        match[i] = stack.back();
        match[stack.back()] = i;
        stack.pop_back();
      }
    }
    const auto fits = [&](const Module& m, const Pattern& p) {
      if (m.symbol != p.symbol || m.params.size() != p.params) return false;
      std::copy(m.params.begin(), m.params.end(), vars.begin() + static_cast<std::ptrdiff_t>(p.firstVar));
      return true;
    };
    const auto leftMatches = [&](const Rule& r, std::size_t i) {
      std::ptrdiff_t j = static_cast<std::ptrdiff_t>(i) - 1;
      for (std::size_t k = r.left.size(); k-- > 0;) {
        for (;;) {
          if (j < 0) return false;
          const char c = word[static_cast<std::size_t>(j)].symbol;
          if (ignored[static_cast<unsigned char>(c)] || IsOpen(c, paren)) --j;
          else if (IsClose(c, paren)) j = static_cast<std::ptrdiff_t>(match[static_cast<std::size_t>(j)]) - 1;
          else break;
        }
        if (!fits(word[static_cast<std::size_t>(j)], r.left[k])) return false;
        --j;
      }
      return true;
    };
    const auto rightMatches = [&](const Rule& r, std::size_t i) {
      std::size_t j = i + 1;
      for (const Pattern& p : r.right) {
        for (;;) {
          if (j >= word.size()) return false;
          const char c = word[j].symbol;
          if (ignored[static_cast<unsigned char>(c)]) ++j;
          else if (IsOpen(c, paren)) j = match[j] + 1;
          else if (IsClose(c, paren)) return false;
          else break;
        }
        if (!fits(word[j], p)) return false;
        ++j;
      }
      return true;
    };
    ModuleWord next;
    std::vector<std::uint64_t> nextPaths;
    next.reserve(word.size());
    for (std::size_t i = 0; i < word.size(); ++i) {
      const Module& m = word[i];
      matching.clear();
      double total = 0.0;
      for (std::uint32_t ri : compiled_->bySymbol[static_cast<unsigned char>(m.symbol)]) {
        const Rule& r = compiled_->rules[ri];
        vars.assign(r.varCount, 0.0);
        if (!fits(m, r.pred) || !leftMatches(r, i) || !rightMatches(r, i)) continue;
        if (r.condition && r.condition->Eval(vars) == 0.0) continue;
        matching.push_back(ri);
        total += r.weight;
      }
      const auto tooLong = [&] {
        return InvalidInput("ParametricLSystem: generation " + std::to_string(gen) + " would exceed " +
                            std::to_string(maxLength) + " modules");
      };
      if (matching.empty()) {
        if (next.size() >= maxLength) throw tooLong();
        next.push_back(m);
        nextPaths.push_back(paths[i]);
        continue;
      }
      std::uint32_t chosen = matching[0];
      if (matching.size() > 1) {
        double u = internal::UnitInterval(internal::HashCombine(paths[i], 0x63686f696365ULL)) * total;
        for (std::uint32_t ri : matching) {
          chosen = ri;
          u -= compiled_->rules[ri].weight;
          if (u < 0.0) break;
        }
      }
      const Rule& r = compiled_->rules[chosen];
      // Rebind the chosen rule's names (another rule may have overwritten vars).
      vars.assign(r.varCount, 0.0);
      fits(m, r.pred);
      leftMatches(r, i);
      rightMatches(r, i);
      for (std::size_t c = 0; c < r.successor.size(); ++c) {
        if (next.size() >= maxLength) throw tooLong();
        Module out{r.successor[c].symbol, {}};
        for (const ExprPtr& e : r.successor[c].args) {
          const double v = e->Eval(vars);
          if (!std::isfinite(v)) {
            throw InvalidInput(r.what + ": computed a non-finite parameter in generation " + std::to_string(gen));
          }
          out.params.push_back(v);
        }
        next.push_back(std::move(out));
        nextPaths.push_back(internal::HashCombine(paths[i], c));
      }
    }
    word = std::move(next);
    paths = std::move(nextPaths);
  }
  return word;
}

}  // namespace gestalt
