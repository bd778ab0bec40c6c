// Writers replace a file only by a complete one: a write that fails or is abandoned leaves the
// old file as it was and no temporary file behind (io/internal/byte_stream.h, ByteSink).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/stat.h>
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

namespace gestalt {
namespace {

struct stat StatOf(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return st;
}

TEST_F(AtomicWrite, AReplacedFileKeepsItsModeAndOwner) {
  // Given a private (0600) file owned by another user (we are root in CI; else the owner stays ours)
  const fs::path p = dir_ / "private.stl";
  std::ofstream(p) << "old";
  ASSERT_EQ(::chmod(p.c_str(), 0600), 0);
  const bool root = ::geteuid() == 0;
  if (root) ASSERT_EQ(::chown(p.c_str(), 4321, 4322), 0);
  // when a mesh replaces it, then it is still 0600 (not 0644) and still theirs
  WriteMesh(Box(Vec3(1, 1, 1)), p.string());
  const struct stat st = StatOf(p);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  if (root) {
    EXPECT_EQ(st.st_uid, 4321u);
    EXPECT_EQ(st.st_gid, 4322u);
  }
  EXPECT_EQ(ReadMesh(p.string()).TriangleCount(), 12u);
  EXPECT_EQ(Files(), 1u);
}

TEST_F(AtomicWrite, HardLinksKeepSharingTheFile) {
  // Given a file with a second hard link
  const fs::path p = dir_ / "a.obj", link = dir_ / "b.obj";
  std::ofstream(p) << "old";
  fs::create_hard_link(p, link);
  const ino_t inode = StatOf(p).st_ino;
  // when a mesh is written to one name, then both names show it (one inode, two links)
  WriteMesh(Box(Vec3(1, 1, 1)), p.string());
  EXPECT_EQ(StatOf(p).st_ino, inode);
  EXPECT_EQ(StatOf(p).st_nlink, 2u);
  EXPECT_EQ(ReadMesh(link.string()).TriangleCount(), 12u);
  EXPECT_EQ(Files(), 2u);  // no temporary left
}

TEST_F(AtomicWrite, AReadOnlyTargetIsRefusedUnlessForced) {
  // Given a 0444 file (root could write it: the mode bits decide)
  const fs::path p = dir_ / "ro.stl";
  std::ofstream(p) << "keep";
  ASSERT_EQ(::chmod(p.c_str(), 0444), 0);
  try {
    WriteMesh(Box(Vec3(1, 1, 1)), p.string());
    ADD_FAILURE() << "a read-only file was replaced";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Slurp(p), "keep");
  EXPECT_EQ(Files(), 1u);
  // with force it is replaced and stays read-only
  WriteMesh(Box(Vec3(1, 1, 1)), p.string(), {.force = true});
  EXPECT_EQ(ReadMesh(p.string()).TriangleCount(), 12u);
  EXPECT_EQ(StatOf(p).st_mode & 07777, 0444u);
}

}  // namespace
}  // namespace gestalt
