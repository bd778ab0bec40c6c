// CSG benchmark: the cases, time and triangles out, optionally side by side with
// OpenSCAD 2021.01 on the same parts (its CGAL Nef backend; wall time of `openscad -o x.stl`).
// Run: build/bench/bench_csg [--openscad] [--level4] [--1000]
// Times are for the booleans and the exit to a double Mesh (Solid::ToMesh: rounding, checked
// and repaired to a valid solid); the operands are made and checked as Solids beforehand.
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

double Seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Wall time of openscad on `scad`, or a negative value when it failed or timed out.
double OpenScadSeconds(const std::string& name, const std::string& scad, int timeoutSeconds) {
  const std::string path = "/tmp/gestalt_csg_bench_" + name;
  std::ofstream(path + ".scad") << scad;
  const std::string cmd = "timeout " + std::to_string(timeoutSeconds) + " openscad -q -o " + path + ".stl " + path +
                          ".scad > /dev/null 2>&1";
  int rc = 0;
  const double t = Seconds([&] { rc = std::system(cmd.c_str()); });
  return rc == 0 ? t : -t;
}

struct Row {
  std::string name;
  double seconds = 0;
  std::size_t triangles = 0;
  bool valid = false;
  double openscad = 0;  // 0: not run; negative: failed or timed out after -openscad s
};

void Print(const Row& r) {
  char os[64] = "-";
  if (r.openscad > 0) std::snprintf(os, sizeof os, "%9.2f s  %7.0fx", r.openscad, r.openscad / r.seconds);
  if (r.openscad < 0) std::snprintf(os, sizeof os, "  > %.0f s (timeout)", -r.openscad);
  std::printf("| %-34s | %9.3f s | %9zu | %-5s | %s\n", r.name.c_str(), r.seconds, r.triangles, r.valid ? "yes" : "NO", os);
  std::fflush(stdout);
}

Row Measure(const std::string& name, const CsgTree& tree) {
  Row r{name};
  Solid s;
  r.seconds = Seconds([&] {
    s = tree.Evaluate();
    (void)s.ToMesh();
  });
  r.triangles = s.TriangleCount();
  r.valid = Validate(s.ToMesh()).ValidSolid();
  return r;
}

CsgTree Sponge(int level) {
  const double side = std::pow(3.0, level);
  std::vector<CsgTree> bars;
  for (int k = 1; k <= level; ++k) {
    const double cell = side / std::pow(3.0, k);
    const int n = static_cast<int>(std::pow(3.0, k - 1));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        bool inHole = false;
        for (int a = i, b = j; a > 0 || b > 0; a /= 3, b /= 3)
          if (a % 3 == 1 && b % 3 == 1) inHole = true;
        if (inHole) continue;
        const Solid z(Box({cell, cell, side + 2}).Transformed(Transform::Translate({(3 * i + 1) * cell, (3 * j + 1) * cell, -1})));
        bars.push_back(CsgTree::Leaf(z));
        bars.push_back(CsgTree::Leaf(z, Transform::RotateDegrees(90, {1, 0, 0}) * Transform::Translate({0, 0, -side})));
        bars.push_back(CsgTree::Leaf(z, Transform::RotateDegrees(-90, {0, 1, 0}) * Transform::Translate({0, 0, -side})));
      }
  }
  return CsgTree::Difference(CsgTree::Leaf(Solid(Box(Vec3::Constant(side)))), std::move(bars));
}

}  // namespace

int main(int argc, char** argv) {
  bool withOpenScad = false, level4 = false, thousand = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--openscad")) withOpenScad = true;
    if (!std::strcmp(argv[i], "--level4")) level4 = true;
    if (!std::strcmp(argv[i], "--1000")) thousand = true;
  }
  std::printf("| %-34s | %11s | %9s | %-5s | %s\n", "case", "gestalt", "triangles", "valid", "openscad 2021.01, ratio");
  std::printf("|%s|%s|%s|%s|%s\n", std::string(36, '-').c_str(), std::string(13, '-').c_str(), std::string(11, '-').c_str(),
              std::string(7, '-').c_str(), std::string(24, '-').c_str());

  for (int fn : {32, 64, 128}) {
    const Solid sphere(OpenScadSphere(1.0, {.fn = double(fn)}));
    const Solid cyl(OpenScadCylinder(3.0, 0.5, 0.5, true, {.fn = double(fn)}));
    const CsgTree t = CsgTree::Difference(CsgTree::Leaf(sphere), {CsgTree::Leaf(cyl),
                                                                 CsgTree::Leaf(cyl, Transform::RotateDegrees(90, {1, 0, 0})),
                                                                 CsgTree::Leaf(cyl, Transform::RotateDegrees(90, {0, 1, 0}))});
    Row r = Measure("sphere - 3 cylinders, $fn=" + std::to_string(fn), t);
    if (withOpenScad) {
      const std::string scad = "$fn=" + std::to_string(fn) +
                               ";\ndifference(){sphere(1);cylinder(h=3,r=0.5,center=true);rotate([90,0,0])cylinder(h=3,r=0.5,center=true);"
                               "rotate([0,90,0])cylinder(h=3,r=0.5,center=true);}\n";
      r.openscad = OpenScadSeconds("cyl" + std::to_string(fn), scad, 120);
    }
    Print(r);
  }

  std::vector<std::pair<int, int>> grids = {{3, 16}, {3, 32}, {5, 16}, {5, 32}};
  if (thousand) grids.push_back({10, 16});
  for (auto [n, fn] : grids) {
    const Solid sphere(OpenScadSphere(1.0, {.fn = double(fn)}));
    std::vector<CsgTree> leaves;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) leaves.push_back(CsgTree::Leaf(sphere, Transform::Translate({1.5 * i, 1.5 * j, 1.5 * k})));
    Row r = Measure("union of " + std::to_string(n * n * n) + " spheres, $fn=" + std::to_string(fn), CsgTree::Union(leaves));
    if (withOpenScad && n * n * n * fn <= 27 * 32) {
      const std::string scad = "$fn=" + std::to_string(fn) + ";\nfor(i=[0:" + std::to_string(n - 1) + "],j=[0:" +
                               std::to_string(n - 1) + "],k=[0:" + std::to_string(n - 1) +
                               "]) translate(1.5*[i,j,k]) sphere(1);\n";
      r.openscad = OpenScadSeconds("spheres" + std::to_string(n) + "_" + std::to_string(fn), scad, 120);
    }
    Print(r);
  }

  for (int level = 3; level <= (level4 ? 4 : 3); ++level) {
    Row r = Measure("Menger sponge, level " + std::to_string(level), Sponge(level));
    Print(r);
  }
  return 0;
}
