// Scene: a scene graph of geometry nodes under transform nodes (hierarchical modelling as in
// lecture 4.3, instancing by sharing one Shape under several transforms).
//
// Node 0 is the root, a transform node with the identity. A transform node holds
// `parentFromNode`; a geometry node holds a Shape in the frame of its parent. Evaluating the
// graph (Instances) walks it depth first with a TransformStack: the world transform of a
// geometry node is the product of the transforms on its path, root first
// (worldFromShape = parentFromNode(root child) * ... * parentFromNode(parent)). Nothing is
// tessellated here: a renderer asks each instance for triangles at the tolerance its view
// needs (render/scene_render.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kernel/core/bbox.h"
#include "kernel/core/transform.h"
#include "kernel/scene/shape.h"

namespace gestalt {

// One geometry node as the graph places it in the world.
struct ShapeInstance {
  std::uint32_t node = 0;  // the geometry node's id
  const Shape* shape = nullptr;  // owned by the scene
  Transform worldFromShape;
  std::string name;        // the geometry node's name, or "<nearest named ancestor>-<node id>" if empty
};

class Scene {
 public:
  using NodeId = std::uint32_t;
  static constexpr NodeId kRoot = 0;

  Scene();

  // A transform node under `parent` (a transform node). The transform must be affine and
  // invertible (InvalidInput otherwise): projective maps have no chordal error to speak of.
  NodeId AddTransform(NodeId parent, const Transform& parentFromNode, std::string name = {});
  // A geometry node under `parent`; the same ShapePtr may be added any number of times.
  NodeId AddGeometry(NodeId parent, ShapePtr shape, std::string name = {});
  // Geometry placed directly by a transform (e.g. a TransformStack's Top()): a transform node
  // under `parent` holding one geometry node. Returns the geometry node.
  NodeId Add(ShapePtr shape, const Transform& parentFromShape, std::string name = {}, NodeId parent = kRoot);

  std::size_t NodeCount() const { return nodes_.size(); }
  bool IsGeometry(NodeId id) const { return Node(id).shape != nullptr; }
  const std::string& Name(NodeId id) const { return Node(id).name; }
  const std::vector<NodeId>& Children(NodeId id) const { return Node(id).children; }
  // The transform node's parentFromNode (identity for a geometry node).
  const Transform& LocalTransform(NodeId id) const { return Node(id).parentFromNode; }
  // Number of geometry nodes.
  std::size_t GeometryCount() const { return geometryCount_; }

  // Every geometry node with its world transform, depth first in insertion order.
  std::vector<ShapeInstance> Instances() const;
  // World bounds of every shape's local box mapped by its world transform (not tessellated).
  BBox Bounds() const;

 private:
  struct NodeData {
    NodeId parent = kRoot;
    Transform parentFromNode;
    ShapePtr shape;  // null for a transform node
    std::string name;
    std::vector<NodeId> children;
  };
  const NodeData& Node(NodeId id) const;
  NodeId AddNode(NodeId parent, NodeData data, const char* where);

  std::vector<NodeData> nodes_;
  std::size_t geometryCount_ = 0;
};

// The world box of `local` mapped by an affine transform (its eight corners).
BBox TransformedBounds(const BBox& local, const Transform& worldFromLocal);
// The largest factor by which `t`'s linear part stretches a length (its largest singular
// value): a local chordal error e is at most LargestScale(t) * e in the world.
double LargestScale(const Transform& t);

}  // namespace gestalt
