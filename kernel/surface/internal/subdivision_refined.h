// OpenSubdiv refinement shared by the subdivision translation units (subdivision.cpp, the
// public API, and subdivision_bound.cpp, the proven limit bound): the uniformly refined cage
// with its vertex positions per level, limit positions, and how face parameters pass to the
// child vertices of one refinement step.
#pragma once

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <vector>

#include "kernel/core/vec.h"
#include "kernel/surface/subdivision.h"

namespace gestalt::internal {

namespace Far = OpenSubdiv::Far;

// A primvar of OpenSubdiv's interpolation: one point.
struct OsdPoint {
  Vec3 p = Vec3::Zero();
  void Clear(void* = nullptr) { p.setZero(); }
  void AddWithWeight(const OsdPoint& s, float w) { p += static_cast<double>(w) * s.p; }
  void AddWithWeight(const OsdPoint& s, double w) { p += w * s.p; }
};

struct Refined {
  std::unique_ptr<Far::TopologyRefiner> refiner;
  std::vector<std::vector<OsdPoint>> levels;  // vertex positions per level
  SubdivisionScheme scheme = SubdivisionScheme::kCatmullClark;
};

// The cage refined uniformly `level` times (0..20; the public API allows 0..10). Throws
// InvalidInput for bad faces, indices, creases or OpenSubdiv's refusal.
Refined BuildRefined(const PolygonMesh& cage, int level, const SubdivisionOptions& options);

// Limit positions and unit normals of the vertices of the last level.
std::vector<LimitPoint> LimitOfLastLevel(const Refined& r);

// Parameters in a face's (u, v) plane of the vertices of one level, for the refinement step to
// the next: given the parameters of the vertices of face f of `level`, those of the child
// vertices of f's corners, edges and (quads) its centre, appended as (child vertex, parameter).
void ChildVertexParameters(const Far::TopologyRefiner& refiner, int level, int f, const std::vector<Vec2>& cornerParams,
                           std::vector<std::pair<int, Vec2>>* out);

}  // namespace gestalt::internal
