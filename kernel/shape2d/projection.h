// OpenSCAD's projection(): a Solid to the 2D shape of its shadow on z = 0 or of its cut by z = 0.
//
// Shadow (cut = false): as OpenSCAD 2021.01, every triangle that is not vertical, projected
// onto the xy plane and turned counter-clockwise, united under the non-zero rule on the grid.
// Cut (cut = true): the closed section {(x, y): (x, y, 0) in the solid}, so a face lying in
// z = 0 is part of it (OpenSCAD intersects its Nef polyhedron with the plane). The section
// just above the plane is the boundary of the triangles crossing it, vertices on the plane
// counted above, edge crossings linked into loops through the mesh's edges, so the loops are
// closed by construction and oriented counter-clockwise around the inside. With no vertex on
// the plane that is the cut, returned unsnapped (OpenSCAD's cut is not snapped either);
// otherwise it is united on the grid with the section just below (vertices on the plane
// counted below).
#pragma once

#include "kernel/csg/solid.h"
#include "kernel/shape2d/shape2d.h"

namespace gestalt {

Shape2d Projection(const Solid& solid, bool cut, const Grid2d& grid = {});

}  // namespace gestalt
