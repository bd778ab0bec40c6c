// Framing: standard views and a camera that frames a bounding box (lecture 4.2.3 applied).
//
// A view is given as the direction from the model toward the eye (what `--view x,y,z` gives).
// The CAD convention: z up; front looks along +y (eye at -y), right along -x, top along -z
// (x right, y up in the image), iso from (1, -1, 1) so front, right and top faces all show.
#pragma once

#include <numbers>
#include <string>

#include "kernel/core/bbox.h"
#include "kernel/core/vec.h"
#include "render/camera.h"

namespace gestalt {

enum class StandardView { kFront, kBack, kTop, kBottom, kRight, kLeft, kIso };

// Unit direction from the model toward the eye for a standard view.
Vec3 ViewDirection(StandardView view);
// Parses "front", "back", "top", "bottom", "right", "left", "iso" or "x,y,z" into a unit
// direction toward the eye; throws InvalidInput naming the text.
Vec3 ParseViewDirection(const std::string& text);
// The up vector used for a view direction: +z, or +y when the direction is (nearly) along z.
Vec3 UpForViewDirection(const Vec3& towardEye);

// How FrameBox frames.
struct FrameOptions {
  bool perspective = false;
  double fovY = std::numbers::pi / 6;  // vertical field of view of a perspective frame, radians
  double margin = 0.05;                // fraction of the image left free on each side
};

// A camera looking at `bounds` from direction `towardEye`, sized width x height pixels, whose
// view volume contains the whole box (parallel: the box's projection fills the window less the
// margin; perspective: its bounding sphere fits in the narrower field of view). Throws
// InvalidInput on an empty box, a zero direction or a non-positive size.
Camera FrameBox(const BBox& bounds, const Vec3& towardEye, int width, int height, const FrameOptions& options = {});

}  // namespace gestalt
