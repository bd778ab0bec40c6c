// Summaries of meshes for people and tools: what `gestalt info` and `gestalt compare` print.
#pragma once

#include <string>

#include "kernel/mesh/hausdorff.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {

struct MeshInfo {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  BBox bbox;
  double area = 0.0;
  double volume = 0.0;     // signed; meaningful when closed
  bool closed = false;
  bool manifold = false;
  Topology topology;       // genus -1 unless a closed 2-manifold
  // Why not closed / not manifold: the open edges and the loops (connected chains) they form,
  // edges used three or more times, vertices whose triangles form several fans (sheets that
  // touch in one vertex), with the first such vertex's position.
  std::size_t openEdges = 0;
  std::size_t boundaryLoops = 0;
  std::size_t nonManifoldEdges = 0;
  std::size_t nonManifoldVertices = 0;
  Vec3 firstNonManifoldVertex = Vec3::Zero();
};
MeshInfo ComputeInfo(const Mesh& mesh);
// One JSON object with keys vertices, triangles, bbox {min, max}, area, volume, closed,
// manifold, genus (null when not defined), components, euler, open_edges, boundary_loops,
// non_manifold_edges, non_manifold_vertices.
std::string ToJson(const MeshInfo& info);
std::string ToText(const MeshInfo& info);

struct MeshComparison {
  double volumeA = 0.0, volumeB = 0.0, relVolumeDiff = 0.0;  // |a-b| / max(|a|,|b|)
  double areaA = 0.0, areaB = 0.0, relAreaDiff = 0.0;
  HausdorffResult hausdorff;   // symmetric
  double diagonal = 0.0;       // of both bboxes together
  double hausdorffRel = 0.0;   // hausdorff.value() / diagonal
};
MeshComparison Compare(const Mesh& a, const Mesh& b, const HausdorffOptions& options = {});
// Keys volume_a, volume_b, rel_volume_diff, area_a, area_b, rel_area_diff, hausdorff,
// hausdorff_bound, hausdorff_rel, diagonal.
std::string ToJson(const MeshComparison& c);
std::string ToText(const MeshComparison& c);

}  // namespace gestalt
