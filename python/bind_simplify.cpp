// Bindings of kernel/mesh/simplify.h: mesh level of detail under a proven Hausdorff bound.
#include "kernel/mesh/simplify.h"
#include "python/common.h"

namespace gestalt::python {

void BindSimplify(py::module_& m) {
  py::class_<SimplifyResult>(m, "SimplifyResult", "A simplified mesh with its proven distance to the input.")
      .def_readonly("mesh", &SimplifyResult::mesh, "The simplified Mesh.")
      .def_readonly("hausdorff_upper", &SimplifyResult::hausdorffUpper,
                    "Proven upper bound of the symmetric Hausdorff distance to the input (<= the tolerance).")
      .def_readonly("hausdorff_lower", &SimplifyResult::hausdorffLower, "The distance attained (a lower bound).")
      .def_readonly("rounds", &SimplifyResult::rounds, "Decimations run.")
      .def_readonly("valid", &SimplifyResult::valid, "The result is a valid closed solid.")
      .def("__repr__", [](const SimplifyResult& r) {
        return "SimplifyResult(triangles=" + std::to_string(r.mesh.TriangleCount()) +
               ", hausdorff_upper=" + Repr(r.hausdorffUpper) + ", valid=" + (r.valid ? "True" : "False") + ")";
      });
  const auto simplify = [](const Mesh& mesh, double tolerance, std::size_t triangles) {
    const Mesh& checked = Checked(mesh, "simplify");
    py::gil_scoped_release release;
    return Simplify(checked, {.tolerance = tolerance, .targetTriangles = triangles});
  };
  m.def("simplify", simplify, py::arg("mesh"), py::arg("tolerance"), py::kw_only(), py::arg("triangles") = 0,
        "Simplifies by edge collapses (OpenMesh's quadric decimater under its Hausdorff module), proven with\n"
        "gestalt's bounded Hausdorff distance: the result is within `tolerance` of the input, and a valid\n"
        "closed input stays valid and closed (a SimplifyResult). triangles > 0 stops at that many.");
  py::reinterpret_borrow<py::class_<Mesh>>(m.attr("Mesh"))
      .def(
          "simplified",
          [simplify](const Mesh& mesh, double tolerance, std::size_t triangles) {
            return simplify(mesh, tolerance, triangles).mesh;
          },
          py::arg("tolerance"), py::kw_only(), py::arg("triangles") = 0,
          "The mesh with fewer triangles within a proven Hausdorff distance `tolerance` (see simplify).");
}

}  // namespace gestalt::python
