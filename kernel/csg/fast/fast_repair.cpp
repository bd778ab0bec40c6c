#include "kernel/csg/fast/fast_repair.h"

#include <algorithm>
#include <string>

#include "kernel/mesh/internal/rounding_repair.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/validate.h"

namespace gestalt::internal {
namespace {
// Where the repair cycles (caps of ulp-sized input features that flip back and forth), the
// exact engine is the way out: stop after this many rounds without fewer bad triangles.
constexpr int kStalledRounds = 6;
}  // namespace

bool RepairFast(FastMesh& fast, std::string* why) {
  Mesh& m = fast.mesh;
  if (std::find(fast.constructed.begin(), fast.constructed.end(), 1) == fast.constructed.end()) return true;
  const double scale = LargestCoordinate(m);
  // The repair keeps face ids aligned with the triangles it keeps: carry the triangle's index
  // there, then look its face id and plane class up.
  const std::vector<std::uint32_t> ids = m.faceIds, planes = fast.planes;
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) m.faceIds[t] = t;
  std::vector<char> moved = fast.constructed;
  moved.resize(m.positions.size(), 0);
  const RoundingRepairReport repair =
      RepairRounding(m, BadTriangles(m, TrianglesWithMovedCorner(m, moved)), kFastBooleanRelativeEpsilon * scale, kStalledRounds);
  fast.planes.resize(m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const std::uint32_t from = m.faceIds[t];
    m.faceIds[t] = ids[from];
    fast.planes[t] = planes[from];
  }
  fast.constructed.assign(m.positions.size(), 0);
  if (!repair.bad.empty()) {
    if (why)
      *why = std::to_string(repair.bad.size()) + " triangles are still degenerate or intersecting after " +
             std::to_string(repair.rounds) + " rounds of repair";
    return false;
  }
  if (repair.rounds == 0) return true;
  const ValidationReport r = Validate(m, {.selfIntersections = false, .maxDefectsPerKind = 1});
  if (r.ValidSolid()) return true;
  if (why) *why = "the repaired mesh is not a valid solid: " + r.defects.front().Describe(m);
  return false;
}

}  // namespace gestalt::internal
