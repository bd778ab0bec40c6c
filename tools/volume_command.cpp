// gestalt offset / gestalt voxelize: level-set offsets and octree approximations of a closed mesh.
#include <cmath>
#include <cstdio>
#include <string>

#include "io/mesh_io.h"
#include "kernel/csg/solid.h"
#include "kernel/volume/level_set.h"
#include "kernel/volume/octree.h"
#include "kernel/volume/voxel_mesh.h"
#include "tools/commands.h"

namespace gestalt::tools {
namespace {

constexpr const char* kOffsetHelp =
    "usage: gestalt offset IN OUT --distance D [--voxel H] [--adaptivity A]\n"
    "Moves the surface of the closed mesh IN by D along its normals (D > 0 grows it and rounds its\n"
    "convex edges with radius D, D < 0 shrinks it) through an OpenVDB level set of voxel size H\n"
    "(default: the bounding box diagonal / 200) and writes the new surface to OUT. A in [0, 1]\n"
    "(default 0) merges flat regions. Prints the triangle count, voxel size and measured deviation\n"
    "of the triangles from the field's zero surface.\n";

constexpr const char* kVoxelizeHelp =
    "usage: gestalt voxelize IN OUT [--depth N]\n"
    "Builds the octree of the closed mesh IN over its bounding cube, down to depth N (default 6;\n"
    "cells classified exactly: full, empty or partial), writes the boundary of the full cells to OUT\n"
    "(a closed 2-manifold) and prints the node counts and the volume bracket inner <= V <= outer.\n";

struct InOut {
  std::string in, out;
};

InOut Files(const Parsed& p) {
  if (p.positional.size() != 2) throw UsageError("expected IN and OUT mesh files");
  return {p.positional[0], p.positional[1]};
}

}  // namespace

int Offset(const Args& args) {
  if (WantsHelp(args, kOffsetHelp)) return 0;
  const Parsed p = Parse(args, {}, {"--distance", "--voxel", "--adaptivity"});
  const InOut files = Files(p);
  if (!p.Has("--distance")) throw UsageError("expected --distance D");
  const Mesh mesh = ReadMesh(files.in, {.limits = LimitsFrom(p)});
  const double voxel = p.Number("--voxel", mesh.Bounds().Diagonal() / 200.0);
  const LevelSet field = LevelSet::FromMesh(mesh, {.voxelSize = voxel});
  const LevelSetMesh result = field.Offset(p.Number("--distance", 0.0)).ToMesh(p.Number("--adaptivity", 0.0));
  WriteMesh(result.mesh, files.out, {.force = p.Has("--force")});
  std::printf("offset: triangles %zu, voxel %.6g, deviation from the field %.6g\n", result.mesh.TriangleCount(),
              result.voxelSize, result.levelSetDeviation);
  return 0;
}

int Voxelize(const Args& args) {
  if (WantsHelp(args, kVoxelizeHelp)) return 0;
  const Parsed p = Parse(args, {}, {"--depth"});
  const InOut files = Files(p);
  const double depth = p.Number("--depth", 6);
  if (depth != std::floor(depth)) throw UsageError("--depth needs a whole number");
  const Mesh mesh = ReadMesh(files.in, {.limits = LimitsFrom(p)});
  const Octree tree = Octree::FromMesh(mesh, Cube::Around(mesh.Bounds()), static_cast<int>(depth));
  WriteMesh(FullRegionMesh(tree), files.out, {.force = p.Has("--force")});
  const VolumeBounds b = tree.Volume();
  std::printf("voxelize: nodes %zu, full %zu, partial %zu, volume in [%.9g, %.9g]\n", tree.NodeCount(),
              tree.LeafCount(OctreeState::kFull), tree.LeafCount(OctreeState::kPartial), b.inner, b.outer);
  return 0;
}

}  // namespace gestalt::tools
