// CSG benchmark: the cases through both boolean engines in one run (fast, exact, their
// ratio, triangles, the fast result's volume against the exact one's), optionally side by side
// with OpenSCAD 2021.01 on the same parts (its CGAL Nef backend; wall time of `openscad -o x.stl`).
// Run: build/bench/bench_csg [--engine fast|exact|both] [--openscad] [--level4] [--1000]
//        [--10000] [--only SUBSTRING] [--repeat N]
// (--only: the cases whose name contains SUBSTRING; --repeat: best of N runs of each case,
// for noisy machines; --in-process: no child process per case, for callgrind; peak memory is
// then that of the whole run; --10000: the union of 10,000 cubes)
// Times are for the booleans and the exit to a double Mesh (Solid::ToMesh: rounding, checked
// and repaired to a valid solid); the operands are made and checked as Solids beforehand.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "kernel/csg/csg_tree.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

using namespace gestalt;

namespace {

// CPU time (user + system, all threads) of this process so far.
double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double Seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs argv, waits for it; returns the exit status and sets the peak resident set (MB) of the
// process and the descendants it waited for.
int RunAndWait(const std::vector<std::string>& args, double& peakMb) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  peakMb = usage.ru_maxrss / 1024.0;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// Wall time of openscad on `scad`, or a negative value when it failed or timed out.
double OpenScadSeconds(const std::string& name, const std::string& scad, int timeoutSeconds, double& peakMb) {
  const std::string path = "/tmp/gestalt_csg_bench_" + name;
  std::ofstream(path + ".scad") << scad;
  int rc = 0;
  const double t = Seconds([&] {
    rc = RunAndWait({"timeout", std::to_string(timeoutSeconds), "openscad", "-q", "-o", path + ".stl", path + ".scad"}, peakMb);
  });
  return rc == 0 ? t : -t;
}

struct Row {
  std::string name;
  double seconds = 0;
  double cpu = 0;  // CPU seconds of the best run (all threads): steadier than wall time under load
  std::size_t triangles = 0;
  bool valid = false;
  double volume = 0;
  double peakMb = 0;
  double openscad = 0;  // 0: not run; negative: failed or timed out after -openscad s
  double openscadPeakMb = 0;
};

void Print(const Row& fast, const Row& exact, bool haveFast, bool haveExact) {
  const Row& r = haveFast ? fast : exact;
  char os[96] = "-";
  if (r.openscad > 0)
    std::snprintf(os, sizeof os, "%8.2f s %6.0f MB %6.0fx", r.openscad, r.openscadPeakMb, r.openscad / r.seconds);
  if (r.openscad < 0) std::snprintf(os, sizeof os, "  > %.0f s (timeout), > %.0fx", -r.openscad, -r.openscad / r.seconds);
  char f[80] = "-", e[80] = "-", ratio[48] = "-", dv[48] = "-";
  if (haveFast)
    std::snprintf(f, sizeof f, "%8.3f s %7.3f s %8zu %5.0f MB %-3s", fast.seconds, fast.cpu, fast.triangles, fast.peakMb,
                  fast.valid ? "yes" : "NO");
  if (haveExact)
    std::snprintf(e, sizeof e, "%8.3f s %7.3f s %8zu %5.0f MB %-3s", exact.seconds, exact.cpu, exact.triangles, exact.peakMb,
                  exact.valid ? "yes" : "NO");
  if (haveFast && haveExact) {
    std::snprintf(ratio, sizeof ratio, "%6.1fx", exact.seconds / fast.seconds);
    std::snprintf(dv, sizeof dv, "%9.1e", exact.volume != 0 ? std::abs(fast.volume - exact.volume) / std::abs(exact.volume)
                                                           : std::abs(fast.volume));
  }
  std::printf("| %-34s | %s | %s | %s | %s | %s\n", r.name.c_str(), f, e, ratio, dv, os);
  std::fflush(stdout);
}

int gRepeat = 1;

// `make` builds the tree (cheap); a fresh one for each run, as Evaluate memoizes in the nodes.
Row Measure(const std::string& name, const std::function<CsgTree()>& make, BooleanEngine engine) {
  Row r{name};
  Solid s;
  for (int i = 0; i < gRepeat; ++i) {
    const CsgTree t = make();
    const double cpu0 = CpuSeconds();
    const double sec = Seconds([&] {
      s = t.Evaluate({.engine = engine});
      (void)s.ToMesh();
    });
    const double cpu = CpuSeconds() - cpu0;
    if (i == 0 || sec < r.seconds) r.seconds = sec;
    if (i == 0 || cpu < r.cpu) r.cpu = cpu;
  }
  r.triangles = s.TriangleCount();
  r.valid = Validate(s.ToMesh()).ValidSolid();
  r.volume = s.Volume();
  return r;
}

// Measure in a child process, so that the peak resident set is this case's alone.
Row MeasureInChild(const std::string& name, const std::function<CsgTree()>& make, BooleanEngine engine) {
  int fd[2];
  if (pipe(fd) != 0) return Measure(name, make, engine);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const Row r = Measure(name, make, engine);
    const double out[5] = {r.seconds, double(r.triangles), r.valid ? 1.0 : 0.0, r.cpu, r.volume};
    const ssize_t n = write(fd[1], out, sizeof out);
    _exit(n == ssize_t(sizeof out) ? 0 : 1);
  }
  close(fd[1]);
  double in[5] = {0, 0, 0, 0, 0};
  const ssize_t n = read(fd[0], in, sizeof in);
  close(fd[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Row r{name};
  if (n == ssize_t(sizeof in)) {
    r.seconds = in[0];
    r.triangles = std::size_t(in[1]);
    r.valid = in[2] != 0;
    r.cpu = in[3];
    r.volume = in[4];
  }
  r.peakMb = usage.ru_maxrss / 1024.0;
  return r;
}

// Calls bar(x, y, cell) for every z-bar of the Menger sponge of `level` (side 3^level): the
// square [x, x + cell] x [y, y + cell]; the same bars turned along x and y complete the cutters.
template <typename Bar>
void ForEachSpongeBar(int level, Bar&& bar) {
  const double side = std::pow(3.0, level);
  for (int k = 1; k <= level; ++k) {
    const double cell = side / std::pow(3.0, k);
    const int n = static_cast<int>(std::pow(3.0, k - 1));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        bool inHole = false;
        for (int a = i, b = j; a > 0 || b > 0; a /= 3, b /= 3)
          if (a % 3 == 1 && b % 3 == 1) inHole = true;
        if (!inHole) bar((3 * i + 1) * cell, (3 * j + 1) * cell, cell);
      }
  }
}

CsgTree Sponge(int level) {
  const double side = std::pow(3.0, level);
  std::vector<CsgTree> bars;
  ForEachSpongeBar(level, [&](double x, double y, double cell) {
    const Solid z(Box({cell, cell, side + 2}).Transformed(Transform::Translate({x, y, -1})));
    bars.push_back(CsgTree::Leaf(z));
    bars.push_back(CsgTree::Leaf(z, Transform::RotateDegrees(90, {1, 0, 0}) * Transform::Translate({0, 0, -side})));
    bars.push_back(CsgTree::Leaf(z, Transform::RotateDegrees(-90, {0, 1, 0}) * Transform::Translate({0, 0, -side})));
  });
  return CsgTree::Difference(CsgTree::Leaf(Solid(Box(Vec3::Constant(side)))), std::move(bars));
}

// The same bars in OpenSCAD.
std::string SpongeScadBars(int level) {
  const double side = std::pow(3.0, level);
  std::string out;
  char buf[256];
  ForEachSpongeBar(level, [&](double x, double y, double cell) {
    std::snprintf(buf, sizeof buf, "translate([%.17g,%.17g,-1])cube([%.17g,%.17g,%.17g]);", x, y, cell, cell, side + 2);
    const std::string bar = buf;
    out += bar;
    std::snprintf(buf, sizeof buf, "rotate([90,0,0])translate([0,0,%.17g])", -side);
    out += buf + bar;
    std::snprintf(buf, sizeof buf, "rotate([0,-90,0])translate([0,0,%.17g])", -side);
    out += buf + bar;
  });
  return out;
}

// The cases: name, the tree (built fresh per run), and the same part as OpenSCAD source.
struct Case {
  std::string name;
  std::function<CsgTree()> make;
  std::string scad;  // empty: not run with OpenSCAD (it would not finish in the time limit)
};

std::vector<Case> Cases(bool level4, bool thousand, bool tenThousand) {
  std::vector<Case> cases;
  {
    // A - A with A = cube(10) + sphere(6.5), $fn = 32, the two A's built apart (regularized: empty).
    const Solid cube(Box(Vec3::Constant(10.0)));
    const Solid sphere(OpenScadSphere(6.5, {.fn = 32}));
    cases.push_back({"A - A, A = cube(10) + sphere(6.5)",
                     [=] {
                       const CsgTree a = CsgTree::Union({CsgTree::Leaf(cube), CsgTree::Leaf(sphere)});
                       const CsgTree b = CsgTree::Union({CsgTree::Leaf(Solid(Box(Vec3::Constant(10.0)))),
                                                         CsgTree::Leaf(Solid(OpenScadSphere(6.5, {.fn = 32})))});
                       return CsgTree::Difference(a, {b});
                     },
                     "$fn=32;\ndifference(){union(){cube(10);sphere(6.5);}union(){cube(10);sphere(6.5);}}\n"});
    cases.push_back({"cube(10) - cube(10) moved by 1e-9",
                     [=] { return CsgTree::Difference(CsgTree::Leaf(cube), {CsgTree::Leaf(cube, Transform::Translate(Vec3::Constant(1e-9)))}); },
                     "difference(){cube(10);translate([1e-9,1e-9,1e-9])cube(10);}\n"});
  }
  for (int fn : {32, 64, 128}) {
    const Solid sphere(OpenScadSphere(1.0, {.fn = double(fn)}));
    const Solid cyl(OpenScadCylinder(3.0, 0.5, 0.5, true, {.fn = double(fn)}));
    cases.push_back({"sphere - 3 cylinders, $fn=" + std::to_string(fn),
                     [=] {
                       return CsgTree::Difference(CsgTree::Leaf(sphere),
                                                  {CsgTree::Leaf(cyl), CsgTree::Leaf(cyl, Transform::RotateDegrees(90, {1, 0, 0})),
                                                   CsgTree::Leaf(cyl, Transform::RotateDegrees(90, {0, 1, 0}))});
                     },
                     "$fn=" + std::to_string(fn) +
                         ";\ndifference(){sphere(1);cylinder(h=3,r=0.5,center=true);rotate([90,0,0])cylinder(h=3,r=0.5,center=true);"
                         "rotate([0,90,0])cylinder(h=3,r=0.5,center=true);}\n"});
  }
  std::vector<std::pair<int, int>> grids = {{3, 16}, {3, 32}, {5, 16}, {5, 32}};
  if (thousand) grids.push_back({10, 16});
  for (auto [n, fn] : grids) {
    const Solid sphere(OpenScadSphere(1.0, {.fn = double(fn)}));
    cases.push_back({"union of " + std::to_string(n * n * n) + " spheres, $fn=" + std::to_string(fn),
                     [=] {
                       std::vector<CsgTree> leaves;
                       for (int i = 0; i < n; ++i)
                         for (int j = 0; j < n; ++j)
                           for (int k = 0; k < n; ++k)
                             leaves.push_back(CsgTree::Leaf(sphere, Transform::Translate({1.5 * i, 1.5 * j, 1.5 * k})));
                       return CsgTree::Union(leaves);
                     },
                     "$fn=" + std::to_string(fn) + ";\nfor(i=[0:" + std::to_string(n - 1) + "],j=[0:" + std::to_string(n - 1) +
                         "],k=[0:" + std::to_string(n - 1) + "]) translate(1.5*[i,j,k]) sphere(1);\n"});
  }
  {
    // A 48-tooth gear: a disk with teeth (boxes around the rim), minus an axle hole and six
    // lightening holes.
    const Solid disk(OpenScadCylinder(2.0, 10.0, 10.0, false, {.fn = 96}));
    const Solid tooth(Box({1.5, 0.8, 2.0}).Transformed(Transform::Translate({9.5, -0.4, 0})));
    const Solid axle(OpenScadCylinder(6.0, 2.0, 2.0, true, {.fn = 32}));
    const Solid hole(OpenScadCylinder(6.0, 1.0, 1.0, true, {.fn = 32}));
    cases.push_back({"gear, 48 teeth, 7 holes",
                     [=] {
                       std::vector<CsgTree> body = {CsgTree::Leaf(disk)};
                       for (int i = 0; i < 48; ++i) body.push_back(CsgTree::Leaf(tooth, Transform::RotateDegrees(7.5 * i, {0, 0, 1})));
                       std::vector<CsgTree> holes = {CsgTree::Leaf(axle)};
                       for (int i = 0; i < 6; ++i)
                         holes.push_back(CsgTree::Leaf(hole, Transform::RotateDegrees(60.0 * i, {0, 0, 1}) * Transform::Translate({6, 0, 0})));
                       return CsgTree::Difference(CsgTree::Union(body), holes);
                     },
                     "difference(){union(){cylinder(h=2,r=10,$fn=96);for(i=[0:47])rotate([0,0,7.5*i])translate([9.5,-0.4,0])"
                     "cube([1.5,0.8,2]);}cylinder(h=6,r=2,center=true,$fn=32);for(i=[0:5])rotate([0,0,60*i])translate([6,0,0])"
                     "cylinder(h=6,r=1,center=true,$fn=32);}\n"});
  }
  {
    // A chain of 300 random boolean steps on boxes and spheres (fixed seed): each step unites,
    // subtracts or intersects a random operand near the part.
    const Solid sphere(OpenScadSphere(1.0, {.fn = 24}));
    const Solid box(Box(Vec3::Constant(1.0), true));
    cases.push_back({"chain of 300 random steps",
                     [=] {
                       std::uint64_t state = 12345;
                       auto next = [&state] {
                         state = state * 6364136223846793005ull + 1442695040888963407ull;
                         return double(state >> 11) / double(1ull << 53);
                       };
                       CsgTree part = CsgTree::Leaf(Solid(Box(Vec3::Constant(4.0), true)));
                       for (int i = 0; i < 300; ++i) {
                         const Vec3 at(4 * next() - 2, 4 * next() - 2, 4 * next() - 2);
                         const double size = 0.3 + 0.7 * next();
                         const Transform t = Transform::Translate(at) * Transform::RotateDegrees(360 * next(), Vec3(next(), next(), next() + 0.1)) *
                                             Transform::Scale(Vec3::Constant(size));
                         const CsgTree op = CsgTree::Leaf(next() < 0.5 ? sphere : box, t);
                         const double k = next();
                         part = k < 0.5 ? CsgTree::Union({part, op}) : k < 0.9 ? CsgTree::Difference(part, {op}) : CsgTree::Union({part, op});
                       }
                       return part;
                     },
                     ""});
  }
  if (tenThousand) {
    const Solid cube(Box(Vec3::Constant(1.0)));
    cases.push_back({"union of 10,000 cubes",
                     [=] {
                       std::vector<CsgTree> leaves;
                       for (int i = 0; i < 100; ++i)
                         for (int j = 0; j < 100; ++j)
                           leaves.push_back(CsgTree::Leaf(cube, Transform::Translate({0.75 * i, 0.75 * j, 0.1 * ((i * 7 + j * 3) % 5)})));
                       return CsgTree::Union(leaves);
                     },
                     "for(i=[0:99],j=[0:99]) translate([0.75*i,0.75*j,0.1*((i*7+j*3)%5)]) cube(1);\n"});
  }
  for (int level = 3; level <= (level4 ? 4 : 3); ++level)
    cases.push_back({"Menger sponge, level " + std::to_string(level), [=] { return Sponge(level); },
                     "difference(){cube(" + std::to_string(int(std::pow(3, level))) + ");" + SpongeScadBars(level) + "}\n"});
  return cases;
}

}  // namespace

int main(int argc, char** argv) {
  bool withOpenScad = false, level4 = false, thousand = false, tenThousand = false;
  bool runFast = true, runExact = true;
  std::string only;
  int openscadTimeout = 120;
  bool inProcess = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--openscad")) withOpenScad = true;
    if (!std::strcmp(argv[i], "--level4")) level4 = true;
    if (!std::strcmp(argv[i], "--1000")) thousand = true;
    if (!std::strcmp(argv[i], "--10000")) tenThousand = true;
    if (!std::strcmp(argv[i], "--engine") && i + 1 < argc) {
      const std::string e = argv[++i];
      runFast = e != "exact";
      runExact = e != "fast";
    }
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    if (!std::strcmp(argv[i], "--in-process")) inProcess = true;
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) gRepeat = std::max(1, std::atoi(argv[++i]));
    if (!std::strcmp(argv[i], "--openscad-timeout") && i + 1 < argc) openscadTimeout = std::atoi(argv[++i]);
  }
  std::printf("| %-34s | %-40s | %-40s | %-7s | %-9s | %s\n", "case", "fast: wall, CPU, triangles, peak, valid",
              "exact: wall, CPU, triangles, peak, valid", "speedup", "vol diff", "openscad 2021.01: time, peak, ratio");
  std::printf("|%s|%s|%s|%s|%s|%s\n", std::string(36, '-').c_str(), std::string(42, '-').c_str(), std::string(42, '-').c_str(),
              std::string(9, '-').c_str(), std::string(11, '-').c_str(), std::string(38, '-').c_str());
  for (const Case& c : Cases(level4, thousand, tenThousand)) {
    if (!only.empty() && c.name.find(only) == std::string::npos) continue;
    auto run = [&](BooleanEngine e) { return inProcess ? Measure(c.name, c.make, e) : MeasureInChild(c.name, c.make, e); };
    Row fast, exact;
    if (runFast) fast = run(BooleanEngine::kFast);
    if (runExact) exact = run(BooleanEngine::kExact);
    Row& r = runFast ? fast : exact;
    if (withOpenScad && !c.scad.empty()) {
      const std::string key = std::to_string(std::hash<std::string>{}(c.name));
      r.openscad = OpenScadSeconds(key, c.scad, openscadTimeout, r.openscadPeakMb);
    }
    Print(fast, exact, runFast, runExact);
  }
  return 0;
}
