#include "render/scene_render.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "kernel/core/error.h"
#include "render/view_tolerance.h"

namespace gestalt {
namespace {

// The largest power of sqrt(2) not above t (so a shared tessellation is never coarser than
// any of the tolerances that round to it).
double QuantizeDown(double t) {
  const double k = std::floor(2.0 * std::log2(t));
  double q = std::exp2(0.5 * k);
  while (q > t) q /= std::sqrt(2.0);  // guard against rounding in log2 / exp2
  return q;
}

}  // namespace

std::vector<const Mesh*> SceneMeshes::Objects() const {
  std::vector<const Mesh*> out;
  out.reserve(meshes.size());
  for (const Mesh& m : meshes) out.push_back(&m);
  return out;
}

std::size_t SceneMeshes::Triangles() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes) n += m.TriangleCount();
  return n;
}

SceneMeshes TessellateForView(const Scene& scene, const Camera& camera, const SceneViewOptions& options) {
  if (!(options.pixels > 0) || !std::isfinite(options.pixels))
    throw InvalidInput("TessellateForView: pixels must be positive and finite");
  if (!(options.minRelativeChordal >= 0) || !std::isfinite(options.minRelativeChordal))
    throw InvalidInput("TessellateForView: minRelativeChordal must be finite and >= 0");
  SceneMeshes out;
  // Shared tessellations: (shape, quantized tolerance) -> result, for this call only.
  std::map<std::pair<const Shape*, double>, Tessellated> cache;
  for (const ShapeInstance& inst : scene.Instances()) {
    NodeViewStats stats;
    stats.node = inst.node;
    stats.name = inst.name;
    const BBox worldBox = TransformedBounds(inst.shape->Bounds(), inst.worldFromShape);
    if (!BoxInView(camera, worldBox)) {
      stats.culled = true;
      out.nodes.push_back(std::move(stats));
      continue;
    }
    double worldTol = ViewChordalTolerance(camera, worldBox, options.pixels);
    const double floor = options.minRelativeChordal * worldBox.Diagonal();
    if (worldTol < floor) {
      worldTol = floor;
      stats.floored = true;
    }
    const double scale = LargestScale(inst.worldFromShape);
    double localTol = worldTol / scale;
    if (options.shareTessellations) localTol = QuantizeDown(localTol);
    stats.tolerance = localTol;
    Tolerance tol;
    tol.chordal = localTol;

    const Tessellated* t = nullptr;
    Tessellated own;
    if (options.shareTessellations) {
      const auto key = std::make_pair(inst.shape, inst.shape->ToleranceIndependent() ? 0.0 : localTol);
      auto it = cache.find(key);
      if (it == cache.end()) {
        it = cache.emplace(key, inst.shape->Tessellate(tol)).first;
        ++out.tessellations;
      }
      t = &it->second;
    } else {
      own = inst.shape->Tessellate(tol);
      ++out.tessellations;
      t = &own;
    }
    stats.worldError = t->chordalError * scale;
    stats.triangles = t->mesh.TriangleCount();
    stats.mesh = static_cast<int>(out.meshes.size());
    out.meshes.push_back(inst.worldFromShape.IsIdentity() ? t->mesh : t->mesh.Transformed(inst.worldFromShape));
    out.names.push_back(inst.name);
    out.nodes.push_back(std::move(stats));
  }
  return out;
}

Drawing HiddenLineDrawing(const Scene& scene, const Camera& camera, const HiddenLineOptions& options,
                          const SceneViewOptions& view) {
  const SceneMeshes meshes = TessellateForView(scene, camera, view);
  Drawing d = HiddenLineDrawing(meshes.Objects(), camera, options);
  d.objects = meshes.names;
  return d;
}

PainterResult Paint(const Scene& scene, const Camera& camera, const PainterOptions& options, const SceneViewOptions& view) {
  const SceneMeshes meshes = TessellateForView(scene, camera, view);
  PainterResult r = Paint(meshes.Objects(), camera, options);
  r.drawing.objects = meshes.names;
  return r;
}

}  // namespace gestalt
