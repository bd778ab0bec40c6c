// Writers replace a file only by a complete one: a write that fails or is abandoned leaves the
// old file as it was and no temporary file behind (io/internal/byte_stream.h, ByteSink).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "io/internal/byte_stream.h"
#include "io/mesh_io.h"
#include "io/png_writer.h"
#include "io/svg_writer.h"
#include "kernel/core/error.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gestalt_atomic_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t Files() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator())); }
  fs::path dir_;
};

TEST_F(AtomicWrite, AnAbandonedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path p = dir_ / "part.stl";
  std::ofstream(p) << "old contents";
  {
    internal::ByteSink sink(p.string());
    sink.Append("half of a new file");
    // destroyed without Finish(): as when a writer throws half way
  }
  EXPECT_EQ(Slurp(p), "old contents");
  EXPECT_EQ(Files(), 1u);
}

TEST_F(AtomicWrite, FinishReplacesTheFileWhole) {
  const fs::path p = dir_ / "part.stl";
  std::ofstream(p) << "old contents";
  internal::ByteSink::WriteFile(p.string(), "new");
  EXPECT_EQ(Slurp(p), "new");
  EXPECT_EQ(Files(), 1u);
}

TEST_F(AtomicWrite, EveryWriterReplacesAndRoundTrips) {
  const Mesh cube = Box({1, 2, 3});
  for (const char* name : {"c.stl", "c.obj", "c.ply", "c.off"}) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << "old";
    WriteMesh(cube, p.string());
    EXPECT_EQ(ReadMesh(p.string()).TriangleCount(), 12u) << name;
  }
  Image image(4, 3, Color{0.5f, 0.25f, 1.0f, 1.0f});
  WritePng((dir_ / "i.png").string(), image);
  EXPECT_EQ(ReadPng((dir_ / "i.png").string()).ToRgba8(), image.ToRgba8());
  Drawing d;
  d.width = 10;
  d.height = 10;
  WriteSvg((dir_ / "d.svg").string(), d);
  EXPECT_NE(Slurp(dir_ / "d.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(Files(), 6u);  // no temporaries left
}

TEST_F(AtomicWrite, ALinkIsFollowedAndKept) {
  const fs::path real = dir_ / "real.off", link = dir_ / "link.off";
  std::ofstream(real) << "old";
  fs::create_symlink(real, link);
  WriteMesh(Box({1, 1, 1}), link.string());
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(ReadMesh(real.string()).TriangleCount(), 12u);
  EXPECT_EQ(Files(), 2u);
}

TEST_F(AtomicWrite, AFileThatCannotBeCreatedIsAnErrorNamingIt) {
  const std::string p = (dir_ / "missing" / "x.svg").string();
  Drawing d;
  d.width = d.height = 10;
  try {
    WriteSvg(p, d);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
  EXPECT_THROW(WritePng(p + ".png", Image(2, 2)), Error);
}

}  // namespace
}  // namespace gestalt
