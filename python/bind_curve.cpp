// Bindings of kernel/curve: Bézier, B-spline, NURBS and piecewise Bézier curves in 2D and 3D
// (classes Bezier2 / Bezier3, ...), exact conics, interpolation, arc length, closest point and
// adaptive tessellation with a proven chordal bound.
#include <optional>
#include <string>

#include "kernel/core/error.h"
#include "kernel/core/tolerance.h"
#include "kernel/curve/arc_length.h"
#include "kernel/curve/bezier.h"
#include "kernel/curve/bspline.h"
#include "kernel/curve/closest_point.h"
#include "kernel/curve/conic.h"
#include "kernel/curve/draw.h"
#include "kernel/curve/interpolate.h"
#include "kernel/curve/nurbs.h"
#include "kernel/curve/piecewise_bezier.h"
#include "python/common.h"
#include "python/curve_arrays.h"

namespace gestalt::python {
namespace {

template <int D>
py::tuple BoundsTuple(const Bounds<D>& b) {
  return py::make_tuple(PointToNumpy<D>(b.min), PointToNumpy<D>(b.max));
}

constexpr const char* kEvalDoc =
    "The point at parameter t (a (D,) array); t may also be an array of parameters, giving an (N, D) array.";
constexpr const char* kTessDoc =
    "Adaptive subdivision until every piece is flat within tolerance.chordal (and, when\n"
    "tolerance.angle > 0, turns by at most that angle): returns (points (N, D) array, bound) with\n"
    "the PROVEN Hausdorff bound between curve and polyline (control-polygon distance bound).";
constexpr const char* kArcDoc =
    "Arc length by adaptive Gauss-Legendre quadrature, to relative_tolerance of the control polygon's length.";
constexpr const char* kClosestDoc =
    "The curve point closest to q: (parameter, point, distance); safeguarded Newton from dense samples.";

// The members every curve class shares: tessellate, arc_length, closest_point.
template <class C, int D, class Cls>
void AddCommon(Cls& cls) {
  cls.def("tessellate",
          [](const C& c, const Tolerance& tol) {
            const CurvePolyline<D> p = Tessellate(c, tol);
            return py::make_tuple(PointsToNumpy<D>(p.points), p.chordalBound);
          },
          py::arg("tolerance") = Tolerance{}, kTessDoc)
      .def("tessellate_parameters",
           [](const C& c, const Tolerance& tol) {
             const CurvePolyline<D> p = Tessellate(c, tol);
             py::array_t<double> a(static_cast<py::ssize_t>(p.parameters.size()));
             std::copy(p.parameters.begin(), p.parameters.end(), a.mutable_data());
             return a;
           },
           py::arg("tolerance") = Tolerance{}, "The curve parameters of the points tessellate() returns.")
      .def("arc_length",
           [](const C& c, double rel) { return ArcLength(c, ArcLengthOptions{.relativeTolerance = rel}).length; },
           py::arg("relative_tolerance") = ArcLengthOptions{}.relativeTolerance, kArcDoc)
      .def("closest_point",
           [](const C& c, py::handle q) {
             const ClosestPointResult<D> r = ClosestPoint(c, ToPoint<D>(q, "closest_point: q"));
             return py::make_tuple(r.parameter, PointToNumpy<D>(r.point), r.distance);
           },
           py::arg("q"), kClosestDoc)
      .def_property_readonly_static("dimension", [](py::object) { return D; }, "The dimension D (2 or 3).");
}

template <int D>
void BindCurvesOfDimension(py::module_& m) {
  const std::string s = std::to_string(D);
  const std::string pointsDoc = "(N, " + s + ")";

  py::class_<Bezier<D>> bezier(m, ("Bezier" + s).c_str(),
      ("A Bézier curve of any degree in " + s + "D, Q(t) = sum P_i B_i,n(t) on [0, 1], evaluated by\n"
       "de Casteljau. Immutable: operations return new curves.").c_str());
  bezier
      .def(py::init([](const ArrayLike& pts) { return Bezier<D>(ToPoints<D>(pts.obj, "Bezier: points")); }),
           py::arg("points"), ("From an " + pointsDoc + " array of control points; degree = N - 1.").c_str())
      .def_property_readonly("degree", &Bezier<D>::Degree, "The degree n (control points - 1).")
      .def_property_readonly("control_points", [](const Bezier<D>& b) { return PointsToNumpy<D>(b.ControlPoints()); },
                             "The control points (a new array).")
      .def("evaluate", [](const Bezier<D>& b, py::handle t) {
             return EvalMany<D>(t, [&](double u) { return b.Evaluate(u); });
           }, py::arg("t"), kEvalDoc)
      .def("derivative", [](const Bezier<D>& b, double t, int k) { return PointToNumpy<D>(b.Derivative(t, k)); },
           py::arg("t"), py::arg("k") = 1, "The k-th derivative at t.")
      .def("hodograph", &Bezier<D>::Hodograph, "The derivative curve (degree n - 1, points n (P_i+1 - P_i)).")
      .def("split", [](const Bezier<D>& b, double t) { auto [l, r] = b.Split(t); return py::make_tuple(l, r); },
           py::arg("t") = 0.5, "The two halves [0, t] and [t, 1], each reparametrized to [0, 1].")
      .def("segment", &Bezier<D>::Segment, py::arg("a"), py::arg("b"), "The piece over [a, b] reparametrized to [0, 1].")
      .def("elevated", &Bezier<D>::Elevated, "The same curve with degree n + 1.")
      .def("reversed", &Bezier<D>::Reversed, "The same curve traversed backwards.")
      .def("control_bounds", [](const Bezier<D>& b) { return BoundsTuple<D>(b.ControlBounds()); },
           "(min, max) of the control points: contains the curve (convex hull).")
      .def("__repr__", [s](const Bezier<D>& b) { return "Bezier" + s + "(degree=" + std::to_string(b.Degree()) + ")"; });
  AddCommon<Bezier<D>, D>(bezier);

  py::class_<PiecewiseBezier<D>> piecewise(m, ("PiecewiseBezier" + s).c_str(),
      ("Bézier segments joined end to end in " + s + "D; segment i covers [breaks[i], breaks[i+1]].\n"
       "What the interpolants return.").c_str());
  piecewise
      .def(py::init([](std::vector<Bezier<D>> segs, std::vector<double> breaks) {
             return PiecewiseBezier<D>(std::move(segs), std::move(breaks));
           }),
           py::arg("segments"), py::arg("breaks"), "From a list of Bezier segments and len(segments) + 1 increasing breaks.")
      .def_property_readonly("segments", &PiecewiseBezier<D>::Segments, "The Bézier segments (copies).")
      .def_property_readonly("breaks", &PiecewiseBezier<D>::Breaks, "The parameter breaks (a list).")
      .def_property_readonly("segment_count", &PiecewiseBezier<D>::SegmentCount, "Number of segments.")
      .def_property_readonly("start", &PiecewiseBezier<D>::Start, "First parameter.")
      .def_property_readonly("end", &PiecewiseBezier<D>::End, "Last parameter.")
      .def("evaluate", [](const PiecewiseBezier<D>& c, py::handle t) {
             return EvalMany<D>(t, [&](double u) { return c.Evaluate(u); });
           }, py::arg("u"), kEvalDoc)
      .def("derivative", [](const PiecewiseBezier<D>& c, double u, int k) { return PointToNumpy<D>(c.Derivative(u, k)); },
           py::arg("u"), py::arg("k") = 1, "The k-th derivative with respect to u (right-continuous at breaks).")
      .def("derivative_at_break",
           [](const PiecewiseBezier<D>& c, std::size_t i, int side, int k) {
             return PointToNumpy<D>(c.DerivativeAtBreak(i, side, k));
           },
           py::arg("i"), py::arg("side"), py::arg("k"),
           "The k-th derivative at break i from the left (side = -1) or right (side = +1).")
      .def("__repr__", [s](const PiecewiseBezier<D>& c) {
        return "PiecewiseBezier" + s + "(segments=" + std::to_string(c.SegmentCount()) + ")";
      });
  AddCommon<PiecewiseBezier<D>, D>(piecewise);

  py::class_<BSpline<D>> bspline(m, ("BSpline" + s).c_str(),
      ("A non-uniform B-spline curve of any degree in " + s + "D on the domain [U_p, U_n+1], evaluated\n"
       "by de Boor. Knot vectors are checked (count, order, multiplicity).").c_str());
  piecewise.def("to_bspline", &PiecewiseBezier<D>::ToBSpline,  // here: its result type is bound now
                "The same curve as a B-spline (breaks as knots of multiplicity p); segments must share one degree.");
  bspline
      .def(py::init([](int p, const ArrayLike& pts, std::vector<double> knots) {
             return BSpline<D>(p, ToPoints<D>(pts.obj, "BSpline: points"), std::move(knots));
           }),
           py::arg("degree"), py::arg("points"), py::arg("knots"),
           ("From the degree, an " + pointsDoc + " control polygon and N + degree + 1 knots.").c_str())
      .def_static("clamped", [](int p, const ArrayLike& pts) { return BSpline<D>::Clamped(p, ToPoints<D>(pts.obj, "BSpline.clamped: points")); },
                  py::arg("degree"), py::arg("points"),
                  "Clamped uniform knots on [0, 1]: the curve starts and ends at the end control points.")
      .def_static("periodic", [](int p, const ArrayLike& pts) { return BSpline<D>::Periodic(p, ToPoints<D>(pts.obj, "BSpline.periodic: points")); },
                  py::arg("degree"), py::arg("points"), "A closed C^(p-1) curve; domain [0, N].")
      .def_property_readonly("degree", &BSpline<D>::Degree, "The degree p.")
      .def_property_readonly("control_points", [](const BSpline<D>& b) { return PointsToNumpy<D>(b.ControlPoints()); },
                             "The control points (a new array).")
      .def_property_readonly("knots", &BSpline<D>::Knots, "The knot vector (a list).")
      .def_property_readonly("domain", &BSpline<D>::Domain, "(U_p, U_n+1).")
      .def_property_readonly("breakpoints", &BSpline<D>::Breakpoints, "The distinct knots inside the domain, ends included.")
      .def("evaluate", [](const BSpline<D>& b, py::handle t) {
             return EvalMany<D>(t, [&](double u) { return b.Evaluate(u); });
           }, py::arg("u"), kEvalDoc)
      .def("derivative", [](const BSpline<D>& b, double u, int k) { return PointToNumpy<D>(b.Derivative(u, k)); },
           py::arg("u"), py::arg("k") = 1, "The k-th derivative at u.")
      .def("derivative_curve", &BSpline<D>::DerivativeCurve, "The derivative curve (degree p - 1).")
      .def("insert_knot", &BSpline<D>::InsertKnot, py::arg("u"), py::arg("times") = 1,
           "The same curve with u inserted `times` more times (Boehm).")
      .def("bezier_pieces",
           [](const BSpline<D>& b) {
             py::list out;
             for (const auto& piece : b.BezierPieces()) out.append(py::make_tuple(piece.bezier, piece.u0, piece.u1));
             return out;
           },
           "The Bézier pieces of the non-empty spans: a list of (Bezier, u0, u1).")
      .def("control_bounds", [](const BSpline<D>& b) { return BoundsTuple<D>(b.ControlBounds()); },
           "(min, max) of the control points: contains the curve.")
      .def("__repr__", [s](const BSpline<D>& b) {
        return "BSpline" + s + "(degree=" + std::to_string(b.Degree()) + ", points=" +
               std::to_string(b.ControlPoints().size()) + ")";
      });
  AddCommon<BSpline<D>, D>(bspline);

  py::class_<Nurbs<D>> nurbs(m, ("Nurbs" + s).c_str(),
      ("A NURBS curve in " + s + "D: a B-spline in homogeneous coordinates (w P, w), positive weights.\n"
       "Exact conics: gestalt.circle, circular_arc, ellipse, elliptical_arc.").c_str());
  nurbs
      .def(py::init([](int p, const ArrayLike& pts, std::vector<double> weights, std::vector<double> knots) {
             return Nurbs<D>(p, ToPoints<D>(pts.obj, "Nurbs: points"), weights, std::move(knots));
           }),
           py::arg("degree"), py::arg("points"), py::arg("weights"), py::arg("knots"),
           ("From the degree, an " + pointsDoc + " control polygon, N positive weights and N + degree + 1 knots.").c_str())
      .def_static("from_bspline", &Nurbs<D>::FromBSpline, py::arg("curve"), "The B-spline with all weights 1.")
      .def_property_readonly("degree", &Nurbs<D>::Degree, "The degree p.")
      .def_property_readonly("control_points", [](const Nurbs<D>& c) { return PointsToNumpy<D>(c.ControlPoints()); },
                             "The Euclidean control points (a new array).")
      .def_property_readonly("weights", &Nurbs<D>::Weights, "The weights (a list).")
      .def_property_readonly("knots", &Nurbs<D>::Knots, "The knot vector (a list).")
      .def_property_readonly("domain", &Nurbs<D>::Domain, "(U_p, U_n+1).")
      .def_property_readonly("breakpoints", &Nurbs<D>::Breakpoints, "The distinct knots inside the domain, ends included.")
      .def("evaluate", [](const Nurbs<D>& c, py::handle t) {
             return EvalMany<D>(t, [&](double u) { return c.Evaluate(u); });
           }, py::arg("u"), kEvalDoc)
      .def("derivative", [](const Nurbs<D>& c, double u, int k) { return PointToNumpy<D>(c.Derivative(u, k)); },
           py::arg("u"), py::arg("k") = 1, "The k-th derivative at u (rational quotient rule).")
      .def("insert_knot", &Nurbs<D>::InsertKnot, py::arg("u"), py::arg("times") = 1,
           "The same curve with u inserted `times` more times.")
      .def("projectively_transformed",
           [](const Nurbs<D>& c, py::handle matrix) {
             const DArray a = AsArray(matrix, "projectively_transformed: matrix");
             if (a.ndim() != 2 || a.shape(0) != D + 1 || a.shape(1) != D + 1)
               throw InvalidInput("projectively_transformed: expected a (" + std::to_string(D + 1) + ", " +
                                  std::to_string(D + 1) + ") matrix");
             typename Nurbs<D>::Projective p;
             for (int i = 0; i <= D; ++i)
               for (int j = 0; j <= D; ++j) p(i, j) = a.data()[i * (D + 1) + j];
             return c.ProjectivelyTransformed(p);
           },
           py::arg("matrix"),
           "The curve mapped by a projective (D+1) x (D+1) matrix acting on (x, 1), applied to the\n"
           "homogeneous control points; GeometryError if a weight would become <= 0.")
      .def("control_bounds", [](const Nurbs<D>& c) { return BoundsTuple<D>(c.ControlBounds()); },
           "(min, max) of the control points: contains the curve.")
      .def("__repr__", [s](const Nurbs<D>& c) {
        return "Nurbs" + s + "(degree=" + std::to_string(c.Degree()) + ", points=" +
               std::to_string(c.Weights().size()) + ")";
      });
  AddCommon<Nurbs<D>, D>(nurbs);
}

SplineEnd ParseEnd(const std::string& s) {
  if (s == "natural") return SplineEnd::kNatural;
  if (s == "clamped") return SplineEnd::kClamped;
  throw InvalidInput("interpolate_cubic_spline: end must be 'natural' or 'clamped', not '" + s + "'");
}

SplineParameters ParseParameters(const std::string& s) {
  if (s == "uniform") return SplineParameters::kUniform;
  if (s == "chord_length") return SplineParameters::kChordLength;
  if (s == "centripetal") return SplineParameters::kCentripetal;
  throw InvalidInput("interpolate_cubic_spline: parameters must be 'uniform', 'chord_length' or 'centripetal', not '" + s + "'");
}

template <int D>
py::object Spline(py::handle pts, const std::string& end, const std::string& params,
                  const std::optional<ArrayLike>& t0, const std::optional<ArrayLike>& t1) {
  CubicSplineOptions<D> o;
  o.end = ParseEnd(end);
  o.parameters = ParseParameters(params);
  if (t0) o.startTangent = ToPoint<D>(t0->obj, "interpolate_cubic_spline: start_tangent");
  if (t1) o.endTangent = ToPoint<D>(t1->obj, "interpolate_cubic_spline: end_tangent");
  return py::cast(InterpolateCubicSpline<D>(ToPoints<D>(pts, "interpolate_cubic_spline: points"), o));
}

template <int D>
py::object Arc(py::handle c, py::handle u, py::handle v, double start, double end, bool full) {
  const Point<D> pc = ToPoint<D>(c, "ellipse: center"), pu = ToPoint<D>(u, "ellipse: u"), pv = ToPoint<D>(v, "ellipse: v");
  return py::cast(full ? Ellipse<D>(pc, pu, pv) : EllipticalArc<D>(pc, pu, pv, start, end));
}

py::object DispatchArc(const ArrayLike& c, const ArrayLike& u, const ArrayLike& v, double start, double end, bool full) {
  const py::ssize_t d = Columns(c.obj, "ellipse: center");
  if (d == 2) return Arc<2>(c.obj, u.obj, v.obj, start, end, full);
  if (d == 3) return Arc<3>(c.obj, u.obj, v.obj, start, end, full);
  throw InvalidInput("ellipse: center must have 2 or 3 coordinates");
}

}  // namespace

void BindCurve(py::module_& m) {
  BindCurvesOfDimension<2>(m);
  BindCurvesOfDimension<3>(m);

  m.def("bernstein", &Bernstein, py::arg("i"), py::arg("n"), py::arg("t"), "B_i,n(t) = C(n, i) t^i (1 - t)^(n - i).");
  m.def("bernstein_basis", &BernsteinBasis, py::arg("n"), py::arg("t"), "All n + 1 Bernstein polynomials of degree n at t (a list).");
  m.def("bezier",
        [](const ArrayLike& pts) -> py::object {
          const py::ssize_t d = Columns(pts.obj, "bezier: points");
          if (d == 2) return py::cast(Bezier<2>(ToPoints<2>(pts.obj, "bezier: points")));
          if (d == 3) return py::cast(Bezier<3>(ToPoints<3>(pts.obj, "bezier: points")));
          throw InvalidInput("bezier: points must be an (N, 2) or (N, 3) array");
        },
        py::arg("points"), "A Bezier2 or Bezier3 from an (N, 2) or (N, 3) array of control points.");
  m.def("circle", [](const ArrayLike& c, double r) { return Circle(ToPoint<2>(c.obj, "circle: center"), r); },
        py::arg("center"), py::arg("radius"),
        "The exact full circle in the plane (a Nurbs2 of rational quadratic pieces), starting at center + (r, 0).");
  m.def("circular_arc",
        [](const ArrayLike& c, double r, double a, double b) { return CircularArc(ToPoint<2>(c.obj, "circular_arc: center"), r, a, b); },
        py::arg("center"), py::arg("radius"), py::arg("start"), py::arg("end"),
        "The exact circular arc from angle start to end (radians, start < end <= start + 2 pi): a Nurbs2.");
  m.def("ellipse", [](const ArrayLike& c, const ArrayLike& u, const ArrayLike& v) { return DispatchArc(c, u, v, 0, 0, true); },
        py::arg("center"), py::arg("u"), py::arg("v"),
        "The exact ellipse center + cos(th) u + sin(th) v (u, v conjugate semi-diameters), 2D or 3D\n"
        "by the length of center: a Nurbs2 or Nurbs3.");
  m.def("elliptical_arc",
        [](const ArrayLike& c, const ArrayLike& u, const ArrayLike& v, double a, double b) { return DispatchArc(c, u, v, a, b, false); },
        py::arg("center"), py::arg("u"), py::arg("v"), py::arg("start"), py::arg("end"),
        "The exact elliptical arc for th from start to end (radians): a Nurbs2 or Nurbs3.");
  m.def("interpolate_c1_bezier",
        [](const ArrayLike& pts) -> py::object {
          const py::ssize_t d = Columns(pts.obj, "interpolate_c1_bezier: points");
          if (d == 2) return py::cast(InterpolateC1Bezier<2>(ToPoints<2>(pts.obj, "interpolate_c1_bezier: points")));
          if (d == 3) return py::cast(InterpolateC1Bezier<3>(ToPoints<3>(pts.obj, "interpolate_c1_bezier: points")));
          throw InvalidInput("interpolate_c1_bezier: points must be an (N, 2) or (N, 3) array");
        },
        py::arg("points"),
        "The lecture's C1 piecewise-cubic Bézier interpolant (9.1.2) through the points; segment i\n"
        "covers [i, i+1]. A PiecewiseBezier2 or PiecewiseBezier3.");
  m.def("interpolate_cubic_spline",
        [](const ArrayLike& pts, const std::string& end, const std::string& params, const std::optional<ArrayLike>& t0,
           const std::optional<ArrayLike>& t1) -> py::object {
          const py::ssize_t d = Columns(pts.obj, "interpolate_cubic_spline: points");
          if (d == 2) return Spline<2>(pts.obj, end, params, t0, t1);
          if (d == 3) return Spline<3>(pts.obj, end, params, t0, t1);
          throw InvalidInput("interpolate_cubic_spline: points must be an (N, 2) or (N, 3) array");
        },
        py::arg("points"), py::kw_only(), py::arg("end") = "natural", py::arg("parameters") = "chord_length",
        py::arg("start_tangent") = py::none(), py::arg("end_tangent") = py::none(),
        "The C2 cubic spline through the points, as cubic Bézier segments (a PiecewiseBezier2/3).\n"
        "end: 'natural' (zero second derivative) or 'clamped' (start_tangent and end_tangent given);\n"
        "parameters: 'uniform', 'chord_length' or 'centripetal'.");
}

}  // namespace gestalt::python
