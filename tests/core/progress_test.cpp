// Progress and cancellation (kernel/core/progress.h): every long operation stops within 0.5 s
// (of the working thread's CPU time) of a request (a listener's answer or RequestCancel from another thread, as SIGINT does), throws
// Cancelled, and runs normally once the request is withdrawn; a CSG evaluation reports its
// stage with fractions rising to 1.
#include <gtest/gtest.h>

#include <pthread.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "kernel/core/progress.h"
#include "kernel/csg/csg_tree.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/primitives.h"
#include "kernel/volume/level_set.h"
#include "kernel/volume/octree.h"
#include "render/camera.h"
#include "render/hidden_line.h"

namespace gestalt {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// CPU seconds of a thread's clock.
double CpuSeconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Runs `work` while another thread requests cancellation after `after` seconds; returns the
// working thread's CPU seconds from the request to the Cancelled (a failure if work finished
// or threw otherwise): the work done between checkpoints, which is the wall time on an idle
// machine (on a loaded one the wall time is longer by the time the thread waits for a core).
template <class Work>
double CancelAfter(double after, Work work) {
  ClearCancel();
  clockid_t workerClock;
  pthread_getcpuclockid(pthread_self(), &workerClock);
  double requestedCpu = 0.0;
  Clock::time_point requested;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::duration<double>(after));
    requestedCpu = CpuSeconds(workerClock);
    requested = Clock::now();
    RequestCancel();
  });
  double latency = -1.0;
  try {
    work();
    ADD_FAILURE() << "finished before it was cancelled";
  } catch (const Cancelled& e) {
    latency = CpuSeconds(workerClock) - requestedCpu;
    std::printf("cancelled after %.3f s CPU, %.3f s wall\n", latency, Since(requested));
    EXPECT_STREQ(e.what(), "cancelled");
  }
  canceller.join();
  ClearCancel();
  return latency;
}

// 64 spheres in a row, each overlapping the next: 63 exact unions.
CsgTree SphereRow(double tolerance) {
  std::vector<CsgTree> spheres;
  for (int i = 0; i < 64; ++i) {
    spheres.push_back(CsgTree::Leaf(Solid(Sphere(1.0, Tolerance::Chordal(tolerance)).mesh), Transform::Translate(Vec3(1.5 * i, 0, 0))));
  }
  return CsgTree::Union(std::move(spheres));
}

TEST(Progress, CsgEvaluationReportsItsStageAndStopsWhenTheListenerSaysSo) {
  // Given a listener that records reports and answers "stop" after 0.3 s and a report,
  // when a 64-sphere union is evaluated, then reports are "csg" with rising fractions in [0, 1]
  // and Cancelled arrives within 0.5 s of the answer.
  const CsgTree row = SphereRow(1e-3);
  std::vector<double> fractions;
  const Clock::time_point start = Clock::now();
  Clock::time_point answered;
  ProgressScope scope({.report = [&](std::string_view stage, double f) {
                         EXPECT_EQ(stage, "csg");
                         fractions.push_back(f);
                       },
                       .cancel = [&] {
                         if (Since(start) < 0.3 || fractions.empty()) return false;
                         answered = Clock::now();
                         return true;
                       },
                       .reportSeconds = 0.0});
  ClearCancel();
  EXPECT_THROW(row.Evaluate({.parallel = false}), Cancelled);
  EXPECT_LT(Since(answered), 0.5);
  ASSERT_FALSE(fractions.empty());
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    EXPECT_GE(fractions[i], 0.0);
    EXPECT_LE(fractions[i], 1.0);
    if (i > 0) {
      EXPECT_GE(fractions[i], fractions[i - 1]);
    }
  }
  EXPECT_TRUE(CancelRequested());  // the listener's answer stands until withdrawn
  ClearCancel();
}

TEST(Progress, LongOperationsStopWithinHalfASecondOfARequest) {
  // A fine sphere (about 20 million triangles), a parallel CSG evaluation, one exact boolean of
  // two 177k-triangle spheres (requested in CGAL's corefinement), a level set and an octree
  // of a fine sphere: each stopped while it runs.
  EXPECT_LT(CancelAfter(0.2, [] { Sphere(1.0, Tolerance::Chordal(1e-6)); }), 0.5);
  EXPECT_LT(CancelAfter(0.3, [] { SphereRow(1e-3).Evaluate(); }), 0.5);
  const Mesh fine = Sphere(1.0, Tolerance::Chordal(3e-5)).mesh;
  const Solid a(fine);
  const Solid b = a.Transformed(Transform::Translate(Vec3(0.5, 0.1, 0.05)));
  // The operands' exact forms (built on first use, kernel/csg/solid.cpp, without checkpoints:
  // seconds for this size) are made by a first run; the second is stopped in the corefinement.
  const Clock::time_point warm = Clock::now();
  Difference(a, b).ToMesh();
  EXPECT_LT(CancelAfter(0.3 * Since(warm), [&] { Difference(a, b).ToMesh(); }), 0.5);
  EXPECT_LT(CancelAfter(0.2, [&] { LevelSet::FromMesh(fine, {.voxelSize = 0.004}); }), 0.5);
  EXPECT_LT(CancelAfter(0.2, [&] { Octree::FromMesh(fine, Cube::Around(fine.Bounds(), 0.01), 9); }), 0.5);
}

TEST(Progress, EveryLongOperationChecksForARequest) {
  // Given a pending request, each operation throws Cancelled instead of running.
  const Mesh ball = Sphere(1.0, Tolerance::Chordal(1e-3)).mesh;
  const Solid a(ball);
  const Solid b = a.Transformed(Transform::Translate(Vec3(0.5, 0, 0)));
  Camera camera = Camera::LookAt(Vec3(3, 2, 4), Vec3::Zero(), Vec3::UnitZ());
  camera.Orthographic(1.5, 1.5, 1.0, 10.0).Viewport(400, 400);
  RequestCancel();
  EXPECT_THROW(Sphere(2.0, Tolerance::Chordal(1e-4)), Cancelled);
  EXPECT_THROW(Solid(Sphere(1.0, Tolerance::Chordal(1e-4)).mesh), Cancelled);
  EXPECT_THROW(Difference(a, b), Cancelled);
  EXPECT_THROW(SphereRow(1e-2).Evaluate(), Cancelled);
  EXPECT_THROW(LevelSet::FromMesh(ball, {.voxelSize = 0.05}), Cancelled);
  EXPECT_THROW(Octree::FromMesh(ball, Cube::Around(ball.Bounds(), 0.01), 6), Cancelled);
  EXPECT_THROW(HiddenLineDrawing(ball, camera), Cancelled);
  ClearCancel();
}

TEST(Progress, AWithdrawnRequestLetsTheNextOperationRun) {
  RequestCancel();
  EXPECT_THROW(Sphere(1.0, Tolerance::Chordal(1e-3)), Cancelled);
  ClearCancel();
  const Tessellated s = Sphere(1.0, Tolerance::Chordal(1e-3));
  EXPECT_LE(s.chordalError, 1e-3);
  EXPECT_FALSE(CancelRequested());
}

}  // namespace
}  // namespace gestalt
