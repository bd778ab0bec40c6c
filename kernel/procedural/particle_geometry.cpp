#include "kernel/procedural/particle_geometry.h"

#include <cmath>

#include "kernel/core/error.h"
#include "kernel/procedural/turtle.h"

namespace gestalt {

Tessellated ParticleSpheres(const ParticleFrame& frame, double radius, const Tolerance& tol) {
  if (!(radius > 0.0) || !std::isfinite(radius)) throw InvalidInput("ParticleSpheres: radius must be positive and finite");
  const Tessellated sphere = Sphere(radius, tol);
  if (frame.particles.size() > kMaxPrimitiveTriangles / sphere.mesh.TriangleCount()) {
    throw InvalidInput("ParticleSpheres: " + std::to_string(frame.particles.size()) + " spheres of " +
                       std::to_string(sphere.mesh.TriangleCount()) + " triangles exceed the primitive limit");
  }
  Tessellated out;
  out.chordalError = sphere.chordalError;
  out.angleError = sphere.angleError;
  const std::size_t nv = sphere.mesh.VertexCount(), nt = sphere.mesh.TriangleCount();
  out.mesh.positions.reserve(nv * frame.particles.size());
  out.mesh.triangles.reserve(nt * frame.particles.size());
  out.mesh.faceIds.reserve(nt * frame.particles.size());
  for (const Particle& p : frame.particles) {
    const auto base = static_cast<std::uint32_t>(out.mesh.positions.size());
    for (const Vec3& v : sphere.mesh.positions) out.mesh.positions.push_back(v + p.state.position);
    for (const auto& t : sphere.mesh.triangles) out.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    out.mesh.faceIds.insert(out.mesh.faceIds.end(), nt, p.emitter);
  }
  return out;
}

Tessellated ParticleTubes(const ParticleFrame& frame, double width, const Tolerance& tol) {
  if (!(width > 0.0) || !std::isfinite(width)) throw InvalidInput("ParticleTubes: width must be positive and finite");
  TurtlePath path;
  for (const Particle& p : frame.particles) {
    for (std::size_t i = 1; i < p.streak.size(); ++i) {
      const Vec3 d = p.streak[i] - p.streak[i - 1];
      if (!(d.norm() > 0.0)) continue;
      // The ring plane: any two unit vectors perpendicular to the segment.
      const Vec3 h = d.normalized();
      const Vec3 other = std::abs(h.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
      const Vec3 left = other.cross(h).normalized();
      path.segments.push_back({p.streak[i - 1], p.streak[i], left, h.cross(left), width, 0});
    }
  }
  if (path.segments.empty()) return {};
  return TurtleTubes(path, tol);
}

}  // namespace gestalt
