// Painter's algorithm (lecture 6.3.1): triangles drawn back to front as filled, flat-shaded
// polygons, the order being the visibility (a vector "z-buffer" for SVG).
//
// The order comes from the Newell-Newell-Sancha tests; cycles and interpenetrations are
// resolved by splitting a polygon with the other's plane. Works in screen space (pixels and
// normalized depth), so parallel and perspective cameras are treated alike; triangles are
// clipped to the near plane first.
#pragma once

#include <cstddef>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "render/camera.h"
#include "render/drawing.h"

namespace gestalt {

struct PainterOptions {
  Color fill = {0.78, 0.80, 0.84};  // every object's colour unless objectFills has one
  std::vector<Color> objectFills;   // per object (index), optional
  // Per object (index), optional: transparency R_t in [0, 1] (7.5.3); a polygon's fill gets
  // alpha 1 - R_t and is blended over what lies behind as the list is painted back to front.
  std::vector<double> objectTransparency;
  // Direction toward the light in camera coordinates (x right, y up, z toward the eye).
  Vec3 light = {0.35, 0.55, 1.0};
  double ambient = 0.25;  // intensity = ambient + diffuse * max(0, n . light), two-sided
  double diffuse = 0.75;
  bool cullBackFaces = true;  // drop back faces of closed meshes (6.2.2)
};

struct PainterResult {
  Drawing drawing;          // polygons back to front, in the camera's viewport
  std::size_t splits = 0;   // polygons cut in two by another's plane
  std::size_t reorders = 0; // polygons moved ahead of the one being drawn
};

// Paints `objects` (one object per mesh) seen by `camera`. Throws InvalidInput on a mesh with
// bad indices. Degenerate triangles and triangles seen edge-on are skipped.
PainterResult Paint(const std::vector<const Mesh*>& objects, const Camera& camera, const PainterOptions& options = {});

}  // namespace gestalt
