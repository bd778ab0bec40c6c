// Visible-surface ray casting (lecture 6.1.1, algorithm 6.1): per pixel the ray through its
// centre, the nearest object it meets (a TriangleBvh instead of testing every object, so the
// cost is O(p log n) for p pixels and n triangles), and what a picture needs from the hit:
// camera depth, the shading normal, the object and triangle. Independent of the z-buffer's
// scan conversion, so each checks the other, and the reference of the hidden-line tests.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "render/camera.h"
#include "render/image.h"

namespace gestalt {

struct RaycastImage {
  static constexpr std::uint32_t kNone = 0xffffffffu;
  int width = 0, height = 0;
  // Per pixel, row 0 at the top (index y * width + x):
  std::vector<double> depth;           // camera depth of the hit, +infinity where none
  std::vector<Vec3> normal;            // unit shading normal in camera coordinates, toward the eye
  std::vector<std::uint32_t> object;   // index into the meshes, kNone where nothing is hit
  std::vector<std::uint32_t> triangle; // in that mesh, kNone where nothing is hit

  std::size_t Index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
  // Depth as grey (nearest hit white, farthest dark grey, background white) .
  Image DepthImage() const;
  // Normals as colours ((n + 1) / 2 per channel, the normal-map convention).
  Image NormalImage() const;
  // One colour per object: colors[i] where given, else ObjectColor(i); background white.
  Image ObjectImage(const std::vector<Color>& colors = {}) const;
};

struct RaycastOptions {
  int threads = 0;  // rows in parallel; 0 = one thread per core
};

// Casts one ray per pixel of `camera`'s viewport into `objects`. Shading normals interpolate
// the corner normals split at creases (kernel/mesh/crease_normals.h). Throws InvalidInput for
// bad indices.
RaycastImage Raycast(const std::vector<const Mesh*>& objects, const Camera& camera, const RaycastOptions& options = {});

}  // namespace gestalt
