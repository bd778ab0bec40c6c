// Arithmetic and logical expressions of parametric L-system rules (kernel/procedural/
// parametric_lsystem.h): parsed once into a tree, evaluated per matched module with the
// rule's formal parameters bound to the module's values.
//
// Grammar (precedence low to high): a || b, a && b, a == b  a != b, a < b  a <= b  a > b  a >= b,
// a + b  a - b, a * b  a / b  a % b, -a  !a, a ^ b (right associative), then numbers (1, 2.5,
// 1e-3), names (a formal parameter, or the constant pi), function calls (sin cos tan asin acos
// atan sqrt abs exp log floor ceil min max pow atan2, angles in degrees for the trigonometric
// ones, as the turtle's) and parentheses. Logical results are 1 or 0; a value is true when it is
// not 0.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace gestalt::internal {

class Expr {
 public:
  virtual ~Expr() = default;
  // `vars` holds the values of the names the expression was parsed with, in that order.
  virtual double Eval(const std::vector<double>& vars) const = 0;
};
using ExprPtr = std::shared_ptr<const Expr>;

// Parses `text` with the variable names `names` (their index is their place in Eval's vars).
// Throws InvalidInput "<where>: <what> at column <n> of '<text>'" for a syntax error, an unknown
// name or function, or a wrong argument count.
ExprPtr ParseExpr(const std::string& text, const std::vector<std::string>& names, const std::string& where);

}  // namespace gestalt::internal
