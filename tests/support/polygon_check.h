// Checks of a triangulation of polygon loops against what TriangulateLoops promises
// (kernel/csg/fast/polygon_triangulation.h), written from the promise, not from the code.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt::testing {

// Empty when `tris` is combinatorially valid for `loops`, else the first violation found:
// each triangle has three distinct loop vertices; no directed edge occurs twice; a loop edge
// whose reverse is no loop edge occurs exactly once; a loop edge whose reverse is a loop edge
// occurs as often as that reverse; every output edge that is no loop edge has its reverse in
// the output and that reverse is no loop edge either. `expectedTriangles` < 0: not checked.
inline std::string CombinatorialViolation(std::span<const std::vector<std::uint32_t>> loops,
                                          const std::vector<Triangle>& tris,
                                          long expectedTriangles = -1) {
  using Edge = std::pair<std::uint32_t, std::uint32_t>;
  std::ostringstream why;
  std::set<std::uint32_t> vertices;
  std::set<Edge> loopEdges;
  for (const auto& loop : loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      vertices.insert(loop[i]);
      const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
      if (a != b) loopEdges.insert({a, b});
    }
  }
  std::map<Edge, int> out;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const Triangle& tri = tris[t];
    for (int k = 0; k < 3; ++k) {
      if (!vertices.count(tri[k])) {
        why << "triangle " << t << " uses vertex " << tri[k] << ", on no loop";
        return why.str();
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
      why << "triangle " << t << " repeats a vertex: " << tri[0] << " " << tri[1] << " " << tri[2];
      return why.str();
    }
    for (int k = 0; k < 3; ++k) {
      if (++out[{tri[k], tri[(k + 1) % 3]}] > 1) {
        why << "directed edge " << tri[k] << "->" << tri[(k + 1) % 3] << " occurs twice";
        return why.str();
      }
    }
  }
  for (const Edge& e : loopEdges) {
    const Edge r{e.second, e.first};
    const int n = out.count(e) ? out[e] : 0;
    if (!loopEdges.count(r) && n != 1) {
      why << "loop edge " << e.first << "->" << e.second << " occurs " << n << " times";
      return why.str();
    }
    if (loopEdges.count(r) && n != (out.count(r) ? out[r] : 0)) {
      why << "loop edges " << e.first << "<->" << e.second << " occur unequally";
      return why.str();
    }
  }
  for (const auto& [e, n] : out) {
    if (loopEdges.count(e)) continue;
    const Edge r{e.second, e.first};
    if (loopEdges.count(r)) {
      why << "edge " << e.first << "->" << e.second << " is the reverse of a loop edge";
      return why.str();
    }
    if (!out.count(r)) {
      why << "inner edge " << e.first << "->" << e.second << " has no reverse";
      return why.str();
    }
  }
  if (expectedTriangles >= 0 && static_cast<long>(tris.size()) != expectedTriangles) {
    why << tris.size() << " triangles, expected " << expectedTriangles;
    return why.str();
  }
  return "";
}

}  // namespace gestalt::testing
