// ZBuffer: the z-buffer algorithm (lecture 6.1.3, algorithm 6.7) with flat, Gouraud and Phong
// shading (7.4.1-7.4.3).
//
// Each triangle is clipped in homogeneous coordinates against the view volume (5.3) before the
// divide, so triangles behind the eye or through the eye plane are drawn exactly where they are
// visible. Vertices are snapped to 1/256 pixel and covered pixels found with exact integer edge
// functions and a top-left fill rule: pixel centres on an edge shared by two triangles belong to
// exactly one of them (no cracks, no double coverage). Depth is NDC z, interpolated linearly in
// the image; attributes are interpolated perspective-correctly (by 1/w).
//
// Besides the picture the buffer is the visibility reference for the vector renderers: per
// pixel the depth (NDC or camera) and the id of the visible triangle. With keepColor = false it
// holds only these (cheap at high resolution).
#pragma once

#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "kernel/mesh/crease_normals.h"
#include "kernel/mesh/mesh.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/shading.h"

namespace gestalt {

// How a triangle's pixels get their colour (7.4).
enum class Shading {
  kNone,     // depth and ids only
  kFlat,     // one evaluation at the centroid with the face normal (7.4.1)
  kGouraud,  // evaluation at the corners, colours interpolated (7.4.2)
  kPhong,    // normals interpolated, evaluation per pixel (7.4.3)
};

// How one mesh is drawn.
struct RasterOptions {
  Shading shading = Shading::kPhong;
  Material material = {};
  bool cullBackFaces = false;  // skip triangles facing away (for closed, outward meshes)
  bool twoSided = true;        // light back faces with the flipped normal
  // Corner normals (kernel/mesh/crease_normals.h): the mesh's own where they lie within this
  // angle of the corner's face, else the average of the faces around the vertex within it
  // (remark 7.19), so creases stay sharp with or without mesh normals.
  double creaseAngle = kShadingCreaseAngle;
  // Transparency R_t in [0, 1] (7.5.3): 0 opaque; above, each fragment in front of the opaque
  // surfaces is blended over what the pixel shows, I = (1 - R_t) I_object + R_t I_behind (the
  // lecture's interpolation), and writes neither depth nor id. The mesh's triangles are drawn
  // farthest first (by their centroid's camera depth); draw transparent meshes after the
  // opaque ones, the farthest first, so layers blend in order (remark 7.28).
  double transparency = 0.0;
};

// Options of the buffer itself.
struct ZBufferOptions {
  Color background = {1, 1, 1, 1};
  bool keepColor = true;         // false: no colour image (depth and ids only)
  bool countFragments = false;   // count every fragment per pixel, before the depth test
};

class ZBuffer {
 public:
  static constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();

  // A buffer of the camera's viewport size, cleared to the background and infinite depth.
  explicit ZBuffer(const Camera& camera, const ZBufferOptions& options = {});

  // Draws `mesh` (checked with CheckIndices); its triangles get the ids first .. first + n - 1,
  // where `first` (returned) counts the triangles of all earlier draws.
  std::uint32_t Draw(const Mesh& mesh, const Lighting& lighting, const RasterOptions& options = {});

  const Camera& GetCamera() const { return camera_; }
  int Width() const { return width_; }
  int Height() const { return height_; }
  // NDC depth in [-1, 1] of the visible surface at pixel (x, y); +infinity where there is none.
  double Depth(int x, int y) const { return depth_[Index(x, y)]; }
  // Camera depth (distance in front of the eye plane) of the visible surface; +infinity if none.
  double CameraDepth(int x, int y) const;
  // Id of the visible triangle at pixel (x, y), or kNoTriangle.
  std::uint32_t TriangleAt(int x, int y) const { return ids_[Index(x, y)]; }
  // Fragments generated at the pixel so far (needs countFragments, else 0).
  int FragmentCount(int x, int y) const { return fragments_.empty() ? 0 : fragments_[Index(x, y)]; }
  // True when, at the pixel the world point projects to, the buffer holds a surface nearer
  // than the point by more than `tolerance` (camera units). False outside the image.
  bool Occluded(const Vec3& world, double tolerance) const;
  // The picture (empty when keepColor is false).
  const Image& GetImage() const { return image_; }

 private:
  std::size_t Index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }

  Camera camera_;
  ZBufferOptions options_;
  int width_ = 0, height_ = 0;
  Mat4 cameraFromPixel_;
  Mat4 pixelFromWorld_;
  Mat4 cameraFromWorld_;
  std::vector<double> depth_;
  std::vector<std::uint32_t> ids_;
  std::vector<std::uint16_t> fragments_;
  Image image_;
  std::uint32_t nextId_ = 0;

  friend class ZBufferRasterizer;
};

}  // namespace gestalt
