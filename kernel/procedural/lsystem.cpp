// L-system derivation (lecture 8.3.2): parallel rewriting, counted before it is allocated.
#include "kernel/procedural/lsystem.h"

#include <cctype>
#include <cmath>

#include "kernel/core/error.h"
#include "kernel/procedural/internal/hash.h"

namespace gestalt {
namespace {

std::string Quoted(const Production& p) { return std::string("production '") + p.symbol + " -> " + p.successor + "'"; }

// The path of the k-th symbol of a successor, from its parent's path; the axiom's symbols
// descend from the seed.
std::uint64_t ChildPath(std::uint64_t parent, std::size_t k) { return internal::HashCombine(parent, k + 1); }

}  // namespace

void CheckBrackets(const std::string& word, const std::string& what) {
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < word.size(); ++i) {
    if (word[i] == '[') {
      open.push_back(i);
    } else if (word[i] == ']') {
      if (open.empty()) throw InvalidInput(what + ": ']' at position " + std::to_string(i) + " closes no '['");
      open.pop_back();
    }
  }
  if (!open.empty()) throw InvalidInput(what + ": '[' at position " + std::to_string(open.front()) + " is never closed");
}

LSystem::LSystem(std::string axiom, std::vector<Production> productions, std::uint64_t seed)
    : axiom_(std::move(axiom)), productions_(std::move(productions)), seed_(seed) {
  const auto checkSymbols = [](const std::string& word, const std::string& what) {
    for (std::size_t i = 0; i < word.size(); ++i) {
      if (!std::isgraph(static_cast<unsigned char>(word[i]))) {
        throw InvalidInput("LSystem: " + what + ": symbol at position " + std::to_string(i) +
                           " is not a printable character");
      }
    }
  };
  checkSymbols(axiom_, "axiom");
  CheckBrackets(axiom_, "LSystem: axiom");
  for (std::uint32_t k = 0; k < productions_.size(); ++k) {
    const Production& p = productions_[k];
    const std::string what = Quoted(p);
    if (!std::isgraph(static_cast<unsigned char>(p.symbol))) throw InvalidInput("LSystem: " + what + ": the symbol is not printable");
    if (p.symbol == '[' || p.symbol == ']') throw InvalidInput("LSystem: " + what + ": brackets cannot be rewritten");
    if (!(p.weight > 0.0) || !std::isfinite(p.weight)) {
      throw InvalidInput("LSystem: " + what + ": weight must be positive and finite, not " + std::to_string(p.weight));
    }
    checkSymbols(p.successor, what);
    CheckBrackets(p.successor, "LSystem: " + what);
    Rules& r = rules_[static_cast<unsigned char>(p.symbol)];
    r.indices.push_back(k);
    r.totalWeight += p.weight;
    if (r.indices.size() > 1) stochastic_ = true;
  }
}

std::uint32_t LSystem::Choose(const Rules& rules, std::uint64_t path) const {
  if (rules.indices.size() == 1) return rules.indices.front();
  // The choice hashes the path with a word no child path uses (ChildPath mixes in k + 1 >= 1).
  const double u = internal::UnitInterval(internal::HashCombine(path, 0)) * rules.totalWeight;
  double sum = 0.0;
  for (std::uint32_t k : rules.indices) {
    sum += productions_[k].weight;
    if (u < sum) return k;
  }
  return rules.indices.back();  // u rounded up to the total
}

std::string LSystem::Derive(int iterations, std::size_t maxLength) const {
  if (iterations < 0 || iterations > kMaxLSystemIterations) {
    throw InvalidInput("LSystem::Derive: iterations must be in [0, " + std::to_string(kMaxLSystemIterations) +
                       "], not " + std::to_string(iterations));
  }
  if (axiom_.size() > maxLength) {
    throw InvalidInput("LSystem::Derive: the axiom has " + std::to_string(axiom_.size()) +
                       " symbols, above maxLength " + std::to_string(maxLength));
  }
  std::string word = axiom_;
  std::vector<std::uint64_t> paths;  // one per symbol, only for stochastic grammars
  if (stochastic_) {
    const std::uint64_t root = internal::Mix64(seed_);
    for (std::size_t i = 0; i < word.size(); ++i) paths.push_back(ChildPath(root, i));
  }
  std::vector<std::uint32_t> chosen;  // production per symbol (UINT32_MAX: kept)
  constexpr std::uint32_t kKeep = ~std::uint32_t{0};
  for (int gen = 1; gen <= iterations; ++gen) {
    // Count first: the next word is allocated only when it fits.
    chosen.assign(word.size(), kKeep);
    std::size_t length = 0;
    bool rewritten = false;
    for (std::size_t i = 0; i < word.size(); ++i) {
      const Rules& r = rules_[static_cast<unsigned char>(word[i])];
      if (r.indices.empty()) {
        length += 1;
      } else {
        chosen[i] = Choose(r, stochastic_ ? paths[i] : 0);
        length += productions_[chosen[i]].successor.size();
        rewritten = true;
      }
      if (length > maxLength) {
        throw InvalidInput("LSystem::Derive: generation " + std::to_string(gen) + " of " + std::to_string(iterations) +
                           " would have more than maxLength = " + std::to_string(maxLength) + " symbols");
      }
    }
    if (!rewritten) break;  // a fixed point: later generations are the same word
    std::string next;
    next.reserve(length);
    std::vector<std::uint64_t> nextPaths;
    if (stochastic_) nextPaths.reserve(length);
    for (std::size_t i = 0; i < word.size(); ++i) {
      if (chosen[i] == kKeep) {
        next.push_back(word[i]);
        if (stochastic_) nextPaths.push_back(paths[i]);
        continue;
      }
      const std::string& s = productions_[chosen[i]].successor;
      next += s;
      if (stochastic_)
        for (std::size_t k = 0; k < s.size(); ++k) nextPaths.push_back(ChildPath(paths[i], k));
    }
    word = std::move(next);
    paths = std::move(nextPaths);
  }
  return word;
}

}  // namespace gestalt
