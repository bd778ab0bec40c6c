// Constrained Delaunay triangulation of contours with "inside" marked by nesting depth
// (CGAL's polygon-with-holes recipe: a flood fill from the infinite face, crossing a
// constrained edge increments the depth; odd depth is inside).
#include "kernel/shape2d/internal/triangulate.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>
#include <exception>
#include <limits>

#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int depth = -1;
};
constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();
struct VertexInfo {
  std::uint32_t index = kNoIndex;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: crossing constraints throw (Clipper output has none).
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

void MarkDomains(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().depth = -1;
  std::deque<Cdt::Face_handle> border{cdt.infinite_face()};
  cdt.infinite_face()->info().depth = 0;
  std::deque<Cdt::Face_handle> queue;
  int depth = 0;
  while (!border.empty()) {
    std::deque<Cdt::Face_handle> next;
    for (Cdt::Face_handle start : border) {
      if (start->info().depth != depth) continue;
      queue.push_back(start);
      while (!queue.empty()) {
        Cdt::Face_handle f = queue.front();
        queue.pop_front();
        for (int i = 0; i < 3; ++i) {
          Cdt::Face_handle n = f->neighbor(i);
          if (n->info().depth != -1) continue;
          if (cdt.is_constrained(Cdt::Edge(f, i))) {
            next.push_back(n);
          } else {
            n->info().depth = depth;
            queue.push_back(n);
          }
        }
      }
    }
    ++depth;
    for (Cdt::Face_handle f : next)
      if (f->info().depth == -1) f->info().depth = depth;
    border = std::move(next);
  }
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> TriangulateContours(const std::vector<std::vector<Vec2>>& contours) {
  Cdt cdt;
  std::uint32_t base = 0;
  try {
    for (const auto& c : contours) {
      std::vector<Cdt::Vertex_handle> handles;
      handles.reserve(c.size());
      for (std::size_t i = 0; i < c.size(); ++i) {
        Cdt::Vertex_handle v = cdt.insert(K::Point_2(c[i].x(), c[i].y()));
        if (v->info().index == kNoIndex) v->info().index = base + std::uint32_t(i);
        handles.push_back(v);
      }
      for (std::size_t i = 0; i < handles.size(); ++i) {
        Cdt::Vertex_handle a = handles[i], b = handles[(i + 1) % handles.size()];
        if (a != b) cdt.insert_constraint(a, b);
      }
      base += std::uint32_t(c.size());
    }
  } catch (const std::exception&) {  // CGAL's Intersection_of_constraints_exception
    throw GeometryError("2D triangulation: contour edges cross each other (the region is not simple)");
  }
  MarkDomains(cdt);
  std::vector<std::array<std::uint32_t, 3>> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().depth % 2 != 1) continue;
    const std::uint32_t a = f->vertex(0)->info().index, b = f->vertex(1)->info().index, c = f->vertex(2)->info().index;
    if (a == kNoIndex || b == kNoIndex || c == kNoIndex) {
      throw GeometryError("2D triangulation: contour edges cross each other (the region is not simple)");
    }
    out.push_back({a, b, c});
  }
  return out;
}

}  // namespace gestalt::internal
