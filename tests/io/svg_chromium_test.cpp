// Our SVG drawn by a browser: Debian's headless Chromium opens the SVG we write (an XML error
// would show Chromium's error page instead), takes a screenshot at the drawing's size, and the
// screenshot is compared with our own PNG of the same drawing (io/render_file.h rasterises it).
//
// Measures, both images on white:
//   painter: a pixel agrees when some pixel of the other image within one pixel has every
//            channel within kChannelTolerance (anti-aliased borders may fall one pixel apart);
//   lines:   of the pixels inked in one image (darkest channel below kInk), the share with a
//            pixel within one pixel in the other below kFaintInk, each way (dash phases, line
//            widths and colours show up here; the two thresholds allow for anti-aliasing of a
//            0.6-pixel hidden line, whose pixels lie near 160 in both).
// Skipped, with the reason, where chromium is not installed (CI installs it: .ci/debian-packages.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "io/png_writer.h"
#include "io/render_file.h"
#include "io/svg_writer.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 480, kHeight = 360;
constexpr int kChannelTolerance = 24;  // of 255
constexpr int kInk = 160;              // a pixel is inked when its darkest channel is below this
constexpr int kFaintInk = 200;         // ... and counts as found in the other image below this

const char* Chromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(p)) return p;
  return nullptr;
}

// Our SVG of `drawing` at `dir`/name.svg and Chromium's screenshot of it, read back.
Image Screenshot(const Drawing& drawing, const fs::path& dir, const std::string& name) {
  const fs::path svg = dir / (name + ".svg"), png = dir / (name + "-chromium.png");
  SvgOptions options;
  options.background = "#ffffff";
  WriteSvg(svg.string(), drawing, options);
  const std::string cmd = std::string("timeout 120 ") + Chromium() +
                          " --headless --no-sandbox --disable-gpu --hide-scrollbars --force-device-scale-factor=1"
                          " --user-data-dir=" + (dir / "profile").string() +
                          " --window-size=" + std::to_string(drawing.width) + "," + std::to_string(drawing.height) +
                          " --screenshot=" + png.string() + " file://" + fs::absolute(svg).string() + " >" +
                          (dir / "chromium.log").string() + " 2>&1";
  if (std::system(cmd.c_str()) != 0 || !fs::exists(png)) ADD_FAILURE() << "chromium failed: " << cmd;
  return ReadPng(png.string());
}

struct Rgb {
  int c[3];
};

Rgb Pixel(const Image& im, int x, int y) {
  const Color& p = im.At(x, y);
  const float a = p.a;  // composite over white
  auto ch = [&](float v) { return static_cast<int>(ToByte(v * a + (1 - a))); };
  return {{ch(p.r), ch(p.g), ch(p.b)}};
}

double PainterAgreement(const Image& a, const Image& b) {
  long agree = 0, total = 0;
  for (int y = 0; y < a.Height(); ++y)
    for (int x = 0; x < a.Width(); ++x) {
      const Rgb pa = Pixel(a, x, y);
      bool ok = false;
      for (int dy = -1; dy <= 1 && !ok; ++dy)
        for (int dx = -1; dx <= 1 && !ok; ++dx) {
          if (!b.Contains(x + dx, y + dy)) continue;
          const Rgb pb = Pixel(b, x + dx, y + dy);
          ok = std::abs(pa.c[0] - pb.c[0]) <= kChannelTolerance && std::abs(pa.c[1] - pb.c[1]) <= kChannelTolerance &&
               std::abs(pa.c[2] - pb.c[2]) <= kChannelTolerance;
        }
      agree += ok;
      ++total;
    }
  return double(agree) / total;
}

bool Inked(const Image& im, int x, int y, int below = kInk) {
  const Rgb p = Pixel(im, x, y);
  return std::min({p.c[0], p.c[1], p.c[2]}) < below;
}

// Share of a's inked pixels with faint ink within one pixel in b; `inked` receives a's count.
double InkFoundIn(const Image& a, const Image& b, long& inked) {
  long found = 0;
  inked = 0;
  for (int y = 0; y < a.Height(); ++y)
    for (int x = 0; x < a.Width(); ++x) {
      if (!Inked(a, x, y)) continue;
      ++inked;
      bool ok = false;
      for (int dy = -1; dy <= 1 && !ok; ++dy)
        for (int dx = -1; dx <= 1 && !ok; ++dx) ok = b.Contains(x + dx, y + dy) && Inked(b, x + dx, y + dy, kFaintInk);
      found += ok;
    }
  return inked ? double(found) / inked : 0.0;
}

Mesh Part() {
  // A sphere with a box cut out of it: curved and flat faces, creases, silhouettes, and hidden
  // lines behind the sphere.
  const Tolerance tol = Tolerance::Chordal(2e-3);
  const Solid sphere(Sphere(1.0, tol).mesh);
  const Solid box(Box({1.2, 1.2, 1.2}, false).Transformed(Transform::Translate({0, -0.4, 0})));
  return Difference(sphere, box).ToMesh();
}

class SvgInChromium : public ::testing::Test {
 protected:
  void SetUp() override {
    if (Chromium() == nullptr) GTEST_SKIP() << "chromium is not installed (Debian package chromium)";
    dir_ = fs::temp_directory_path() / ("gestalt_svg_chromium_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty() && !HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(SvgInChromium, PainterScreenshotMatchesOurPng) {
  const Mesh part = Part();
  RenderOptions o;
  o.style = RenderStyle::kPainter;
  o.width = kWidth;
  o.height = kHeight;
  const Drawing d = RenderDrawing({&part}, o);
  ASSERT_GT(d.polygons.size(), 100u);
  const Image chromium = Screenshot(d, dir_, "painter");
  const Image ours = RenderImage({&part}, o);
  ASSERT_EQ(chromium.Width(), ours.Width());
  ASSERT_EQ(chromium.Height(), ours.Height());
  const double ab = PainterAgreement(ours, chromium), ba = PainterAgreement(chromium, ours);
  std::printf("painter: %.4f of our pixels found in chromium's, %.4f the other way\n", ab, ba);
  EXPECT_GE(ab, 0.995);
  EXPECT_GE(ba, 0.995);
}

TEST_F(SvgInChromium, HiddenLineScreenshotMatchesOurPng) {
  const Mesh part = Part();
  for (const RenderStyle style : {RenderStyle::kHiddenLine, RenderStyle::kHiddenDashed}) {
    RenderOptions o;
    o.style = style;
    o.width = kWidth;
    o.height = kHeight;
    o.towardEye = Vec3(1, -1.5, 0.8);
    const Drawing d = RenderDrawing({&part}, o);
    const Image chromium = Screenshot(d, dir_, Name(style));
    const Image ours = RenderImage({&part}, o);
    WritePng((dir_ / (std::string(Name(style)) + "-ours.png")).string(), ours);  // kept when the test fails
    ASSERT_EQ(chromium.Width(), ours.Width());
    long inkOurs = 0, inkChromium = 0;
    const double ab = InkFoundIn(ours, chromium, inkOurs), ba = InkFoundIn(chromium, ours, inkChromium);
    std::printf("%s: %ld inked pixels ours, %ld chromium's; %.4f of ours found in chromium's, %.4f the other way\n",
                Name(style), inkOurs, inkChromium, ab, ba);
    EXPECT_GT(inkOurs, 1000);
    EXPECT_GE(ab, 0.98) << Name(style);
    EXPECT_GE(ba, 0.98) << Name(style);
  }
}

}  // namespace
}  // namespace gestalt
