// Model only what a scene needs (DESIGN.md): a Scene (kernel/scene/scene.h) evaluated for one
// Camera. Each geometry node's world box is culled against the view volume (BoxInView, 5.3)
// and only a node that may be seen is tessellated, at the chordal tolerance that gives at most
// `pixels` of error at the nearest depth it reaches (ViewChordalTolerance), mapped back into
// the node's frame by its largest scale factor. The result is world-space meshes for
// HiddenLineDrawing, Paint or ZBuffer, with what happened to every node.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "kernel/scene/scene.h"
#include "render/camera.h"
#include "render/drawing.h"
#include "render/hidden_line.h"
#include "render/painter.h"

namespace gestalt {

struct SceneViewOptions {
  double pixels = 0.5;  // largest screen-space error of a tessellation, pixels
  // The tolerance never goes below this fraction of a node's world box diagonal, so a camera
  // inside or touching a curved shape (nearest depth clamped to the near plane) cannot ask
  // for millions of triangles; the floor reached is reported in NodeViewStats::floored.
  double minRelativeChordal = 1e-5;
  // Instances of one Shape whose asked tolerances round down to the same power of sqrt(2)
  // share one tessellation (the finer one is used, so no node gets more error than asked).
  bool shareTessellations = true;
};

// What the view did with one geometry node (in Scene::Instances order).
struct NodeViewStats {
  Scene::NodeId node = 0;
  std::string name;
  bool culled = false;            // wholly outside the view volume: never tessellated
  bool floored = false;           // the tolerance hit minRelativeChordal
  double tolerance = 0.0;         // chordal tolerance asked of the shape, in its own frame
  double worldError = 0.0;        // bound achieved, world units (chordalError * LargestScale)
  std::size_t triangles = 0;      // 0 when culled
  int mesh = -1;                  // index into SceneMeshes::meshes, -1 when culled
};

struct SceneMeshes {
  std::vector<Mesh> meshes;         // world coordinates, one per visible node
  std::vector<std::string> names;   // the node name of each mesh
  std::vector<NodeViewStats> nodes; // every geometry node
  std::size_t tessellations = 0;    // Shape::Tessellate calls made

  // Pointers to the meshes, the renderers' argument (valid while this object lives).
  std::vector<const Mesh*> Objects() const;
  std::size_t Triangles() const;
};

// The meshes of `scene` that `camera` needs, each tessellated for its distance.
SceneMeshes TessellateForView(const Scene& scene, const Camera& camera, const SceneViewOptions& options = {});

// Hidden-line drawing and painter's drawing of a scene; the Drawing's objects are the nodes'
// names (so the SVG groups are named after them).
Drawing HiddenLineDrawing(const Scene& scene, const Camera& camera, const HiddenLineOptions& options = {},
                          const SceneViewOptions& view = {});
PainterResult Paint(const Scene& scene, const Camera& camera, const PainterOptions& options = {},
                    const SceneViewOptions& view = {});

}  // namespace gestalt
