// Bindings of kernel/surface and io/bpt_reader.h: Bézier and NURBS patches, crack-free patch
// meshes, the interpolating surface through a grid, revolution, sweeps along a path and
// subdivision surfaces. Curves (Nurbs2, Nurbs3) come from python/bind_curve.cpp.
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>

#include "io/bpt_reader.h"
#include "kernel/core/error.h"
#include "kernel/core/tolerance.h"
#include "kernel/surface/bezier_surface.h"
#include "kernel/surface/interpolate_surface.h"
#include "kernel/surface/nurbs_surface.h"
#include "kernel/surface/patch_mesh.h"
#include "kernel/surface/revolve.h"
#include "kernel/surface/subdivision.h"
#include "kernel/surface/sweep.h"
#include "python/common.h"
#include "python/curve_arrays.h"

#include <pybind11/stl/filesystem.h>

namespace gestalt::python {
namespace {

py::dict SurfacePointDict(const SurfacePoint& p) {
  py::dict d;
  d["point"] = ToNumpy(p.point);
  d["du"] = ToNumpy(p.du);
  d["dv"] = ToNumpy(p.dv);
  d["duu"] = ToNumpy(p.duu);
  d["duv"] = ToNumpy(p.duv);
  d["dvv"] = ToNumpy(p.dvv);
  d["normal"] = ToNumpy(p.normal);
  return d;
}

constexpr const char* kDerivDoc =
    "The point, first and second partial derivatives and unit normal at (u, v): a dict with keys\n"
    "point, du, dv, duu, duv, dvv, normal (each a (3,) array).";

SubdivisionOptions SubdivOptions(const std::string& scheme, const std::vector<std::tuple<std::uint32_t, std::uint32_t, double>>& creases) {
  SubdivisionOptions o;
  if (scheme == "catmull_clark") {
    o.scheme = SubdivisionScheme::kCatmullClark;
  } else if (scheme == "loop") {
    o.scheme = SubdivisionScheme::kLoop;
  } else {
    throw InvalidInput("subdivision: scheme must be 'catmull_clark' or 'loop', not '" + scheme + "'");
  }
  for (const auto& [a, b, sharp] : creases) o.creases.push_back({a, b, sharp});
  return o;
}

using CreaseList = std::vector<std::tuple<std::uint32_t, std::uint32_t, double>>;
constexpr const char* kSchemeDoc =
    "scheme: 'catmull_clark' (any polygons) or 'loop' (triangles); creases: a list of\n"
    "(a, b, sharpness) for cage edges (sharpness 0 smooth ... >= 10 infinitely sharp).";

void BindPatches(py::module_& m) {
  py::class_<BezierSurface>(m, "BezierSurface",
      "A Bézier surface of any degree, polynomial or rational, on [0, 1]^2 (tensor de Casteljau).\n"
      "Control points are row-major: index i * (degree_v + 1) + j is P_ij, i along u.")
      .def(py::init([](int du, int dv, const ArrayLike& pts, std::optional<std::vector<double>> w) {
             std::vector<Vec3> p = ToVec3Vector(pts.obj, "BezierSurface: points");
             return w ? BezierSurface(du, dv, p, *w) : BezierSurface(du, dv, std::move(p));
           }),
           py::arg("degree_u"), py::arg("degree_v"), py::arg("points"), py::arg("weights") = py::none(),
           "From the degrees and ((degree_u+1)(degree_v+1), 3) control points; optional positive weights\n"
           "make it rational.")
      .def_property_readonly("degree_u", &BezierSurface::DegreeU, "Degree in u.")
      .def_property_readonly("degree_v", &BezierSurface::DegreeV, "Degree in v.")
      .def_property_readonly("is_rational", &BezierSurface::IsRational, "True when some weight is not 1.")
      .def_property_readonly("control_points", [](const BezierSurface& s) { return PointsToNumpy<3>(s.ControlPoints()); },
                             "The Euclidean control points, row-major ((m+1)(n+1), 3) array.")
      .def_property_readonly("weights",
                             [](const BezierSurface& s) {
                               std::vector<double> w;
                               for (const Vec4& h : s.Homogeneous()) w.push_back(h.w());
                               return w;
                             },
                             "The weights, row-major (a list).")
      .def("evaluate", [](const BezierSurface& s, double u, double v) { return ToNumpy(s.Evaluate(u, v)); },
           py::arg("u"), py::arg("v"), "S(u, v) (a (3,) array).")
      .def("derivatives", [](const BezierSurface& s, double u, double v) { return SurfacePointDict(s.Derivatives(u, v)); },
           py::arg("u"), py::arg("v"), kDerivDoc)
      .def("derivative", [](const BezierSurface& s, double u, double v, int k, int l) { return ToNumpy(s.Derivative(u, v, k, l)); },
           py::arg("u"), py::arg("v"), py::arg("k"), py::arg("l"), "The partial derivative d^(k+l) S / du^k dv^l.")
      .def("normal", [](const BezierSurface& s, double u, double v) { return ToNumpy(s.Normal(u, v)); },
           py::arg("u"), py::arg("v"), "The unit normal; the limit normal at a collapsed edge (never NaN or zero).")
      .def("sub_patch", &BezierSurface::SubPatch, py::arg("u0"), py::arg("u1"), py::arg("v0"), py::arg("v1"),
           "The piece over [u0, u1] x [v0, v1] reparametrised to [0, 1]^2.")
      .def("transposed", &BezierSurface::Transposed, "The same surface with u and v exchanged (normal reversed).")
      .def_property_readonly("control_diameter", &BezierSurface::ControlDiameter, "Largest distance between control points.")
      .def("flatness_bound", [](const BezierSurface& s) { return PatchFlatnessBound(s); },
           "The proven parameter-wise deviation bound of the patch from its two corner triangles.")
      .def("__repr__", [](const BezierSurface& s) {
        return "BezierSurface(degree_u=" + std::to_string(s.DegreeU()) + ", degree_v=" + std::to_string(s.DegreeV()) +
               (s.IsRational() ? ", rational" : "") + ")";
      });

  py::class_<NurbsSurface>(m, "NurbsSurface",
      "A NURBS (or B-spline) surface of any degree on [U_p, U_nu] x [V_q, V_nv]; control points row-major\n"
      "(index i * count_v + j, i along u).")
      .def(py::init([](int du, int dv, int nu, int nv, const ArrayLike& pts, const std::vector<double>& w,
                       std::vector<double> ku, std::vector<double> kv) {
             return NurbsSurface(du, dv, nu, nv, ToVec3Vector(pts.obj, "NurbsSurface: points"), w, std::move(ku), std::move(kv));
           }),
           py::arg("degree_u"), py::arg("degree_v"), py::arg("count_u"), py::arg("count_v"), py::arg("points"),
           py::arg("weights"), py::arg("knots_u"), py::arg("knots_v"),
           "From degrees, counts, (count_u * count_v, 3) points, one positive weight each and the knot vectors.")
      .def_static("bspline",
                  [](int du, int dv, int nu, int nv, const ArrayLike& pts, std::vector<double> ku, std::vector<double> kv) {
                    return NurbsSurface::BSpline(du, dv, nu, nv, ToVec3Vector(pts.obj, "NurbsSurface.bspline: points"),
                                                 std::move(ku), std::move(kv));
                  },
                  py::arg("degree_u"), py::arg("degree_v"), py::arg("count_u"), py::arg("count_v"), py::arg("points"),
                  py::arg("knots_u"), py::arg("knots_v"), "The polynomial B-spline surface (weights 1).")
      .def_property_readonly("degree_u", &NurbsSurface::DegreeU, "Degree in u.")
      .def_property_readonly("degree_v", &NurbsSurface::DegreeV, "Degree in v.")
      .def_property_readonly("count_u", &NurbsSurface::CountU, "Control points along u.")
      .def_property_readonly("count_v", &NurbsSurface::CountV, "Control points along v.")
      .def_property_readonly("knots_u", &NurbsSurface::KnotsU, "Knot vector in u (a list).")
      .def_property_readonly("knots_v", &NurbsSurface::KnotsV, "Knot vector in v (a list).")
      .def_property_readonly("domain_u", &NurbsSurface::DomainU, "(U_p, U_nu).")
      .def_property_readonly("domain_v", &NurbsSurface::DomainV, "(V_q, V_nv).")
      .def("evaluate", [](const NurbsSurface& s, double u, double v) { return ToNumpy(s.Evaluate(u, v)); },
           py::arg("u"), py::arg("v"), "S(u, v) (a (3,) array).")
      .def("derivatives", [](const NurbsSurface& s, double u, double v) { return SurfacePointDict(s.Derivatives(u, v)); },
           py::arg("u"), py::arg("v"), kDerivDoc)
      .def("bezier_patches", [](const NurbsSurface& s) { return s.BezierPatches(); },
           "The rational Bézier patches of the non-empty spans, row-major (a list of BezierSurface).");

  py::class_<PatchMeshResult>(m, "PatchMesh",
      "A crack-free tessellation of a set of patches: the mesh, the PROVEN chordal bound (both ways)\n"
      "and the measured angle error.")
      .def_property_readonly("mesh", [](const PatchMeshResult& r) -> const Mesh& { return r.tessellated.mesh; },
                             py::return_value_policy::reference_internal, "The mesh (a view: it keeps this object alive).")
      .def_property_readonly("chordal_error", [](const PatchMeshResult& r) { return r.tessellated.chordalError; },
                             "Proven upper bound of the distance between mesh and surface, both ways.")
      .def_property_readonly("angle_error", [](const PatchMeshResult& r) { return r.tessellated.angleError; },
                             "Measured largest angle (radians) between neighbouring facet normals, creases between\n"
                             "patches excepted (see crease_edges).")
      .def_property_readonly("crease_edges", [](const PatchMeshResult& r) { return r.creaseEdges; },
                             "Mesh edges on creases between patches (the exact normals of the two sides differ):\n"
                             "feature edges, not counted in angle_error.")
      .def_property_readonly("shared_edges", [](const PatchMeshResult& r) { return r.sharedEdges; },
                             "Patch edges found shared with another patch (tessellated with the same samples).")
      .def_property_readonly("grids",
                             [](const PatchMeshResult& r) {
                               py::list out;
                               for (const PatchGrid& g : r.grids) out.append(py::make_tuple(g.u, g.v));
                               return out;
                             },
                             "Per patch, the (u, v) breakpoint lists chosen.")
      .def("__repr__", [](const PatchMeshResult& r) {
        return "PatchMesh(triangles=" + std::to_string(r.tessellated.mesh.TriangleCount()) +
               ", chordal_error=" + Repr(r.tessellated.chordalError) + ", shared_edges=" + std::to_string(r.sharedEdges) + ")";
      });

  m.def("tessellate_patches",
        [](const std::vector<BezierSurface>& patches, const Tolerance& tol, bool normals,
           std::optional<std::vector<std::uint32_t>> faceIds) {
          PatchMeshOptions o;
          o.normals = normals;
          if (faceIds) o.faceIds = *faceIds;
          py::gil_scoped_release release;
          return TessellatePatches(patches, tol, o);
        },
        py::arg("patches"), py::arg("tolerance") = Tolerance{}, py::kw_only(), py::arg("normals") = true,
        py::arg("face_ids") = py::none(),
        "Tessellates a list of BezierSurface to one Tolerance, crack-free (shared edges use the same\n"
        "samples): a PatchMesh. face_ids: one per patch (default the patch index).");
  m.def("read_bpt", [](const std::filesystem::path& path) { return ReadBpt(path.string()); }, py::arg("path"),
        "Reads a .bpt Bézier patch file (the Utah teapot's format): a list of BezierSurface. ParseError on a bad file.");
  m.def("read_bpt_from_string", [](const std::string& text, const std::string& name) { return ReadBptFromMemory(text, name); },
        py::arg("text"), py::arg("name") = "<string>", "Parses .bpt text; `name` is used in errors.");
  m.def("interpolate_grid",
        [](const ArrayLike& grid) {
          auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(grid.obj);
          if (!a || a.ndim() != 3 || a.shape(2) != 3) {
            PyErr_Clear();
            throw InvalidInput("interpolate_grid: expected a (rows, cols, 3) array of points");
          }
          const int rows = static_cast<int>(a.shape(0)), cols = static_cast<int>(a.shape(1));
          std::vector<Vec3> pts(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
          for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = Vec3(a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]);
          return InterpolateGrid(pts, rows, cols);
        },
        py::arg("points"),
        "The bicubic Bézier surface through a (rows, cols, 3) grid of points (lecture example 9.8):\n"
        "(rows-1)(cols-1) patches, patch (a, b) at index a * (cols-1) + b, C1, sharing edges exactly.");
}

void BindRevolveSweep(py::module_& m) {
  const RevolveOptions dr{};
  auto revolveOptions = [](double angle, bool caps, const Tolerance& tol, const Vec3Arg& o, const Vec3Arg& d) {
    return RevolveOptions{.angle = angle, .caps = caps, .tolerance = tol, .axisOrigin = o, .axisDirection = d};
  };
  m.def("revolve",
        [revolveOptions](const Nurbs<2>& profile, double angle, bool caps, const Tolerance& tol, const Vec3Arg& o,
                         const Vec3Arg& d) { return Revolve(profile, revolveOptions(angle, caps, tol, o, d)); },
        py::arg("profile"), py::kw_only(), py::arg("angle") = dr.angle, py::arg("caps") = dr.caps,
        py::arg("tolerance") = dr.tolerance, py::arg("axis_origin") = Vec3Arg{}, py::arg("axis_direction") = Vec3Arg{Vec3::UnitZ()},
        "The surface of revolution of a Nurbs2 profile in the (r, z) half-plane about the axis, exact\n"
        "rational patches tessellated crack-free: a Tessellated with the proven chordal bound. angle in\n"
        "(0, 2 pi]; caps close open ends; a closed profile gives a closed surface (torus). A profile\n"
        "with r < 0 raises InvalidInput.");
  m.def("revolve_patches",
        [revolveOptions](const Nurbs<2>& profile, double angle, const Vec3Arg& o, const Vec3Arg& d) {
          return RevolvePatches(profile, revolveOptions(angle, false, {}, o, d));
        },
        py::arg("profile"), py::kw_only(), py::arg("angle") = dr.angle, py::arg("axis_origin") = Vec3Arg{},
        py::arg("axis_direction") = Vec3Arg{Vec3::UnitZ()},
        "The exact rational Bézier patches of the revolution (u along the profile, v around), no caps.");

  py::class_<Frame>(m, "Frame", "A moving frame on a path: origin, tangent, normal (profile x), binormal (profile y).")
      .def_property_readonly("origin", [](const Frame& f) { return ToNumpy(f.origin); }, "The path point.")
      .def_property_readonly("tangent", [](const Frame& f) { return ToNumpy(f.tangent); }, "Unit tangent.")
      .def_property_readonly("normal", [](const Frame& f) { return ToNumpy(f.normal); }, "Unit normal (the profile's x axis).")
      .def_property_readonly("binormal", [](const Frame& f) { return ToNumpy(f.binormal); }, "Unit binormal (the profile's y axis).");
  m.def("rotation_minimizing_frames",
        [](const Nurbs<3>& path, const std::vector<double>& params, const Vec3Arg& n) {
          return RotationMinimizingFrames(path, params, n);
        },
        py::arg("path"), py::arg("parameters"), py::arg("initial_normal") = Vec3Arg{},
        "Rotation-minimizing frames (double reflection) at increasing path parameters (a list of Frame).");
  m.def("frenet_frames", &FrenetFrames, py::arg("path"), py::arg("parameters"),
        "Frenet frames at the parameters (they flip where the curvature vanishes), for comparison.");
  m.def("max_frame_twist", &MaxFrameTwist, py::arg("frames"),
        "The largest rotation about the tangent between consecutive frames (radians, in [0, pi]).");

  const SweepOptions ds{};
  m.def("sweep",
        [](const Nurbs<2>& profile, const Nurbs<3>& path, const Tolerance& tol, const std::string& frames, double s0,
           double s1, std::optional<Nurbs<2>> endProfile, bool caps, bool check, const Vec3Arg& n) {
          SweepOptions o;
          o.tolerance = tol;
          if (frames == "rotation_minimizing") {
            o.frames = FrameMethod::kRotationMinimizing;
          } else if (frames == "frenet") {
            o.frames = FrameMethod::kFrenet;
          } else {
            throw InvalidInput("sweep: frames must be 'rotation_minimizing' or 'frenet', not '" + frames + "'");
          }
          o.startScale = s0;
          o.endScale = s1;
          o.endProfile = std::move(endProfile);
          o.caps = caps;
          o.checkSelfIntersection = check;
          o.initialNormal = n;
          py::gil_scoped_release release;
          return Sweep(profile, path, o);
        },
        py::arg("profile"), py::arg("path"), py::kw_only(), py::arg("tolerance") = ds.tolerance,
        py::arg("frames") = "rotation_minimizing", py::arg("start_scale") = ds.startScale,
        py::arg("end_scale") = ds.endScale, py::arg("end_profile") = py::none(), py::arg("caps") = ds.caps,
        py::arg("check_self_intersection") = ds.checkSelfIntersection, py::arg("initial_normal") = Vec3Arg{},
        "Sweeps a closed Nurbs2 profile along a Nurbs3 path (frames 'rotation_minimizing' or 'frenet'),\n"
        "scaled linearly from start_scale to end_scale, optionally morphed into end_profile; caps close\n"
        "an open path. A Tessellated (proven bound: profile polyline plus the trajectories' sag and the cells' twist). GeometryError for\n"
        "a self-intersecting result.");
}

void BindSubdivision(py::module_& m) {
  py::class_<PolygonMesh>(m, "PolygonMesh",
      "A polygon mesh (subdivision cage): positions (N, 3) and faces, lists of >= 3 vertex indices,\n"
      "counter-clockwise seen from outside.")
      .def(py::init([](const ArrayLike& pts, std::vector<std::vector<std::uint32_t>> faces) {
             return PolygonMesh{ToVec3Vector(pts.obj, "PolygonMesh: positions"), std::move(faces)};
           }),
           py::arg("positions"), py::arg("faces"), "From (N, 3) positions and a list of faces (index lists).")
      .def_static("from_mesh", &PolygonMesh::FromMesh, py::arg("mesh"), "The triangles of a Mesh as faces.")
      .def_property_readonly("positions", [](const PolygonMesh& p) { return PointsToNumpy<3>(p.positions); },
                             "The vertex positions (a new (N, 3) array).")
      .def_property_readonly("faces", [](const PolygonMesh& p) { return p.faces; }, "The faces (a list of index lists).")
      .def_property_readonly("vertex_count", [](const PolygonMesh& p) { return p.positions.size(); }, "Number of vertices.")
      .def_property_readonly("face_count", [](const PolygonMesh& p) { return p.faces.size(); }, "Number of faces.")
      .def("triangulated", &PolygonMesh::Triangulated, "The faces fanned into triangles (a Mesh).")
      .def("__repr__", [](const PolygonMesh& p) {
        return "PolygonMesh(vertices=" + std::to_string(p.positions.size()) + ", faces=" + std::to_string(p.faces.size()) + ")";
      });

  m.def("refine",
        [](const PolygonMesh& cage, int level, const std::string& scheme, const CreaseList& creases) {
          return Refine(cage, level, SubdivOptions(scheme, creases));
        },
        py::arg("cage"), py::arg("level"), py::kw_only(), py::arg("scheme") = "catmull_clark",
        py::arg("creases") = CreaseList{},
        (std::string("The cage after `level` (0..10) uniform subdivision steps (a PolygonMesh).\n") + kSchemeDoc).c_str());
  m.def("limit_points",
        [](const PolygonMesh& cage, int level, const std::string& scheme, const CreaseList& creases) {
          const std::vector<LimitPoint> lp = LimitPoints(cage, level, SubdivOptions(scheme, creases));
          std::vector<Vec3> p, n;
          for (const LimitPoint& l : lp) {
            p.push_back(l.position);
            n.push_back(l.normal);
          }
          return py::make_tuple(PointsToNumpy<3>(p), PointsToNumpy<3>(n));
        },
        py::arg("cage"), py::arg("level") = 0, py::kw_only(), py::arg("scheme") = "catmull_clark",
        py::arg("creases") = CreaseList{},
        (std::string("The limit-surface (positions, normals) of the level-`level` vertices, (N, 3) arrays.\n") + kSchemeDoc).c_str());
  py::class_<LimitSurface>(m, "LimitSurface",
                           "The exact limit surface of a cage, evaluated at any (u, v) of OpenSubdiv's ptex faces:\n"
                           "a cage quad (Catmull-Clark) or triangle (Loop) is one face with its own (u, v); a\n"
                           "Catmull-Clark face with n != 4 corners is n faces, the quads at its corners in order\n"
                           "((0, 0) at the corner, (1, 1) at the face centre).")
      .def(py::init([](const PolygonMesh& cage, const std::string& scheme, const CreaseList& creases) {
             return LimitSurface(cage, SubdivOptions(scheme, creases));
           }),
           py::arg("cage"), py::kw_only(), py::arg("scheme") = "catmull_clark", py::arg("creases") = CreaseList{},
           (std::string("The limit surface of `cage`.\n") + kSchemeDoc).c_str())
      .def_property_readonly("face_count", &LimitSurface::FaceCount, "Number of ptex faces.")
      .def(
          "evaluate",
          [](const LimitSurface& s, int face, double u, double v) {
            const LimitPoint p = s.Evaluate(face, u, v);
            return py::make_tuple(PointsToNumpy<3>({p.position}).attr("reshape")(3), PointsToNumpy<3>({p.normal}).attr("reshape")(3));
          },
          py::arg("face"), py::arg("u"), py::arg("v"),
          "(position, unit normal) of the limit surface at (u, v) of ptex face `face`, exact up to rounding\n"
          "(except within 2^-26 of an extraordinary vertex); ValueError outside the face's domain.");
  m.def("subdivision_limit",
        [](const PolygonMesh& cage, const Tolerance& tol, const std::string& scheme, const CreaseList& creases) {
          const SubdivisionOptions o = SubdivOptions(scheme, creases);
          py::gil_scoped_release release;
          return SubdivisionLimit(cage, tol, o);
        },
        py::arg("cage"), py::arg("tolerance") = Tolerance{}, py::kw_only(), py::arg("scheme") = "catmull_clark",
        py::arg("creases") = CreaseList{},
        (std::string("The limit surface tessellated adaptively to the tolerance (a Tessellated: cells refined only\n"
                     "where their proven bound misses it, neighbours stitched crack-free;\n"
                     "the chordal_error is a proven bound of the distance to the exact limit surface, both ways;\n"
                     "angle_error is measured, infinitely sharp crease edges left out, and met by refining further\n"
                     "unless the bound is already within 1/64 of the chordal tolerance).\n") + kSchemeDoc).c_str());
}

}  // namespace

void BindSurface(py::module_& m) {
  BindPatches(m);
  BindRevolveSweep(m);
  BindSubdivision(m);
}

}  // namespace gestalt::python
