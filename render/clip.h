// Clipping of segments and polygons (lecture chapter 5).
//
// 2D: against an axis-parallel window, Cohen–Sutherland (5.2.2) and Cyrus–Beck / Liang–Barsky
// (5.2.3) for segments, Sutherland–Hodgman (5.2.4) for polygons. The window is closed: a
// segment lying on its boundary is kept.
// 3D (5.3): in homogeneous clip coordinates, before the divide by w, against the view volume
// -w <= x, y, z <= w. These six planes include the near plane, and together they imply w >= 0,
// so an edge that passes through the eye plane (w = 0) keeps exactly its finite visible part
// and a camera inside the model works.
#pragma once

#include <optional>
#include <vector>

#include "kernel/core/vec.h"

namespace gestalt {

// The window [xMin, xMax] x [yMin, yMax].
struct ClipRect {
  double xMin = -1, yMin = -1, xMax = 1, yMax = 1;
};

// The visible part of the segment a + t (b - a), t in [t0, t1] within [0, 1].
struct ClippedSegment2 {
  Vec2 a, b;
  double t0 = 0, t1 = 1;
};

// Cohen–Sutherland with 4-bit outcodes (5.2.2). Empty when nothing is visible.
std::optional<ClippedSegment2> ClipSegmentCohenSutherland(const Vec2& a, const Vec2& b, const ClipRect& window);
// Liang–Barsky (5.2.3): the parameter interval [mu_in, mu_out]. Empty when nothing is visible.
std::optional<ClippedSegment2> ClipSegmentLiangBarsky(const Vec2& a, const Vec2& b, const ClipRect& window);
// Sutherland–Hodgman (5.2.4): the polygon clipped against the four half planes in turn. A
// concave polygon that splits stays one polygon joined along the window boundary (remark 5.10).
std::vector<Vec2> ClipPolygon(const std::vector<Vec2>& polygon, const ClipRect& window);

// Bits of the 3D outcode: which of the six view-volume planes a clip point lies outside.
// Zero means inside; a shared bit of all points of a primitive means it is wholly outside.
unsigned ClipOutcode(const Vec4& clip);

// The visible part of the clip-space segment a + t (b - a), t in [t0, t1].
struct ClippedSegment4 {
  Vec4 a, b;
  double t0 = 0, t1 = 1;
};

// Liang–Barsky in homogeneous coordinates against the view volume. Empty when nothing is
// visible (including a segment that only touches the volume in the eye point w = 0).
std::optional<ClippedSegment4> ClipSegmentHomogeneous(const Vec4& a, const Vec4& b);

// A polygon vertex in clip space with its weights: the affine combination of the original
// polygon's vertices it stands for (barycentric coordinates for a triangle). Weights interpolate
// linearly in clip space, which is exactly linear in the model: attributes follow from them.
struct ClipVertex {
  Vec4 position;
  Vec3 weights;
};

// Sutherland–Hodgman in homogeneous coordinates against the six planes of the view volume.
// Intersection points are computed from the two edge endpoints in a canonical order, so an
// edge shared by two polygons is cut at bit-identical points (no cracks after clipping).
std::vector<ClipVertex> ClipPolygonHomogeneous(std::vector<ClipVertex> polygon);

}  // namespace gestalt
