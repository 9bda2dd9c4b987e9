// The one drawer of plot layouts natively: Cairo, into an image surface (PNG, JPEG, the
// viewer's map overlay), an SVG or a PDF surface, with the embedded font through cairo-ft.
#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "analysis/plot.hpp"
#include "analysis/plot_file.hpp"
#include "image/font.hpp"
#include "io/number_format.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

// The embedded DejaVu Sans as a Cairo font face, made once and kept for the process (Cairo
// locks the FreeType face while it uses it, so threads may share it).
struct EmbeddedFace {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    cairo_font_face_t* cairo = nullptr;
    EmbeddedFace() {
        const FontFile f = fontFile();
        if (FT_Init_FreeType(&library) || FT_New_Memory_Face(library, f.data, FT_Long(f.size), 0, &face))
            throw std::runtime_error("plot: FreeType cannot open the embedded font");
        cairo = cairo_ft_font_face_create_for_ft_face(face, 0);
    }
};
const EmbeddedFace& embeddedFace() {
    static const EmbeddedFace face;
    return face;
}

// The text as the font can draw it: valid UTF-8, a character the font lacks as U+FFFD (as
// image/font.hpp draws it), tabs and line feeds as spaces (one line).
std::string drawable(const std::string& text) {
    const FT_Face face = embeddedFace().face;
    std::string out;
    for (char32_t c : decodeUtf8(validUtf8(text))) {
        if (c == U'\t' || c == U'\n') c = U' ';
        if (FT_Get_Char_Index(face, FT_ULong(c)) == 0) c = 0xFFFD;
        // UTF-8 of c
        if (c < 0x80) out += char(c);
        else if (c < 0x800) out += char(0xC0 | (c >> 6)), out += char(0x80 | (c & 0x3F));
        else if (c < 0x10000)
            out += char(0xE0 | (c >> 12)), out += char(0x80 | ((c >> 6) & 0x3F)), out += char(0x80 | (c & 0x3F));
        else
            out += char(0xF0 | (c >> 18)), out += char(0x80 | ((c >> 12) & 0x3F)), out += char(0x80 | ((c >> 6) & 0x3F)),
                out += char(0x80 | (c & 0x3F));
    }
    return out;
}

void setColor(cairo_t* cr, PlotRgba c) { cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0); }

// Where a text item's pen starts: its baseline below the line box's top.
struct Pen {
    double x, y;
};
Pen penOf(const PlotText& t) { return {double(t.x), t.y + fontMetrics(t.px).ascent}; }

void selectFont(cairo_t* cr, float px) {
    cairo_set_font_face(cr, embeddedFace().cairo);
    cairo_set_font_size(cr, px);
}

// The RGBA image as a Cairo surface (premultiplied ARGB32, native order).
cairo_surface_t* surfaceOf(const Image& img) {
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, img.width, img.height);
    cairo_surface_flush(s);
    unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < img.height; ++y) {
        auto* row = reinterpret_cast<uint32_t*>(data + size_t(y) * size_t(stride));
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = pixelAt(img, x, y);
            const uint32_t a = p[3];
            const auto pre = [a](uint32_t v) { return (v * a + 127) / 255; };
            row[x] = (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
        }
    }
    cairo_surface_mark_dirty(s);
    return s;
}

void drawItem(cairo_t* cr, const PlotFill& f) {
    setColor(cr, f.color);
    cairo_rectangle(cr, f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0);
    cairo_fill(cr);
}

void drawItem(cairo_t* cr, const PlotStroke& s) {
    if (s.xy.size() < 2) return;
    setColor(cr, s.color);
    cairo_set_line_width(cr, s.width);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_move_to(cr, s.xy[0], s.xy[1]);
    if (s.xy.size() == 2) cairo_line_to(cr, s.xy[0], s.xy[1]);  // a dot: the round caps of no length
    for (size_t i = 2; i + 1 < s.xy.size(); i += 2) cairo_line_to(cr, s.xy[i], s.xy[i + 1]);
    cairo_stroke(cr);
}

void drawItem(cairo_t* cr, const PlotText& t) {
    const std::string text = drawable(t.text);
    selectFont(cr, t.px);
    const Pen p = penOf(t);
    setColor(cr, t.color);
    cairo_move_to(cr, p.x, p.y);
    cairo_show_text(cr, text.c_str());
}

void drawItem(cairo_t* cr, const PlotCells& c) {
    if (c.cells.width <= 0 || c.cells.height <= 0) return;
    cairo_surface_t* s = surfaceOf(c.cells);
    cairo_save(cr);
    cairo_rectangle(cr, c.x0, c.y0, c.x1 - c.x0, c.y1 - c.y0);
    cairo_clip(cr);
    cairo_translate(cr, c.x0, c.y0);
    cairo_scale(cr, (c.x1 - c.x0) / c.cells.width, (c.y1 - c.y0) / c.cells.height);
    cairo_set_source_surface(cr, s, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
    cairo_surface_destroy(s);
}

// The layout on white: every item in order, grey-antialiased, the text unhinted (the
// outlines and advances image/font.hpp measures with).
void paint(cairo_t* cr, const PlotLayout& layout) {
    cairo_font_options_t* o = cairo_font_options_create();
    cairo_font_options_set_antialias(o, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
    cairo_set_font_options(cr, o);
    cairo_font_options_destroy(o);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_GRAY);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (const PlotItem& item : layout.items) std::visit([cr](const auto& i) { drawItem(cr, i); }, item);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("plot: Cairo: ") + cairo_status_to_string(cairo_status(cr)));
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

std::string xmlEscaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

// The SVG's words as text: a <title>, and each text item as an invisible <text> over its
// glyphs (Cairo draws the glyphs as outlines, which no search or tool reads as words).
std::string svgTextLayer(const PlotLayout& layout) {
    std::string o;
    if (!layout.title.empty()) o += "<title>" + xmlEscaped(drawable(layout.title)) + "</title>\n";
    o += "<g class=\"text\" fill-opacity=\"0\" font-family=\"DejaVu Sans\">\n";
    for (const PlotItem& item : layout.items) {
        const auto* t = std::get_if<PlotText>(&item);
        if (!t) continue;
        const std::string text = drawable(t->text);
        const Pen p = penOf(*t);
        o += "<text x=\"" + formatFixed(p.x, 2) + "\" y=\"" + formatFixed(p.y, 2) + "\" font-size=\"" +
             formatFixed(double(t->px), 2) + "\">" + xmlEscaped(text) + "</text>\n";
    }
    return o + "</g>\n";
}

}  // namespace

Image drawPlot(const PlotLayout& layout) {
    // Cairo draws into the picture's own bytes (ARGB32 rows of width * 4 bytes: the Image's
    // stride), which then only swap red and blue: no second buffer of the picture's size.
    if (cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, layout.width) != layout.width * 4)
        throw std::logic_error("plot: Cairo's ARGB32 rows are not width * 4 bytes");
    Image img = makeImage(layout.width, layout.height);
    cairo_surface_t* s = cairo_image_surface_create_for_data(img.rgba.data(), CAIRO_FORMAT_ARGB32, layout.width,
                                                             layout.height, layout.width * 4);
    cairo_t* cr = cairo_create(s);
    std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> ownS(s, cairo_surface_destroy);
    std::unique_ptr<cairo_t, void (*)(cairo_t*)> ownCr(cr, cairo_destroy);
    paint(cr, layout);
    cairo_surface_flush(s);
    for (size_t p = 0; p < img.rgba.size(); p += 4) {  // opaque (painted on white): no unpremultiplying
        uint32_t argb;
        std::memcpy(&argb, &img.rgba[p], 4);
        img.rgba[p] = uint8_t(argb >> 16), img.rgba[p + 1] = uint8_t(argb >> 8), img.rgba[p + 2] = uint8_t(argb);
        img.rgba[p + 3] = 255;
    }
    return img;
}

std::string plotDocument(const PlotLayout& layout, PlotDocument kind) {
    std::string bytes;
    cairo_surface_t* s = kind == PlotDocument::Pdf
                             ? cairo_pdf_surface_create_for_stream(appendBytes, &bytes, layout.width, layout.height)
                             : cairo_svg_surface_create_for_stream(appendBytes, &bytes, layout.width, layout.height);
    if (kind == PlotDocument::Pdf) {
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, drawable(layout.title).c_str());
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "stripview");
    } else {
        cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PX);
    }
    cairo_t* cr = cairo_create(s);
    std::string layer;
    try {
        paint(cr, layout);
        if (kind == PlotDocument::Svg) layer = svgTextLayer(layout);
    } catch (...) {
        cairo_destroy(cr);
        cairo_surface_destroy(s);
        throw;
    }
    cairo_destroy(cr);
    cairo_surface_finish(s);
    const cairo_status_t status = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("plot: Cairo: ") + cairo_status_to_string(status));
    if (kind == PlotDocument::Svg) {
        const size_t end = bytes.rfind("</svg>");
        if (end == std::string::npos) throw std::runtime_error("plot: Cairo wrote no </svg>");
        bytes.insert(end, layer);
    }
    return bytes;
}

bool drawsPlotDocuments() { return true; }

}  // namespace stripview
