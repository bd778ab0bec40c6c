#include "kernel/mesh/crease_normals.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace gestalt {

std::vector<std::array<Vec3, 3>> CreaseCornerNormals(const Mesh& mesh, double creaseAngle) {
  mesh.CheckIndices("CreaseCornerNormals");
  const std::size_t nf = mesh.triangles.size(), nv = mesh.positions.size();
  const bool hasNormals = mesh.normals.size() == nv && nv > 0;
  std::vector<Vec3> area(nf), unit(nf);  // (b - a) x (c - a) and its direction (zero if degenerate)
  for (std::size_t f = 0; f < nf; ++f) {
    const Triangle& t = mesh.triangles[f];
    area[f] = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    const double len = area[f].norm();
    unit[f] = len > 0 ? Vec3(area[f] / len) : Vec3::Zero();
  }
  // Vertex -> incident triangles (compressed rows).
  std::vector<std::uint32_t> start(nv + 1, 0), faces(3 * nf);
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t v : t) ++start[v + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < nf; ++f)
    for (std::uint32_t v : mesh.triangles[f]) faces[fill[v]++] = static_cast<std::uint32_t>(f);
  const double cosCrease = std::cos(creaseAngle);
  // Vertices on a crease: an end of an edge whose two triangles turn by more than the angle.
  std::vector<char> onCrease(nv, 0);
  if (hasNormals) {
    std::unordered_map<std::uint64_t, std::uint32_t> firstFace;
    firstFace.reserve(3 * nf / 2 + 1);
    for (std::uint32_t f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
        const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
        const auto [it, inserted] = firstFace.emplace(key, f);
        if (!inserted && unit[it->second].dot(unit[f]) < cosCrease) onCrease[a] = onCrease[b] = 1;
      }
  }
  std::vector<std::array<Vec3, 3>> out(nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.triangles[f][k];
      if (hasNormals) {
        const Vec3& n = mesh.normals[v];
        const double len = n.norm();
        if (len > 0 && (!onCrease[v] || unit[f].isZero() || n.dot(unit[f]) >= cosCrease * len)) {
          out[f][k] = n / len;
          continue;
        }
      }
      Vec3 sum = Vec3::Zero();
      for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
        const std::uint32_t g = faces[i];
        if (unit[f].isZero() || unit[g].dot(unit[f]) >= cosCrease) sum += area[g];
      }
      const double len = sum.norm();
      out[f][k] = len > 0 ? Vec3(sum / len) : unit[f];
    }
  return out;
}

Mesh SplitAtCreases(const Mesh& mesh, double creaseAngle) {
  const std::vector<std::array<Vec3, 3>> corners = CreaseCornerNormals(mesh, creaseAngle);
  const std::size_t nv = mesh.positions.size();
  // The distinct corner normals of each vertex, in order of first use.
  std::vector<std::vector<Vec3>> normals(nv);
  auto slot = [&](std::uint32_t v, const Vec3& n) {
    std::vector<Vec3>& list = normals[v];
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i] == n) return i;
    list.push_back(n);
    return list.size() - 1;
  };
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) slot(mesh.triangles[f][k], corners[f][k]);
  // The original index goes to the mesh's own normal where a corner keeps it (a smooth vertex
  // is then unchanged), else to the first normal; the others become new vertices.
  Mesh out;
  out.positions = mesh.positions;
  out.normals.assign(nv, Vec3::Zero());
  out.faceIds = mesh.faceIds;
  std::vector<std::vector<std::uint32_t>> index(nv);
  const bool hasNormals = mesh.normals.size() == nv;
  for (std::uint32_t v = 0; v < nv; ++v) {
    const std::vector<Vec3>& list = normals[v];
    std::size_t keeper = 0;
    if (hasNormals && mesh.normals[v].norm() > 0) {
      const Vec3 own = mesh.normals[v].normalized();
      for (std::size_t i = 0; i < list.size(); ++i)
        if (list[i] == own) keeper = i;
    }
    index[v].resize(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (i == keeper) {
        index[v][i] = v;
        out.normals[v] = list[i];
      } else {
        index[v][i] = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(mesh.positions[v]);
        out.normals.push_back(list[i]);
      }
    }
    if (list.empty() && hasNormals) out.normals[v] = mesh.normals[v];  // an unused vertex
  }
  out.triangles.reserve(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    Triangle t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) t[k] = index[t[k]][slot(t[k], corners[f][k])];
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace gestalt
