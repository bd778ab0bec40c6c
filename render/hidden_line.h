// Hidden-line removal, analytic (lecture 6.2): the edges to draw (render/edges.h) split into
// visible and hidden pieces, as a Drawing in viewport pixels.
//
// Every drawn edge is tested against the triangles that can hide it (front-facing ones of
// closed meshes, all of open ones: back-face culling, 6.2.2); the covered parameter ranges
// are merged in a sorted set of disjoint intervals (6.10); a cell raster over the image
// (6.1.2, method II) picks the candidate triangles, so the cost grows about as n log n. Works
// for parallel and perspective cameras: edges are clipped to the view volume in homogeneous
// coordinates first (near plane included), occluding triangles to the near plane.
#pragma once

#include <vector>

#include "kernel/mesh/mesh.h"
#include "render/camera.h"
#include "render/drawing.h"
#include "render/edges.h"

namespace gestalt {

struct HiddenLineOptions {
  EdgeOptions edges;        // which edges are drawn
  bool keepHidden = true;   // also return the hidden pieces (for dashed hidden lines)
  // Pieces (hidden or visible) shorter than this fraction of their edge's projected length
  // are dropped: they are rounding noise at shared vertices and along shared edges.
  double minPiece = 1e-9;
  int cellsPerAxis = 0;     // cell raster resolution; 0 picks about sqrt(#occluders) per axis
  bool chain = true;        // join pieces that meet end to end into one polyline
  // Threads testing edges (0: one per hardware thread; 1: serial). The result does not
  // depend on it: edges are split into chunks whose pieces are joined in order.
  int threads = 0;
};

// A visible or hidden piece of an edge in screen space: pixel x, pixel y (down) and the
// normalized depth in [-1, 1] (the camera's ToPixel).
struct ScreenSegment {
  Vec3 a;
  Vec3 b;
  LineKind kind = LineKind::kVisible;
  EdgeClass edgeClass = EdgeClass::kCrease;
  std::uint32_t object = 0;
};

// The pieces of all edges of `objects` (one object per mesh) seen by `camera`. Throws
// InvalidInput on a mesh with bad indices.
std::vector<ScreenSegment> HiddenLineSegments(const std::vector<const Mesh*>& objects, const Camera& camera,
                                              const HiddenLineOptions& options = {});

// The same as a Drawing (the camera's viewport size, objects named "object-<i>").
Drawing HiddenLineDrawing(const std::vector<const Mesh*>& objects, const Camera& camera,
                          const HiddenLineOptions& options = {});
Drawing HiddenLineDrawing(const Mesh& mesh, const Camera& camera, const HiddenLineOptions& options = {});

// Screen segments into a Drawing of the given viewport; with `chain`, pieces of the same
// object, kind and class that share an end point exactly become one polyline.
Drawing SegmentsToDrawing(const std::vector<ScreenSegment>& segments, int width, int height,
                          std::size_t objectCount, bool chain = true);

}  // namespace gestalt
