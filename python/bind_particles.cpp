// Bindings of kernel/procedural/particles.h and render/particle_render.h: particle systems.
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>

#include "io/png_writer.h"
#include "io/render_file.h"
#include "io/svg_writer.h"
#include "kernel/core/error.h"
#include "kernel/procedural/particle_collider.h"
#include "kernel/procedural/particle_geometry.h"
#include "kernel/procedural/particles.h"
#include "python/common.h"
#include "python/curve_arrays.h"
#include "render/color_model.h"
#include "render/framing.h"
#include "render/particle_render.h"

namespace gestalt::python {
namespace {

EmitterShape ShapeArg(const std::string& s) {
  if (s == "point") return EmitterShape::kPoint;
  if (s == "disc") return EmitterShape::kDisc;
  if (s == "box") return EmitterShape::kBox;
  if (s == "surface") return EmitterShape::kSurface;
  throw InvalidInput("ParticleEmitter: shape must be 'point', 'disc', 'box' or 'surface', not '" + s + "'");
}

const char* ShapeName(EmitterShape s) {
  switch (s) {
    case EmitterShape::kPoint: return "point";
    case EmitterShape::kDisc: return "disc";
    case EmitterShape::kBox: return "box";
    case EmitterShape::kSurface: return "surface";
  }
  return "point";
}

py::array_t<double> Column(const ParticleFrame& f, double (*get)(const Particle&)) {
  py::array_t<double> a(static_cast<py::ssize_t>(f.particles.size()));
  for (std::size_t i = 0; i < f.particles.size(); ++i) a.mutable_data()[i] = get(f.particles[i]);
  return a;
}

void BindEmitter(py::module_& m) {
  py::class_<ParticleEmitter>(m, "ParticleEmitter",
      "Where, when and how particles start (lecture 8.3.3). shape 'point' (at center), 'disc' (of radius\n"
      "about center, perpendicular to direction), 'box' (center +- half_extent) or 'surface' (uniform by\n"
      "area on the triangles of `surface`, directions about each face normal). rate particles per second\n"
      "over [start, stop), or `burst` particles at start. A child (parent = index of an earlier root\n"
      "emitter) gives `burst` particles where each parent particle dies, moving with it. Start velocity:\n"
      "speed (1 + speed_jitter r) on the cap of half-angle spread (radians) about direction, plus\n"
      "base_velocity; lifetime (1 + lifetime_jitter r) seconds; r in [-1, 1) from the seeded hash.")
      .def(py::init([](const std::string& shape, const Vec3Arg& center, double radius, const Vec3Arg& halfExtent,
                       std::optional<Mesh> surface, double rate, double start, double stop, int burst, int parent,
                       const Vec3Arg& direction, double spread, double speed, double speedJitter,
                       const Vec3Arg& baseVelocity, double lifetime, double lifetimeJitter) {
             ParticleEmitter e;
             e.shape = ShapeArg(shape);
             e.center = center;
             e.radius = radius;
             e.halfExtent = halfExtent;
             if (surface) e.surface = Checked(*surface, "ParticleEmitter");
             e.rate = rate;
             e.start = start;
             e.stop = stop;
             e.burst = burst;
             e.parent = parent;
             e.direction = direction;
             e.spread = spread;
             e.speed = speed;
             e.speedJitter = speedJitter;
             e.baseVelocity = baseVelocity;
             e.lifetime = lifetime;
             e.lifetimeJitter = lifetimeJitter;
             return e;
           }),
           py::kw_only(), py::arg("shape") = "point", py::arg("center") = Vec3Arg{Vec3::Zero()}, py::arg("radius") = 0.0,
           py::arg("half_extent") = Vec3Arg{Vec3::Zero()}, py::arg("surface") = py::none(), py::arg("rate") = 100.0,
           py::arg("start") = 0.0, py::arg("stop") = 1.0, py::arg("burst") = 0, py::arg("parent") = -1,
           py::arg("direction") = Vec3Arg{Vec3::UnitZ()}, py::arg("spread") = 0.0, py::arg("speed") = 1.0,
           py::arg("speed_jitter") = 0.0, py::arg("base_velocity") = Vec3Arg{Vec3::Zero()}, py::arg("lifetime") = 1.0,
           py::arg("lifetime_jitter") = 0.0, "An emitter; the ParticleSystem checks it (InvalidInput names the field).")
      .def_property_readonly("shape", [](const ParticleEmitter& e) { return std::string(ShapeName(e.shape)); },
                             "The emitter's shape name.")
      .def_readonly("rate", &ParticleEmitter::rate, "Particles per second.")
      .def_readonly("burst", &ParticleEmitter::burst, "Particles at start (or per parent particle).")
      .def_readonly("parent", &ParticleEmitter::parent, "The parent emitter's index, or -1.")
      .def_readonly("lifetime", &ParticleEmitter::lifetime, "Mean lifetime, seconds.");
}

void BindFrame(py::module_& m) {
  py::class_<ParticleFrame>(m, "ParticleFrame", "The particles alive at one time, ordered by emitter and index.")
      .def_readonly("time", &ParticleFrame::time, "The frame's time, seconds.")
      .def_readonly("steps", &ParticleFrame::steps, "RK4 steps taken to compute the frame.")
      .def("__len__", [](const ParticleFrame& f) { return f.particles.size(); })
      .def_property_readonly(
          "positions",
          [](const ParticleFrame& f) {
            std::vector<Vec3> v;
            for (const Particle& p : f.particles) v.push_back(p.state.position);
            return PointsToNumpy<3>(v);
          },
          "Positions, an (n, 3) array.")
      .def_property_readonly(
          "velocities",
          [](const ParticleFrame& f) {
            std::vector<Vec3> v;
            for (const Particle& p : f.particles) v.push_back(p.state.velocity);
            return PointsToNumpy<3>(v);
          },
          "Velocities, an (n, 3) array.")
      .def_property_readonly("ages", [](const ParticleFrame& f) { return Column(f, [](const Particle& p) { return p.age; }); },
                             "Seconds since each particle's birth, (n,).")
      .def_property_readonly("lifetimes",
                             [](const ParticleFrame& f) { return Column(f, [](const Particle& p) { return p.lifetime; }); },
                             "Each particle's lifetime, (n,).")
      .def_property_readonly(
          "emitters",
          [](const ParticleFrame& f) {
            std::vector<std::uint32_t> v;
            for (const Particle& p : f.particles) v.push_back(p.emitter);
            return v;
          },
          "Each particle's emitter index.")
      .def_property_readonly(
          "indices",
          [](const ParticleFrame& f) {
            std::vector<std::uint64_t> v;
            for (const Particle& p : f.particles) v.push_back(p.index);
            return v;
          },
          "Each particle's index within its emitter.")
      .def_property_readonly(
          "streaks",
          [](const ParticleFrame& f) {
            py::list out;
            for (const Particle& p : f.particles) out.append(PointsToNumpy<3>(p.streak));
            return out;
          },
          "Each particle's streak over the shutter, an (m, 3) array oldest first (empty without shutter).")
      .def("spheres", &ParticleSpheres, py::arg("radius"), py::arg("tolerance") = Tolerance{},
           "A sphere of `radius` per particle (a Tessellated; face_ids are the emitters).")
      .def("tubes", &ParticleTubes, py::arg("width"), py::arg("tolerance") = Tolerance{},
           "A tube of diameter `width` along every streak segment (a Tessellated).");
}

void BindSystem(py::module_& m) {
  py::class_<ParticleSystem>(m, "ParticleSystem",
      "A particle system (lecture 8.3.3): x' = v, v' = gravity - drag (v - wind(x)), wind(x) = wind +\n"
      "swirl e_z x (x - swirl_center), integrated by RK4 with the fixed step `step` from each particle's\n"
      "birth. Every start value is a hash of (seed, emitter, index): any frame is computed alone and is\n"
      "bitwise the same. colliders: meshes (a Solid's, a terrain's) the particles bounce off with\n"
      "restitution (normal velocity kept) and friction (tangential velocity lost); a particle that starts\n"
      "outside a closed collider never enters it.")
      .def(py::init([](const std::vector<ParticleEmitter>& emitters, const Vec3Arg& gravity, double drag,
                       const Vec3Arg& wind, double swirl, const Vec3Arg& swirlCenter, double step, double restitution,
                       double friction, std::uint64_t seed, const std::vector<Mesh>& colliders) {
             ParticleSystemOptions o;
             o.emitters = emitters;
             o.forces = {gravity, drag, wind, swirl, swirlCenter};
             o.step = step;
             o.restitution = restitution;
             o.friction = friction;
             o.seed = seed;
             std::vector<std::shared_ptr<const ParticleCollider>> c;
             for (const Mesh& mesh : colliders) c.push_back(std::make_shared<const ParticleCollider>(Checked(mesh, "ParticleSystem")));
             return ParticleSystem(std::move(o), std::move(c));
           }),
           py::arg("emitters"), py::kw_only(), py::arg("gravity") = Vec3Arg{Vec3(0, 0, -9.81)}, py::arg("drag") = 0.0,
           py::arg("wind") = Vec3Arg{Vec3::Zero()}, py::arg("swirl") = 0.0, py::arg("swirl_center") = Vec3Arg{Vec3::Zero()},
           py::arg("step") = 1.0 / 240.0, py::arg("restitution") = 0.5, py::arg("friction") = 0.0, py::arg("seed") = 0,
           py::arg("colliders") = std::vector<Mesh>{}, "A system; InvalidInput names a bad option.")
      .def_property_readonly("emitter_count", [](const ParticleSystem& s) { return s.Options().emitters.size(); },
                             "The number of emitters.")
      .def("count", &ParticleSystem::Count, py::arg("emitter"), "Particles the emitter gives over the whole run.")
      .def(
          "at",
          [](const ParticleSystem& s, std::size_t e, std::uint64_t k, double t) -> py::object {
            const auto st = s.At(e, k, t);
            if (!st) return py::none();
            return py::make_tuple(ToNumpy(st->position), ToNumpy(st->velocity));
          },
          py::arg("emitter"), py::arg("index"), py::arg("time"),
          "(position, velocity) of one particle at `time`, or None when it is not alive then.")
      .def(
          "frame",
          [](const ParticleSystem& s, double t, double shutter) {
            py::gil_scoped_release release;
            return s.Frame(t, shutter);
          },
          py::arg("time"), py::kw_only(), py::arg("shutter") = 0.0,
          "Every particle alive at `time` (a ParticleFrame); with shutter > 0 each with its streak over\n"
          "[time - shutter, time].");
}

void BindRenderParticles(py::module_& m) {
  m.def(
      "render_particles",
      [](const ParticleFrame& frame, const std::filesystem::path& path, std::pair<Vec3Arg, Vec3Arg> box,
         const std::string& view, std::pair<int, int> size, bool perspective, const std::vector<Mesh>& meshes,
         const std::vector<std::string>& ramp, double intensity, double dim) {
        BBox bounds;
        bounds.Add(box.first.v);
        bounds.Add(box.second.v);
        const Vec3 towardEye = ParseViewDirection(view);
        const Camera camera = FrameBox(bounds, towardEye, size.first, size.second, {.perspective = perspective});
        ParticleLook look;
        look.intensity = intensity;
        if (!ramp.empty()) {
          look.ramp.clear();
          for (const std::string& c : ramp) look.ramp.push_back(ParseColor(c));
        }
        std::vector<const Mesh*> objects;
        for (const Mesh& mesh : meshes) objects.push_back(&Checked(mesh, "render_particles"));
        RenderOptions ro;
        ro.towardEye = towardEye;
        const std::string p = path.string();
        const bool svg = p.size() >= 4 && p.compare(p.size() - 4, 4, ".svg") == 0;
        py::gil_scoped_release release;
        if (svg) {
          ro.style = RenderStyle::kHiddenLine;
          Drawing d = objects.empty() ? Drawing{size.first, size.second, {}, {}, {}} : RenderDrawing(objects, camera, ro);
          const Drawing particles = ParticleDrawing(frame, camera, look);
          const auto offset = static_cast<std::uint32_t>(d.objects.size());
          d.objects.insert(d.objects.end(), particles.objects.begin(), particles.objects.end());
          for (Polyline line : particles.lines) {
            line.object += offset;
            d.lines.push_back(std::move(line));
          }
          WriteSvg(p, d);
          return;
        }
        Image image(size.first, size.second, Color{0, 0, 0, 1});
        if (!objects.empty()) {
          ro.style = RenderStyle::kShaded;
          image = RenderImage(objects, camera, ro);
          for (int y = 0; y < image.Height(); ++y)
            for (int x = 0; x < image.Width(); ++x) {
              Color& c = image.At(x, y);
              c = {static_cast<float>(dim) * c.r, static_cast<float>(dim) * c.g, static_cast<float>(dim) * c.b, 1.0f};
            }
        }
        AccumulateParticles(image, frame, camera, look);
        WritePng(p, image);
      },
      py::arg("frame"), py::arg("path"), py::kw_only(), py::arg("box"), py::arg("view") = "iso",
      py::arg("size") = std::pair<int, int>(800, 600), py::arg("perspective") = false,
      py::arg("meshes") = std::vector<Mesh>{}, py::arg("ramp") = std::vector<std::string>{}, py::arg("intensity") = 0.6,
      py::arg("dim") = 0.3,
      "Draws a ParticleFrame to path (.svg or .png) through the camera framing box = (lo, hi) from `view`\n"
      "(as render). PNG: `meshes` shaded and dimmed by `dim`, then every streak (or point) adds its\n"
      "colour to the pixels it crosses (8.3.3), the colour going with age through `ramp` ('#rrggbb',\n"
      "'hsv(...)', ...; default white, orange, red, black). SVG: the meshes' visible edges and the\n"
      "streaks as lines.");
}

}  // namespace

void BindParticles(py::module_& m) {
  BindEmitter(m);
  BindFrame(m);
  BindSystem(m);
  BindRenderParticles(m);
}

}  // namespace gestalt::python
