// text() through fontconfig, FreeType and HarfBuzz (text_shape.h). The only file with their
// headers.
#include "io/text_shape.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_GLYPH_H
#include FT_OUTLINE_H
#include FT_TRUETYPE_IDS_H
#include <hb-ft.h>
#include <hb.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

constexpr double kOutlineScale = 1e5;       // OpenSCAD's FreetypeRenderer::scale
constexpr double kMetricScale = 1.024e5;    // its "unscale" divisor for advances and boxes
constexpr const char* kDefaultFont = "Liberation Sans:style=Regular";

// fontconfig and FreeType, started once per process (OpenSCAD's FontCache). FreeType faces
// are not thread-safe: every use holds `mutex`.
struct FontSystem {
  FcConfig* config = nullptr;
  FT_Library library = nullptr;
  std::mutex mutex;

  FontSystem() {
    config = FcInitLoadConfig();
    if (!config) throw Error("text(): fontconfig cannot load its configuration");
    auto addDir = [this](const std::filesystem::path& dir) {
      std::error_code ec;
      if (std::filesystem::is_directory(dir, ec)) {
        FcConfigAppFontAddDir(config, reinterpret_cast<const FcChar8*>(std::filesystem::absolute(dir).c_str()));
      }
    };
    if (const char* home = std::getenv("HOME")) addDir(std::filesystem::path(home) / ".fonts");
    if (const char* paths = std::getenv("OPENSCAD_FONT_PATH")) {
      std::string all(paths);
      std::size_t start = 0;
      while (start <= all.size()) {
        const std::size_t end = std::min(all.find(':', start), all.size());
        if (end > start) addDir(all.substr(start, end - start));
        start = end + 1;
      }
    }
    if (!FcConfigBuildFonts(config)) throw Error("text(): fontconfig cannot build its font list");
    if (FT_Init_FreeType(&library)) throw Error("text(): FreeType cannot start");
  }
};

FontSystem& Fonts() {
  static FontSystem system;
  return system;
}

struct FaceDeleter {
  void operator()(FT_Face f) const { FT_Done_Face(f); }
};
using FacePtr = std::unique_ptr<std::remove_pointer_t<FT_Face>, FaceDeleter>;

bool TryCharmap(FT_Face face, int platform, int encoding) {
  for (int i = 0; i < face->num_charmaps; ++i) {
    const FT_CharMap m = face->charmaps[i];
    if (m->platform_id == platform && (encoding < 0 || m->encoding_id == encoding) && FT_Set_Charmap(face, m) == 0) return true;
  }
  return false;
}

// The face fontconfig matches for `pattern`, with a Unicode character map where it has one
// (else, in OpenSCAD's order, another one it can read).
FacePtr OpenFace(FontSystem& fonts, const std::string& pattern, const std::function<void(const std::string&)>& warn) {
  FcPattern* p = FcNameParse(reinterpret_cast<const FcChar8*>(pattern.c_str()));
  if (!p) throw InvalidInput("text(): font '" + pattern + "' is not a fontconfig pattern");
  FcPatternAddBool(p, FC_OUTLINE, FcTrue);
  FcPatternAddBool(p, FC_SCALABLE, FcTrue);
  FcConfigSubstitute(fonts.config, p, FcMatchPattern);
  FcDefaultSubstitute(p);
  FcResult result;
  FcPattern* match = FcFontMatch(fonts.config, p, &result);
  FcPatternDestroy(p);
  FcChar8* file = nullptr;
  int index = 0;
  if (!match || FcPatternGetString(match, FC_FILE, 0, &file) != FcResultMatch || FcPatternGetInteger(match, FC_INDEX, 0, &index) != FcResultMatch) {
    if (match) FcPatternDestroy(match);
    throw Error("text(): fontconfig finds no font for '" + pattern + "' (is fonts-liberation installed?)");
  }
  const std::string path = reinterpret_cast<const char*>(file);
  FcPatternDestroy(match);
  FT_Face face = nullptr;
  if (FT_New_Face(fonts.library, path.c_str(), index, &face)) throw Error("text(): FreeType cannot load the font file '" + path + "'");
  FacePtr owned(face);
  if (FT_Select_Charmap(face, FT_ENCODING_UNICODE) != 0 && !TryCharmap(face, TT_PLATFORM_MICROSOFT, TT_MS_ID_UNICODE_CS) &&
      !TryCharmap(face, TT_PLATFORM_ISO, TT_ISO_ID_10646) && !TryCharmap(face, TT_PLATFORM_APPLE_UNICODE, -1) &&
      !TryCharmap(face, TT_PLATFORM_MICROSOFT, TT_MS_ID_SYMBOL_CS) && !TryCharmap(face, TT_PLATFORM_MACINTOSH, TT_MAC_ID_ROMAN) &&
      !TryCharmap(face, TT_PLATFORM_ISO, TT_ISO_ID_8859_1) && !TryCharmap(face, TT_PLATFORM_ISO, TT_ISO_ID_7BIT_ASCII)) {
    warn(std::string("text(): no character map of font '") + (face->family_name ? face->family_name : path) + "' can be read");
  }
  return owned;
}

// A Windows symbol font (Webdings): its characters sit at U+F000 + code.
bool IsSymbolFont(FT_Face face) {
  if (!face->charmap || face->charmap->platform_id != TT_PLATFORM_MICROSOFT || face->charmap->encoding_id != TT_MS_ID_SYMBOL_CS) return false;
  FT_UInt glyph = 0;
  const FT_ULong first = FT_Get_First_Char(face, &glyph);
  return glyph != 0 && first >= 0xF000;
}

bool IgnoredScript(hb_script_t s) {
  return s == HB_SCRIPT_COMMON || s == HB_SCRIPT_INHERITED || s == HB_SCRIPT_UNKNOWN || s == HB_SCRIPT_INVALID;
}

// The script given, or the one script of the text's characters (unknown when they mix), and
// the direction given or the script's (OpenSCAD's detect_properties).
void DetectProperties(const TextOptions& o, hb_script_t* script, hb_direction_t* direction) {
  *script = hb_script_from_string(o.script.c_str(), -1);
  if (*script == HB_SCRIPT_INVALID) {
    hb_buffer_t* buf = hb_buffer_create();
    hb_buffer_add_utf8(buf, o.text.c_str(), int(o.text.size()), 0, int(o.text.size()));
    unsigned count = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &count);
    for (unsigned i = 0; i < count; ++i) {
      const hb_script_t s = hb_unicode_script(hb_unicode_funcs_get_default(), info[i].codepoint);
      if (IgnoredScript(s)) continue;
      if (*script == HB_SCRIPT_INVALID) {
        *script = s;
      } else if (*script != s) {
        *script = HB_SCRIPT_UNKNOWN;
      }
    }
    hb_buffer_destroy(buf);
  }
  *direction = hb_direction_from_string(o.direction.c_str(), -1);
  if (*direction == HB_DIRECTION_INVALID) *direction = hb_script_get_horizontal_direction(*script);
  if (*direction == HB_DIRECTION_INVALID) *direction = HB_DIRECTION_LTR;
}

// Outline decomposition into contours: points in OpenSCAD's units (before `size`), moved by
// the glyph's offset; Bezier pieces as `segments` chords.
struct OutlineSink {
  std::vector<Contour2d>* contours;
  Vec2 offset;   // the alignment and the glyph's own offset
  Vec2 advance;  // the pen position along the line
  double size;
  int segments;
  Vec2 pen = Vec2::Zero();

  static Vec2 Point(const FT_Vector* v) { return Vec2(double(v->x) / kOutlineScale, double(v->y) / kOutlineScale); }
  void Add(const Vec2& v) { contours->back().push_back(size * (v + offset + advance)); }

  static int MoveTo(const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    s->contours->emplace_back();
    s->pen = Point(to);
    s->Add(s->pen);
    return 0;
  }
  static int LineTo(const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    s->pen = Point(to);
    s->Add(s->pen);
    return 0;
  }
  static int ConicTo(const FT_Vector* control, const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    const Vec2 p0 = s->pen, c = Point(control), p1 = Point(to);
    for (int i = 1; i <= s->segments; ++i) {
      const double t = i * (1.0 / s->segments), u = 1.0 - t;
      s->Add(p0 * (u * u) + c * (2.0 * u * t) + p1 * (t * t));
    }
    s->pen = p1;
    return 0;
  }
  static int CubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    const Vec2 p0 = s->pen, a = Point(c1), b = Point(c2), p1 = Point(to);
    for (int i = 1; i <= s->segments; ++i) {
      const double t = i * (1.0 / s->segments), u = 1.0 - t;
      s->Add(p0 * (u * u * u) + a * (3.0 * u * u * t) + b * (3.0 * u * t * t) + p1 * (t * t * t));
    }
    s->pen = p1;
    return 0;
  }
};

struct GlyphDeleter {
  void operator()(FT_Glyph g) const { FT_Done_Glyph(g); }
};
struct Glyph {
  std::unique_ptr<std::remove_pointer_t<FT_Glyph>, GlyphDeleter> glyph;
  hb_glyph_position_t position{};
};
struct HbDeleter {
  void operator()(hb_buffer_t* b) const { hb_buffer_destroy(b); }
  void operator()(hb_font_t* f) const { hb_font_destroy(f); }
};
using HbBuffer = std::unique_ptr<hb_buffer_t, HbDeleter>;
using HbFont = std::unique_ptr<hb_font_t, HbDeleter>;

}  // namespace

int TextSegments(double size, const OpenScadFragments& fragments) {
  return std::max(OpenScadFragmentCount(size, fragments) / 8 + 1, 2);
}

Shape2d TextShape(const TextOptions& o, const std::function<void(const std::string&)>& warn) {
  if (o.text.empty()) return {};
  if (!std::isfinite(o.size) || !std::isfinite(o.spacing)) throw InvalidInput("text(): size and spacing must be finite");
  if (o.segments < 1) throw InvalidInput("text(): segments must be at least 1");
  FontSystem& fonts = Fonts();
  std::lock_guard<std::mutex> lock(fonts.mutex);
  std::string pattern = o.font;
  pattern.erase(0, pattern.find_first_not_of(" \t\n\r"));
  pattern.erase(pattern.find_last_not_of(" \t\n\r") + 1);
  const FacePtr face = OpenFace(fonts, pattern.empty() ? kDefaultFont : pattern, warn);
  if (FT_Set_Char_Size(face.get(), 0, FT_F26Dot6(kOutlineScale), 100, 100)) throw Error("text(): FreeType cannot size font '" + pattern + "'");

  hb_script_t script;
  hb_direction_t direction;
  DetectProperties(o, &script, &direction);
  const HbFont font(hb_ft_font_create(face.get(), nullptr));
  const HbBuffer buffer(hb_buffer_create());
  hb_buffer_t* buf = buffer.get();
  hb_buffer_set_direction(buf, direction);
  hb_buffer_set_script(buf, IgnoredScript(script) ? HB_SCRIPT_INVALID : script);
  hb_buffer_set_language(buf, hb_language_from_string(o.language.c_str(), -1));
  if (IsSymbolFont(face.get())) {
    const HbBuffer probe(hb_buffer_create());
    hb_buffer_add_utf8(probe.get(), o.text.c_str(), int(o.text.size()), 0, int(o.text.size()));
    unsigned count = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(probe.get(), &count);
    for (unsigned i = 0; i < count; ++i) {
      const hb_codepoint_t c = info[i].codepoint < 0x100 ? 0xF000 + info[i].codepoint : info[i].codepoint;
      hb_buffer_add(buf, c, i);
    }
    hb_buffer_set_content_type(buf, HB_BUFFER_CONTENT_TYPE_UNICODE);
  } else {
    hb_buffer_add_utf8(buf, o.text.c_str(), int(o.text.size()), 0, int(o.text.size()));
  }
  hb_shape(font.get(), buf, nullptr, 0);
  unsigned count = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &count);
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &count);
  std::vector<Glyph> glyphs;
  for (unsigned i = 0; i < count; ++i) {
    FT_Glyph g = nullptr;
    if (FT_Load_Glyph(face.get(), info[i].codepoint, FT_LOAD_DEFAULT) || FT_Get_Glyph(face->glyph, &g)) {
      warn("text(): cannot load glyph " + std::to_string(info[i].codepoint) + " of '" + o.text + "': left out");
      continue;
    }
    glyphs.push_back({decltype(Glyph::glyph)(g), pos[i]});
  }
  const bool horizontal = HB_DIRECTION_IS_HORIZONTAL(direction);

  // The line's extent for alignment, from grid-fitted glyph boxes and the advances.
  double width = 0.0, ascent = 0.0, descent = 0.0;
  for (const Glyph& g : glyphs) {
    FT_BBox box;
    FT_Glyph_Get_CBox(g.glyph.get(), FT_GLYPH_BBOX_GRIDFIT, &box);
    if (horizontal) {
      width += g.position.x_advance / kMetricScale * o.spacing;
      ascent = std::max(ascent, std::max(0.0, box.yMax / kMetricScale));
      descent = std::max(descent, std::max(0.0, -box.yMin / kMetricScale));
    } else {
      width = std::max(width, (box.xMax - box.xMin) / kMetricScale);
      ascent += g.position.y_advance / kMetricScale * o.spacing;
    }
  }
  double dx = 0.0, dy = 0.0;
  if (o.halign == "right") {
    dx = -width;
  } else if (o.halign == "center") {
    dx = -width / 2.0;
  } else if (o.halign != "left") {
    warn("text(): unknown halign '" + o.halign + "' (use \"left\", \"right\" or \"center\"): left");
  }
  if (o.valign == "top") {
    dy = -ascent;
  } else if (o.valign == "center") {
    dy = descent / 2.0 - ascent / 2.0;
  } else if (o.valign == "bottom") {
    dy = descent;
  } else if (o.valign != "baseline") {
    warn("text(): unknown valign '" + o.valign + "' (use \"baseline\", \"bottom\", \"top\" or \"center\"): baseline");
  }

  std::vector<Contour2d> contours;
  Vec2 advance = Vec2::Zero();
  for (Glyph& g : glyphs) {
    OutlineSink sink{&contours, Vec2(dx + g.position.x_offset / kMetricScale, dy + g.position.y_offset / kMetricScale),
                     advance, o.size, o.segments};
    if (g.glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
      FT_Outline_Funcs funcs{&OutlineSink::MoveTo, &OutlineSink::LineTo, &OutlineSink::ConicTo, &OutlineSink::CubicTo, 0, 0};
      FT_Outline_Decompose(&reinterpret_cast<FT_OutlineGlyph>(g.glyph.get())->outline, &funcs, &sink);
    }
    advance += Vec2(g.position.x_advance / kMetricScale * o.spacing, g.position.y_advance / kMetricScale * o.spacing);
  }
  std::erase_if(contours, [](const Contour2d& c) { return c.size() < 3; });
  return Shape2d(std::move(contours)).Normalized();
}

}  // namespace gestalt
