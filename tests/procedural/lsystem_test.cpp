// L-system derivation: known words, the lecture's stochastic grammar, reproducible paths,
// bracket errors with positions, the length limit.
#include "kernel/procedural/lsystem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

TEST(LSystem, KochCurveWordsByHand) {
  const LSystem koch("F", {{'F', "F+F--F+F"}});
  EXPECT_EQ(koch.Derive(0), "F");
  EXPECT_EQ(koch.Derive(1), "F+F--F+F");
  EXPECT_EQ(koch.Derive(2), "F+F--F+F+F+F--F+F--F+F--F+F+F+F--F+F");
  for (int n = 0; n <= 6; ++n) {
    const std::string w = koch.Derive(n);
    EXPECT_EQ(std::count(w.begin(), w.end(), 'F'), std::lround(std::pow(4, n)));
    EXPECT_EQ(w.size(), std::size_t(std::lround(std::pow(4, n) + 4 * (std::pow(4, n) - 1) / 3)));  // + and -: 4 per F rewritten
  }
  EXPECT_FALSE(koch.Stochastic());
}

TEST(LSystem, ParallelRewritingKeepsSymbolsWithoutProductions) {
  // Lindenmayer's algae (ABOP 1.2): A -> AB, B -> A; lengths are Fibonacci numbers.
  const LSystem algae("A", {{'A', "AB"}, {'B', "A"}});
  EXPECT_EQ(algae.Derive(4), "ABAABABA");
  EXPECT_EQ(algae.Derive(10).size(), 144u);
  // X has no production and stays; an empty successor is the lecture's epsilon.
  EXPECT_EQ(LSystem("XAX", {{'A', ""}}).Derive(3), "XX");
}

// The lecture's grammar (8.3.2): a bud K dies, flowers, leafs or sprouts left ( ) and right [ ].
LSystem LectureGrammar(std::uint64_t seed) {
  return LSystem("zK", {{'K', "K"}, {'K', ""}, {'K', "B"}, {'K', "I"}, {'K', "zK"}, {'K', "(K)zK"},
                        {'K', "[K]zK"}, {'K', "(K)[K]zK"}, {'B', "B"}, {'B', ""}},
                 seed);
}

TEST(LSystem, StochasticDerivationIsReproducibleAndSeeded) {
  const LSystem a = LectureGrammar(7), b = LectureGrammar(7);
  EXPECT_TRUE(a.Stochastic());
  const std::string w = a.Derive(12);
  EXPECT_EQ(w, b.Derive(12));
  EXPECT_NE(w, LectureGrammar(8).Derive(12));
  EXPECT_EQ(w.find_first_not_of("zKBI()[]"), std::string::npos);
  CheckBrackets(w, "derived word");
}

TEST(LSystem, ChoiceDependsOnTheSymbolsPathNotOnItsNeighbours) {
  // Given a stochastic grammar, the derivation of the axiom's first symbol is a prefix of the
  // derivation of a longer axiom: the second symbol's choices do not shift the first's.
  const std::vector<Production> rules = {{'A', "A[B]A", 1.0}, {'A', "BA", 1.0}, {'A', "", 0.5}, {'B', "AB", 2.0}, {'B', "B", 1.0}};
  const std::string one = LSystem("A", rules, 3).Derive(8);
  const std::string two = LSystem("AB", rules, 3).Derive(8);
  ASSERT_GT(one.size(), 20u);
  EXPECT_EQ(two.substr(0, one.size()), one);
  EXPECT_NE(two.substr(one.size()), one);
}

TEST(LSystem, WeightsSetTheFrequencies) {
  // 1 : 3 weights over 2^14 independent choices (fixed seed: deterministic, the count is
  // within 4 sigma of the expectation 4096, sigma = 55).
  const LSystem l(std::string(1 << 14, 'A'), {{'A', "x", 1.0}, {'A', "y", 3.0}}, 11);
  const std::string w = l.Derive(1);
  const auto xs = std::count(w.begin(), w.end(), 'x');
  EXPECT_NEAR(double(xs), 4096.0, 220.0);
  EXPECT_EQ(std::count(w.begin(), w.end(), 'y'), (1 << 14) - xs);
}

TEST(LSystem, UnbalancedBracketsNameTheProductionAndPosition) {
  EXPECT_NE(ErrorOf([] { LSystem("F", {{'F', "F[+F"}}); }).find("production 'F -> F[+F': '[' at position 1 is never closed"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { LSystem("F]F", {}); }).find("axiom: ']' at position 1 closes no '['"), std::string::npos);
  EXPECT_NE(ErrorOf([] { LSystem("F", {{'[', "F"}}); }).find("brackets cannot be rewritten"), std::string::npos);
  EXPECT_NE(ErrorOf([] { LSystem("F", {{'F', "F", 0.0}}); }).find("weight"), std::string::npos);
  EXPECT_NE(ErrorOf([] { LSystem("F F", {}); }).find("position 1"), std::string::npos);
}

TEST(LSystem, DerivationAboveTheLengthLimitIsRefusedBeforeItIsBuilt) {
  const LSystem doubling("F", {{'F', "FF"}});
  EXPECT_EQ(doubling.Derive(19, 1'000'000).size(), 524288u);
  const std::string e = ErrorOf([&] { doubling.Derive(60, 1'000'000); });
  EXPECT_NE(e.find("generation 20 of 60 would have more than maxLength = 1000000"), std::string::npos) << e;
  EXPECT_NE(ErrorOf([&] { doubling.Derive(-1); }).find("iterations"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { doubling.Derive(kMaxLSystemIterations + 1); }).find("iterations"), std::string::npos);
  // A word that stops growing reaches its fixed point at once, whatever the iteration count.
  EXPECT_EQ(LSystem("A", {{'A', "B"}}).Derive(kMaxLSystemIterations), "B");
}

}  // namespace
}  // namespace gestalt
