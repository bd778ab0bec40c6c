#include "kernel/scene/scene.h"

#include <Eigen/SVD>
#include <utility>

#include "kernel/core/error.h"
#include "kernel/core/transform_stack.h"

namespace gestalt {

Scene::Scene() { nodes_.push_back(NodeData{.parent = kRoot, .parentFromNode = {}, .shape = nullptr, .name = "scene", .children = {}}); }

const Scene::NodeData& Scene::Node(NodeId id) const {
  if (id >= nodes_.size()) throw InvalidInput("Scene: no node " + std::to_string(id));
  return nodes_[id];
}

Scene::NodeId Scene::AddNode(NodeId parent, NodeData data, const char* where) {
  if (parent >= nodes_.size()) throw InvalidInput(std::string(where) + ": no parent node " + std::to_string(parent));
  if (nodes_[parent].shape) throw InvalidInput(std::string(where) + ": node " + std::to_string(parent) + " is a geometry node, not a transform node");
  const NodeId id = static_cast<NodeId>(nodes_.size());
  data.parent = parent;
  nodes_.push_back(std::move(data));
  nodes_[parent].children.push_back(id);
  return id;
}

Scene::NodeId Scene::AddTransform(NodeId parent, const Transform& parentFromNode, std::string name) {
  if (!parentFromNode.IsAffine()) throw InvalidInput("Scene::AddTransform: the transform must be affine");
  return AddNode(parent, NodeData{.parent = parent, .parentFromNode = parentFromNode, .shape = nullptr, .name = std::move(name), .children = {}},
                 "Scene::AddTransform");
}

Scene::NodeId Scene::AddGeometry(NodeId parent, ShapePtr shape, std::string name) {
  if (!shape) throw InvalidInput("Scene::AddGeometry: no shape");
  const NodeId id = AddNode(parent, NodeData{.parent = parent, .parentFromNode = {}, .shape = std::move(shape), .name = std::move(name), .children = {}},
                            "Scene::AddGeometry");
  ++geometryCount_;
  return id;
}

Scene::NodeId Scene::Add(ShapePtr shape, const Transform& parentFromShape, std::string name, NodeId parent) {
  if (!shape) throw InvalidInput("Scene::Add: no shape");
  const NodeId t = AddTransform(parent, parentFromShape);
  return AddGeometry(t, std::move(shape), std::move(name));
}

std::vector<ShapeInstance> Scene::Instances() const {
  std::vector<ShapeInstance> out;
  out.reserve(geometryCount_);
  TransformStack stack;
  // Depth first; a geometry node without a name is called after its nearest named ancestor.
  auto visit = [&](auto&& self, NodeId id, const std::string& context) -> void {
    const NodeData& n = nodes_[id];
    if (n.shape) {
      out.push_back({id, n.shape.get(), stack.Top(), n.name.empty() ? context + "-" + std::to_string(id) : n.name});
      return;
    }
    stack.Push();
    stack.Apply(n.parentFromNode);
    const std::string& here = n.name.empty() ? context : n.name;
    for (NodeId c : n.children) self(self, c, here);
    stack.Pop();
  };
  visit(visit, kRoot, nodes_[kRoot].name);
  return out;
}

BBox Scene::Bounds() const {
  BBox box;
  for (const ShapeInstance& i : Instances()) box.Add(TransformedBounds(i.shape->Bounds(), i.worldFromShape));
  return box;
}

BBox TransformedBounds(const BBox& local, const Transform& worldFromLocal) {
  BBox box;
  if (local.Empty()) return box;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? local.max.x() : local.min.x(), (i & 2) ? local.max.y() : local.min.y(),
                      (i & 4) ? local.max.z() : local.min.z());
    box.Add(worldFromLocal.Point(corner));
  }
  return box;
}

double LargestScale(const Transform& t) {
  const Eigen::Matrix3d linear = t.Matrix().topLeftCorner<3, 3>();
  return Eigen::JacobiSVD<Eigen::Matrix3d>(linear).singularValues()(0);
}

}  // namespace gestalt
