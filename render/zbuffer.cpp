#include "render/zbuffer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "kernel/core/error.h"
#include "kernel/mesh/crease_normals.h"
#include "render/clip.h"

namespace gestalt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kSubBits = 8;                  // vertices snap to 1/256 pixel
constexpr std::int64_t kSub = 1 << kSubBits;
constexpr std::int64_t kHalf = kSub / 2;     // pixel centre offset

// A clipped vertex after the divide: snapped pixel position, NDC depth, 1/w and weights.
struct ScreenVertex {
  std::int64_t x, y;
  double z, invW;
  Vec3 weights;
};

}  // namespace

// Draws one mesh into a ZBuffer; holds the per-mesh precomputation.
class ZBufferRasterizer {
 public:
  ZBufferRasterizer(ZBuffer& buffer, const Mesh& mesh, const Lighting& lighting, const RasterOptions& options)
      : b_(buffer), mesh_(mesh), lighting_(lighting), options_(options) {}

  void Run(std::uint32_t firstId) {
    const Mat4 clipFromWorld = b_.camera_.ClipFromWorld().Matrix();
    pixelFromClip_ = b_.camera_.PixelFromClip().Matrix();
    clip_.resize(mesh_.positions.size());
    codes_.resize(mesh_.positions.size());
    for (std::size_t v = 0; v < mesh_.positions.size(); ++v) {
      clip_[v] = clipFromWorld * mesh_.positions[v].homogeneous();
      codes_[v] = ClipOutcode(clip_[v]);
    }
    const std::size_t nf = mesh_.triangles.size();
    faceNormals_.resize(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      const Triangle& t = mesh_.triangles[f];
      const Vec3& p0 = mesh_.positions[t[0]];
      faceNormals_[f] = (mesh_.positions[t[1]] - p0).cross(mesh_.positions[t[2]] - p0);
    }
    const bool shade = b_.options_.keepColor && options_.shading != Shading::kNone;
    if (shade && options_.shading != Shading::kFlat) corners_ = CreaseCornerNormals(mesh_, options_.creaseAngle);
    cueing_ = shade && lighting_.depthCue.kind != DepthCue::Kind::kNone;
    transparent_ = options_.transparency > 0;
    if (!transparent_) {
      for (std::size_t f = 0; f < nf; ++f) DrawTriangle(f, firstId + static_cast<std::uint32_t>(f), shade);
      return;
    }
    // Farthest first, so the layers of one mesh blend in order.
    std::vector<double> depth(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      const Triangle& t = mesh_.triangles[f];
      depth[f] = b_.camera_.CameraDepth((mesh_.positions[t[0]] + mesh_.positions[t[1]] + mesh_.positions[t[2]]) / 3.0);
    }
    std::vector<std::uint32_t> order(nf);
    for (std::uint32_t f = 0; f < nf; ++f) order[f] = f;
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return depth[x] > depth[y]; });
    for (std::uint32_t f : order) DrawTriangle(f, firstId + f, shade);
  }

 private:
  void DrawTriangle(std::size_t f, std::uint32_t id, bool shade) {
    const Triangle& t = mesh_.triangles[f];
    if ((codes_[t[0]] & codes_[t[1]] & codes_[t[2]]) != 0) return;  // wholly outside one plane
    const Vec3& normal = faceNormals_[f];
    if (!(normal.squaredNorm() > 0)) return;  // zero area (also NaN): covers no pixel
    const Vec3 centroid = (mesh_.positions[t[0]] + mesh_.positions[t[1]] + mesh_.positions[t[2]]) / 3.0;
    if (options_.cullBackFaces && normal.dot(b_.camera_.ToViewer(centroid)) < 0) return;
    tri_ = &t;
    face_ = f;
    centroid_ = centroid;
    prepared_ = false;  // shading inputs are computed at the first visible fragment
    shading_ = shade ? options_.shading : Shading::kNone;
    // Clip against the view volume before the divide (5.3); weights start as the corners.
    poly_.assign({{clip_[t[0]], {1, 0, 0}}, {clip_[t[1]], {0, 1, 0}}, {clip_[t[2]], {0, 0, 1}}});
    if ((codes_[t[0]] | codes_[t[1]] | codes_[t[2]]) != 0) poly_ = ClipPolygonHomogeneous(std::move(poly_));
    if (poly_.size() < 3) return;
    screen_.clear();
    for (const ClipVertex& v : poly_) {
      if (!(v.position.w() > 0)) return;
      const Vec4 p = pixelFromClip_ * v.position;
      const double invW = 1.0 / p.w();
      const double x = p.x() * invW, y = p.y() * invW;
      if (!std::isfinite(x) || !std::isfinite(y)) return;
      screen_.push_back({std::llround(x * kSub), std::llround(y * kSub), p.z() * invW, 1.0 / v.position.w(), v.weights});
    }
    const std::vector<ScreenVertex>& screen = screen_;
    for (std::size_t i = 1; i + 1 < screen.size(); ++i) Rasterize(screen[0], screen[i], screen[i + 1], id);
  }

  void PrepareShading(std::size_t f, const Vec3& centroid) {
    const Triangle& t = mesh_.triangles[f];
    const Camera& cam = b_.camera_;
    if (options_.shading == Shading::kFlat) {
      Vec3 c = Illuminate(lighting_, options_.material, centroid, faceNormals_[f].normalized(), cam.ToViewer(centroid),
                          options_.twoSided);
      if (cueing_) c = ApplyDepthCue(lighting_.depthCue, c, cam.CameraDepth(centroid));
      flatColor_ = c;
      return;
    }
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh_.positions[t[k]];
      cornerDepth_[k] = cam.CameraDepth(p);
      if (options_.shading == Shading::kGouraud) {
        cornerColor_[k] = Illuminate(lighting_, options_.material, p, corners_[f][k], cam.ToViewer(p), options_.twoSided);
      }
    }
    cornerNormal_ = corners_[f];
  }

  // Colour of a fragment with weights `w` on the original triangle.
  Vec3 Shade(const Vec3& w) {
    if (!prepared_) {
      PrepareShading(face_, centroid_);
      prepared_ = true;
    }
    Vec3 c;
    if (shading_ == Shading::kFlat) return flatColor_;
    if (shading_ == Shading::kGouraud) {
      c = w[0] * cornerColor_[0] + w[1] * cornerColor_[1] + w[2] * cornerColor_[2];
    } else {
      const Triangle& t = *tri_;
      const Vec3 p = w[0] * mesh_.positions[t[0]] + w[1] * mesh_.positions[t[1]] + w[2] * mesh_.positions[t[2]];
      Vec3 n = w[0] * cornerNormal_[0] + w[1] * cornerNormal_[1] + w[2] * cornerNormal_[2];
      const double len = n.norm();
      n = len > 0 ? Vec3(n / len) : cornerNormal_[0];  // remark 7.20: renormalize
      c = Illuminate(lighting_, options_.material, p, n, b_.camera_.ToViewer(p), options_.twoSided);
    }
    if (cueing_) {
      const double depth = w[0] * cornerDepth_[0] + w[1] * cornerDepth_[1] + w[2] * cornerDepth_[2];
      c = ApplyDepthCue(lighting_.depthCue, c, depth);
    }
    return c;
  }

  // Edge functions in 1/256 pixel units, exact in 64-bit integers. A pixel centre exactly on an
  // edge belongs to the triangle for which the centre moved by (+e, +e^2) lies inside: a rule
  // that gives a shared edge (and a shared vertex) to exactly one triangle.
  void Rasterize(ScreenVertex a, ScreenVertex b, ScreenVertex c, std::uint32_t id) {
    std::int64_t area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area == 0) return;
    if (area < 0) {
      std::swap(b, c);
      area = -area;
    }
    const ScreenVertex* v[3] = {&a, &b, &c};
    // Edge k is opposite vertex k: from v[k+1] to v[k+2].
    std::int64_t dx[3], dy[3], bias[3];
    for (int k = 0; k < 3; ++k) {
      const ScreenVertex& p = *v[(k + 1) % 3];
      const ScreenVertex& q = *v[(k + 2) % 3];
      dx[k] = q.x - p.x;
      dy[k] = q.y - p.y;
      const bool includeEdge = dy[k] < 0 || (dy[k] == 0 && dx[k] > 0);
      bias[k] = includeEdge ? 0 : -1;
    }
    const std::int64_t minX = std::min({a.x, b.x, c.x}), maxX = std::max({a.x, b.x, c.x});
    const std::int64_t minY = std::min({a.y, b.y, c.y}), maxY = std::max({a.y, b.y, c.y});
    // Pixels whose centre i * 256 + 128 lies in [min, max].
    const auto firstPixel = [](std::int64_t lo) { return (lo - kHalf + kSub - 1) >> kSubBits; };
    const auto lastPixel = [](std::int64_t hi) { return (hi - kHalf) >> kSubBits; };
    const int x0 = static_cast<int>(std::max<std::int64_t>(firstPixel(minX), 0));
    const int x1 = static_cast<int>(std::min<std::int64_t>(lastPixel(maxX), b_.width_ - 1));
    const int y0 = static_cast<int>(std::max<std::int64_t>(firstPixel(minY), 0));
    const int y1 = static_cast<int>(std::min<std::int64_t>(lastPixel(maxY), b_.height_ - 1));
    if (x0 > x1 || y0 > y1) return;
    const double invArea = 1.0 / static_cast<double>(area);
    const std::int64_t px0 = std::int64_t(x0) * kSub + kHalf;
    for (int y = y0; y <= y1; ++y) {
      const std::int64_t py = std::int64_t(y) * kSub + kHalf;
      std::int64_t e[3];
      for (int k = 0; k < 3; ++k) {
        const ScreenVertex& p = *v[(k + 1) % 3];
        e[k] = dx[k] * (py - p.y) - dy[k] * (px0 - p.x);
      }
      for (int x = x0; x <= x1; ++x, e[0] -= dy[0] * kSub, e[1] -= dy[1] * kSub, e[2] -= dy[2] * kSub) {
        if (e[0] + bias[0] < 0 || e[1] + bias[1] < 0 || e[2] + bias[2] < 0) continue;
        const std::size_t index = b_.Index(x, y);
        if (!b_.fragments_.empty() && b_.fragments_[index] < 0xffff) ++b_.fragments_[index];
        const double l0 = e[0] * invArea, l1 = e[1] * invArea, l2 = e[2] * invArea;
        const double z = l0 * a.z + l1 * b.z + l2 * c.z;
        if (!(z < b_.depth_[index])) continue;
        if (transparent_) {
          if (shading_ == Shading::kNone) continue;
        } else {
          b_.depth_[index] = z;
          b_.ids_[index] = id;
          if (shading_ == Shading::kNone) continue;
        }
        // Perspective-correct weights: interpolate weights / w and 1 / w linearly in the image.
        const double w0 = l0 * a.invW, w1 = l1 * b.invW, w2 = l2 * c.invW;
        const Vec3 weights = (w0 * a.weights + w1 * b.weights + w2 * c.weights) / (w0 + w1 + w2);
        const Vec3 color = Shade(weights);
        Color& pixel = b_.image_.At(x, y);
        if (transparent_) {  // 7.5.3, interpolation
          const double t = options_.transparency;
          pixel = {float((1 - t) * color.x() + t * pixel.r), float((1 - t) * color.y() + t * pixel.g),
                   float((1 - t) * color.z() + t * pixel.b), pixel.a};
        } else {
          pixel = {float(color.x()), float(color.y()), float(color.z()), 1.0f};
        }
      }
    }
  }

  ZBuffer& b_;
  const Mesh& mesh_;
  const Lighting& lighting_;
  const RasterOptions& options_;
  Mat4 pixelFromClip_;
  std::vector<Vec4> clip_;
  std::vector<unsigned> codes_;
  std::vector<Vec3> faceNormals_;
  std::vector<std::array<Vec3, 3>> corners_;
  bool cueing_ = false;
  bool transparent_ = false;
  // The triangle being drawn.
  const Triangle* tri_ = nullptr;
  std::size_t face_ = 0;
  Vec3 centroid_;
  bool prepared_ = false;
  Shading shading_ = Shading::kNone;
  std::vector<ClipVertex> poly_;
  std::vector<ScreenVertex> screen_;
  Vec3 flatColor_;
  std::array<Vec3, 3> cornerColor_, cornerNormal_;
  std::array<double, 3> cornerDepth_ = {0, 0, 0};
};

ZBuffer::ZBuffer(const Camera& camera, const ZBufferOptions& options)
    : camera_(camera), options_(options), width_(camera.Width()), height_(camera.Height()) {
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  cameraFromPixel_ = (camera.PixelFromClip() * camera.ClipFromCamera()).InverseMatrix();
  pixelFromWorld_ = camera.PixelFromWorld().Matrix();
  cameraFromWorld_ = camera.CameraFromWorld().Matrix();
  depth_.assign(n, kInf);
  ids_.assign(n, kNoTriangle);
  if (options.countFragments) fragments_.assign(n, 0);
  if (options.keepColor) image_ = Image(width_, height_, options.background);
}

std::uint32_t ZBuffer::Draw(const Mesh& mesh, const Lighting& lighting, const RasterOptions& options) {
  mesh.CheckIndices("ZBuffer::Draw");
  if (!(options.transparency >= 0 && options.transparency <= 1))
    throw InvalidInput("ZBuffer::Draw: transparency must lie in [0, 1], got " + std::to_string(options.transparency));
  if (mesh.triangles.size() >= std::size_t(kNoTriangle) - nextId_) {
    throw InvalidInput("ZBuffer::Draw: more than 2^32 - 1 triangles in one buffer");
  }
  const std::uint32_t first = nextId_;
  ZBufferRasterizer(*this, mesh, lighting, options).Run(first);
  nextId_ += static_cast<std::uint32_t>(mesh.triangles.size());
  return first;
}

double ZBuffer::CameraDepth(int x, int y) const {
  const double z = Depth(x, y);
  if (!std::isfinite(z)) return kInf;
  const Vec4 p = cameraFromPixel_ * Vec4(x + 0.5, y + 0.5, z, 1.0);
  return -p.z() / p.w();
}

bool ZBuffer::Occluded(const Vec3& world, double tolerance) const {
  const Vec4 h = pixelFromWorld_ * world.homogeneous();
  if (!(h.w() > 0)) return false;  // behind the eye
  const Vec3 p = h.head<3>() / h.w();
  if (!p.allFinite()) return false;
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return false;
  const double depth = -(cameraFromWorld_.row(2).dot(world.homogeneous()));
  return CameraDepth(x, y) < depth - tolerance;
}

}  // namespace gestalt
