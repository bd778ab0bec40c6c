#include "kernel/curve/internal/gauss_legendre.h"

#include <array>
#include <cmath>

namespace gestalt::internal {
namespace {

// Nodes (positive half) and weights of the 10-point Gauss–Legendre rule on [−1, 1].
constexpr std::array<double, 5> kNodes = {0.1488743389816312108848260, 0.4333953941292471907992659,
                                          0.6794095682990244062343274, 0.8650633666889845107320967,
                                          0.9739065285171717200779640};
constexpr std::array<double, 5> kWeights = {0.2955242247147528701738930, 0.2692667193099963550912269,
                                            0.2190863625159820439955349, 0.1494513491505805931457763,
                                            0.0666713443086881375935688};

double Gauss(const std::function<double(double)>& f, double a, double b) {
  const double c = 0.5 * (a + b), r = 0.5 * (b - a);
  double s = 0.0;
  for (std::size_t i = 0; i < kNodes.size(); ++i) s += kWeights[i] * (f(c - r * kNodes[i]) + f(c + r * kNodes[i]));
  return r * s;
}

void Recurse(const std::function<double(double)>& f, double a, double b, double whole, double tol, int depth,
             Quadrature& q) {
  const double m = 0.5 * (a + b);
  const double left = Gauss(f, a, m), right = Gauss(f, m, b);
  const double err = std::abs(whole - (left + right));
  if (err <= tol || depth <= 0 || !(m > a && m < b)) {
    q.value += left + right;
    q.errorEstimate += err;
    q.intervals += 2;
    return;
  }
  Recurse(f, a, m, left, 0.5 * tol, depth - 1, q);
  Recurse(f, m, b, right, 0.5 * tol, depth - 1, q);
}

}  // namespace

Quadrature IntegrateAdaptive(const std::function<double(double)>& f, double a, double b, double absTol,
                             int maxDepth) {
  Quadrature q;
  if (!(b > a)) return q;
  Recurse(f, a, b, Gauss(f, a, b), absTol, maxDepth, q);
  return q;
}

}  // namespace gestalt::internal
