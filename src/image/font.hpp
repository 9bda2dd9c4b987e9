// The pictures' text: UTF-8 strings drawn antialiased into an RGBA Image with one TrueType
// font (DejaVu Sans, Debian fonts-dejavu-core, embedded at build time: cmake/EmbedFont.cmake)
// at a size in pixels, and measured for layout. Rasterised by FreeType natively and by
// stb_truetype in the browser and board builds (the same unhinted outlines and metrics). No GL.
//
// How to use:
//   const float px = textSize(img.width, img.height);   // the picture's text size (em, pixels)
//   const FontMetrics m = fontMetrics(px);               // ascent, line height, cap height
//   drawText(img, 10, 10, "temperatur [°C]", px, ink);   // (10, 10): the line box's top left
//   const int w = textWidth("temperatur [°C]", px);      // its advance width in pixels
//
// Bytes that are not valid UTF-8 are drawn as U+FFFD; a character the font lacks is drawn as
// the font's U+FFFD glyph (its .notdef where it has none). Thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "image/image.hpp"

namespace stripview {

// The text size (pixels per em) of a picture of width x height: proportional to its smaller
// side (360 px: 14 px text; 2160 px: 83 px), times `fontScale` (--font-scale), at least 8 px
// (legible; below 208 px the text no longer shrinks).
float textSize(int width, int height, float fontScale = 1);

struct FontMetrics {
    float ascent = 0;      // baseline below the line box's top
    float descent = 0;     // bottom of the line box below the baseline
    float lineHeight = 0;  // ascent + descent + the font's line gap
    float capHeight = 0;   // height of a capital (H) above the baseline
};
FontMetrics fontMetrics(float px);
// The line height in whole pixels (layout).
int lineHeight(float px);

// The advance width of `text` in pixels, rounded up.
int textWidth(std::string_view text, float px);
// `text` blended over `img` in colour `rgb` (premultiplied over: alpha grows with coverage),
// its line box's top left at (x, y), clipped to the image.
void drawText(Image& img, int x, int y, std::string_view text, float px, const uint8_t rgb[3]);

// The code points of `text`; each maximal invalid byte sequence becomes one U+FFFD.
std::u32string decodeUtf8(std::string_view text);
// `text` as valid UTF-8: each invalid sequence and each C0 control but tab and line feed
// replaced by U+FFFD (what an SVG's or XML file's text may hold).
std::string validUtf8(std::string_view text);

// The embedded font file's bytes (tests rasterise with the library directly) and the backend.
struct FontFile {
    const unsigned char* data;
    size_t size;
};
FontFile fontFile();
const char* fontBackend();  // "freetype" or "stb_truetype"

}  // namespace stripview
