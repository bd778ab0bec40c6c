// An outside program built against gestalt (tests/package/run_consumer.cmake): a plate with a
// hole, exact volume checked; the kernel (CSG), render (hidden lines) and io (STL round trip)
// each used once. Exit 0 when every check holds.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "io/mesh_io.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/primitives.h"
#include "render/framing.h"
#include "render/hidden_line.h"

int main(int argc, char** argv) {
  using namespace gestalt;
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer OUT.stl\n");
    return 2;
  }
  // Given a 2 x 2 x 1 plate and a cylinder of radius 0.5 through it (at most 1e-4 from exact)
  const Solid plate(Box({2, 2, 1}, /*center=*/true));
  const Tessellated rod = Cylinder(0.5, 3, Tolerance::Chordal(1e-4), /*center=*/true);
  // When the hole is drilled
  const Solid part = plate - Solid(rod.mesh);
  // Then the volume is 4 - pi r^2 h within what the chordal bound allows (inscribed polygon:
  // its area is short of the circle's by at most 2 pi r * chordal)
  const double exact = 4.0 - std::numbers::pi * 0.25;
  const double slack = 2 * std::numbers::pi * 0.5 * rod.chordalError * 1.0;
  const bool volumeOk = part.Volume() >= exact && part.Volume() <= exact + slack;
  // and the part draws with visible lines, and reads back from STL with the same triangles
  const Mesh mesh = part.ToMesh();
  const Camera camera = FrameBox(mesh.Bounds(), ViewDirection(StandardView::kIso), 400, 300);
  const Drawing drawing = HiddenLineDrawing(mesh, camera);
  WriteMesh(mesh, argv[1]);
  const Mesh back = ReadMesh(argv[1]);
  const bool drawingOk = !drawing.lines.empty();
  const bool readOk = back.TriangleCount() == mesh.TriangleCount();
  std::printf("volume %.9g (exact %.9g, +%.3g allowed), %zu lines drawn, %zu triangles read back\n",
              part.Volume(), exact, slack, drawing.lines.size(), back.TriangleCount());
  return volumeOk && drawingOk && readOk ? 0 : 1;
}
