// Bindings of kernel/mesh: measures, validation, welding, Hausdorff distance, info / compare.
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "kernel/mesh/hausdorff.h"
#include "kernel/mesh/info.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "kernel/mesh/weld.h"
#include "python/common.h"

namespace gestalt::python {
namespace {

// What validate() returns: the C++ report with the defects described as text.
struct PyValidationReport {
  bool closed = false;
  bool manifold = false;
  bool oriented = false;
  bool validSolid = false;
  std::vector<std::string> defects;          // one line each, at most max_defects_per_kind per kind
  std::map<std::string, std::size_t> counts;  // all of them, by kind name
};

PyValidationReport ToPython(const ValidationReport& r, const Mesh& mesh) {
  PyValidationReport out;
  out.closed = r.closed;
  out.manifold = r.manifold;
  out.oriented = r.oriented;
  out.validSolid = r.ValidSolid();
  for (const Defect& d : r.defects) out.defects.push_back(d.Describe(mesh));
  for (std::size_t k = 0; k < r.counts.size(); ++k) out.counts[ToString(static_cast<DefectKind>(k))] = r.counts[k];
  return out;
}

HausdorffOptions Options(double relativeError, double absoluteError, std::size_t maxRefinements,
                         double distanceRelativeError) {
  HausdorffOptions o;
  o.relativeError = relativeError;
  o.absoluteError = absoluteError;
  o.maxRefinements = maxRefinements;
  o.distanceRelativeError = distanceRelativeError;
  return o;
}

// A number as JSON has it: NaN and Inf become None (null).
py::object Num(double d) { return std::isfinite(d) ? py::object(py::float_(d)) : py::object(py::none()); }

py::list ToList(const Vec3& v) { return py::cast(std::vector<double>{v.x(), v.y(), v.z()}); }

// The dict of `gestalt info --json` (ToJson of MeshInfo), built from the struct.
py::dict InfoDict(const MeshInfo& info) {
  py::dict d;
  d["vertices"] = info.vertices;
  d["triangles"] = info.triangles;
  if (info.bbox.Empty()) {
    d["bbox"] = py::none();
  } else {
    py::dict bbox;
    bbox["min"] = ToList(info.bbox.min);
    bbox["max"] = ToList(info.bbox.max);
    d["bbox"] = bbox;
  }
  d["area"] = Num(info.area);
  d["volume"] = Num(info.volume);
  d["closed"] = info.closed;
  d["manifold"] = info.manifold;
  d["genus"] = info.topology.genus < 0 ? py::object(py::none()) : py::object(py::int_(info.topology.genus));
  d["components"] = info.topology.components;
  d["euler"] = info.topology.euler;
  d["open_edges"] = info.openEdges;
  d["boundary_loops"] = info.boundaryLoops;
  d["non_manifold_edges"] = info.nonManifoldEdges;
  d["non_manifold_vertices"] = info.nonManifoldVertices;
  return d;
}

// The dict of `gestalt compare --json` (ToJson of MeshComparison).
py::dict CompareDict(const MeshComparison& c) {
  py::dict d;
  d["volume_a"] = Num(c.volumeA);
  d["volume_b"] = Num(c.volumeB);
  d["rel_volume_diff"] = Num(c.relVolumeDiff);
  d["area_a"] = Num(c.areaA);
  d["area_b"] = Num(c.areaB);
  d["rel_area_diff"] = Num(c.relAreaDiff);
  d["hausdorff"] = Num(c.hausdorff.value());
  d["hausdorff_bound"] = Num(c.hausdorff.bound());
  d["hausdorff_rel"] = Num(c.hausdorffRel);
  d["diagonal"] = Num(c.diagonal);
  return d;
}

#define GESTALT_HAUSDORFF_ARGS                                                                        \
  py::kw_only(), py::arg("relative_error") = HausdorffOptions{}.relativeError,                        \
      py::arg("absolute_error") = HausdorffOptions{}.absoluteError,                                   \
      py::arg("max_refinements") = HausdorffOptions{}.maxRefinements,                                 \
      py::arg("distance_relative_error") = HausdorffOptions{}.distanceRelativeError

// compare's defaults are the command's (tools/commands.cpp): the bound is at most 1% of the
// distance, or 1e-9 of the diagonal, whichever is reached first.
#define GESTALT_COMPARE_ARGS                                                                          \
  py::kw_only(), py::arg("relative_error") = 1e-9, py::arg("absolute_error") = 0.0,                   \
      py::arg("max_refinements") = HausdorffOptions{}.maxRefinements, py::arg("distance_relative_error") = 0.01

constexpr const char* kHausdorffOptionsDoc =
    "Accuracy: upper - lower <= max(absolute_error, relative_error * bbox diagonal of both,\n"
    "2 * distance_relative_error * lower), so bound <= distance_relative_error * value with the last;\n"
    "max_refinements limits the work (the result then says converged=False).";

void BindMeasures(py::module_& m) {
  m.def("area", [](const Mesh& mesh) { return Area(Checked(mesh, "area")); }, py::arg("mesh"),
        "Total area of the triangles.");
  m.def("signed_volume", [](const Mesh& mesh) { return SignedVolume(Checked(mesh, "signed_volume")); },
        py::arg("mesh"),
        "Enclosed volume by the divergence theorem: positive for a closed outward mesh, meaningless for an open one.");
  m.def("centroid", [](const Mesh& mesh) { return ToNumpy(Centroid(Checked(mesh, "centroid"))); }, py::arg("mesh"),
        "Centroid of the enclosed volume (of the area for a mesh of (near) zero volume).");

  py::class_<Topology>(m, "Topology", "Combinatorial summary of a mesh (measures.h).")
      .def_readonly("vertices", &Topology::vertices, "Vertices used by at least one triangle.")
      .def_readonly("edges", &Topology::edges, "Distinct undirected edges.")
      .def_readonly("faces", &Topology::faces, "Triangles.")
      .def_readonly("components", &Topology::components, "Edge-connected components.")
      .def_readonly("euler", &Topology::euler, "Euler characteristic V - E + F.")
      .def_readonly("genus", &Topology::genus, "Total genus of a closed 2-manifold; -1 when not defined.")
      .def("__repr__", [](const Topology& t) {
        std::ostringstream s;
        s << "Topology(vertices=" << t.vertices << ", edges=" << t.edges << ", faces=" << t.faces
          << ", components=" << t.components << ", euler=" << t.euler << ", genus=" << t.genus << ")";
        return s.str();
      });
  m.def("topology", [](const Mesh& mesh) { return ComputeTopology(Checked(mesh, "topology")); }, py::arg("mesh"),
        "Vertices, edges, faces, components, Euler characteristic and genus (a Topology).");
}

void BindValidate(py::module_& m) {
  py::class_<PyValidationReport>(m, "ValidationReport", "What validate() found.")
      .def_readonly("closed", &PyValidationReport::closed, "No open edges.")
      .def_readonly("manifold", &PyValidationReport::manifold, "No non-manifold edges or vertices.")
      .def_readonly("oriented", &PyValidationReport::oriented, "Consistent orientation, outward if closed.")
      .def_readonly("valid_solid", &PyValidationReport::validSolid,
                    "Closed, manifold, outward, no degenerate, duplicate or self-intersecting triangles.")
      .def_readonly("defects", &PyValidationReport::defects,
                    "One line per listed defect, with indices and coordinates (list of str).")
      .def_readonly("counts", &PyValidationReport::counts, "Number of defects of each kind, all counted (dict).")
      .def("__repr__", [](const PyValidationReport& r) {
        auto b = [](bool v) { return v ? "True" : "False"; };
        return std::string("ValidationReport(closed=") + b(r.closed) + ", manifold=" + b(r.manifold) +
               ", oriented=" + b(r.oriented) + ", valid_solid=" + b(r.validSolid) +
               ", defects=" + std::to_string(r.defects.size()) + ")";
      });
  m.def("validate",
        [](const Mesh& mesh, bool selfIntersections, std::size_t maxDefectsPerKind) {
          Checked(mesh, "validate");
          ValidateOptions o;
          o.selfIntersections = selfIntersections;
          o.maxDefectsPerKind = maxDefectsPerKind;
          ValidationReport r;
          {
            py::gil_scoped_release release;
            r = Validate(mesh, o);
          }
          return ToPython(r, mesh);
        },
        py::arg("mesh"), py::kw_only(), py::arg("self_intersections") = true, py::arg("max_defects_per_kind") = 20,
        "Checks a mesh: open and non-manifold edges, orientation, degenerate, duplicate and (unless\n"
        "self_intersections=False) self-intersecting triangles. Returns a ValidationReport.");
}

void BindWeld(py::module_& m) {
  py::class_<WeldResult>(m, "WeldResult", "What weld() made.")
      .def_readonly("mesh", &WeldResult::mesh, "The welded mesh.")
      .def_property_readonly("remap", [](const WeldResult& w) { return py::array_t<std::uint32_t>(
                                          static_cast<py::ssize_t>(w.remap.size()), w.remap.data()); },
                             "Old vertex index -> new vertex index (uint32 array, a copy).")
      .def_readonly("merged_vertices", &WeldResult::mergedVertices, "How many vertices disappeared.")
      .def_readonly("dropped_triangles", &WeldResult::droppedTriangles, "Triangles that collapsed and were dropped.");
  m.def("weld",
        [](const Mesh& mesh, double epsilon, bool dropCollapsed) {
          Checked(mesh, "weld");
          py::gil_scoped_release release;
          return Weld(mesh, epsilon, dropCollapsed);
        },
        py::arg("mesh"), py::arg("epsilon") = 0.0, py::arg("drop_collapsed") = true,
        "Merges vertices with equal positions (epsilon = 0) or within epsilon of a kept vertex\n"
        "(greedy, in index order); drops collapsed triangles unless drop_collapsed=False.");
}

void BindHausdorff(py::module_& m) {
  py::class_<HausdorffResult>(m, "HausdorffResult",
      "A Hausdorff distance bracketed: lower <= exact <= upper; value = (lower + upper) / 2 is\n"
      "within bound = (upper - lower) / 2 of the exact distance.")
      .def_readonly("lower", &HausdorffResult::lower, "The attained lower bound (the distance of the point from_point).")
      .def_readonly("upper", &HausdorffResult::upper, "Proven upper bound.")
      .def_property_readonly("value", &HausdorffResult::value, "(lower + upper) / 2.")
      .def_property_readonly("bound", &HausdorffResult::bound, "(upper - lower) / 2: |value - exact| <= bound.")
      .def_property_readonly("from_point", [](const HausdorffResult& r) { return ToNumpy(r.from); },
                             "The point where the lower bound is attained.")
      .def_readonly("converged", &HausdorffResult::converged, "False when max_refinements stopped the refinement.")
      .def("__repr__", [](const HausdorffResult& r) {
        return "HausdorffResult(value=" + Repr(r.value()) + ", bound=" + Repr(r.bound()) +
               ", converged=" + (r.converged ? "True" : "False") + ")";
      });
  m.def("hausdorff",
        [](const Mesh& a, const Mesh& b, double rel, double abs, std::size_t maxRefinements, double distRel) {
          Checked(a, "hausdorff");
          Checked(b, "hausdorff");
          py::gil_scoped_release release;
          return SymmetricHausdorff(a, b, Options(rel, abs, maxRefinements, distRel));
        },
        py::arg("a"), py::arg("b"), GESTALT_HAUSDORFF_ARGS,
        (std::string("Symmetric Hausdorff distance max(h(a, b), h(b, a)) (a HausdorffResult).\n") +
         kHausdorffOptionsDoc)
            .c_str());
  m.def("one_sided_hausdorff",
        [](const Mesh& from, const Mesh& to, double rel, double abs, std::size_t maxRefinements, double distRel) {
          Checked(from, "one_sided_hausdorff");
          Checked(to, "one_sided_hausdorff");
          py::gil_scoped_release release;
          return OneSidedHausdorff(from, to, Options(rel, abs, maxRefinements, distRel));
        },
        py::arg("from_mesh"), py::arg("to_mesh"), GESTALT_HAUSDORFF_ARGS,
        (std::string("One-sided h(from_mesh, to_mesh): the largest distance from a point of from_mesh to to_mesh.\n") +
         kHausdorffOptionsDoc)
            .c_str());
}

void BindInfo(py::module_& m) {
  m.def("info", [](const Mesh& mesh) { return InfoDict(ComputeInfo(Checked(mesh, "info"))); }, py::arg("mesh"),
        "The summary of `gestalt info --json` as a dict: vertices, triangles, bbox {min, max} (None\n"
        "when empty), area, volume, closed, manifold, genus (None when not defined), components, euler.");
  m.def("info_json", [](const Mesh& mesh) { return ToJson(ComputeInfo(Checked(mesh, "info_json"))); },
        py::arg("mesh"), "The JSON text of `gestalt info --json`.");
  m.def("info_text", [](const Mesh& mesh) { return ToText(ComputeInfo(Checked(mesh, "info_text"))); },
        py::arg("mesh"), "The text of `gestalt info`.");

  auto compare = [](const Mesh& a, const Mesh& b, double rel, double abs, std::size_t maxRefinements, double distRel) {
    Checked(a, "compare");
    Checked(b, "compare");
    py::gil_scoped_release release;
    return Compare(a, b, Options(rel, abs, maxRefinements, distRel));
  };
  m.def("compare",
        [compare](const Mesh& a, const Mesh& b, double rel, double abs, std::size_t maxRefinements, double distRel) {
          return CompareDict(compare(a, b, rel, abs, maxRefinements, distRel));
        },
        py::arg("a"), py::arg("b"), GESTALT_COMPARE_ARGS,
        (std::string("The comparison of `gestalt compare --json` as a dict: volume_a, volume_b,\n"
                     "rel_volume_diff, area_a, area_b, rel_area_diff, hausdorff (symmetric), hausdorff_bound,\n"
                     "hausdorff_rel (hausdorff / diagonal), diagonal (of both bboxes together). By default,\n"
                     "as the command, hausdorff_bound <= 1% of hausdorff or 1e-9 of the diagonal.\n") +
         kHausdorffOptionsDoc)
            .c_str());
  m.def("compare_json",
        [compare](const Mesh& a, const Mesh& b, double rel, double abs, std::size_t maxRefinements, double distRel) {
          return ToJson(compare(a, b, rel, abs, maxRefinements, distRel));
        },
        py::arg("a"), py::arg("b"), GESTALT_COMPARE_ARGS, "The JSON text of `gestalt compare --json`.");
  m.def("compare_text",
        [compare](const Mesh& a, const Mesh& b, double rel, double abs, std::size_t maxRefinements, double distRel) {
          return ToText(compare(a, b, rel, abs, maxRefinements, distRel));
        },
        py::arg("a"), py::arg("b"), GESTALT_COMPARE_ARGS, "The text of `gestalt compare`.");
}

}  // namespace

void BindAnalysis(py::module_& m) {
  BindMeasures(m);
  BindValidate(m);
  BindWeld(m);
  BindHausdorff(m);
  BindInfo(m);
}

}  // namespace gestalt::python
