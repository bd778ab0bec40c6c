// Fuzz: chains of 100 booleans on random boxes and cylinders, fixed seeds. Every result must
// be closed, 2-manifold and outward; for axis-aligned boxes on an integer grid the volume must
// be exact, checked against an independent evaluation of the same chain on the grid's cells
// (coordinate compression: every box coordinate is an integer, so unit cells decide exactly).
// Results touching themselves along an edge or in a vertex are Solids (coincident vertices),
// and every step must succeed: about a third of them have an operand that touches itself
// exactly where the other operand's surface passes, or a result touching itself along an edge
// joined at both ends (kernel/csg/README.md, "Touching in a point or along an edge").
// The rotated chain runs one seed: exact coordinates of rotated parts grow with the chain
// (about 5 s CPU for 100 steps here; see kernel/csg/README.md).
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "kernel/core/error.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

constexpr int kGrid = 16;

struct Cells {
  std::vector<char> in = std::vector<char>(kGrid * kGrid * kGrid, 0);
  long Count() const { return std::count(in.begin(), in.end(), 1); }
};

struct IntBox {
  int lo[3], hi[3];
};

Cells CellsOf(const IntBox& b) {
  Cells c;
  for (int x = b.lo[0]; x < b.hi[0]; ++x)
    for (int y = b.lo[1]; y < b.hi[1]; ++y)
      for (int z = b.lo[2]; z < b.hi[2]; ++z) c.in[(x * kGrid + y) * kGrid + z] = 1;
  return c;
}

IntBox RandomBox(std::mt19937& rng, int minSize, int maxSize) {
  IntBox b;
  for (int a = 0; a < 3; ++a) {
    const int size = std::uniform_int_distribution<int>(minSize, maxSize)(rng);
    b.lo[a] = std::uniform_int_distribution<int>(0, kGrid - size)(rng);
    b.hi[a] = b.lo[a] + size;
  }
  return b;
}

Solid SolidOf(const IntBox& b) {
  const Vec3 lo(b.lo[0], b.lo[1], b.lo[2]), hi(b.hi[0], b.hi[1], b.hi[2]);
  return Solid(Box(hi - lo).Transformed(Transform::Translate(lo)));
}

void ExpectClosedManifold(const Solid& s, bool selfIntersections) {
  if (s.Empty()) return;
  const ValidationReport r = Validate(s.ToMesh(), {.selfIntersections = selfIntersections});
  EXPECT_TRUE(r.closed && r.manifold && r.oriented);
  if (selfIntersections) {
    EXPECT_TRUE(r.ValidSolid());
  }
}

TEST(CsgFuzz, ChainsOfAxisAlignedBoxesHaveExactVolumes) {
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    IntBox first = RandomBox(rng, 4, 10);
    Solid s = SolidOf(first);
    Cells ref = CellsOf(first);
    for (int step = 0; step < 100; ++step) {
      const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
      const IntBox b = kind < 9 ? RandomBox(rng, 1, 8) : RandomBox(rng, 10, 16);
      const Cells cb = CellsOf(b);
      try {
        s = kind < 6 ? s + SolidOf(b) : kind < 9 ? s - SolidOf(b) : s & SolidOf(b);
      } catch (const GeometryError& e) {
        FAIL() << "step " << step << " refused: " << e.what();
      }
      for (std::size_t i = 0; i < ref.in.size(); ++i)
        ref.in[i] = kind < 6 ? (ref.in[i] | cb.in[i]) : kind < 9 ? (ref.in[i] & !cb.in[i]) : (ref.in[i] & cb.in[i]);
      ASSERT_NEAR(s.Volume(), double(ref.Count()), 1e-9) << "step " << step;
      ExpectClosedManifold(s, step % 25 == 24);
      if (s.Empty()) {  // restart from a fresh box so the chain keeps working
        first = RandomBox(rng, 4, 10);
        s = SolidOf(first);
        ref = CellsOf(first);
      }
    }
    std::printf("  seed %u: %zu triangles at the end\n", seed, s.TriangleCount());
  }
}

TEST(CsgFuzz, ChainsOfRotatedBoxesAndCylindersStayValid) {
  for (unsigned seed : {11u}) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto randomTransform = [&] {
      const Vec3 axis(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5 + 1e-3);
      return Transform::Translate({4 * unit(rng), 4 * unit(rng), 4 * unit(rng)}) *
             Transform::Rotate(2 * std::numbers::pi * unit(rng), axis);
    };
    Solid s = Solid(Box({3, 3, 3})).Transformed(Transform::Translate({1, 1, 1}));
    for (int step = 0; step < 100; ++step) {
      Solid part;
      if (step % 2 == 0) {
        part = Solid(Box({0.3 + unit(rng), 0.3 + unit(rng), 0.3 + 2 * unit(rng)}, true));
      } else {
        const double fn = std::uniform_int_distribution<int>(6, 16)(rng);
        part = Solid(OpenScadCylinder(0.5 + 2 * unit(rng), 0.1 + 0.5 * unit(rng), 0.1 + 0.5 * unit(rng), true, {.fn = fn}));
      }
      part = part.Transformed(randomTransform());
      const double before = s.Volume();
      s = unit(rng) < 0.6 ? s + part : s - part;
      if (s.Empty()) s = Solid(Box({3, 3, 3}));
      ExpectClosedManifold(s, step % 25 == 24);
      EXPECT_GT(s.Volume(), 0.0);
      (void)before;
    }
    std::printf("  seed %u: %zu triangles at the end\n", seed, s.TriangleCount());
  }
}

}  // namespace
}  // namespace gestalt
