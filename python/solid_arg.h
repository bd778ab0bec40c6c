// SolidArg: any result that is a solid, as a Solid argument (python/bind_compose.cpp). Internal
// to python/.
#pragma once

#include "kernel/csg/csg_tree.h"
#include "kernel/csg/solid.h"
#include "python/common.h"

namespace gestalt::python {

// A Solid; a Mesh (checked: GeometryError names the first problem); a CsgTree (evaluated, the
// result memoized); or any result with a `mesh` attribute holding a Mesh (Tessellated,
// PatchMesh, LevelSetMesh, TerrainTessellated). Solids share their representation, so this
// copies nothing big.
struct SolidArg {
  Solid solid;
  operator const Solid&() const { return solid; }  // NOLINT: implicit on purpose
};

}  // namespace gestalt::python

namespace pybind11::detail {

template <>
struct type_caster<gestalt::python::SolidArg> {
  PYBIND11_TYPE_CASTER(gestalt::python::SolidArg,
                       const_name("Union[Solid, Mesh, Tessellated, PatchMesh, LevelSetMesh, TerrainTessellated, CsgTree]"));

  bool load(handle src, bool /*convert*/) {
    if (!src) return false;
    if (isinstance<gestalt::Solid>(src)) {
      value.solid = src.cast<gestalt::Solid>();
    } else if (isinstance<gestalt::Mesh>(src)) {
      value.solid = FromMesh(src.cast<const gestalt::Mesh&>());
    } else if (isinstance<gestalt::CsgTree>(src)) {
      value.solid = src.cast<const gestalt::CsgTree&>().Evaluate();
    } else if (hasattr(src, "mesh") && isinstance<gestalt::Mesh>(src.attr("mesh"))) {
      value.solid = FromMesh(src.attr("mesh").cast<const gestalt::Mesh&>());
    } else {
      return false;
    }
    return true;
  }

 private:
  static gestalt::Solid FromMesh(const gestalt::Mesh& mesh) {
    mesh.CheckIndices("Solid");
    return gestalt::Solid(mesh);
  }
};

}  // namespace pybind11::detail
