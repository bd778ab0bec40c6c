// The silhouette algorithm for height fields z = f(x, y) (lecture 6.3.2): the curves
// y = const (or x = const) of the field drawn front to back; what lies inside the contour of
// the curves drawn so far (between the upper and the lower horizon of each pixel column) is
// hidden. Faster and simpler than general hidden-line removal, for this one kind of surface.
#pragma once

#include <functional>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "render/camera.h"
#include "render/drawing.h"

namespace gestalt {

// Samples of z = f(x, y) on a regular nx x ny grid over [x0, x1] x [y0, y1].
struct HeightField {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  int nx = 0, ny = 0;     // samples per axis, at least 2 each
  std::vector<double> z;  // nx * ny values, z[j * nx + i] at (x0 + i (x1 - x0) / (nx - 1), y0 + j ...)

  double X(int i) const { return x0 + (x1 - x0) * i / (nx - 1); }
  double Y(int j) const { return y0 + (y1 - y0) * j / (ny - 1); }
  double At(int i, int j) const { return z[static_cast<std::size_t>(j) * nx + i]; }
  // Samples f on the grid; throws InvalidInput for fewer than 2 samples per axis.
  static HeightField Sample(const std::function<double(double, double)>& f, double x0, double x1, double y0,
                            double y1, int nx, int ny);
  // The height field whose grid a mesh's vertices lie on (as `gestalt terrain` writes one):
  // their distinct x and y values (within 1e-9 of the extent) must be evenly spaced and every
  // grid point must carry a vertex; z is the highest vertex there (the top of a closed block).
  // Throws InvalidInput naming what does not fit.
  static HeightField FromMesh(const Mesh& mesh);
};

struct HeightFieldOptions {
  bool alongX = true;       // draw the curves y = const (true) or x = const (false)
  bool keepHidden = false;  // also return the hidden pieces (LineKind::kHidden)
  int columnsPerPixel = 4;  // horizon samples per pixel column (the lecture uses 1)
};

// The drawing (class EdgeClass::kCurve, object 0) in the camera's viewport. Throws
// InvalidInput for a malformed field. Points behind the eye are not drawn.
Drawing DrawHeightField(const HeightField& field, const Camera& camera, const HeightFieldOptions& options = {});

}  // namespace gestalt
