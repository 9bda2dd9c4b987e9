#include "image/font.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#if STRIPVIEW_FONT_FREETYPE
#include <ft2build.h>
#include FT_FREETYPE_H
#else
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>
#endif

namespace stripview {

namespace font_data {
extern const unsigned char bytes[];  // generated/font_data.cpp (cmake/EmbedFontScript.cmake)
extern const std::size_t size;
}  // namespace font_data

FontFile fontFile() { return {font_data::bytes, font_data::size}; }

namespace {

// One glyph at one size: its coverage bitmap (0..255, w x h) placed at (left, -top) from the
// pen on the baseline, and the pen's advance.
struct Glyph {
    int w = 0, h = 0, left = 0, top = 0;
    float advance = 0;
    std::vector<uint8_t> coverage;
};

// Sizes are quantised to 1/64 pixel, FreeType's 26.6 units, in both backends.
float quantise(float px) { return std::max(1.0f, std::round(px * 64) / 64); }

#if STRIPVIEW_FONT_FREETYPE
class Backend {
public:
    Backend() {
        if (FT_Init_FreeType(&lib_) != 0) throw std::runtime_error("font: FreeType does not start");
        if (FT_New_Memory_Face(lib_, font_data::bytes, FT_Long(font_data::size), 0, &face_) != 0)
            throw std::runtime_error("font: the embedded font is not a font FreeType reads");
        replacement_ = FT_Get_Char_Index(face_, 0xFFFD);
    }
    unsigned index(char32_t c) const {
        const unsigned i = FT_Get_Char_Index(face_, FT_ULong(c));
        return i != 0 ? i : replacement_;
    }
    Glyph render(unsigned index, float px) {
        Glyph g;
        FT_Set_Char_Size(face_, 0, FT_F26Dot6(std::lround(px * 64)), 72, 72);
        if (FT_Load_Glyph(face_, index, FT_LOAD_NO_HINTING | FT_LOAD_RENDER) != 0) return g;
        const FT_GlyphSlot s = face_->glyph;
        g.advance = float(s->linearHoriAdvance) / 65536.0f;
        g.w = int(s->bitmap.width);
        g.h = int(s->bitmap.rows);
        g.left = s->bitmap_left;
        g.top = s->bitmap_top;
        g.coverage.resize(size_t(g.w) * g.h);
        for (int y = 0; y < g.h; ++y)
            std::copy_n(s->bitmap.buffer + y * s->bitmap.pitch, g.w, g.coverage.begin() + size_t(y) * g.w);
        return g;
    }
    FontMetrics metrics(float px) const {
        const float k = px / float(face_->units_per_EM);
        FontMetrics m;
        m.ascent = face_->ascender * k;
        m.descent = -face_->descender * k;
        m.lineHeight = face_->height * k;
        return m;
    }

private:
    FT_Library lib_ = nullptr;
    FT_Face face_ = nullptr;
    unsigned replacement_ = 0;
};
const char* kBackend = "freetype";
#else
class Backend {
public:
    Backend() {
        if (!stbtt_InitFont(&info_, font_data::bytes, stbtt_GetFontOffsetForIndex(font_data::bytes, 0)))
            throw std::runtime_error("font: the embedded font is not a font stb_truetype reads");
        replacement_ = unsigned(stbtt_FindGlyphIndex(&info_, 0xFFFD));
    }
    unsigned index(char32_t c) const {
        const unsigned i = unsigned(stbtt_FindGlyphIndex(&info_, int(c)));
        return i != 0 ? i : replacement_;
    }
    Glyph render(unsigned index, float px) {
        Glyph g;
        const float k = stbtt_ScaleForMappingEmToPixels(&info_, px);
        int advance = 0, lsb = 0, x0 = 0, y0 = 0, x1 = 0, y1 = 0;
        stbtt_GetGlyphHMetrics(&info_, int(index), &advance, &lsb);
        g.advance = advance * k;
        stbtt_GetGlyphBitmapBox(&info_, int(index), k, k, &x0, &y0, &x1, &y1);
        g.w = std::max(0, x1 - x0);
        g.h = std::max(0, y1 - y0);
        g.left = x0;
        g.top = -y0;
        g.coverage.resize(size_t(g.w) * g.h);
        if (g.w > 0 && g.h > 0) stbtt_MakeGlyphBitmap(&info_, g.coverage.data(), g.w, g.h, g.w, k, k, int(index));
        return g;
    }
    FontMetrics metrics(float px) const {
        int ascent = 0, descent = 0, gap = 0;
        stbtt_GetFontVMetrics(&info_, &ascent, &descent, &gap);
        const float k = stbtt_ScaleForMappingEmToPixels(&info_, px);
        FontMetrics m;
        m.ascent = ascent * k;
        m.descent = -descent * k;
        m.lineHeight = (ascent - descent + gap) * k;
        return m;
    }

private:
    stbtt_fontinfo info_{};
    unsigned replacement_ = 0;
};
const char* kBackend = "stb_truetype";
#endif

// The backend and a cache of the glyphs drawn (a video's legend redraws the same ones each
// frame), behind one lock: neither library's face may be used by two threads at once.
class Font {
public:
    static Font& get() {
        static Font font;
        return font;
    }
    std::unique_lock<std::mutex> lock() { return std::unique_lock<std::mutex>(mutex_); }
    // With the lock held.
    const Glyph& glyph(char32_t c, float px) {
        const unsigned i = backend_.index(c);
        const std::pair<unsigned, int> key{i, int(std::lround(px * 64))};
        auto it = cache_.find(key);
        if (it != cache_.end()) return it->second;
        if (cache_.size() > 4096) cache_.clear();
        return cache_.emplace(key, backend_.render(i, px)).first->second;
    }
    FontMetrics metrics(float px) {
        FontMetrics m = backend_.metrics(px);
        m.capHeight = float(glyph(U'H', px).top);
        return m;
    }

private:
    Backend backend_;
    std::mutex mutex_;
    std::map<std::pair<unsigned, int>, Glyph> cache_;
};

}  // namespace

const char* fontBackend() { return kBackend; }

float textSize(int width, int height, float fontScale) {
    return std::max(8.0f, float(std::min(width, height)) / 26.0f * fontScale);
}

FontMetrics fontMetrics(float px) {
    Font& f = Font::get();
    const auto held = f.lock();
    return f.metrics(quantise(px));
}

int lineHeight(float px) { return int(std::ceil(fontMetrics(px).lineHeight)); }

std::u32string decodeUtf8(std::string_view s) {
    std::u32string out;
    out.reserve(s.size());
    size_t i = 0;
    while (i < s.size()) {
        const unsigned char b = static_cast<unsigned char>(s[i]);
        // The sequence's length and the bounds of its second byte (no overlong forms, no
        // surrogates, nothing above U+10FFFF: Unicode's table 3-7).
        int n = 0;
        unsigned char lo = 0x80, hi = 0xBF;
        char32_t c = 0;
        if (b < 0x80) n = 1, c = b;
        else if (b >= 0xC2 && b <= 0xDF) n = 2, c = b & 0x1F;
        else if (b >= 0xE0 && b <= 0xEF) n = 3, c = b & 0x0F, lo = b == 0xE0 ? 0xA0 : 0x80, hi = b == 0xED ? 0x9F : 0xBF;
        else if (b >= 0xF0 && b <= 0xF4) n = 4, c = b & 0x07, lo = b == 0xF0 ? 0x90 : 0x80, hi = b == 0xF4 ? 0x8F : 0xBF;
        if (n == 0) {  // not a lead byte
            out += U'\uFFFD';
            ++i;
            continue;
        }
        size_t k = 1;
        for (; k < size_t(n); ++k) {
            if (i + k >= s.size()) break;
            const unsigned char t = static_cast<unsigned char>(s[i + k]);
            if (t < (k == 1 ? lo : 0x80) || t > (k == 1 ? hi : 0xBF)) break;
            c = (c << 6) | (t & 0x3F);
        }
        out += k == size_t(n) ? c : U'\uFFFD';  // a truncated sequence: one U+FFFD for its bytes
        i += k;
    }
    return out;
}

std::string validUtf8(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char32_t c : decodeUtf8(text)) {
        if ((c < 0x20 && c != U'\t' && c != U'\n') || c == 0x7F) c = 0xFFFD;
        if (c < 0x80) {
            out += char(c);
        } else if (c < 0x800) {
            out += char(0xC0 | (c >> 6)), out += char(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
            out += char(0xE0 | (c >> 12)), out += char(0x80 | ((c >> 6) & 0x3F)), out += char(0x80 | (c & 0x3F));
        } else {
            out += char(0xF0 | (c >> 18)), out += char(0x80 | ((c >> 12) & 0x3F));
            out += char(0x80 | ((c >> 6) & 0x3F)), out += char(0x80 | (c & 0x3F));
        }
    }
    return out;
}

int textWidth(std::string_view text, float px) {
    px = quantise(px);
    Font& f = Font::get();
    const auto held = f.lock();
    float w = 0;
    for (char32_t c : decodeUtf8(text)) w += f.glyph(c, px).advance;
    return int(std::ceil(w - 1e-3f));
}

void drawText(Image& img, int x, int y, std::string_view text, float px, const uint8_t rgb[3]) {
    px = quantise(px);
    Font& f = Font::get();
    const auto held = f.lock();
    const int baseline = y + int(std::lround(f.metrics(px).ascent));
    float pen = float(x);
    for (char32_t c : decodeUtf8(text)) {
        const Glyph& g = f.glyph(c, px);
        const int gx = int(std::lround(pen)) + g.left, gy = baseline - g.top;
        for (int j = std::max(0, -gy); j < g.h && gy + j < img.height; ++j)
            for (int i = std::max(0, -gx); i < g.w && gx + i < img.width; ++i) {
                const int a = g.coverage[size_t(j) * g.w + i];
                if (a == 0) continue;
                uint8_t* p = pixelAt(img, gx + i, gy + j);
                for (int ch = 0; ch < 3; ++ch) p[ch] = uint8_t((rgb[ch] * a + p[ch] * (255 - a) + 127) / 255);
                p[3] = uint8_t(a + (p[3] * (255 - a) + 127) / 255);
            }
        pen += g.advance;
    }
}

}  // namespace stripview
