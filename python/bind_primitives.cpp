// Bindings of kernel/mesh/primitives.h and openscad_primitives.h.
#include <optional>

#include "kernel/core/error.h"
#include "kernel/core/tolerance.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"
#include "python/common.h"

namespace gestalt::python {
namespace {

OpenScadFragments Fragments(double fn, double fa, double fs) { return {fn, fa, fs}; }

constexpr const char* kFragmentsDoc =
    "fn, fa, fs are OpenSCAD's $fn, $fa, $fs: fn > 0 fixes the segment count (at least 3),\n"
    "otherwise it is ceil(max(min(360 / fa, 2 pi r / fs), 5)).";

}  // namespace

void BindPrimitives(py::module_& m) {
  py::class_<Tessellated>(m, "Tessellated",
      "A tessellated primitive: the mesh and the error bounds it meets (computed from the segment\n"
      "counts, not sampled).")
      .def_readonly("mesh", &Tessellated::mesh, "The closed, outward-oriented mesh (a view: it keeps this object alive).")
      .def_readonly("chordal_error", &Tessellated::chordalError,
                    "Guaranteed upper bound of the distance between mesh and exact surface.")
      .def_readonly("angle_error", &Tessellated::angleError,
                    "Largest angle (radians) between the normals of neighbouring facets.")
      .def("__repr__", [](const Tessellated& t) {
        return "Tessellated(triangles=" + std::to_string(t.mesh.TriangleCount()) +
               ", chordal_error=" + Repr(t.chordalError) +
               ", angle_error=" + Repr(t.angleError) + ")";
      });

  const Tolerance defaultTol{};
  m.def("box", [](const Vec3Arg& size, bool center) { return Box(size, center); }, py::arg("size"),
        py::arg("center") = false,
        "Axis-aligned box [0, size] (or centred on the origin): 12 triangles, exact (a Mesh).\n"
        "face_ids 0..5 mark the faces -x, +x, -y, +y, -z, +z.");
  m.def("box", [](double size, bool center) { return Box(Vec3::Constant(size), center); }, py::arg("size"),
        py::arg("center") = false, "A cube of edge `size`.");
  using Opt = std::optional<double>;
  m.def("sphere", [](Opt r, const Tolerance& t, Opt d) { return Sphere(RadiusOrDiameter(r, d, "sphere"), t); },
        py::arg("r") = py::none(), py::arg("tolerance") = defaultTol, py::kw_only(), py::arg("d") = py::none(),
        "Sphere of radius r (or diameter d) about the origin, within `tolerance` (a Tessellated).\n"
        "face_ids all 0.");
  m.def("cylinder",
        [](Opt r, Opt h, const Tolerance& t, bool c, Opt d, Opt r1, Opt r2, Opt d1, Opt d2) {
          if (!h) throw InvalidInput("cylinder: give the height h");
          const Opt r0 = (r || d) ? Opt(RadiusOrDiameter(r, d, "cylinder")) : std::nullopt;
          const double bottom = RadiusOrDiameter(r1, d1, "cylinder (r1 or d1)", r0);
          const double top = RadiusOrDiameter(r2, d2, "cylinder (r2 or d2)", r0);
          return bottom == top ? Cylinder(bottom, *h, t, c) : Cone(bottom, top, *h, t, c);
        },
        py::arg("r") = py::none(), py::arg("h") = py::none(), py::arg("tolerance") = defaultTol,
        py::arg("center") = false, py::kw_only(), py::arg("d") = py::none(), py::arg("r1") = py::none(),
        py::arg("r2") = py::none(), py::arg("d1") = py::none(), py::arg("d2") = py::none(),
        "Cylinder along +z from z = 0 to h (or centred), within `tolerance` (a Tessellated). As in\n"
        "OpenSCAD the radius is r or d / 2, and r1 / d1 (bottom) and r2 / d2 (top) make a cone\n"
        "frustum (one may be 0). face_ids: 0 side, 1 bottom, 2 top.");
  m.def("cone",
        [](Opt r1, Opt r2, double h, const Tolerance& t, bool c, Opt d1, Opt d2) {
          return Cone(RadiusOrDiameter(r1, d1, "cone (r1 or d1)"), RadiusOrDiameter(r2, d2, "cone (r2 or d2)"), h, t, c);
        },
        py::arg("r1") = py::none(), py::arg("r2") = py::none(), py::arg("h") = 1.0, py::arg("tolerance") = defaultTol,
        py::arg("center") = false, py::kw_only(), py::arg("d1") = py::none(), py::arg("d2") = py::none(),
        "Cone frustum along +z, radius r1 (or d1 / 2) at the bottom and r2 (or d2 / 2) at the top (one\n"
        "may be 0), within `tolerance` (a Tessellated). face_ids: 0 side, 1 bottom, 2 top.");
  m.def("torus", [](double major, double minor, const Tolerance& t) { return Torus(major, minor, t); }, py::arg("major"), py::arg("minor"), py::arg("tolerance") = defaultTol,
        "Torus about the z axis (major > minor > 0), genus 1, within `tolerance` (a Tessellated).");

  m.def("openscad_fragment_count",
        [](double r, double fn, double fa, double fs) { return OpenScadFragmentCount(r, Fragments(fn, fa, fs)); },
        py::arg("r"), py::kw_only(), py::arg("fn") = 0.0, py::arg("fa") = 12.0, py::arg("fs") = 2.0,
        (std::string("The number of segments OpenSCAD 2021.01 uses for a circle of radius r.\n") + kFragmentsDoc)
            .c_str());
  m.def("openscad_circle",
        [](double r, double fn, double fa, double fs) {
          const std::vector<Vec2> pts = OpenScadCircle(r, Fragments(fn, fa, fs));
          py::array_t<double> out({static_cast<py::ssize_t>(pts.size()), py::ssize_t{2}});
          auto w = out.mutable_unchecked<2>();
          for (std::size_t i = 0; i < pts.size(); ++i) {
            w(i, 0) = pts[i].x();
            w(i, 1) = pts[i].y();
          }
          return out;
        },
        py::arg("r"), py::kw_only(), py::arg("fn") = 0.0, py::arg("fa") = 12.0, py::arg("fs") = 2.0,
        (std::string("OpenSCAD's circle(r): an (n, 2) array of vertices, counter-clockwise from (r, 0).\n") +
         kFragmentsDoc)
            .c_str());
  m.def("openscad_sphere",
        [](Opt r, Opt d, double fn, double fa, double fs) {
          return OpenScadSphere(RadiusOrDiameter(r, d, "openscad_sphere", 1.0), Fragments(fn, fa, fs));
        },
        py::arg("r") = py::none(), py::kw_only(), py::arg("d") = py::none(), py::arg("fn") = 0.0, py::arg("fa") = 12.0,
        py::arg("fs") = 2.0,
        (std::string("OpenSCAD's sphere(r | d) (r = 1 by default), vertex for vertex (a Mesh).\n") + kFragmentsDoc).c_str());
  m.def("openscad_cylinder",
        [](double h, Opt r1, Opt r2, bool center, Opt r, Opt d, Opt d1, Opt d2, double fn, double fa, double fs) {
          const double r0 = RadiusOrDiameter(r, d, "openscad_cylinder", 1.0);
          const double bottom = RadiusOrDiameter(r1, d1, "openscad_cylinder (r1 or d1)", r0);
          const double top = RadiusOrDiameter(r2, d2, "openscad_cylinder (r2 or d2)", r0);
          return OpenScadCylinder(h, bottom, top, center, Fragments(fn, fa, fs));
        },
        py::arg("h") = 1.0, py::arg("r1") = py::none(), py::arg("r2") = py::none(), py::arg("center") = false,
        py::kw_only(), py::arg("r") = py::none(), py::arg("d") = py::none(), py::arg("d1") = py::none(),
        py::arg("d2") = py::none(), py::arg("fn") = 0.0, py::arg("fa") = 12.0, py::arg("fs") = 2.0,
        (std::string("OpenSCAD's cylinder(h, r1, r2, center, r=, d=, d1=, d2=) with its defaults (h = 1,\n"
                     "r = 1; r1 and r2 default to r), vertex for vertex (a Mesh).\n") +
         kFragmentsDoc)
            .c_str());
}

}  // namespace gestalt::python
