// The pictures' text (image/font.hpp): a user's words (°C, ü, µm) are drawn with the font's
// own glyphs, pixel for pixel what the font library draws when called directly; invalid UTF-8
// is drawn as U+FFFD and never crashes; a character the font lacks is its replacement glyph;
// the text's size follows the picture's (640x360 -> 3840x2160: 6 times) and --font-scale.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "analysis/plot.hpp"
#include "analysis/plot_file.hpp"
#include "image/font.hpp"
#include "image/legend.hpp"

#if STRIPVIEW_FONT_FREETYPE
#include <ft2build.h>
#include FT_FREETYPE_H
#else
#include <stb_truetype.h>
#endif

namespace font_test {

using namespace stripview;

const uint8_t kBlack[3] = {0, 0, 0};

Image white(int w, int h) { return makeImage(w, h, 255, 255, 255, 255); }

// `text` in black on white by the font library itself (not image/font.cpp): each glyph's
// coverage at the pen rounded to a pixel, the line box's top at (x, y), no hinting.
Image libraryText(const std::u32string& text, float px, int w, int h, int x, int y) {
    Image img = white(w, h);
    const FontFile file = fontFile();
    auto blit = [&](const unsigned char* cov, int gw, int gh, int pitch, int gx, int gy) {
        for (int j = 0; j < gh; ++j)
            for (int i = 0; i < gw; ++i) {
                if (gx + i < 0 || gy + j < 0 || gx + i >= w || gy + j >= h) continue;
                uint8_t* p = pixelAt(img, gx + i, gy + j);
                const int v = std::max(0, int(p[0]) - int(cov[j * pitch + i]));
                p[0] = p[1] = p[2] = uint8_t(v);
            }
    };
#if STRIPVIEW_FONT_FREETYPE
    FT_Library lib = nullptr;
    FT_Face face = nullptr;
    EXPECT_EQ(FT_Init_FreeType(&lib), 0);
    EXPECT_EQ(FT_New_Memory_Face(lib, file.data, FT_Long(file.size), 0, &face), 0);
    FT_Set_Char_Size(face, 0, FT_F26Dot6(std::lround(px * 64)), 72, 72);
    const int baseline = y + int(std::lround(face->ascender * px / face->units_per_EM));
    double pen = x;
    for (char32_t c : text) {
        EXPECT_EQ(FT_Load_Char(face, FT_ULong(c), FT_LOAD_NO_HINTING | FT_LOAD_RENDER), 0);
        const FT_GlyphSlot s = face->glyph;
        blit(s->bitmap.buffer, int(s->bitmap.width), int(s->bitmap.rows), s->bitmap.pitch,
             int(std::lround(pen)) + s->bitmap_left, baseline - s->bitmap_top);
        pen += s->linearHoriAdvance / 65536.0;
    }
    FT_Done_Face(face);
    FT_Done_FreeType(lib);
#else
    stbtt_fontinfo info;
    EXPECT_TRUE(stbtt_InitFont(&info, file.data, 0));
    const float k = stbtt_ScaleForMappingEmToPixels(&info, px);
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
    const int baseline = y + int(std::lround(ascent * k));
    double pen = x;
    for (char32_t c : text) {
        int gw = 0, gh = 0, xoff = 0, yoff = 0, advance = 0, lsb = 0;
        unsigned char* cov = stbtt_GetCodepointBitmap(&info, k, k, int(c), &gw, &gh, &xoff, &yoff);
        blit(cov, gw, gh, gw, int(std::lround(pen)) + xoff, baseline + yoff);
        stbtt_FreeBitmap(cov, nullptr);
        stbtt_GetCodepointHMetrics(&info, int(c), &advance, &lsb);
        pen += advance * k;
    }
#endif
    return img;
}

// Whether the font has a glyph of its own for `c`, asked of the library directly.
bool libraryHas(char32_t c) {
    const FontFile file = fontFile();
#if STRIPVIEW_FONT_FREETYPE
    FT_Library lib = nullptr;
    FT_Face face = nullptr;
    FT_Init_FreeType(&lib);
    FT_New_Memory_Face(lib, file.data, FT_Long(file.size), 0, &face);
    const bool has = FT_Get_Char_Index(face, FT_ULong(c)) != 0;
    FT_Done_Face(face);
    FT_Done_FreeType(lib);
    return has;
#else
    stbtt_fontinfo info;
    stbtt_InitFont(&info, file.data, 0);
    return stbtt_FindGlyphIndex(&info, int(c)) != 0;
#endif
}

Image moduleText(const std::string& utf8, float px, int w, int h, int x, int y) {
    Image img = white(w, h);
    drawText(img, x, y, utf8, px, kBlack);
    return img;
}

// The largest channel difference and the pixels with ink (darker than 250) of a.
struct Compare {
    int worst = 0, ink = 0;
};
Compare compare(const Image& a, const Image& b) {
    Compare c;
    for (size_t i = 0; i < a.rgba.size(); ++i) c.worst = std::max(c.worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
    for (size_t i = 0; i < a.rgba.size(); i += 4) c.ink += a.rgba[i] < 250;
    return c;
}

// Rows [top, bottom) holding ink.
std::pair<int, int> inkRows(const Image& img) {
    int top = img.height, bottom = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (pixelAt(img, x, y)[0] < 128) top = std::min(top, y), bottom = std::max(bottom, y + 1);
    return {top, bottom};
}

struct Words {
    const char* utf8;
    std::u32string codePoints;
    char32_t special;  // the character beyond ASCII
};

class FontWords : public ::testing::TestWithParam<std::tuple<Words, int>> {};

// A field `temperatur` in °C, a file name with ü, a title in µm, at 640x360's and 4K's size.
TEST_P(FontWords, AreTheFontLibrarysOwnGlyphs) {
    const Words& words = std::get<0>(GetParam());
    const int height = std::get<1>(GetParam());
    const float px = textSize(height * 16 / 9, height);
    ASSERT_TRUE(libraryHas(words.special)) << "the font has the glyph itself";
    const int w = textWidth(words.utf8, px) + 8, h = lineHeight(px) + 8;
    const Image ours = moduleText(words.utf8, px, w, h, 4, 4);
    const Image theirs = libraryText(words.codePoints, px, w, h, 4, 4);
    const Compare c = compare(ours, theirs);
    EXPECT_LE(c.worst, 2) << words.utf8 << " at " << px << " px";
    EXPECT_GT(c.ink, int(px * px / 4)) << "the text has ink";
    // The special character alone: its own glyph, not the replacement's box.
    std::string special;
    for (size_t i = 0; words.utf8[i]; ++i)
        if (static_cast<unsigned char>(words.utf8[i]) >= 0x80) special += words.utf8[i];
    const int sw = int(px * 2), sh = lineHeight(px) + 4;
    const Image glyph = moduleText(special, px, sw, sh, 2, 2);
    EXPECT_LE(compare(glyph, libraryText({words.special}, px, sw, sh, 2, 2)).worst, 2);
    EXPECT_GT(compare(glyph, moduleText("\xEF\xBF\xBD", px, sw, sh, 2, 2)).worst, 100) << "not U+FFFD";
}

INSTANTIATE_TEST_SUITE_P(
    UsersWords, FontWords,
    ::testing::Combine(::testing::Values(Words{"temperatur [\xC2\xB0" "C]", U"temperatur [\u00B0C]", U'\u00B0'},
                                         Words{"Lauf_Pr\xC3\xBC" "fstand.csv", U"Lauf_Pr\u00FCfstand.csv", U'\u00FC'},
                                         Words{"Verformung [\xC2\xB5m]", U"Verformung [\u00B5m]", U'\u00B5'}),
                       ::testing::Values(360, 2160)));

TEST(Font, InvalidUtf8IsDecodedAsReplacementCharacters) {
    EXPECT_EQ(decodeUtf8("a\xFF" "b"), U"a\uFFFDb");
    EXPECT_EQ(decodeUtf8("\xE2\x82"), U"\uFFFD");              // truncated: one for the sequence
    EXPECT_EQ(decodeUtf8("\xC0\xAF"), U"\uFFFD\uFFFD");        // overlong '/'
    EXPECT_EQ(decodeUtf8("\xED\xA0\x80"), U"\uFFFD\uFFFD\uFFFD");  // a surrogate
    EXPECT_EQ(decodeUtf8("\xF4\x90\x80\x80"), U"\uFFFD\uFFFD\uFFFD\uFFFD");  // above U+10FFFF
    EXPECT_EQ(decodeUtf8("\xC2\xB0" "C \xF0\x9F\x98\x80"), U"\u00B0C \U0001F600");
    EXPECT_EQ(validUtf8("a\xFF<\x01"), "a\xEF\xBF\xBD<\xEF\xBF\xBD");
}

TEST(Font, InvalidUtf8IsDrawnAsUFFFDAndNeverCrashes) {
    const float px = 20;
    const Image bad = moduleText("x\xFFy", px, 80, 40, 2, 2);
    const Image fffd = moduleText("x\xEF\xBF\xBDy", px, 80, 40, 2, 2);
    EXPECT_EQ(compare(bad, fffd).worst, 0);
    EXPECT_EQ(textWidth("x\xFFy", px), textWidth("x\xEF\xBF\xBDy", px));
    std::mt19937 rng(31);
    Image img = white(64, 32);
    for (int i = 0; i < 500; ++i) {
        std::string s(size_t(rng() % 24), '\0');
        for (char& c : s) c = char(rng() & 0xFF);
        drawText(img, int(rng() % 80) - 8, int(rng() % 40) - 8, s, 4 + float(rng() % 40), kBlack);
        EXPECT_GE(textWidth(s, 12), 0);
    }
}

TEST(Font, ACharacterTheFontLacksIsItsReplacementGlyph) {
    ASSERT_FALSE(libraryHas(U'\u4E00')) << "DejaVu Sans has no CJK ideographs";
    const float px = 24;
    const Image lacking = moduleText("\xE4\xB8\x80", px, 60, 40, 2, 2);  // U+4E00
    const Image fffd = moduleText("\xEF\xBF\xBD", px, 60, 40, 2, 2);
    EXPECT_EQ(compare(lacking, fffd).worst, 0);
    EXPECT_GT(compare(lacking, white(60, 40)).ink, 20) << "something is drawn";
}

TEST(Font, TextHeightFollowsThePictureAndTheFontScale) {
    EXPECT_NEAR(textSize(3840, 2160) / textSize(640, 360), 6.0, 1e-4);
    EXPECT_NEAR(textSize(640, 360, 2) / textSize(640, 360), 2.0, 1e-4);
    // The ink of a capital: 6 times as tall at 4K.
    const float small = textSize(640, 360), big = textSize(3840, 2160);
    const auto s = inkRows(moduleText("H", small, 40, 40, 2, 2));
    const auto b = inkRows(moduleText("H", big, 200, 200, 2, 2));
    EXPECT_NEAR(double(b.second - b.first) / (s.second - s.first), 6.0, 0.6);
    // The legend's text box and colour bar grow with it.
    Legend l;
    l.title = "temperatur [\xC2\xB0" "C]";
    l.lines = {"zoom 100x", "t = 0.250 s"};
    const std::vector<LegendPiece> at360 = legendPieces(l, 640, 360), at2160 = legendPieces(l, 3840, 2160);
    ASSERT_EQ(at360.size(), 2u);
    ASSERT_EQ(at2160.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        EXPECT_NEAR(double(at2160[i].image.height) / at360[i].image.height, 6.0, 0.6) << "piece " << i;
        EXPECT_NEAR(double(at2160[i].image.width) / at360[i].image.width, 6.0, 0.6) << "piece " << i;
    }
    Legend larger = l;
    larger.fontScale = 1.5f;
    EXPECT_NEAR(double(legendPieces(larger, 1920, 1080)[0].image.height) / legendPieces(l, 1920, 1080)[0].image.height,
                1.5, 0.1);
}

TEST(Font, TheLegendTitleDrawsTheDegreeSign) {
    Legend a, b;
    a.title = "temperatur [\xC2\xB0" "C]";
    b.title = "temperatur [\xEF\xBF\xBD" "C]";
    const Image pa = legendPieces(a, 1280, 720).at(0).image, pb = legendPieces(b, 1280, 720).at(0).image;
    // The degree sign's advance differs from U+FFFD's: the bar's piece is narrower.
    EXPECT_LT(pa.width, pb.width);
    EXPECT_EQ(pa.width - pb.width, textWidth(a.title, textSize(1280, 720)) - textWidth(b.title, textSize(1280, 720)));
}

TEST(Font, SvgTextIsValidEscapedUtf8) {
    LinePlot plot;
    plot.title = "Verformung [\xC2\xB5m] <A & B> \xFF";
    plot.xLabel = "t [s]";
    PlotPanel panel;
    panel.yLabel = "temperatur [\xC2\xB0" "C]";
    panel.series.push_back({"Pr\xC3\xBC" "fstand", {0, 1, 2}, {1, 3, 2}});
    plot.panels.push_back(panel);
    // The PNG of the same plot draws the title's µ (its own glyph, not a box).
    LinePlot box = plot;
    box.title = "Verformung [\xEF\xBF\xBDm] <A & B> \xFF";
    EXPECT_GT(compare(plotImage(plot, 800, 500), plotImage(box, 800, 500)).worst, 100);
    if (!drawsPlotDocuments()) return;  // no SVG (built without Cairo)
    const std::string svg = plotDocument(linePlotLayout(plot, 800, 500), PlotDocument::Svg);
    EXPECT_NE(svg.find("Verformung [\xC2\xB5m] &lt;A &amp; B&gt; \xEF\xBF\xBD</text>"), std::string::npos);
    EXPECT_NE(svg.find(">temperatur [\xC2\xB0" "C]</text>"), std::string::npos);
    EXPECT_NE(svg.find(">Pr\xC3\xBC" "fstand</text>"), std::string::npos);
    EXPECT_EQ(validUtf8(svg), svg) << "the whole file is valid UTF-8";
}

}  // namespace font_test
