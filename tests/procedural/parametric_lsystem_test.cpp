// Parametric, conditional and context-sensitive L-systems and user-defined interpretation
// (kernel/procedural/parametric_lsystem.h, lsystem_interpretation.h): derivations by hand.
#include "kernel/procedural/parametric_lsystem.h"

#include <gtest/gtest.h>

#include <map>

#include "kernel/core/error.h"
#include "kernel/procedural/lsystem_interpretation.h"

namespace gestalt {
namespace {

std::string DeriveText(const std::string& axiom, const std::vector<ParametricRule>& rules, int n,
                       ParametricOptions o = {}) {
  return ToString(ParametricLSystem(axiom, rules, o).Derive(n));
}

TEST(ParametricLSystem, ConditionalParametricRulesDeriveAsByHand) {
  // Given ABOP's parametric example (1.10): B(2)A(4,4) with two conditional rules per symbol
  const std::vector<ParametricRule> rules = {{"A(x,y): y <= 3 -> A(x*2, x+y)"},
                                             {"A(x,y): y > 3 -> B(x)A(x/y,0)"},
                                             {"B(x): x < 1 -> C"},
                                             {"B(x): x >= 1 -> B(x-1)"}};
  const ParametricLSystem s("B(2)A(4,4)", rules);
  // Then each generation is what the rules give by hand
  EXPECT_EQ(ToString(s.Derive(0)), "B(2)A(4,4)");
  EXPECT_EQ(ToString(s.Derive(1)), "B(1)B(4)A(1,0)");  // A(4,4): y > 3
  EXPECT_EQ(ToString(s.Derive(2)), "B(0)B(3)A(2,1)");  // A(1,0): y <= 3 -> A(2, 1)
  EXPECT_EQ(ToString(s.Derive(3)), "CB(2)A(4,3)");     // B(0) -> C
  EXPECT_EQ(ToString(s.Derive(4)), "CB(1)A(8,7)");
  const ModuleWord g5 = s.Derive(5);  // A(8,7): y > 3 -> B(8)A(8/7,0)
  ASSERT_EQ(g5.size(), 4u);
  EXPECT_EQ(g5[0], (Module{'C', {}}));
  EXPECT_EQ(g5[1], (Module{'B', {0.0}}));
  EXPECT_EQ(g5[2], (Module{'B', {8.0}}));
  EXPECT_EQ(g5[3], (Module{'A', {8.0 / 7.0, 0.0}}));
  // The example: a branch halving until it is short
  EXPECT_EQ(DeriveText("A(4)", {{"A(x): x > 1 -> F(x)[+A(x/2)]"}}, 3), "F(4)[+F(2)[+A(1)]]");
  EXPECT_EQ(DeriveText("A(4)", {{"A(x): x > 1 -> F(x)[+A(x/2)]"}}, 5), "F(4)[+F(2)[+A(1)]]");
  // Functions, logic and the power operator
  EXPECT_EQ(DeriveText("X(2,3)", {{"X(a,b): a < b && !(a == 3) -> Y(a^b, max(a,b), sqrt(16), -a^2)"}}, 1), "Y(8,3,4,-4)");
}

TEST(ParametricLSystem, ContextSensitiveRulesPropagateASignal) {
  // Given ABOP's signal (1.8): b < a -> b moves the b one place right per generation
  const std::vector<ParametricRule> right = {{"b < a -> b"}, {"b -> a"}};
  EXPECT_EQ(DeriveText("baaaa", right, 1), "abaaa");
  EXPECT_EQ(DeriveText("baaaa", right, 2), "aabaa");
  EXPECT_EQ(DeriveText("baaaa", right, 4), "aaaab");
  EXPECT_EQ(DeriveText("baaaa", right, 5), "aaaaa");
  // and a > b -> b moves it left
  const std::vector<ParametricRule> left = {{"a > b -> b"}, {"b -> a"}};
  EXPECT_EQ(DeriveText("aaab", left, 1), "aaba");
  EXPECT_EQ(DeriveText("aaab", left, 3), "baaa");
  // Context parameters bind too: the left neighbour's value is added
  EXPECT_EQ(DeriveText("N(1)N(2)N(3)", {{"N(l) < N(x) -> N(x+l)"}}, 1), "N(1)N(3)N(5)");
  EXPECT_EQ(DeriveText("N(1)N(2)N(3)", {{"N(x) > N(r) -> N(x*r)"}}, 1), "N(2)N(6)N(3)");
}

TEST(ParametricLSystem, ContextSkipsBranchesAndIgnoredSymbols) {
  // Given A[B]C: A's right context skips the branch [B] and finds C; C's left context skips
  // [B] and finds A; B's left context leaves its branch through '[' and finds A; B's right
  // context ends at ']' (a branch's context never continues in its parent)
  const std::vector<ParametricRule> rules = {{"A > C -> Y"}, {"A < C -> X"}, {"A < B -> Z"}, {"B > C -> W"}};
  EXPECT_EQ(DeriveText("A[B]C", rules, 1), "Y[Z]X");
  EXPECT_EQ(DeriveText("A[B]C", {{"B > C -> W"}}, 1), "A[B]C");
  // Ignored symbols are skipped by the context match
  ParametricOptions ignore;
  ignore.ignore = "+-";
  EXPECT_EQ(DeriveText("A+B", {{"A < B -> X"}}, 1), "A+B");
  EXPECT_EQ(DeriveText("A+B", {{"A < B -> X"}}, 1, ignore), "A+X");
  // Multi-module contexts: A B < C matches only with both in order
  EXPECT_EQ(DeriveText("ABC", {{"A B < C -> X"}}, 1), "ABX");
  EXPECT_EQ(DeriveText("BAC", {{"A B < C -> X"}}, 1), "BAC");
}

TEST(ParametricLSystem, TheLecturesZkGrammarWithParenthesisBranches) {
  // Given the zK grammar (8.3.2) where ( ) is a branch, not a parameter list
  ParametricOptions zk;
  zk.parenBranches = true;
  const ModuleWord parsed = ParseModuleWord("F(F)F", true);
  ASSERT_EQ(parsed.size(), 5u);  // the example: five symbols, no parameters
  EXPECT_EQ(parsed[1], (Module{'(', {}}));
  // When K -> (K)[K]zK is applied deterministically
  EXPECT_EQ(DeriveText("zK", {{"K -> (K)[K]zK"}}, 1, zk), "z(K)[K]zK");
  EXPECT_EQ(DeriveText("zK", {{"K -> (K)[K]zK"}}, 2, zk), "z((K)[K]zK)[(K)[K]zK]z(K)[K]zK");
  // With all the lecture's productions for K (equal weights), each is chosen about equally often
  // over seeds (generation 1 from zK makes exactly one choice)
  const std::vector<std::string> successors = {"K", "", "B", "I", "zK", "(K)zK", "[K]zK", "(K)[K]zK"};
  std::vector<ParametricRule> rules;
  for (const std::string& s : successors) rules.push_back({"K -> " + s});
  rules.push_back({"B -> B"});
  rules.push_back({"B -> "});
  std::map<std::string, int> counts;
  for (std::uint64_t seed = 0; seed < 1600; ++seed) {
    zk.seed = seed;
    counts[DeriveText("zK", rules, 1, zk)]++;
  }
  ASSERT_EQ(counts.size(), 8u);
  for (const std::string& s : successors) EXPECT_NEAR(counts["z" + s], 200, 60) << s;
  // Deeper derivations stay balanced, use only the grammar's symbols and repeat with the seed
  zk.seed = 42;
  const ParametricLSystem tree("zK", rules, zk);
  const std::string w = ToString(tree.Derive(8));
  EXPECT_EQ(w, ToString(ParametricLSystem("zK", rules, zk).Derive(8)));
  EXPECT_EQ(w.find_first_not_of("zKBI()[]"), std::string::npos);
  EXPECT_NO_THROW(ParseModuleWord(w, true));
}

TEST(ParametricLSystem, BadRulesNameTheRuleAndColumn) {
  const auto message = [](const std::string& rule) {
    try {
      ParametricLSystem("A", {{rule}});
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("A B").find("rule 0 'A B': expected '->'"), std::string::npos);
  EXPECT_NE(message("A(x): y > 1 -> B").find("unknown name 'y' at column 2"), std::string::npos);
  EXPECT_NE(message("A(x,x) -> B").find("named twice"), std::string::npos);
  EXPECT_NE(message("A -> B[C").find("never closed"), std::string::npos);
  EXPECT_NE(message("A(x) -> B(x +)").find("expected a number"), std::string::npos);
  EXPECT_NE(message("A(x) -> B(foo(x))").find("unknown function 'foo'"), std::string::npos);
  EXPECT_THROW(ParametricLSystem("A(1", {}), InvalidInput);
  EXPECT_THROW(ParametricLSystem("A", {{"A -> B", 0.0}}), InvalidInput);
  // A rule computing a non-finite parameter, or a word over the length limit
  EXPECT_THROW(ParametricLSystem("A(0)", {{"A(x) -> A(1/x)"}}).Derive(1), InvalidInput);
  EXPECT_THROW(ParametricLSystem("A", {{"A -> AA"}}).Derive(20, 1000), InvalidInput);
}

TEST(Interpretation, ZkBranchesGoLeftAndRightAndLeavesAreInstances) {
  // Given z(z)[z]zI at 90 degrees, heading +x, up +z (so left is +y)
  TurtleOptions o;
  o.angleDeg = 90;
  const TurtleDrawing d = Interpret(ParseModuleWord("z(z)[z]zI", true), Interpretation::ZK(), o);
  // Then the segments are exactly: trunk, a left branch (+y), a right branch (-y), trunk
  ASSERT_EQ(d.path.segments.size(), 4u);
  EXPECT_EQ(d.path.segments[0].end, Vec3(1, 0, 0));
  EXPECT_EQ(d.path.segments[1].start, Vec3(1, 0, 0));
  EXPECT_EQ(d.path.segments[1].end, Vec3(1, 1, 0));
  EXPECT_EQ(d.path.segments[2].end, Vec3(1, -1, 0));
  EXPECT_EQ(d.path.segments[3].end, Vec3(2, 0, 0));
  EXPECT_EQ(d.path.segments[1].depth, 1);
  // and the leaf I sits at the tip, in the turtle's frame
  ASSERT_EQ(d.instances.size(), 1u);
  EXPECT_EQ(d.instances[0].geometry, 0u);
  EXPECT_EQ(d.instances[0].position, Vec3(2, 0, 0));
  Mesh leaf;
  leaf.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  leaf.triangles = {{0, 1, 2}};
  const Mesh m = InstanceMesh(d.instances, {leaf});
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[1], Vec3(3, 0, 0));  // x along the heading
  EXPECT_EQ(m.positions[2], Vec3(2, 1, 0));  // y along left
  EXPECT_THROW(InstanceMesh(d.instances, {}), InvalidInput);
}

TEST(Interpretation, ParametersDriveTheStandardAndTextActions) {
  TurtleOptions o;
  o.angleDeg = 30;
  // F(2)+(90)F(0.5): the parameters replace step and angle
  const TurtleDrawing d = Interpret(ParseModuleWord("F(2)+(90)F(0.5)"), Interpretation::Standard(), o);
  ASSERT_EQ(d.path.segments.size(), 2u);
  EXPECT_EQ(d.path.segments[0].end, Vec3(2, 0, 0));
  EXPECT_EQ(d.path.segments[1].end, Vec3(2, 0.5, 0));
  // A user action from text: A(len, deg) moves twice its length, then turns by its angle
  Interpretation in;
  in.Set('A', "forward(p0*2), turn(p1)");
  in.Set('W', "width(width/2)");
  const TurtleDrawing e = Interpret(ParseModuleWord("A(1,90)WA(1,0)"), in, o);
  ASSERT_EQ(e.path.segments.size(), 2u);
  EXPECT_EQ(e.path.segments[1].start, Vec3(2, 0, 0));
  EXPECT_EQ(e.path.segments[1].end, Vec3(2, 2, 0));
  EXPECT_EQ(e.path.segments[1].width, 0.05);
  // and a C++ callable per symbol
  int calls = 0;
  in.Set('X', [&](Turtle& t, const std::vector<double>& p) {
    ++calls;
    t.Move(p.at(0));
  });
  const TurtleDrawing x = Interpret(ParseModuleWord("X(3)A(1,0)"), in, o);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(x.path.segments[0].start, Vec3(3, 0, 0));
  EXPECT_THROW(in.Set('Q', "jump"), InvalidInput);
  EXPECT_THROW(in.Set('Q', "forward(q)"), InvalidInput);
  EXPECT_THROW(Interpret(ParseModuleWord("]"), Interpretation::Standard(), o), InvalidInput);
}

}  // namespace
}  // namespace gestalt
