// OpenSCAD-compatible tessellation: the fragment rule by hand, exact vertex placement, and
// (when /usr/bin/openscad is installed, as CI installs it) vertex sets compared with the
// real program's output.
#include "kernel/mesh/openscad_primitives.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

TEST(OpenScadFragments, TableByHand) {
  struct Row {
    double r, fn, fa, fs;
    int expected;
  };
  // Each expected value worked out from: r < 2^-20 -> 3; fn > 0 -> max(floor(fn), 3);
  // else ceil(max(min(360 / fa, 2 pi r / fs), 5)) with fa, fs clamped to >= 0.01.
  const Row rows[] = {
      {1.0, 0, 12, 2, 5},        // min(30, 3.14) = 3.14 -> max 5
      {5.0, 0, 12, 2, 16},       // min(30, 15.71) -> 16
      {10.0, 0, 12, 2, 30},      // min(30, 31.4) = 30
      {10.0, 0, 12, 1, 30},      // min(30, 62.8) = 30
      {10.0, 0, 5, 0.5, 72},     // min(72, 125.7) = 72
      {1.0, 0, 1, 0.1, 63},      // min(360, 62.83) -> 63
      {2.0, 0, 7, 1, 13},        // min(51.43, 12.57) -> 13
      {100.0, 0, 0.5, 1, 629},   // min(720, 628.3) -> 629
      {0.5, 0, 12, 2, 5},        // min(30, 1.57) -> 5
      {3.0, 0, 50, 2, 8},        // min(7.2, 9.42) = 7.2 -> 8
      {3.0, 0, 90, 0.1, 5},      // min(4, 188) = 4 -> max 5
      {1.0, 0, 0.001, 0.001, 629},  // clamped: min(36000, 628.3) -> 629
      {1.0, 6, 12, 2, 6},
      {1.0, 7.9, 12, 2, 7},
      {1.0, 2.5, 12, 2, 3},
      {1.0, 3, 12, 2, 3},
      {1.0, 1, 12, 2, 3},
      {1.0, 0.5, 12, 2, 3},
      {1e-7, 100, 12, 2, 3},     // below 2^-20: always 3
      {1e-7, 0, 12, 2, 3},
      {std::ldexp(1.0, -20), 0, 12, 2, 5},  // exactly 2^-20 is not below it
      {1e6, 0, 12, 2, 30},
      {1e6, 0, 0.01, 2, 36000},
  };
  for (const Row& row : rows) {
    EXPECT_EQ(OpenScadFragmentCount(row.r, {row.fn, row.fa, row.fs}), row.expected)
        << "r=" << row.r << " fn=" << row.fn << " fa=" << row.fa << " fs=" << row.fs;
  }
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(OpenScadFragmentCount(inf, {}), InvalidInput);
  EXPECT_THROW(OpenScadFragmentCount(1.0, {std::nan(""), 12, 2}), InvalidInput);
  EXPECT_THROW(OpenScadFragmentCount(1.0, {0, 0, 2}), InvalidInput);
  EXPECT_THROW(OpenScadFragmentCount(1.0, {0, 12, -1}), InvalidInput);
  EXPECT_THROW(OpenScadFragmentCount(1.0, {1e9, 12, 2}), InvalidInput);  // above kMaxSegments
  EXPECT_EQ(OpenScadFragmentCount(1.0, {5, 0, 0}), 5);  // fa, fs unused when fn is set
}

TEST(OpenScadCircle, ExactQuarterAndSpecialPoints) {
  // $fn = 4: exactly (r, 0), (0, r), (-r, 0), (0, -r).
  const auto c4 = OpenScadCircle(2.5, {4});
  ASSERT_EQ(c4.size(), 4u);
  EXPECT_EQ(c4[0], Vec2(2.5, 0.0));
  EXPECT_EQ(c4[1], Vec2(0.0, 2.5));
  EXPECT_EQ(c4[2], Vec2(-2.5, 0.0));
  EXPECT_EQ(c4[3], Vec2(0.0, -2.5));
  // $fn = 12: 30 and 60 degrees use the exact 1/2 and sqrt(3)/2.
  const auto c12 = OpenScadCircle(1.0, {12});
  EXPECT_EQ(c12[1], Vec2(std::sqrt(3.0) / 2.0, 0.5));
  EXPECT_EQ(c12[2], Vec2(0.5, std::sqrt(3.0) / 2.0));
  EXPECT_EQ(c12[3], Vec2(0.0, 1.0));
  EXPECT_EQ(c12[7], Vec2(-std::sqrt(3.0) / 2.0, -0.5));
  // $fn = 8: 45 degrees is sqrt(1/2) in both coordinates.
  const auto c8 = OpenScadCircle(1.0, {8});
  EXPECT_EQ(c8[1], Vec2(std::sqrt(0.5), std::sqrt(0.5)));
  EXPECT_EQ(c8[5], Vec2(-std::sqrt(0.5), -std::sqrt(0.5)));
  // Default $fa/$fs for r = 1: 5 points; the first at (r, 0); counter-clockwise.
  const auto c5 = OpenScadCircle(1.0, {});
  ASSERT_EQ(c5.size(), 5u);
  EXPECT_EQ(c5[0], Vec2(1.0, 0.0));
  EXPECT_GT(c5[1].y(), 0.0);
  EXPECT_THROW(OpenScadCircle(0.0, {}), InvalidInput);
}

double SignedVolume(const Mesh& m) {
  double v = 0.0;
  for (const Triangle& t : m.triangles) {
    v += m.positions[t[0]].dot(m.positions[t[1]].cross(m.positions[t[2]]));
  }
  return v / 6.0;
}

bool ClosedOriented(const Mesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Triangle& t : m.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [e, count] : directed) {
    auto twin = directed.find({e.second, e.first});
    if (count != 1 || twin == directed.end() || twin->second != 1) return false;
  }
  return true;
}

TEST(OpenScadSphere, RingsAndPlacement) {
  // $fn = 6: 3 rings at polar angles 30, 90, 150 degrees; the middle ring is the equator.
  const Mesh s = OpenScadSphere(1.0, {6});
  ASSERT_EQ(s.VertexCount(), 18u);
  EXPECT_EQ(s.positions[0], Vec3(0.5, 0.0, std::sqrt(3.0) / 2.0));
  EXPECT_EQ(s.positions[6], Vec3(1.0, 0.0, 0.0));
  EXPECT_EQ(s.positions[9], Vec3(-1.0, 0.0, 0.0));
  EXPECT_EQ(s.positions[12].z(), -std::sqrt(3.0) / 2.0);
  // 2 caps of n - 2 triangles and 2 n per band.
  EXPECT_EQ(s.TriangleCount(), std::size_t(2 * 4 + 2 * 6 * 2));
  EXPECT_TRUE(ClosedOriented(s));
  EXPECT_GT(SignedVolume(s), 0.0);
  // Odd $fn = 7: (7 + 1) / 2 = 4 rings.
  EXPECT_EQ(OpenScadSphere(2.0, {7}).VertexCount(), 28u);
  EXPECT_THROW(OpenScadSphere(-1.0, {}), InvalidInput);
}

TEST(OpenScadCylinder, ShapesAndApexes) {
  const Mesh c = OpenScadCylinder(2.0, 1.0, 1.0, false, {8});
  EXPECT_EQ(c.VertexCount(), 16u);
  EXPECT_TRUE(ClosedOriented(c));
  EXPECT_GT(SignedVolume(c), 0.0);
  const Mesh cone = OpenScadCylinder(3.0, 0.0, 2.0, true, {5});
  EXPECT_EQ(cone.VertexCount(), 6u);
  EXPECT_EQ(cone.positions[0], Vec3(0.0, 0.0, -1.5));
  EXPECT_TRUE(ClosedOriented(cone));
  EXPECT_GT(SignedVolume(cone), 0.0);
  const Mesh apexTop = OpenScadCylinder(1.0, 1.0, 0.0, false, {});
  EXPECT_EQ(apexTop.VertexCount(), 6u);  // default fragments for r = 1: 5
  EXPECT_TRUE(ClosedOriented(apexTop));
  EXPECT_GT(SignedVolume(apexTop), 0.0);
  EXPECT_THROW(OpenScadCylinder(0.0, 1.0, 1.0, false, {}), InvalidInput);
  EXPECT_THROW(OpenScadCylinder(1.0, 0.0, 0.0, false, {}), InvalidInput);
  EXPECT_THROW(OpenScadCylinder(1.0, -1.0, 1.0, false, {}), InvalidInput);
}

// ---- conformance with the real program -------------------------------------------------

constexpr const char* kOpenScad = "/usr/bin/openscad";

// Vertices of an OFF file as OpenSCAD writes it (header "OFF V F E" on the first line).
std::vector<Vec3> ReadOffVertices(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string magic;
  std::size_t v = 0, f = 0, e = 0;
  in >> magic >> v >> f >> e;
  std::vector<Vec3> points(v);
  for (Vec3& p : points) in >> p.x() >> p.y() >> p.z();
  if (!in || magic != "OFF") points.clear();
  return points;
}

// Runs openscad on `source` and returns the vertices of the exported OFF.
std::vector<Vec3> RunOpenScad(const std::string& source, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("gestalt_openscad_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto scad = dir / (name + ".scad"), off = dir / (name + ".off");
  std::ofstream(scad) << source << "\n";
  const std::string command = std::string(kOpenScad) + " -o '" + off.string() + "' '" + scad.string() + "' >/dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return ReadOffVertices(off);
}

// Our vertices (without duplicates) against OpenSCAD's, which it prints with 6 significant
// digits: each coordinate within 6e-6 of its magnitude (plus 1e-12 of the size). Returns the
// largest relative difference found, or infinity when the sets do not match one to one.
double CompareVertexSets(std::vector<Vec3> ours, const std::vector<Vec3>& theirs, double size) {
  std::sort(ours.begin(), ours.end(), [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  ours.erase(std::unique(ours.begin(), ours.end()), ours.end());
  if (ours.size() != theirs.size()) return std::numeric_limits<double>::infinity();
  std::vector<bool> used(theirs.size(), false);
  double worst = 0.0;
  for (const Vec3& p : ours) {
    std::size_t match = theirs.size();
    double matchDiff = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < theirs.size(); ++k) {
      if (used[k]) continue;
      bool close = true;
      double diff = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(p[c] - theirs[k][c]);
        close = close && d <= 6e-6 * std::abs(p[c]) + 1e-12 * size;
        diff = std::max(diff, d / size);
      }
      if (close && diff < matchDiff) {
        match = k;
        matchDiff = diff;
      }
    }
    if (match == theirs.size()) return std::numeric_limits<double>::infinity();
    used[match] = true;
    worst = std::max(worst, matchDiff);
  }
  return worst;
}

std::string Specials(const OpenScadFragments& f) {
  std::ostringstream s;
  s.precision(17);
  s << "$fn=" << f.fn << ", $fa=" << f.fa << ", $fs=" << f.fs;
  return s.str();
}

TEST(OpenScadConformance, VertexSetsMatchTheProgram) {
  if (!std::filesystem::exists(kOpenScad)) GTEST_SKIP() << "openscad is not installed";
  struct SphereCase {
    double r;
    OpenScadFragments f;
  };
  const SphereCase spheres[] = {{1.0, {3}},  {1.0, {6}},        {1.0, {7}},          {2.5, {12}},
                                {1.0, {30}}, {5.0, {0, 12, 2}}, {10.0, {0, 5, 0.5}}, {0.3, {0, 12, 2}},
                                {1e-3, {8}}, {1e3, {0, 10, 50}}};
  double worst = 0.0;
  int index = 0;
  for (const SphereCase& c : spheres) {
    std::ostringstream src;
    src.precision(17);
    src << "sphere(r=" << c.r << ", " << Specials(c.f) << ");";
    const double d = CompareVertexSets(OpenScadSphere(c.r, c.f).positions,
                                       RunOpenScad(src.str(), "sphere" + std::to_string(index++)), c.r);
    EXPECT_LT(d, 1e-5) << src.str();
    worst = std::max(worst, d);
  }
  struct CylinderCase {
    double h, r1, r2;
    bool center;
    OpenScadFragments f;
  };
  const CylinderCase cylinders[] = {{2.0, 1.0, 1.0, false, {8}},       {3.0, 2.0, 0.5, true, {9}},
                                    {1.0, 0.0, 2.0, false, {0, 10, 0.3}}, {1.0, 1.5, 0.0, true, {0, 12, 2}},
                                    {1.0, 0.5, 0.5, false, {0, 12, 2}},   {10.0, 7.0, 3.0, false, {0, 4, 1}}};
  for (const CylinderCase& c : cylinders) {
    std::ostringstream src;
    src.precision(17);
    src << "cylinder(h=" << c.h << ", r1=" << c.r1 << ", r2=" << c.r2 << ", center=" << (c.center ? "true" : "false")
        << ", " << Specials(c.f) << ");";
    const double size = std::max({c.h, c.r1, c.r2});
    const double d = CompareVertexSets(OpenScadCylinder(c.h, c.r1, c.r2, c.center, c.f).positions,
                                       RunOpenScad(src.str(), "cylinder" + std::to_string(index++)), size);
    EXPECT_LT(d, 1e-5) << src.str();
    worst = std::max(worst, d);
  }
  // circle(): extruded to a prism so that it exports as a 3D OFF; z = 0 and 1.
  const std::pair<double, OpenScadFragments> circles[] = {{1.0, {7}}, {4.0, {0, 12, 2}}, {1.0, {0, 0.001, 0.001}}};
  for (const auto& [r, f] : circles) {
    std::ostringstream src;
    src.precision(17);
    src << "linear_extrude(height=1) circle(r=" << r << ", " << Specials(f) << ");";
    std::vector<Vec3> ours;
    for (const Vec2& p : OpenScadCircle(r, f)) {
      ours.emplace_back(p.x(), p.y(), 0.0);
      ours.emplace_back(p.x(), p.y(), 1.0);
    }
    const double d = CompareVertexSets(ours, RunOpenScad(src.str(), "circle" + std::to_string(index++)), r);
    EXPECT_LT(d, 1e-5) << src.str();
    worst = std::max(worst, d);
  }
  std::printf("OpenSCAD conformance: %d shapes, largest vertex difference %.3g (relative to size)\n", index, worst);
}

}  // namespace
}  // namespace gestalt
