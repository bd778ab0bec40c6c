// .scad input through the installed openscad (skipped where it is missing).
#include "io/scad_input.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

namespace fs = std::filesystem;

bool HaveOpenScad() { return std::system("openscad --version > /dev/null 2>&1") == 0; }

struct Folder {
  fs::path dir = fs::temp_directory_path() / ("gestalt_scad_" + std::to_string(::getpid()));
  Folder() { fs::create_directories(dir / "cache"); }
  ~Folder() { fs::remove_all(dir); }
  fs::path Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
};

TEST(ScadInputTest, DefinesAndTheCache) {
  if (!HaveOpenScad()) GTEST_SKIP() << "openscad is not installed";
  Folder f;
  const fs::path scad = f.Write("part.scad", "n = 2;\ncube(n);\ntranslate([10, 0, 0]) cube(1);\n");
  const ScadOptions o{.cacheDirectory = (f.dir / "cache").string()};
  EXPECT_NEAR(ReadScadSolid(scad.string(), o).Volume(), 9.0, 1e-12);
  // -D overrides the model's value; the cache holds one .csg per (content, defines)
  ScadOptions three = o;
  three.defines["n"] = "3";
  EXPECT_NEAR(ReadScadSolid(scad.string(), three).Volume(), 28.0, 1e-12);
  std::size_t cached = 0;
  for (const auto& e : fs::directory_iterator(f.dir / "cache")) cached += e.path().extension() == ".csg";
  EXPECT_EQ(cached, 2u);
  const std::string first = ExportScadCsg(scad.string(), three);
  EXPECT_EQ(ExportScadCsg(scad.string(), three), first);
  // a changed file is exported again
  f.Write("part.scad", "cube(1);\n");
  EXPECT_NEAR(ReadScadSolid(scad.string(), o).Volume(), 1.0, 1e-12);
}

TEST(ScadInputTest, TheCacheNoticesChangedLibraries) {
  if (!HaveOpenScad()) GTEST_SKIP() << "openscad is not installed";
  // Given a model that uses one library (a name with a space) and includes another
  Folder f;
  f.Write("lib one.scad", "module part() cube(2);\n");
  f.Write("sizes.scad", "n = 3;\n");
  const fs::path scad = f.Write("main.scad", "use <lib one.scad>\ninclude <sizes.scad>\npart();\ntranslate([10, 0, 0]) cube(n);\n");
  const ScadOptions o{.cacheDirectory = (f.dir / "cache").string()};
  EXPECT_NEAR(ReadScadSolid(scad.string(), o).Volume(), 8.0 + 27.0, 1e-12);
  const std::string first = ExportScadCsg(scad.string(), o);
  EXPECT_EQ(ExportScadCsg(scad.string(), o), first);  // unchanged: the cached .csg
  // when the included file changes, the model is exported again
  f.Write("sizes.scad", "n = 1;\n");
  EXPECT_NEAR(ReadScadSolid(scad.string(), o).Volume(), 8.0 + 1.0, 1e-12);
  // and when the used library changes
  f.Write("lib one.scad", "module part() cube(3);\n");
  EXPECT_NEAR(ReadScadSolid(scad.string(), o).Volume(), 27.0 + 1.0, 1e-12);
}

TEST(ScadInputTest, OpenScadErrorsAndAMissingProgram) {
  if (!HaveOpenScad()) GTEST_SKIP() << "openscad is not installed";
  Folder f;
  const fs::path bad = f.Write("bad.scad", "cube(1);\ncube(2)\n");
  const ScadOptions o{.cacheDirectory = (f.dir / "cache").string()};
  try {
    ReadScadSolid(bad.string(), o);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    // OpenSCAD's own message, with the .scad's line
    EXPECT_NE(std::string(e.what()).find("bad.scad, line "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("syntax error"), std::string::npos) << e.what();
  }
  ScadOptions missing = o;
  missing.openscad = "gestalt-no-such-openscad";
  try {
    ReadScadSolid(f.Write("ok.scad", "cube(1);\n").string(), missing);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Debian package 'openscad'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gestalt
