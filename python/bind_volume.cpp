// Bindings of kernel/volume: Octree (exact classification, set operations, volume bounds),
// VoxelGrid (bitfield) and LevelSet (OpenVDB signed distance fields: CSG, offset, meshing).
// Operators as for Solid: a + b union, a - b difference, a & b intersection.
#include <optional>
#include <string>

#include "kernel/core/error.h"
#include "kernel/csg/solid.h"
#include "kernel/volume/level_set.h"
#include "kernel/volume/octree.h"
#include "kernel/volume/voxel_grid.h"
#include "kernel/volume/voxel_mesh.h"
#include "python/common.h"

namespace gestalt::python {
namespace {

OctreeState StateFromString(const std::string& s) {
  if (s == "full") return OctreeState::kFull;
  if (s == "empty") return OctreeState::kEmpty;
  if (s == "partial") return OctreeState::kPartial;
  throw InvalidInput("state must be 'full', 'empty' or 'partial', got '" + s + "'");
}

VoxelSelect SelectFromString(const std::string& s) {
  if (s == "full") return VoxelSelect::kFull;
  if (s == "occupied") return VoxelSelect::kFullOrPartial;
  throw InvalidInput("select must be 'full' or 'occupied', got '" + s + "'");
}

Cube CubeOf(const Vec3Arg& min, double size) { return {min.v, size}; }

LevelSetOptions Options(std::optional<double> voxelSize, std::optional<Tolerance> tolerance, double halfWidth) {
  if (voxelSize && tolerance) throw InvalidInput("LevelSet: give voxel_size or tolerance, not both");
  if (!voxelSize && !tolerance) throw InvalidInput("LevelSet: give voxel_size or tolerance");
  LevelSetOptions o = tolerance ? LevelSetOptions::FromTolerance(*tolerance) : LevelSetOptions{.voxelSize = *voxelSize};
  o.halfWidth = halfWidth;
  return o;
}

void BindOctree(py::module_& m) {
  py::class_<Octree> octree(m, "Octree",
      "Volume enumeration by an octree over a cube (kernel/volume/octree.h, lecture 8.2.3): nodes are\n"
      "'full', 'empty' or 'partial', decided by exact predicates, so volume_bounds brackets the\n"
      "exact volume of solid ∩ cube. a + b, a & b, a - b walk both trees (same cube required).");
  octree
      .def(py::init([](const Vec3Arg& min, double size, int maxDepth) { return Octree(CubeOf(min, size), maxDepth); }),
           py::arg("min"), py::arg("size"), py::arg("max_depth"), "The empty octree over the cube [min, min + size].")
      .def_static("from_solid", [](const Solid& s, const Vec3Arg& min, double size, int maxDepth, std::size_t maxNodes) {
            return Octree::FromSolid(s, CubeOf(min, size), maxDepth, maxNodes);
          }, py::arg("solid"), py::arg("min"), py::arg("size"), py::arg("max_depth"), py::arg("max_nodes") = kMaxOctreeNodes,
          "The octree of a Solid over the cube [min, min + size], partial cells split down to max_depth;\n"
          "GeometryError when it would need more than max_nodes nodes.")
      .def_static("from_mesh", [](const Mesh& mesh, const Vec3Arg& min, double size, int maxDepth, std::size_t maxNodes) {
            return Octree::FromMesh(Checked(mesh, "Octree.from_mesh"), CubeOf(min, size), maxDepth, maxNodes);
          }, py::arg("mesh"), py::arg("min"), py::arg("size"), py::arg("max_depth"), py::arg("max_nodes") = kMaxOctreeNodes,
          "The octree of a closed solid mesh (GeometryError naming the defect otherwise).")
      .def_static("cube_around", [](const BBox& box, double margin) {
            const Cube c = Cube::Around(box, margin);
            return py::make_tuple(ToNumpy(c.min), c.size);
          }, py::arg("bbox"), py::arg("margin") = 0.05,
          "(min, size) of the smallest cube about the box's centre containing it, grown by margin x size per side.")
      .def_property_readonly("min", [](const Octree& t) { return ToNumpy(t.Domain().min); }, "Lower corner of the cube.")
      .def_property_readonly("size", [](const Octree& t) { return t.Domain().size; }, "Edge length of the cube.")
      .def_property_readonly("max_depth", &Octree::MaxDepth, "Deepest level of subdivision.")
      .def_property_readonly("node_count", &Octree::NodeCount, "Nodes, inner and leaves.")
      .def("leaf_count", [](const Octree& t, const std::string& state) { return t.LeafCount(StateFromString(state)); },
           py::arg("state"), "Leaves in the state 'full', 'empty' or 'partial'.")
      .def_property_readonly("volume_bounds", [](const Octree& t) {
            const VolumeBounds b = t.Volume();
            return py::make_tuple(b.inner, b.outer);
          }, "(inner, outer): full-cell volume <= exact volume <= full + partial volume.")
      .def("state_at", [](const Octree& t, const Vec3Arg& p) { return std::string(ToString(t.StateAt(p))); },
           py::arg("point"), "'full', 'empty' or 'partial': the leaf containing the point ('empty' outside the cube).")
      .def("full_mesh", &FullRegionMesh, "The boundary of the full cells: a closed 2-manifold Mesh (inner approximation).")
      .def("__add__", [](const Octree& a, const Octree& b) { return Union(a, b); })
      .def("__and__", [](const Octree& a, const Octree& b) { return Intersection(a, b); })
      .def("__sub__", [](const Octree& a, const Octree& b) { return Difference(a, b); })
      .def("__repr__", [](const Octree& t) {
        const VolumeBounds b = t.Volume();
        return "Octree(nodes=" + std::to_string(t.NodeCount()) + ", max_depth=" + std::to_string(t.MaxDepth()) +
               ", volume in [" + Repr(b.inner) + ", " + Repr(b.outer) + "])";
      });

  py::class_<VoxelGrid> voxels(m, "VoxelGrid",
      "n x n x n voxels over a cube, one bit each (kernel/volume/voxel_grid.h). a | b, a & b, a - b are\n"
      "bitwise set operations (same cube and resolution required).");
  octree.def("voxels",  // here: its result type is bound now
             [](const Octree& t, const std::string& select) { return VoxelGrid::FromOctree(t, SelectFromString(select)); },
             py::arg("select") = "full", "The cells at max_depth as a VoxelGrid: 'full' ones or 'occupied' (full or partial).");
  voxels
      .def(py::init([](const Vec3Arg& min, double size, int n) { return VoxelGrid(CubeOf(min, size), n); }),
           py::arg("min"), py::arg("size"), py::arg("resolution"), "All voxels empty.")
      .def_property_readonly("resolution", &VoxelGrid::Resolution, "Voxels per axis.")
      .def_property_readonly("voxel_size", &VoxelGrid::VoxelSize, "Edge length of a voxel.")
      .def_property_readonly("count", &VoxelGrid::Count, "Occupied voxels.")
      .def_property_readonly("volume", &VoxelGrid::Volume, "Occupied voxels times the voxel volume.")
      .def("get", &VoxelGrid::Get, py::arg("i"), py::arg("j"), py::arg("k"), "Voxel (i, j, k) occupied? False outside.")
      .def("set", &VoxelGrid::Set, py::arg("i"), py::arg("j"), py::arg("k"), py::arg("value"), "Sets voxel (i, j, k).")
      .def("to_numpy", [](const VoxelGrid& g) {
            const int n = g.Resolution();
            py::array_t<bool> a({n, n, n});
            auto w = a.mutable_unchecked<3>();
            for (int i = 0; i < n; ++i)
              for (int j = 0; j < n; ++j)
                for (int k = 0; k < n; ++k) w(i, j, k) = g.Get(i, j, k);
            return a;
          }, "The bits as a bool array indexed [i, j, k] (x, y, z).")
      .def("boundary_mesh", &BoundaryMesh, "The boundary of the occupied voxels: a closed 2-manifold Mesh.")
      .def("__or__", [](const VoxelGrid& a, const VoxelGrid& b) { return a | b; })
      .def("__and__", [](const VoxelGrid& a, const VoxelGrid& b) { return a & b; })
      .def("__sub__", [](const VoxelGrid& a, const VoxelGrid& b) { return a - b; });
}

void BindLevelSet(py::module_& m) {
  py::class_<LevelSetMesh>(m, "LevelSetMesh", "What LevelSet.to_mesh returns: the mesh and what was measured.")
      .def_readonly("mesh", &LevelSetMesh::mesh, "The zero surface as an outward triangle Mesh.")
      .def_readonly("voxel_size", &LevelSetMesh::voxelSize, "Voxel size of the level set.")
      .def_readonly("level_set_deviation", &LevelSetMesh::levelSetDeviation,
                    "Largest |field| at the triangles' centroids and edge midpoints (model units).");

  py::class_<LevelSet>(m, "LevelSet",
      "Narrow-band signed distance field on OpenVDB (kernel/volume/level_set.h): negative inside.\n"
      "a + b, a & b, a - b are booleans (same voxel size); offset(d) moves the surface by d.")
      .def(py::init<>(), "The empty level set.")
      .def_static("from_mesh", [](const Mesh& mesh, std::optional<double> voxelSize, std::optional<Tolerance> tol, double hw) {
            return LevelSet::FromMesh(Checked(mesh, "LevelSet.from_mesh"), Options(voxelSize, tol, hw));
          }, py::arg("mesh"), py::arg("voxel_size") = py::none(), py::arg("tolerance") = py::none(),
          py::arg("half_width") = 3.0,
          "The distance field of a closed solid mesh; voxel_size, or tolerance (voxel size = tolerance.chordal).")
      .def_static("from_solid", [](const Solid& s, std::optional<double> voxelSize, std::optional<Tolerance> tol, double hw) {
            return LevelSet::FromSolid(s, Options(voxelSize, tol, hw));
          }, py::arg("solid"), py::arg("voxel_size") = py::none(), py::arg("tolerance") = py::none(),
          py::arg("half_width") = 3.0, "The distance field of a Solid (as from_mesh).")
      .def_property_readonly("voxel_size", &LevelSet::VoxelSize, "Voxel edge length.")
      .def_property_readonly("half_width", &LevelSet::HalfWidth, "Half width of the narrow band, in model units.")
      .def_property_readonly("empty", &LevelSet::Empty, "True when no voxel is inside.")
      .def_property_readonly("active_voxel_count", &LevelSet::ActiveVoxelCount, "Voxels in the narrow band.")
      .def_property_readonly("bounds", &LevelSet::Bounds, "Bounding box of the band (a BBox).")
      .def("signed_distance", [](const LevelSet& s, const Vec3Arg& p) { return s.SignedDistance(p); }, py::arg("point"),
           "The field at a point (trilinear), clamped to +-half_width outside the band.")
      .def("offset", &LevelSet::Offset, py::arg("distance"), "The surface moved by distance (> 0 dilates, < 0 erodes).")
      .def("to_mesh", &LevelSet::ToMesh, py::arg("adaptivity") = 0.0,
           "The zero surface as a LevelSetMesh; adaptivity in [0, 1] merges flat regions.")
      .def("__add__", [](const LevelSet& a, const LevelSet& b) { return Union(a, b); })
      .def("__and__", [](const LevelSet& a, const LevelSet& b) { return Intersection(a, b); })
      .def("__sub__", [](const LevelSet& a, const LevelSet& b) { return Difference(a, b); })
      .def("__repr__", [](const LevelSet& s) {
        return "LevelSet(voxel_size=" + Repr(s.VoxelSize()) + ", active_voxels=" + std::to_string(s.ActiveVoxelCount()) + ")";
      });
}

}  // namespace

void BindVolume(py::module_& m) {
  BindOctree(m);
  BindLevelSet(m);
}

}  // namespace gestalt::python
