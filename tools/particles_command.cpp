// gestalt particles: one frame of a particle system preset (lecture 8.3.3) as a picture or a mesh.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <string>

#include "io/mesh_io.h"
#include "io/png_writer.h"
#include "io/render_file.h"
#include "io/svg_writer.h"
#include "kernel/mesh/primitives.h"
#include "kernel/procedural/particle_collider.h"
#include "kernel/procedural/particle_geometry.h"
#include "kernel/procedural/particles.h"
#include "render/framing.h"
#include "render/particle_render.h"
#include "tools/commands.h"

namespace gestalt::tools {
namespace {

constexpr const char* kHelp =
    "usage: gestalt particles --preset fountain|firework -o OUT [--frame N] [--fps F] [--time T] [--shutter S]\n"
    "                         [--seed N] [--step H] [--size WxH] [--view DIR] [--perspective] [--radius R]\n"
    "                         [--tubes D] [--tolerance T]\n"
    "One frame of a particle system (each frame computed alone: the same frame is the same bitwise).\n"
    "  fountain  a jet from a disc on a pedestal, drag and a breeze, bouncing off the pedestal and the ground\n"
    "  firework  rockets launched 1.25 per second that burst into 250 stars each when they die\n"
    "Time T = N / F (default frame 0, 24 fps; --time overrides). Streaks cover the shutter S before T\n"
    "(default 1 / F fountain, 0.12 s firework). OUT .svg: the colliders' edges and the streaks; .png:\n"
    "the colliders shaded and dimmed, the streaks added into the pixels (8.3.3); a mesh file: a sphere\n"
    "of radius R (default: preset) per particle, or with --tubes D a tube of diameter D along each\n"
    "streak, at the chordal tolerance T (default R / 4). --view as gestalt render (default iso-like).\n"
    "Prints the time, the particles alive and the integration steps taken.\n";

struct Preset {
  ParticleSystemOptions options;
  std::vector<Mesh> colliders;
  BBox view;
  double shutter = 0.0;  // 0: one frame period
  double radius = 0.01;
  ParticleLook look;
  Vec3 towardEye = Vec3(1.0, -1.4, 0.6);
};

Mesh Quad(double half) {
  Mesh m;
  m.positions = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

Preset Fountain() {
  Preset p;
  ParticleEmitter jet;
  jet.shape = EmitterShape::kDisc;
  jet.center = {0.0, 0.0, 1.02};
  jet.radius = 0.02;
  jet.rate = 4000.0;
  jet.start = 0.0;
  jet.stop = 3600.0;
  jet.spread = 0.22;
  jet.speed = 4.0;
  jet.speedJitter = 0.05;
  jet.lifetime = 2.0;
  jet.lifetimeJitter = 0.15;
  p.options.emitters = {jet};
  p.options.forces.drag = 0.3;
  p.options.forces.wind = {0.4, 0.0, 0.0};
  p.options.restitution = 0.3;
  p.options.friction = 0.2;
  Mesh pedestal = Box({0.3, 0.3, 1.0});
  for (Vec3& v : pedestal.positions) v += Vec3(-0.15, -0.15, 0.0);
  p.colliders = {Quad(2.5), pedestal};
  p.view.Add(Vec3(-2.5, -2.5, 0.0));
  p.view.Add(Vec3(2.5, 2.5, 2.2));
  p.radius = 0.01;
  p.look.ramp = {{0.75f, 0.9f, 1.0f, 1}, {0.25f, 0.55f, 1.0f, 1}, {0.05f, 0.2f, 0.6f, 1}};
  p.look.intensity = 0.25;
  return p;
}

Preset Firework() {
  Preset p;
  ParticleEmitter rockets;
  rockets.rate = 1.25;
  rockets.start = 0.0;
  rockets.stop = 3600.0;
  rockets.spread = 0.2;
  rockets.speed = 30.0;
  rockets.speedJitter = 0.08;
  rockets.lifetime = 1.7;
  rockets.lifetimeJitter = 0.15;
  ParticleEmitter stars;
  stars.parent = 0;
  stars.burst = 250;
  stars.spread = std::numbers::pi;
  stars.speed = 8.0;
  stars.speedJitter = 0.15;
  stars.lifetime = 1.6;
  stars.lifetimeJitter = 0.35;
  p.options.emitters = {rockets, stars};
  p.options.forces.drag = 0.4;
  p.view.Add(Vec3(-15.0, -15.0, 0.0));
  p.view.Add(Vec3(15.0, 15.0, 40.0));
  p.shutter = 0.12;
  p.radius = 0.08;
  p.look.intensity = 0.9;
  p.towardEye = Vec3(0.0, -1.0, 0.05);
  return p;
}

Preset PresetNamed(const std::string& name) {
  if (name == "fountain") return Fountain();
  if (name == "firework") return Firework();
  throw UsageError("--preset needs fountain or firework, got '" + name + "'");
}

std::string Extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? std::string() : path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void ParseSize(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  char* end = nullptr;
  if (x != std::string::npos) {
    width = static_cast<int>(std::strtol(text.c_str(), &end, 10));
    if (end == text.c_str() + x) height = static_cast<int>(std::strtol(text.c_str() + x + 1, &end, 10));
  }
  if (x == std::string::npos || *end != '\0' || width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw UsageError("--size needs WxH (positive, at most 16384), got '" + text + "'");
  }
}

}  // namespace

int Particles(const Args& args) {
  if (WantsHelp(args, kHelp)) return 0;
  const Parsed p = Parse(args, {"--perspective"}, {"-o", "--preset", "--frame", "--fps", "--time", "--shutter", "--seed",
                                                  "--step", "--size", "--view", "--radius", "--tubes", "--tolerance"});
  if (!p.Has("-o")) throw UsageError("expected -o OUT (.svg, .png or a mesh file)");
  if (!p.positional.empty()) throw UsageError("unexpected argument '" + p.positional.front() + "'");
  if (!p.Has("--preset")) throw UsageError("expected --preset fountain|firework");
  Preset preset = PresetNamed(p.Value("--preset"));
  const double fps = p.Number("--fps", 24.0);
  if (!(fps > 0.0)) throw UsageError("--fps needs a positive number");
  const double frameNumber = p.Number("--frame", 0.0);
  if (frameNumber != static_cast<double>(static_cast<long long>(frameNumber)) || frameNumber < 0) {
    throw UsageError("--frame needs a whole number >= 0");
  }
  const double t = p.Has("--time") ? p.Number("--time", 0.0) : frameNumber / fps;
  const double shutter = p.Number("--shutter", preset.shutter > 0.0 ? preset.shutter : 1.0 / fps);
  if (p.Has("--seed")) {
    const std::string text = p.Value("--seed");
    char* end = nullptr;
    preset.options.seed = std::strtoull(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || text[0] == '-') throw UsageError("--seed needs a whole number, got '" + text + "'");
  }
  if (p.Has("--step")) preset.options.step = p.Number("--step", preset.options.step);
  std::vector<std::shared_ptr<const ParticleCollider>> colliders;
  for (const Mesh& m : preset.colliders) colliders.push_back(std::make_shared<const ParticleCollider>(m));
  const ParticleSystem system(preset.options, colliders);
  const ParticleFrame frame = system.Frame(t, shutter);

  const std::string out = p.Value("-o");
  const std::string ext = Extension(out);
  if (ext == "svg" || ext == "png") {
    int width = 800, height = 600;
    if (p.Has("--size")) ParseSize(p.Value("--size"), width, height);
    const Vec3 towardEye = p.Has("--view") ? ParseViewDirection(p.Value("--view")) : preset.towardEye.normalized();
    const Camera camera = FrameBox(preset.view, towardEye, width, height, {.perspective = p.Has("--perspective")});
    std::vector<const Mesh*> objects;
    for (const Mesh& m : preset.colliders) objects.push_back(&m);
    RenderOptions ro;
    ro.towardEye = towardEye;
    if (ext == "svg") {
      ro.style = RenderStyle::kHiddenLine;
      Drawing d = objects.empty() ? Drawing{width, height, {}, {}, {}} : RenderDrawing(objects, camera, ro);
      const Drawing particles = ParticleDrawing(frame, camera, preset.look);
      const auto offset = static_cast<std::uint32_t>(d.objects.size());
      for (const std::string& name : particles.objects) d.objects.push_back(name);
      for (Polyline line : particles.lines) {
        line.object += offset;
        d.lines.push_back(std::move(line));
      }
      SvgOptions so;
      so.visibleWidth = 0.6;
      WriteSvg(out, d, so);
    } else {
      ro.style = RenderStyle::kShaded;
      Image image(width, height, Color{0, 0, 0, 1});
      if (!objects.empty()) {
        image = RenderImage(objects, camera, ro);
        for (int y = 0; y < height; ++y)
          for (int x = 0; x < width; ++x) {
            Color& c = image.At(x, y);
            c = {0.3f * c.r, 0.3f * c.g, 0.3f * c.b, 1.0f};
          }
      }
      AccumulateParticles(image, frame, camera, preset.look);
      WritePng(out, image);
    }
  } else {
    const double radius = p.Number("--radius", preset.radius);
    const Tessellated mesh = p.Has("--tubes")
                                 ? ParticleTubes(frame, p.Number("--tubes", 0.0), Tolerance::Chordal(p.Number("--tolerance", p.Number("--tubes", 0.0) / 4)))
                                 : ParticleSpheres(frame, radius, Tolerance::Chordal(p.Number("--tolerance", radius / 4)));
    if (mesh.mesh.triangles.empty()) throw UsageError("no particles (or no streaks) at time " + std::to_string(t) + ": nothing to write");
    WriteMesh(mesh.mesh, out);
  }
  std::printf("particles: t %.6g s, alive %zu, steps %llu\n", t, frame.particles.size(),
              static_cast<unsigned long long>(frame.steps));
  return 0;
}

}  // namespace gestalt::tools
