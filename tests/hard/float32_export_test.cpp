// Hard cases for writing solids to float32 formats (binary STL, GLB, Draco): every file is
// read back from disk and judged as `gestalt check` judges it (Validate with the exact
// self-intersection test, on the float32 values as read). Without the snapping these cases
// give invalid files (checked below on the plain float cast), so the tests can fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "io/csg_reader.h"
#include "io/internal/mesh_formats.h"
#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "kernel/csg/csg_tree.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/snap.h"
#include "kernel/mesh/validate.h"
#include "kernel/mesh/weld.h"

namespace gestalt {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("gestalt_float32_" + name)).string();
}

// OpenSCAD's .csg of sphere(10) minus three orthogonal cylinders r = 5, h = 30.
std::string SphereMinusCylindersCsg(int fn) {
  const std::string f = "$fn = " + std::to_string(fn) + ", $fa = 12, $fs = 2";
  return "difference() {\n sphere(" + f + ", r = 10);\n cylinder(" + f +
         ", h = 30, r1 = 5, r2 = 5, center = true);\n multmatrix([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], "
         "[0, 0, 0, 1]]) {\n  cylinder(" + f + ", h = 30, r1 = 5, r2 = 5, center = true);\n }\n"
         " multmatrix([[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]) {\n  cylinder(" + f +
         ", h = 30, r1 = 5, r2 = 5, center = true);\n }\n}\n";
}

// `csg` moved by d (in the .csg, so the exact engine rounds the moved result once).
std::string MovedCsg(const std::string& csg, const Vec3& d) {
  char m[160];
  std::snprintf(m, sizeof m, "multmatrix([[1, 0, 0, %.17g], [0, 1, 0, %.17g], [0, 0, 1, %.17g], [0, 0, 0, 1]]) {\n", d.x(), d.y(), d.z());
  return m + csg + "}\n";
}

Mesh FromCsg(const std::string& text) {
  const CsgDesign d = ReadCsgDesignFromMemory(text, "part.csg", ".");
  return EvaluateCsgDesign(d, "part.csg").ToMesh();
}

// The mesh as a binary STL of plain float casts reads back: positions to float, welded.
Mesh CastAndWeld(const Mesh& m) {
  Mesh c = m;
  for (Vec3& p : c.positions)
    for (int k = 0; k < 3; ++k) {
      volatile float f = static_cast<float>(p[k]);  // volatile: without it the -O3 build of this test left values unrounded
      p[k] = f;
    }
  return Weld(c, 0.0, false).mesh;
}

// Writes `m` as `ext` (Draco: `bits`), reads the file back, returns what was read; expects
// it to be a valid solid (or empty when `mayVanish`), with its volume within the moved
// distances times the area of the input's.
Mesh WriteReadCheck(const Mesh& m, const std::string& ext, const std::string& what, bool mayVanish = false, int bits = 14) {
  SCOPED_TRACE(what + " as ." + ext);
  const std::string path = TempPath(what + "." + ext);
  MeshWriteReport report;
  try {
    report = WriteMesh(m, path, {.dracoPositionBits = bits});
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
    return {};
  }
  const Mesh back = ReadMesh(path);
  std::filesystem::remove(path);
  EXPECT_TRUE(report.snapped);
  if (back.Empty()) {
    EXPECT_TRUE(mayVanish) << "the file holds no triangles";
    EXPECT_GT(report.snap.removedParts, 0u);
    return back;
  }
  const ValidationReport r = Validate(back);
  EXPECT_TRUE(r.ValidSolid()) << r.Count(DefectKind::kSelfIntersection) << " self-intersections, "
                              << r.Count(DefectKind::kNonManifoldEdge) << " non-manifold edges, "
                              << r.Count(DefectKind::kDegenerateTriangle) << " degenerate, "
                              << r.Count(DefectKind::kNonManifoldVertex) << " non-manifold vertices";
  if (report.snap.removedParts == 0) {
    const double moved = report.snap.maxVertexMove + report.snap.repairBound;
    EXPECT_NEAR(SignedVolume(back), SignedVolume(m), moved * Area(m));
  }
  return back;
}

void ExpectValidInEveryFloat32Format(const Mesh& m, const std::string& what, bool mayVanish = false) {
  for (const char* ext : {"stl", "glb", "drc"}) WriteReadCheck(m, ext, what, mayVanish);
}

TEST(Float32Export, SphereMinusThreeCylindersFromOpenScadCsg) {
  // Given OpenSCAD's .csg of the part at $fn 32 (its cylinder edges pass within 1e-17 of the
  // sphere's ring vertices), the plain float cast welds into 16 non-manifold edges; when
  // written, then every float32 file reads back as a valid solid.
  const Mesh m = FromCsg(SphereMinusCylindersCsg(32));
  ASSERT_TRUE(Validate(m).ValidSolid());
  EXPECT_FALSE(Validate(CastAndWeld(m)).ValidSolid());
  ExpectValidInEveryFloat32Format(m, "sphere_3cyl_32");
}

TEST(Float32Export, SphereOfFn128MinusThreeCylinders) {
  const Mesh m = FromCsg(SphereMinusCylindersCsg(128));
  EXPECT_FALSE(Validate(CastAndWeld(m)).ValidSolid());
  ExpectValidInEveryFloat32Format(m, "sphere_3cyl_128");
}

TEST(Float32Export, CubeMinusCubeMovedBy1e9Vanishes) {
  // Given cube(10) - translate([1e-9, 1e-9, 1e-9]) cube(10): three slabs 1e-9 thick, far below
  // float32's 9.5e-7 near 10; when written, then nothing is left (never a flat sheet).
  const Mesh m = FromCsg(
      "difference() {\n cube(size = [10, 10, 10], center = false);\n multmatrix([[1, 0, 0, 1e-9], [0, 1, 0, 1e-9], "
      "[0, 0, 1, 1e-9], [0, 0, 0, 1]]) {\n  cube(size = [10, 10, 10], center = false);\n }\n}\n");
  ASSERT_FALSE(m.Empty());
  for (const char* ext : {"stl", "glb"}) EXPECT_TRUE(WriteReadCheck(m, ext, "thin_cube", true).Empty());
  // Draco cannot hold an empty mesh: a GeometryError, no file.
  EXPECT_THROW(WriteMesh(m, TempPath("thin_cube.drc")), GeometryError);
  EXPECT_FALSE(std::filesystem::exists(TempPath("thin_cube.drc")));
}

TEST(Float32Export, ThinSphericalShellVanishesAndAThickOneStays) {
  // Given sphere(10) minus itself scaled by 1 - 1e-10 (a shell 1e-9 thick) and, beside it, a
  // cube; when written, then only the cube is left. A shell 1e-3 thick is kept, valid.
  const Solid sphere(OpenScadSphere(10.0, {.fn = 32}));
  const Solid thin = sphere - sphere.Transformed(Transform::Scale(1.0 - 1e-10));
  Mesh m = thin.ToMesh();
  m.Append(Box({5, 5, 5}).Transformed(Transform::Translate({30.1, 0.3, 0.7})));
  for (const char* ext : {"stl", "glb", "drc"}) {
    const Mesh back = WriteReadCheck(m, ext, "thin_shell", true);
    EXPECT_EQ(back.TriangleCount(), 12u);
    EXPECT_NEAR(SignedVolume(back), 125.0, 0.25);  // Draco's 14-bit step over the 45-unit box: 0.0028
  }
  const Solid thick = sphere - sphere.Transformed(Transform::Scale(1.0 - 1e-4));
  for (const char* ext : {"stl", "glb"}) EXPECT_GT(WriteReadCheck(thick.ToMesh(), ext, "thick_shell").TriangleCount(), 1000u);
}

TEST(Float32Export, RotatedParts) {
  // Cutters and the whole part at arbitrary angles: no coordinate is a float.
  const Solid sphere(OpenScadSphere(10.0, {.fn = 32}));
  const Solid cyl(OpenScadCylinder(30.0, 5.0, 5.0, true, {.fn = 32}));
  for (double degrees : {17.0, 45.0, 89.999}) {
    const Solid c = cyl.Transformed(Transform::RotateDegrees(degrees, Vec3(1, 1, 0.3)));
    const Solid part = (sphere - c - cyl.Transformed(Transform::RotateDegrees(90, {1, 0, 0})))
                           .Transformed(Transform::RotateDegrees(degrees / 3, Vec3(0.2, -1, 0.5)));
    ExpectValidInEveryFloat32Format(part.ToMesh(), "rotated_" + std::to_string(static_cast<int>(degrees)));
  }
}

TEST(Float32Export, PartAtCoordinates1e6) {
  // Given the part moved to (1e6, 1e6, 1e6), where floats are 0.0625 apart (its short edges
  // and thin slivers are below that); when written, then the files are valid solids and every
  // vertex moved by at most half a spacing per coordinate, plus one spacing where nudged.
  const Mesh m = FromCsg(MovedCsg(SphereMinusCylindersCsg(32), {1e6, 1e6, 1e6}));
  ASSERT_TRUE(Validate(m).ValidSolid());
  EXPECT_FALSE(Validate(CastAndWeld(m)).ValidSolid());
  for (const char* ext : {"stl", "glb", "drc"}) WriteReadCheck(m, ext, "far");
  const SnapResult r = SnapToGrid(m, SnapGrid::Float32(), {.weldsEqualPositions = true});
  EXPECT_EQ(r.report.spacing, 0.0625);
  EXPECT_LE(r.report.maxVertexMove, 1.5 * 0.0625 * std::sqrt(3.0));
}

TEST(Float32Export, DracoFileHoldsExactlyTheGridValues) {
  // Given the part off the origin written as Draco at 11 and 14 bits, when decoded, then every
  // position is a value of the writer's grid (SnapGrid::Quantized over DracoPositionBox: the
  // snapping reproduces the decoder's float32 arithmetic), and the solid is valid.
  const Mesh m = FromCsg(MovedCsg(SphereMinusCylindersCsg(32), {0.37, -2.1, 5.3}));
  const internal::DracoBox box = internal::DracoPositionBox(m);
  for (int bits : {11, 14}) {
    const Mesh back = WriteReadCheck(m, "drc", "grid_" + std::to_string(bits), false, bits);
    ASSERT_FALSE(back.Empty());
    const SnapGrid g = SnapGrid::Quantized(box.origin, box.range, bits);
    for (const Vec3& p : back.positions)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(g.Snap(p[c], c), p[c]) << "bits " << bits << " axis " << c;
  }
}

TEST(Float32Export, RandomBooleansOfBoxesAndSpheres) {
  // Property: random unions, differences and intersections of rotated boxes and spheres
  // (fixed seed), each written to STL, GLB and Draco, read back valid (or empty when thin).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto operand = [&]() {
    const bool box = rng() % 2;
    const Mesh shape = box ? Box(Vec3(2 + u(rng), 2 + u(rng), 2 + u(rng)), true)
                           : OpenScadSphere(1.2 + 0.5 * u(rng), {.fn = double(12 + rng() % 20)});
    const Transform t = Transform::Translate(Vec3(u(rng), u(rng), u(rng))) *
                        Transform::RotateDegrees(180 * u(rng), Vec3(u(rng), u(rng), 1.0));
    return Solid(shape).Transformed(t);
  };
  for (int trial = 0; trial < 12; ++trial) {
    Solid s = operand();
    for (int step = 0; step < 3; ++step) {
      const Solid o = operand();
      const int op = static_cast<int>(rng() % 3);
      s = op == 0 ? s + o : op == 1 ? s - o : s & o;
    }
    if (s.Empty()) continue;
    ExpectValidInEveryFloat32Format(s.ToMesh(), "random_" + std::to_string(trial), true);
  }
}

}  // namespace
}  // namespace gestalt
