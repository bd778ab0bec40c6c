// Exact box-triangle overlap and point-in-solid for the octree (CGAL Epick, exact predicates).
#include "kernel/volume/internal/solid_classifier.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/intersections.h>

namespace gestalt::internal {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
}  // namespace

struct SolidClassifier::Impl {
  std::vector<K::Triangle_3> triangles;
  SurfaceMesh mesh;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<SurfaceMesh, K>> side;
};

SolidClassifier::SolidClassifier(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(mesh.positions.size());
  std::vector<Point> p;
  p.reserve(mesh.positions.size());
  for (const Vec3& q : mesh.positions) {
    p.emplace_back(q.x(), q.y(), q.z());
    v.push_back(impl_->mesh.add_vertex(p.back()));
  }
  impl_->triangles.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    impl_->triangles.emplace_back(p[t[0]], p[t[1]], p[t[2]]);
    impl_->mesh.add_face(v[t[0]], v[t[1]], v[t[2]]);
  }
  impl_->side = std::make_unique<CGAL::Side_of_triangle_mesh<SurfaceMesh, K>>(impl_->mesh);
}

SolidClassifier::~SolidClassifier() = default;

std::size_t SolidClassifier::TriangleCount() const { return impl_->triangles.size(); }

void SolidClassifier::Overlapping(const BBox& box, std::span<const std::uint32_t> candidates,
                                  std::vector<std::uint32_t>& out) const {
  const K::Iso_cuboid_3 cuboid(Point(box.min.x(), box.min.y(), box.min.z()),
                               Point(box.max.x(), box.max.y(), box.max.z()));
  for (std::uint32_t t : candidates) {
    if (CGAL::do_intersect(impl_->triangles[t], cuboid)) out.push_back(t);
  }
}

bool SolidClassifier::Inside(const Vec3& p) const {
  return (*impl_->side)(Point(p.x(), p.y(), p.z())) == CGAL::ON_BOUNDED_SIDE;
}

}  // namespace gestalt::internal
