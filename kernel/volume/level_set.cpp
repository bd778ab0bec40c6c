// LevelSet on OpenVDB (level_set.h). The only translation unit that includes OpenVDB: its
// headers cost 25-37 s to compile here (/work/shared/LIBRARIES.md).
//
// Notes measured on this machine: csgUnion / csgIntersection / csgDifference modify the first
// grid and empty the second, so the csg*Copy forms are used; meshToLevelSet takes world-space
// points; openvdb::initialize() is needed for file I/O only (none here).
#include "kernel/volume/level_set.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/LevelSetFilter.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "kernel/core/progress.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/measures.h"

namespace gestalt {

namespace internal {
struct VdbLevelSet {
  openvdb::FloatGrid::Ptr grid;
};
}  // namespace internal

namespace {

using openvdb::FloatGrid;

std::shared_ptr<const internal::VdbLevelSet> Wrap(FloatGrid::Ptr grid) {
  return std::make_shared<const internal::VdbLevelSet>(internal::VdbLevelSet{std::move(grid)});
}

void CheckBudget(double estimate, const char* where) {
  if (!(estimate <= static_cast<double>(kMaxLevelSetVoxels))) {
    throw GeometryError(std::string(where) + ": about " + std::to_string(static_cast<long long>(std::min(estimate, 1e18))) +
                        " voxels needed, above kMaxLevelSetVoxels = " + std::to_string(kMaxLevelSetVoxels) +
                        "; use a larger voxel size");
  }
}

const FloatGrid& GridOf(const LevelSet& s) { return *s.Grid()->grid; }

LevelSet Boolean(const LevelSet& a, const LevelSet& b, const char* name,
                 FloatGrid::Ptr (*op)(const FloatGrid&, const FloatGrid&)) {
  if (a.VoxelSize() != b.VoxelSize()) {
    throw InvalidInput(std::string(name) + ": the level sets have different voxel sizes (" + std::to_string(a.VoxelSize()) +
                       " and " + std::to_string(b.VoxelSize()) + "); build both with the same one");
  }
  return LevelSet::FromGrid(Wrap(op(GridOf(a), GridOf(b))));
}

}  // namespace

LevelSetOptions LevelSetOptions::FromTolerance(const Tolerance& tolerance) {
  CheckTolerance(tolerance, "LevelSetOptions::FromTolerance");
  return {.voxelSize = tolerance.chordal};
}

LevelSet::LevelSet() : grid_(Wrap(openvdb::createLevelSet<FloatGrid>(1.0, 3.0))) {}

LevelSet LevelSet::FromGrid(std::shared_ptr<const internal::VdbLevelSet> grid) {
  LevelSet s;
  s.grid_ = std::move(grid);
  return s;
}

namespace {

void CheckOptions(const LevelSetOptions& options, const char* where) {
  if (!(options.voxelSize > 0.0) || !std::isfinite(options.voxelSize)) {
    throw InvalidInput(std::string(where) + ": voxelSize must be finite and > 0, got " + std::to_string(options.voxelSize));
  }
  if (!(options.halfWidth >= 2.0) || !std::isfinite(options.halfWidth)) {
    throw InvalidInput(std::string(where) + ": halfWidth must be finite and >= 2 voxels");
  }
}

// OpenVDB's interrupter over our checkpoints (kernel/core/progress.h): it answers "stop" once
// cancellation was requested instead of throwing through OpenVDB's threads; the caller's next
// Checkpoint() then throws Cancelled.
struct CancelInterrupter : openvdb::util::NullInterrupter {
  bool wasInterrupted(int /*percent*/ = -1) override {
    try {
      Checkpoint();
    } catch (const Cancelled&) {
      return true;
    }
    return false;
  }
};

// The field of a mesh known to be a closed solid.
FloatGrid::Ptr SignedDistanceGrid(const Mesh& mesh, const LevelSetOptions& options, const char* where) {
  const double h = options.voxelSize;
  if (mesh.Empty()) return openvdb::createLevelSet<FloatGrid>(h, options.halfWidth);
  // The band holds about area / h^2 voxels per layer, 2 * halfWidth + 1 layers; the index
  // range must also fit OpenVDB's 32-bit coordinates.
  CheckBudget(Area(mesh) / (h * h) * (2.0 * options.halfWidth + 1.0), where);
  CheckBudget(mesh.Bounds().Size().maxCoeff() / h, where);
  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) points.emplace_back(float(p.x()), float(p.y()), float(p.z()));
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  const auto transform = openvdb::math::Transform::createLinearTransform(h);
  CancelInterrupter interrupter;
  FloatGrid::Ptr grid = openvdb::tools::meshToLevelSet<FloatGrid>(interrupter, *transform, points, triangles, float(options.halfWidth));
  Checkpoint();  // throws when the conversion was interrupted
  return grid;
}

}  // namespace

LevelSet LevelSet::FromMesh(const Mesh& mesh, const LevelSetOptions& options) {
  CheckOptions(options, "LevelSet::FromMesh");
  mesh.CheckIndices("LevelSet::FromMesh");
  try {
    Solid checked(mesh);
  } catch (const GeometryError& e) {
    throw GeometryError(std::string("LevelSet::FromMesh: the mesh is not a closed solid: ") + e.what());
  }
  return FromGrid(Wrap(SignedDistanceGrid(mesh, options, "LevelSet::FromMesh")));
}

LevelSet LevelSet::FromSolid(const Solid& solid, const LevelSetOptions& options) {
  CheckOptions(options, "LevelSet::FromSolid");
  return FromGrid(Wrap(SignedDistanceGrid(solid.ToMesh(), options, "LevelSet::FromSolid")));  // proven closed
}

double LevelSet::VoxelSize() const { return grid_->grid->voxelSize()[0]; }

double LevelSet::HalfWidth() const { return grid_->grid->background(); }

bool LevelSet::Empty() const {
  for (auto it = grid_->grid->cbeginValueAll(); it; ++it) {
    if (*it < 0.0f) return false;
  }
  return true;
}

std::size_t LevelSet::ActiveVoxelCount() const { return grid_->grid->activeVoxelCount(); }

BBox LevelSet::Bounds() const {
  BBox b;
  if (grid_->grid->activeVoxelCount() == 0) return b;
  const openvdb::CoordBBox ib = grid_->grid->evalActiveVoxelBoundingBox();
  const auto lo = grid_->grid->indexToWorld(ib.min()), hi = grid_->grid->indexToWorld(ib.max());
  b.Add(Vec3(lo.x(), lo.y(), lo.z()));
  b.Add(Vec3(hi.x(), hi.y(), hi.z()));
  return b;
}

double LevelSet::SignedDistance(const Vec3& p) const {
  const openvdb::Vec3d index = grid_->grid->worldToIndex(openvdb::Vec3d(p.x(), p.y(), p.z()));
  return openvdb::tools::BoxSampler::sample(grid_->grid->tree(), index);
}

LevelSet LevelSet::Offset(double distance) const {
  if (!std::isfinite(distance)) throw InvalidInput("LevelSet::Offset: the distance must be finite");
  if (distance == 0.0 || Empty()) return *this;
  if (std::abs(distance) / VoxelSize() > kMaxOffsetVoxels) {
    throw GeometryError("LevelSet::Offset: |distance| = " + std::to_string(std::abs(distance)) + " is " +
                        std::to_string(std::abs(distance) / VoxelSize()) + " voxels, above kMaxOffsetVoxels = " +
                        std::to_string(static_cast<int>(kMaxOffsetVoxels)) + "; use a larger voxel size");
  }
  if (distance > 0.0) {
    // The band's surface grows like the offset surface: at most by ((L + 2d) / L)^2 for a
    // bounding box of largest side L (exact for a sphere, an upper estimate for convex shapes).
    const double L = std::max(Bounds().Size().maxCoeff(), VoxelSize());
    const double grow = (L + 2.0 * distance) / L;
    CheckBudget(static_cast<double>(ActiveVoxelCount()) * grow * grow, "LevelSet::Offset");
  }
  FloatGrid::Ptr grid = grid_->grid->deepCopy();
  CancelInterrupter interrupter;
  openvdb::tools::LevelSetFilter<FloatGrid, FloatGrid, CancelInterrupter> filter(*grid, &interrupter);
  filter.offset(static_cast<float>(-distance));  // OpenVDB adds the value to the field: minus dilates
  Checkpoint();
  return FromGrid(Wrap(grid));
}

LevelSetMesh LevelSet::ToMesh(double adaptivity) const {
  if (!(adaptivity >= 0.0 && adaptivity <= 1.0)) throw InvalidInput("LevelSet::ToMesh: adaptivity must be in [0, 1]");
  LevelSetMesh out;
  out.voxelSize = VoxelSize();
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  Checkpoint();
  openvdb::tools::volumeToMesh(*grid_->grid, points, triangles, quads, 0.0, adaptivity);
  Checkpoint();
  Mesh& m = out.mesh;
  m.positions.reserve(points.size());
  for (const auto& p : points) m.positions.emplace_back(p.x(), p.y(), p.z());
  // OpenVDB orders polygons clockwise seen from outside (Houdini's convention): reversed here.
  for (const auto& t : triangles) m.triangles.push_back({t[2], t[1], t[0]});
  for (const auto& q : quads) {
    m.triangles.push_back({q[2], q[1], q[0]});
    m.triangles.push_back({q[3], q[2], q[0]});
  }
  for (const Triangle& t : m.triangles) {
    const Vec3 &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    for (const Vec3& p : {Vec3((a + b + c) / 3.0), Vec3(0.5 * (a + b)), Vec3(0.5 * (b + c)), Vec3(0.5 * (c + a))}) {
      out.levelSetDeviation = std::max(out.levelSetDeviation, std::abs(SignedDistance(p)));
    }
  }
  return out;
}

// An empty operand decides without a grid (whatever its voxel size), so a union can start from
// the empty LevelSet().
LevelSet Union(const LevelSet& a, const LevelSet& b) {
  if (a.Empty()) return b;
  if (b.Empty()) return a;
  return Boolean(a, b, "Union(LevelSet)", [](const FloatGrid& x, const FloatGrid& y) { return openvdb::tools::csgUnionCopy(x, y); });
}
LevelSet Intersection(const LevelSet& a, const LevelSet& b) {
  if (a.Empty()) return a;
  if (b.Empty()) return b;
  return Boolean(a, b, "Intersection(LevelSet)",
                 [](const FloatGrid& x, const FloatGrid& y) { return openvdb::tools::csgIntersectionCopy(x, y); });
}
LevelSet Difference(const LevelSet& a, const LevelSet& b) {
  if (a.Empty() || b.Empty()) return a;
  return Boolean(a, b, "Difference(LevelSet)",
                 [](const FloatGrid& x, const FloatGrid& y) { return openvdb::tools::csgDifferenceCopy(x, y); });
}

}  // namespace gestalt
