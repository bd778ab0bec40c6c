// Text as a 2D shape, for OpenSCAD's text() (2021.01's FreetypeRenderer and FontCache rules).
//
// The font is found through fontconfig (the pattern `font`, or "Liberation Sans:style=Regular"
// when empty; outline and scalable fonts only; ~/.fonts and the folders in OPENSCAD_FONT_PATH
// are added, as OpenSCAD adds them), loaded by FreeType at OpenSCAD's character size (10^5 in
// 26.6 points at 100 dpi: the em is 100/72 of `size`, hinted as FreeType hints by default) and
// shaped by HarfBuzz (kerning, ligatures, right-to-left and vertical runs). Outline points
// are divided by 10^5 and multiplied by `size`; HarfBuzz's advances and offsets, and the glyph
// boxes used for alignment, are divided by 1.024 * 10^5 (OpenSCAD's "unscale", 2.4% smaller).
// Each quadratic or cubic Bezier piece becomes `segments` chords at equal parameter steps.
// Alignment: halign left | center | right moves by 0, -width / 2, -width (width = the sum of
// the advances times `spacing`, or for vertical text the widest grid-fitted glyph box);
// valign baseline | top | center | bottom by 0, -ascent, (descent - ascent) / 2, descent (the
// largest grid-fitted glyph box above and below the baseline, or for vertical text the
// advances). The glyphs' contours are united under the non-zero rule on the 2^-16 grid.
#pragma once

#include <functional>
#include <string>

#include "kernel/mesh/openscad_primitives.h"
#include "kernel/shape2d/shape2d.h"

namespace gestalt {

struct TextOptions {
  std::string text;              // UTF-8
  double size = 10.0;
  std::string font;              // fontconfig pattern ("Liberation Serif:style=Bold"); empty: Liberation Sans
  std::string halign = "left";   // left | center | right
  std::string valign = "baseline";  // baseline | top | center | bottom
  double spacing = 1.0;          // factor on every advance
  std::string direction;         // ltr | rtl | ttb | btt; empty: the script's direction
  std::string language = "en";   // BCP 47 tag for HarfBuzz
  std::string script;            // ISO 15924 tag ("Latn", "Arab"); empty: from the text
  int segments = 2;              // chords per Bezier piece
};

// OpenSCAD's chords per Bezier piece of text(size) under $fn/$fa/$fs:
// max(floor(OpenScadFragmentCount(size) / 8) + 1, 2).
int TextSegments(double size, const OpenScadFragments& fragments);

// The text's region. Unknown halign/valign values align as left/baseline, a font without the
// text's characters gives its missing-glyph boxes, invalid UTF-8 is skipped by HarfBuzz:
// each with a warning where OpenSCAD warns. Throws Error when fontconfig or FreeType cannot
// start or the matched font file cannot be loaded.
Shape2d TextShape(const TextOptions& options, const std::function<void(const std::string&)>& warn);

}  // namespace gestalt
