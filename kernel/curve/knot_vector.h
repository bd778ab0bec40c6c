// Knot vectors of B-splines (lecture 9.1.3, "nicht-uniforme B-Splines"): checks, span search,
// the Cox–de Boor basis and the usual kinds of knot vector.
//
// A B-spline of degree p with n+1 control points has n+p+2 knots U_0 <= … <= U_{n+p+1} and is
// defined on the domain [U_p, U_{n+1}]. Inside the domain spans are half-open [U_k, U_{k+1})
// (a curve with a discontinuity at a knot of multiplicity p+1 takes the right-hand value),
// except at the domain end U_{n+1}, which belongs to the last non-empty span.
#pragma once

#include <cstddef>
#include <vector>

namespace gestalt {

// Throws InvalidInput naming the problem (and the index) unless: degree >= 0, the knot count
// is numControl + degree + 1, every knot is finite, the knots are non-decreasing, no knot is
// repeated more than degree+1 times, and the domain [U_p, U_{n+1}] has positive length.
void CheckKnotVector(const std::vector<double>& knots, int degree, std::size_t numControl,
                     const char* where);

// The span k (p <= k <= n) with U_k <= u < U_{k+1} and U_k < U_{k+1}; at u = U_{n+1} the last
// non-empty span. Throws InvalidInput for u outside the domain or NaN.
int FindSpan(const std::vector<double>& knots, int degree, double u);

// The p+1 basis functions N_{k−p,p}(u) … N_{k,p}(u) that can be non-zero in span k
// (the triangular Cox–de Boor scheme; non-negative, and they sum to one).
std::vector<double> BasisFunctions(const std::vector<double>& knots, int degree, int span, double u);

// One basis function N_{i,p}(u) by the lecture's recursion, with 0/0 read as 0.
double BasisFunction(const std::vector<double>& knots, int degree, int i, double u);

// How many knots equal u exactly.
int KnotMultiplicity(const std::vector<double>& knots, double u);

// Clamped knot vector (end multiplicity p+1, the curve interpolates its end points) on [a, b],
// interior knots uniform.
std::vector<double> ClampedKnots(std::size_t numControl, int degree, double a = 0.0, double b = 1.0);
// Unclamped ("open", "floating") uniform knots 0, 1, 2, …; the domain is [p, n+1]. The uniform cubic
// B-spline of the lecture is this with p = 3.
std::vector<double> UniformKnots(std::size_t numControl, int degree);

}  // namespace gestalt
