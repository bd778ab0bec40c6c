// Bad input to a boolean: booleans take Solids, so an invalid mesh is refused where it would
// become an operand, with an error naming the problem and where it is.
#include <gtest/gtest.h>

#include <string>

#include "kernel/core/error.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/primitives.h"
#include "support/test_meshes.h"

namespace gestalt {
namespace {

std::string UnionError(const Mesh& bad) {
  const Solid cube(Box({1, 1, 1}));
  try {
    (void)(cube + Solid(bad));
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

TEST(CsgBadInput, OpenMesh) {
  Mesh m = testing::UnitCube();
  m.triangles.pop_back();
  const std::string e = UnionError(m);
  EXPECT_NE(e.find("open mesh: 3 open edges, e.g. open edge"), std::string::npos) << e;
  EXPECT_NE(e.find("vertices"), std::string::npos) << e;
}

TEST(CsgBadInput, SelfIntersectingMesh) {
  Mesh m = testing::UnitCube();
  m.Append(testing::UnitCube().Transformed(Transform::Translate({0.5, 0.25, 0.25})));
  const std::string e = UnionError(m);
  EXPECT_NE(e.find("self-intersecting mesh"), std::string::npos) << e;
  EXPECT_NE(e.find("triangles"), std::string::npos) << e;
}

TEST(CsgBadInput, NonManifoldMesh) {
  // Two cubes sharing one edge through welded vertices: closed, but four triangles on the edge.
  Mesh m = testing::UnitCube();
  const Mesh b = testing::UnitCube().Transformed(Transform::Translate({1, 1, 0}));
  const auto offset = static_cast<std::uint32_t>(m.positions.size());
  m.Append(b);
  for (std::size_t f = 12; f < m.triangles.size(); ++f)
    for (std::uint32_t& v : m.triangles[f]) {
      if (v == offset + 0) v = 2;  // b's (1,1,0) is a's vertex 2
      if (v == offset + 4) v = 6;  // b's (1,1,1) is a's vertex 6
    }
  const std::string e = UnionError(m);
  EXPECT_NE(e.find("non-manifold mesh"), std::string::npos) << e;
}

TEST(CsgBadInput, BrokenIndicesAreInvalidInput) {
  Mesh m = testing::UnitCube();
  m.triangles[0][0] = 99;
  EXPECT_THROW(Solid{m}, InvalidInput);
}

}  // namespace
}  // namespace gestalt
