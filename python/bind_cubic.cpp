// Bindings of the lecture's cubic matrix forms (kernel/curve/hermite.h, power_basis.h,
// uniform_bspline.h, basis_matrix.h; kernel/surface/bicubic_patch.h): Hermite cubics, the power
// basis, uniform cubic B-splines with the lecture's subdivision, the 4 x 4 basis matrices and
// bicubic patches Q(s,t) = T^T M^T G M S in the Hermite, Bézier and B-spline bases.
#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/basis_matrix.h"
#include "kernel/curve/hermite.h"
#include "kernel/curve/power_basis.h"
#include "kernel/curve/uniform_bspline.h"
#include "kernel/surface/bicubic_patch.h"
#include "python/common.h"
#include "python/curve_arrays.h"

namespace gestalt::python {
namespace {

int CheckedDerivative(int k, const char* where) {
  if (k < 0 || k > 3) throw InvalidInput(std::string(where) + ": derivative must be 0, 1, 2 or 3, got " + std::to_string(k));
  return k;
}

py::array_t<double> MatrixToNumpy(const Mat4& m) {
  py::array_t<double> a({4, 4});
  auto w = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < 4; ++i)
    for (py::ssize_t j = 0; j < 4; ++j) w(i, j) = m(i, j);
  return a;
}

CubicBasis ParseBasis(const std::string& s) {
  if (s == "hermite") return CubicBasis::kHermite;
  if (s == "bezier") return CubicBasis::kBezier;
  if (s == "bspline") return CubicBasis::kBSpline;
  throw InvalidInput("BicubicPatch: basis must be 'hermite', 'bezier' or 'bspline', not '" + s + "'");
}

const char* BasisName(CubicBasis b) {
  switch (b) {
    case CubicBasis::kHermite: return "hermite";
    case CubicBasis::kBezier: return "bezier";
    case CubicBasis::kBSpline: return "bspline";
  }
  return "?";
}

template <int D>
void BindCubicsOfDimension(py::module_& m) {
  const std::string s = std::to_string(D);

  py::class_<HermiteCubic<D>> hermite(m, ("HermiteCubic" + s).c_str(),
      ("A Hermite cubic in " + s + "D (lecture 9.1.1): end points p1 = Q(0), p4 = Q(1) and end tangents\n"
       "r1 = Q'(0), r4 = Q'(1); Q(t) = G_H M_H T with G_H = (p1, p4, r1, r4), T = (t^3, t^2, t, 1).").c_str());
  hermite
      .def(py::init([](const ArrayLike& p1, const ArrayLike& p4, const ArrayLike& r1, const ArrayLike& r4) {
             return HermiteCubic<D>{ToPoint<D>(p1.obj, "HermiteCubic: p1"), ToPoint<D>(p4.obj, "HermiteCubic: p4"),
                                    ToPoint<D>(r1.obj, "HermiteCubic: r1"), ToPoint<D>(r4.obj, "HermiteCubic: r4")};
           }),
           py::arg("p1"), py::arg("p4"), py::arg("r1"), py::arg("r4"), "From the end points and the end tangents.")
      .def_property_readonly("p1", [](const HermiteCubic<D>& h) { return PointToNumpy<D>(h.p1); }, "Q(0).")
      .def_property_readonly("p4", [](const HermiteCubic<D>& h) { return PointToNumpy<D>(h.p4); }, "Q(1).")
      .def_property_readonly("r1", [](const HermiteCubic<D>& h) { return PointToNumpy<D>(h.r1); }, "Q'(0).")
      .def_property_readonly("r4", [](const HermiteCubic<D>& h) { return PointToNumpy<D>(h.r4); }, "Q'(1).")
      .def_property_readonly("geometry",
                             [](const HermiteCubic<D>& h) {
                               const Eigen::Matrix<double, D, 4> g = h.Geometry();
                               py::array_t<double> a({static_cast<py::ssize_t>(D), py::ssize_t{4}});
                               auto w = a.mutable_unchecked<2>();
                               for (int i = 0; i < D; ++i)
                                 for (int j = 0; j < 4; ++j) w(i, j) = g(i, j);
                               return a;
                             },
                             "The geometry matrix G_H (a (D, 4) array, columns p1, p4, r1, r4).")
      .def("evaluate",
           [](const HermiteCubic<D>& h, double t, int k) { return PointToNumpy<D>(h.Evaluate(t, CheckedDerivative(k, "HermiteCubic.evaluate"))); },
           py::arg("t"), py::arg("derivative") = 0, "The k-th derivative (0: the point) at t, by the matrix form G_H M_H T.")
      .def("to_bezier", &HermiteCubic<D>::ToBezier, "The same cubic as a Bezier: P2 = p1 + r1/3, P3 = p4 - r4/3 (lecture 9.1.2).")
      .def_static("from_bezier", &HermiteCubic<D>::FromBezier, py::arg("cubic"),
                  "A cubic Bezier as Hermite: r1 = 3 (P2 - P1), r4 = 3 (P4 - P3); InvalidInput unless degree 3.")
      .def("__repr__", [s](const HermiteCubic<D>&) { return "HermiteCubic" + s + "()"; });

  py::class_<PowerCurve<D>> power(m, ("PowerCurve" + s).c_str(),
      ("A polynomial curve in the power basis in " + s + "D, Q(t) = sum a_j t^j, evaluated by Horner\n"
       "(cheap, but loses digits as the degree grows: prefer Bezier for evaluation).").c_str());
  hermite.def("to_power_basis", &HermiteCubic<D>::ToPowerBasis,  // here: its result type is bound now
              "The same cubic in the power basis (a PowerCurve).");
  power
      .def(py::init([](const ArrayLike& a) {
             PowerCurve<D> c{ToPoints<D>(a.obj, "PowerCurve: coefficients")};
             if (c.coefficients.empty()) throw InvalidInput("PowerCurve: no coefficients");
             return c;
           }),
           py::arg("coefficients"), "From an (N, D) array a_0 ... a_(N-1) (a_j multiplies t^j).")
      .def_property_readonly("coefficients", [](const PowerCurve<D>& c) { return PointsToNumpy<D>(c.coefficients); },
                             "The coefficients a_0 ... a_n (a new (n+1, D) array).")
      .def_property_readonly("degree", &PowerCurve<D>::Degree, "The degree n.")
      .def("evaluate", [](const PowerCurve<D>& c, py::handle t) {
             return EvalMany<D>(t, [&](double u) { return c.Evaluate(u); });
           }, py::arg("t"), "Q(t) by Horner; t may be an array of parameters, giving an (N, D) array.")
      .def("to_bezier", [](const PowerCurve<D>& c) { return FromPowerBasis(c); },
           "The same curve in Bernstein form: P_i = sum_(j<=i) C(i,j)/C(n,j) a_j.")
      .def_static("from_bezier", [](const Bezier<D>& b) { return ToPowerBasis(b); }, py::arg("curve"),
                  "A Bezier in the power basis: a_j = C(n,j) sum_(i<=j) (-1)^(j-i) C(j,i) P_i.")
      .def("__repr__", [s](const PowerCurve<D>& c) { return "PowerCurve" + s + "(degree=" + std::to_string(c.Degree()) + ")"; });

  py::class_<UniformCubicBSpline<D>>(m, ("UniformCubicBSpline" + s).c_str(),
      ("A uniform cubic B-spline in " + s + "D (lecture 9.1.3): N >= 4 control points, N - 3 segments;\n"
       "segment i is G_BS_i M_BS T over t in [i, i+1]; C2, approximating its control points.").c_str())
      .def(py::init([](const ArrayLike& pts) { return UniformCubicBSpline<D>(ToPoints<D>(pts.obj, "UniformCubicBSpline: points")); }),
           py::arg("points"), "From an (N, D) array of control points, N >= 4.")
      .def_property_readonly("control_points", [](const UniformCubicBSpline<D>& c) { return PointsToNumpy<D>(c.ControlPoints()); },
                             "The control points (a new array).")
      .def_property_readonly("segment_count", &UniformCubicBSpline<D>::SegmentCount, "N - 3.")
      .def("evaluate",
           [](const UniformCubicBSpline<D>& c, double t, int k) {
             return PointToNumpy<D>(c.Evaluate(t, CheckedDerivative(k, "UniformCubicBSpline.evaluate")));
           },
           py::arg("t"), py::arg("derivative") = 0, "The k-th derivative at t in [0, segment_count] (matrix form).")
      .def("subdivided", &UniformCubicBSpline<D>::Subdivided,
           "Every segment halved: edge points (P_i + P_i+1)/2, vertex points (P_i-1 + 6 P_i + P_i+1)/8;\n"
           "the new curve at 2t is the old one at t.")
      .def_static("subdivide_segment",
                  [](const ArrayLike& a, const ArrayLike& b, const ArrayLike& c, const ArrayLike& d) {
                    const auto r = UniformCubicBSpline<D>::SubdivideSegment(
                        ToPoint<D>(a.obj, "subdivide_segment: a"), ToPoint<D>(b.obj, "subdivide_segment: b"),
                        ToPoint<D>(c.obj, "subdivide_segment: c"), ToPoint<D>(d.obj, "subdivide_segment: d"));
                    return PointsToNumpy<D>(std::vector<Point<D>>(r.begin(), r.end()));
                  },
                  py::arg("a"), py::arg("b"), py::arg("c"), py::arg("d"),
                  "The lecture's remark 9.7: the five points (a (5, D) array) that replace the four of one\n"
                  "segment, (a, b, c, d) times 1/8 [[4,1,0,0,0], [4,6,4,1,0], [0,1,4,6,4], [0,0,0,1,4]].")
      .def("to_bspline", &UniformCubicBSpline<D>::ToBSpline, "The same curve as a BSpline (knots -3, -2, ...; domain [0, N-3]).")
      .def("__repr__", [s](const UniformCubicBSpline<D>& c) {
        return "UniformCubicBSpline" + s + "(segments=" + std::to_string(c.SegmentCount()) + ")";
      });
}

}  // namespace

void BindCubic(py::module_& m) {
  BindCubicsOfDimension<2>(m);
  BindCubicsOfDimension<3>(m);

  m.def("hermite_basis_matrix", [] { return MatrixToNumpy(HermiteBasisMatrix()); },
        "M_H (4 x 4) for G_H = (P1, P4, R1, R4), lecture 9.1.1: Q(t) = G_H M_H (t^3, t^2, t, 1).");
  m.def("hermite_from_bezier_matrix", [] { return MatrixToNumpy(HermiteFromBezierMatrix()); },
        "M_HB (4 x 4) with G_H = G_B M_HB: R1 = 3 (P2 - P1), R4 = 3 (P4 - P3), lecture 9.1.2.");
  m.def("bezier_basis_matrix", [] { return MatrixToNumpy(BezierBasisMatrix()); },
        "M_B = M_HB M_H (4 x 4) for G_B = (P1, P2, P3, P4): the cubic Bernstein polynomials.");
  m.def("uniform_bspline_basis_matrix", [] { return MatrixToNumpy(UniformBSplineBasisMatrix()); },
        "M_BS (4 x 4) of the uniform cubic B-spline, segment G_BS = (P_i-3, ..., P_i), lecture 9.1.3.");

  py::class_<BicubicPatch>(m, "BicubicPatch",
      "A bicubic patch in matrix form (lecture 9.2): Q(s,t) = T^T M^T G M S per coordinate, with\n"
      "S = (s^3, s^2, s, 1), T = (t^3, t^2, t, 1) and M the Hermite, Bezier or uniform B-spline basis.\n"
      "geometry[i][j] = G(i, j): row i along t, column j along s. Bezier: the control point of row i,\n"
      "column j. Hermite: rows Q(., 0), Q(., 1), Qt(., 0), Qt(., 1), columns Q(0, .), Q(1, .), Qs(0, .),\n"
      "Qs(1, .) (kernel/surface/bicubic_patch.h). B-spline: a 4 x 4 window of a uniform control grid.")
      .def(py::init([](const std::string& basis, const ArrayLike& geometry) {
             const DArray a = AsArray(geometry.obj, "BicubicPatch: geometry");
             if (a.ndim() != 3 || a.shape(0) != 4 || a.shape(1) != 4 || a.shape(2) != 3) {
               throw InvalidInput("BicubicPatch: geometry must be a (4, 4, 3) array");
             }
             BicubicPatch p;
             p.basis = ParseBasis(basis);
             for (int i = 0; i < 4; ++i)
               for (int j = 0; j < 4; ++j) {
                 for (int c = 0; c < 3; ++c) p.g[i][j][c] = a.data()[(i * 4 + j) * 3 + c];
                 if (!p.g[i][j].allFinite()) throw InvalidInput("BicubicPatch: geometry[" + std::to_string(i) + "][" + std::to_string(j) + "] is not finite");
               }
             return p;
           }),
           py::arg("basis"), py::arg("geometry"), "From 'hermite', 'bezier' or 'bspline' and a (4, 4, 3) geometry array.")
      .def_property_readonly("basis", [](const BicubicPatch& p) { return std::string(BasisName(p.basis)); },
                             "'hermite', 'bezier' or 'bspline'.")
      .def_property_readonly("geometry",
                             [](const BicubicPatch& p) {
                               py::array_t<double> a({4, 4, 3});
                               auto w = a.mutable_unchecked<3>();
                               for (py::ssize_t i = 0; i < 4; ++i)
                                 for (py::ssize_t j = 0; j < 4; ++j)
                                   for (py::ssize_t c = 0; c < 3; ++c) w(i, j, c) = p.g[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)][c];
                               return a;
                             },
                             "The geometry G (a new (4, 4, 3) array; [i][j]: i along t, j along s).")
      .def("evaluate",
           [](const BicubicPatch& p, double s, double t, int ds, int dt) {
             return ToNumpy(p.Evaluate(s, t, CheckedDerivative(ds, "BicubicPatch.evaluate: ds"), CheckedDerivative(dt, "BicubicPatch.evaluate: dt")));
           },
           py::arg("s"), py::arg("t"), py::arg("ds") = 0, py::arg("dt") = 0,
           "The ds-th s- and dt-th t-derivative (0..3) of Q at (s, t), by the matrix form.")
      .def("normal", [](const BicubicPatch& p, double s, double t) { return ToNumpy(p.Derivatives(s, t).normal); },
           py::arg("s"), py::arg("t"), "The unit normal along Qs x Qt (the limit normal at a collapsed edge).")
      .def("in_basis", [](const BicubicPatch& p, const std::string& b) { return p.InBasis(ParseBasis(b)); },
           py::arg("basis"), "The same surface in another basis: G_b = X^T G_a X with X = M_a M_b^-1.")
      .def("to_bezier", &BicubicPatch::ToBezier, "The BezierSurface with u = s, v = t.")
      .def("__repr__", [](const BicubicPatch& p) { return std::string("BicubicPatch(basis='") + BasisName(p.basis) + "')"; });
}

}  // namespace gestalt::python
