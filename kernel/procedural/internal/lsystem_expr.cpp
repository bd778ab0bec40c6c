#include "kernel/procedural/internal/lsystem_expr.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <numbers>

#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

struct Number : Expr {
  double v;
  explicit Number(double x) : v(x) {}
  double Eval(const std::vector<double>&) const override { return v; }
};

struct Var : Expr {
  std::size_t index;
  explicit Var(std::size_t i) : index(i) {}
  double Eval(const std::vector<double>& vars) const override { return vars[index]; }
};

struct Unary : Expr {
  char op;
  ExprPtr a;
  Unary(char o, ExprPtr x) : op(o), a(std::move(x)) {}
  double Eval(const std::vector<double>& vars) const override {
    const double x = a->Eval(vars);
    return op == '-' ? -x : (x == 0.0 ? 1.0 : 0.0);
  }
};

struct Binary : Expr {
  std::string op;
  ExprPtr a, b;
  Binary(std::string o, ExprPtr x, ExprPtr y) : op(std::move(o)), a(std::move(x)), b(std::move(y)) {}
  double Eval(const std::vector<double>& vars) const override {
    const double x = a->Eval(vars);
    if (op == "&&") return x != 0.0 && b->Eval(vars) != 0.0 ? 1.0 : 0.0;
    if (op == "||") return x != 0.0 || b->Eval(vars) != 0.0 ? 1.0 : 0.0;
    const double y = b->Eval(vars);
    switch (op[0]) {
      case '+': return x + y;
      case '-': return x - y;
      case '*': return x * y;
      case '/': return x / y;
      case '%': return std::fmod(x, y);
      case '^': return std::pow(x, y);
      case '=': return x == y ? 1.0 : 0.0;
      case '!': return x != y ? 1.0 : 0.0;
      case '<': return (op.size() == 2 ? x <= y : x < y) ? 1.0 : 0.0;
      case '>': return (op.size() == 2 ? x >= y : x > y) ? 1.0 : 0.0;
      default: return 0.0;
    }
  }
};

struct Call : Expr {
  std::function<double(const std::vector<double>&)> f;
  std::vector<ExprPtr> args;
  double Eval(const std::vector<double>& vars) const override {
    std::vector<double> v;
    v.reserve(args.size());
    for (const auto& a : args) v.push_back(a->Eval(vars));
    return f(v);
  }
};

constexpr double kDeg = std::numbers::pi / 180.0;

struct Function {
  const char* name;
  std::size_t arity;
  double (*f)(const std::vector<double>&);
};
constexpr Function kFunctions[] = {
    {"sin", 1, [](const std::vector<double>& v) { return std::sin(v[0] * kDeg); }},
    {"cos", 1, [](const std::vector<double>& v) { return std::cos(v[0] * kDeg); }},
    {"tan", 1, [](const std::vector<double>& v) { return std::tan(v[0] * kDeg); }},
    {"asin", 1, [](const std::vector<double>& v) { return std::asin(v[0]) / kDeg; }},
    {"acos", 1, [](const std::vector<double>& v) { return std::acos(v[0]) / kDeg; }},
    {"atan", 1, [](const std::vector<double>& v) { return std::atan(v[0]) / kDeg; }},
    {"atan2", 2, [](const std::vector<double>& v) { return std::atan2(v[0], v[1]) / kDeg; }},
    {"sqrt", 1, [](const std::vector<double>& v) { return std::sqrt(v[0]); }},
    {"abs", 1, [](const std::vector<double>& v) { return std::abs(v[0]); }},
    {"exp", 1, [](const std::vector<double>& v) { return std::exp(v[0]); }},
    {"log", 1, [](const std::vector<double>& v) { return std::log(v[0]); }},
    {"floor", 1, [](const std::vector<double>& v) { return std::floor(v[0]); }},
    {"ceil", 1, [](const std::vector<double>& v) { return std::ceil(v[0]); }},
    {"min", 2, [](const std::vector<double>& v) { return std::min(v[0], v[1]); }},
    {"max", 2, [](const std::vector<double>& v) { return std::max(v[0], v[1]); }},
    {"pow", 2, [](const std::vector<double>& v) { return std::pow(v[0], v[1]); }},
};

class Parser {
 public:
  Parser(const std::string& text, const std::vector<std::string>& names, const std::string& where)
      : s_(text), names_(names), where_(where) {}

  ExprPtr Parse() {
    ExprPtr e = Or();
    Skip();
    if (i_ < s_.size()) Fail("unexpected '" + std::string(1, s_[i_]) + "'");
    return e;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw InvalidInput(where_ + ": " + what + " at column " + std::to_string(i_ + 1) + " of '" + s_ + "'");
  }
  void Skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool Eat(const char* op) {
    Skip();
    const std::size_t n = std::char_traits<char>::length(op);
    if (s_.compare(i_, n, op) != 0) return false;
    // "<" must not take the first character of "<=", "!" not that of "!=".
    if (n == 1 && i_ + 1 < s_.size() && s_[i_ + 1] == '=' && (op[0] == '<' || op[0] == '>' || op[0] == '!' || op[0] == '=')) {
      return false;
    }
    i_ += n;
    return true;
  }
  ExprPtr Or() {
    ExprPtr e = And();
    while (Eat("||")) e = std::make_shared<Binary>("||", e, And());
    return e;
  }
  ExprPtr And() {
    ExprPtr e = Equality();
    while (Eat("&&")) e = std::make_shared<Binary>("&&", e, Equality());
    return e;
  }
  ExprPtr Equality() {
    ExprPtr e = Relation();
    for (;;) {
      if (Eat("==")) e = std::make_shared<Binary>("==", e, Relation());
      else if (Eat("!=")) e = std::make_shared<Binary>("!=", e, Relation());
      else return e;
    }
  }
  ExprPtr Relation() {
    ExprPtr e = Sum();
    for (;;) {
      if (Eat("<=")) e = std::make_shared<Binary>("<=", e, Sum());
      else if (Eat(">=")) e = std::make_shared<Binary>(">=", e, Sum());
      else if (Eat("<")) e = std::make_shared<Binary>("<", e, Sum());
      else if (Eat(">")) e = std::make_shared<Binary>(">", e, Sum());
      else return e;
    }
  }
  ExprPtr Sum() {
    ExprPtr e = Product();
    for (;;) {
      if (Eat("+")) e = std::make_shared<Binary>("+", e, Product());
      else if (Eat("-")) e = std::make_shared<Binary>("-", e, Product());
      else return e;
    }
  }
  ExprPtr Product() {
    ExprPtr e = Prefix();
    for (;;) {
      if (Eat("*")) e = std::make_shared<Binary>("*", e, Prefix());
      else if (Eat("/")) e = std::make_shared<Binary>("/", e, Prefix());
      else if (Eat("%")) e = std::make_shared<Binary>("%", e, Prefix());
      else return e;
    }
  }
  ExprPtr Prefix() {
    if (Eat("-")) return std::make_shared<Unary>('-', Prefix());
    if (Eat("+")) return Prefix();
    if (Eat("!")) return std::make_shared<Unary>('!', Prefix());
    return Power();
  }
  ExprPtr Power() {
    ExprPtr base = Atom();
    if (Eat("^")) return std::make_shared<Binary>("^", base, Prefix());  // right associative
    return base;
  }
  ExprPtr Atom() {
    Skip();
    if (i_ >= s_.size()) Fail("expected a number, a name or '('");
    const char c = s_[i_];
    if (c == '(') {
      ++i_;
      ExprPtr e = Or();
      if (!Eat(")")) Fail("expected ')'");
      return e;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + i_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin) Fail("bad number");
      i_ += static_cast<std::size_t>(end - begin);
      return std::make_shared<Number>(v);
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = i_;
      while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) ++i_;
      const std::string name = s_.substr(start, i_ - start);
      Skip();
      if (i_ < s_.size() && s_[i_] == '(') {
        ++i_;
        auto call = std::make_shared<Call>();
        if (!Eat(")")) {
          do call->args.push_back(Or());
          while (Eat(","));
          if (!Eat(")")) Fail("expected ')' or ','");
        }
        for (const Function& f : kFunctions) {
          if (name != f.name) continue;
          if (call->args.size() != f.arity) {
            i_ = start;
            Fail(name + " takes " + std::to_string(f.arity) + " argument(s), not " + std::to_string(call->args.size()));
          }
          call->f = f.f;
          return call;
        }
        i_ = start;
        Fail("unknown function '" + name + "'");
      }
      for (std::size_t k = 0; k < names_.size(); ++k)
        if (names_[k] == name) return std::make_shared<Var>(k);
      if (name == "pi") return std::make_shared<Number>(std::numbers::pi);
      i_ = start;
      Fail("unknown name '" + name + "'");
    }
    Fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& s_;
  const std::vector<std::string>& names_;
  const std::string& where_;
  std::size_t i_ = 0;
};

}  // namespace

ExprPtr ParseExpr(const std::string& text, const std::vector<std::string>& names, const std::string& where) {
  return Parser(text, names, where).Parse();
}

}  // namespace gestalt::internal
