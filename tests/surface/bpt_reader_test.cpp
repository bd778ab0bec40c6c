// The .bpt reader: the teapot file, and errors with file and line.
#include <gtest/gtest.h>

#include "io/bpt_reader.h"
#include "io/file_error.h"
#include "kernel/core/error.h"
#include "surface/surface_test_support.h"

namespace gestalt {
namespace {

TEST(BptReader, ReadsTheTeapot) {
  const std::string path = test::TeapotPath();
  if (path.empty()) GTEST_SKIP() << "teapot.bpt not found in GESTALT_SHARED_DATA or /work/shared/data";
  const std::vector<BezierSurface> patches = ReadBpt(path);
  ASSERT_EQ(patches.size(), 32u);
  EXPECT_EQ(patches[0].DegreeU(), 3);
  EXPECT_EQ(patches[0].ControlPoint(0, 0), Vec3(1.4, 0.0, 2.4));
  EXPECT_EQ(patches[0].ControlPoint(0, 1), Vec3(1.4, -0.784, 2.4));
}

TEST(BptReader, ErrorsNameFileAndLine) {
  auto lineOf = [](const std::string& text) {
    try {
      ReadBptFromMemory(text, "t.bpt");
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().file, "t.bpt");
      return static_cast<long>(e.where().line);
    }
    return -1L;
  };
  EXPECT_EQ(lineOf("1\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 x\n"), 6);   // bad number
  EXPECT_EQ(lineOf("2\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"), 7);   // missing patch
  EXPECT_EQ(lineOf("1\n0 3\n"), 2);                              // bad degree
  EXPECT_EQ(lineOf("1\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n5\n"), 7); // trailing data
  EXPECT_EQ(lineOf("1000000\n"), 1);                             // count beyond the file
  EXPECT_EQ(lineOf("1\n1 1\n0 0 nan\n"), 3);                     // not finite
  EXPECT_THROW(ReadBpt("/nonexistent/x.bpt"), FileError);  // with the system's reason
  EXPECT_EQ(ReadBptFromMemory("1\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n", "ok").size(), 1u);
}

}  // namespace
}  // namespace gestalt
