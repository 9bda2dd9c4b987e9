#include "analysis/study_html.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "analysis/plot_file.hpp"
#include "image/image.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

using json = nlohmann::ordered_json;

// Text and attribute values alike.
std::string escape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string base64(const uint8_t* p, size_t n) {
    static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((n + 2) / 3 * 4);
    for (size_t i = 0; i < n; i += 3) {
        const uint32_t v = uint32_t(p[i]) << 16 | (i + 1 < n ? uint32_t(p[i + 1]) << 8 : 0) | (i + 2 < n ? p[i + 2] : 0);
        out += kAlphabet[v >> 18];
        out += kAlphabet[(v >> 12) & 63];
        out += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
        out += i + 2 < n ? kAlphabet[v & 63] : '=';
    }
    return out;
}

std::string pngUri(const Image& img) {
    const std::vector<uint8_t> png = encodePng(img);
    return "data:image/png;base64," + base64(png.data(), png.size());
}

// Cairo's SVG names its glyphs and clips "glyph-0-1", "clip-1" in every document: inline in one
// page, the second plot's references would find the first's. Each gets its own prefix.
std::string inlineSvg(std::string svg, const std::string& prefix) {
    const size_t start = svg.find("<svg");
    if (start != std::string::npos) svg.erase(0, start);  // no <?xml ...?> inside HTML
    const auto replaceAll = [&](const std::string& from, const std::string& to) {
        for (size_t at = 0; (at = svg.find(from, at)) != std::string::npos; at += to.size()) svg.replace(at, from.size(), to);
    };
    replaceAll("id=\"", "id=\"" + prefix);
    replaceAll("href=\"#", "href=\"#" + prefix);
    replaceAll("url(#", "url(#" + prefix);
    return svg;
}

std::string trendFigure(const PlotLayout& layout, size_t i) {
    const std::string alt = escape(printable(layout.title));
    if (!drawsPlotDocuments())
        return "<img src=\"" + pngUri(drawPlot(layout)) + "\" width=\"" + std::to_string(layout.width) + "\" height=\"" +
               std::to_string(layout.height) + "\" alt=\"" + alt + "\">";
    return inlineSvg(plotDocument(layout, PlotDocument::Svg), "t" + std::to_string(i) + "-");
}

// A cell's text and its exact value (data-v); a null is empty, with no data-v.
std::string cell(const json& v, const StudyColumn& c) {
    if (v.is_null()) return "<td></td>";
    std::string shown, exact;
    if (v.is_number_unsigned()) shown = exact = std::to_string(v.get<uint64_t>());
    else if (v.is_number_integer()) shown = exact = std::to_string(v.get<int64_t>());
    else if (v.is_number()) {
        const double x = v.get<double>();
        exact = exactNumber(x);
        shown = c.kind == "parameter" ? exact : formatValue(x);
    } else {
        shown = exact = v.is_string() ? printable(v.get<std::string>()) : printable(v.dump());
    }
    const std::string title = shown == exact ? "" : " title=\"" + escape(exact) + "\"";
    return "<td data-v=\"" + escape(exact) + "\"" + title + ">" + escape(shown) + "</td>";
}

// "tension 1200 N, misalignment 0.001 m": a map's caption, of the parameters that vary.
std::string parametersOf(const StudyTable& t, size_t row) {
    std::string out;
    for (size_t c = 0; c < t.columns.size(); ++c) {
        const json& v = t.rows[row][c];
        if (t.columns[c].kind != "parameter" || !v.is_number()) continue;
        bool varies = false;
        for (const auto& other : t.rows) varies = varies || (other.back().is_null() && other[c] != v);  // among those read
        if (!varies) continue;
        out += (out.empty() ? "" : ", ") + printable(t.columns[c].quantity) + " " + exactNumber(v.get<double>()) +
               (t.columns[c].unit.empty() ? "" : " " + printable(t.columns[c].unit));
    }
    return out;
}

constexpr const char* kStyle = R"css(
body { font: 14px/1.4 "DejaVu Sans", sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.5em; }
div.table { max-width: 100%; max-height: 75vh; overflow: auto; border: 1px solid #ccc; }
table { border-collapse: collapse; font-variant-numeric: tabular-nums; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; white-space: nowrap; }
th { background: #f2f2f2; cursor: pointer; user-select: none; position: sticky; top: 0; }
th:focus-visible { outline: 2px solid #0072b2; outline-offset: -2px; }
th[aria-sort=ascending]::after { content: " \25B2"; } th[aria-sort=descending]::after { content: " \25BC"; }
td[data-v] { text-align: right; } td:first-child, td:last-child { text-align: left; }
tr.failed td { background: #fdecea; } tr.failed td:last-child { white-space: normal; color: #a00; }
.maps { display: flex; flex-wrap: wrap; gap: 0.8em; } .maps figure { margin: 0; }
figcaption { font-size: 0.85em; max-width: 300px; } figure.trend svg, figure.trend img { max-width: 100%; height: auto; }
)css";

// Sorting by data-v (numbers as numbers, none last, ties in the study's order), the links into
// the viewer (a run's URL resolved against this page, so the viewer finds it from wherever it
// is), and compare for two checked runs (A: the first checked). It formats no number.
constexpr const char* kScript = R"js(
(() => {
  const viewer = document.body.dataset.viewer;
  const table = document.getElementById('study');
  const rows = table.tBodies[0];
  const abs = (u) => new URL(u, location.href).href;
  const open = (a, b) => `${new URL(viewer, location.href).href}?src=${encodeURIComponent(abs(a))}` +
    (b ? `&compare=${encodeURIComponent(abs(b))}` : '');
  for (const a of document.querySelectorAll('a[data-run]')) a.href = open(a.dataset.run);
  const sortBy = (th) => {
    const col = th.cellIndex, numeric = th.dataset.sort === 'number';
    const dir = th.getAttribute('aria-sort') === 'ascending' ? -1 : 1;
    for (const h of th.parentNode.cells) h.removeAttribute('aria-sort');
    th.setAttribute('aria-sort', dir > 0 ? 'ascending' : 'descending');
    const sorted = [...rows.rows].sort((a, b) => {
      const x = a.cells[col].dataset.v, y = b.cells[col].dataset.v, order = a.dataset.i - b.dataset.i;
      if (x === undefined || y === undefined) return (x === undefined) - (y === undefined) || order;
      const d = numeric ? Number(x) - Number(y) : x.localeCompare(y);
      return d * dir || order;
    });
    rows.append(...sorted);
  };
  table.tHead.addEventListener('click', (e) => { if (e.target.closest('th')) sortBy(e.target.closest('th')); });
  table.tHead.addEventListener('keydown', (e) => {  // the keyboard's click: Enter or Space on a focused name
    if ((e.key === 'Enter' || e.key === ' ') && e.target.closest('th')) {
      e.preventDefault();
      sortBy(e.target.closest('th'));
    }
  });
  const button = document.getElementById('compare');
  let picked = [];
  rows.addEventListener('change', (e) => {
    const run = e.target.closest('tr').dataset.run;
    picked = picked.filter((r) => r !== run);
    if (e.target.checked) picked.push(run);
    button.disabled = picked.length !== 2;
  });
  button.addEventListener('click', () => { if (picked.length === 2) location.href = open(picked[0], picked[1]); });
})();
)js";

}  // namespace

std::string urlPathOf(const std::string& path) {
    static const char kHex[] = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') out += char(c);
        else out += std::string("%") + kHex[c >> 4] + kHex[c & 15];
    }
    return out;
}

std::string studyHtml(const StudyTable& t, const StudyHtml& h) {
    if (h.runUrls.size() != t.rows.size()) throw std::invalid_argument("studyHtml: a run URL per row");
    if (!h.maps.empty() && h.maps.size() != t.rows.size()) throw std::invalid_argument("studyHtml: a map per row, or none");
    size_t failed = 0;
    for (const auto& row : t.rows) failed += row.back().is_string();
    std::string o = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                    escape(printable(h.title)) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body data-viewer=\"" +
                    escape(h.viewer) + "\">\n<h1>" + escape(printable(h.title)) + "</h1>\n<p>" +
                    std::to_string(t.rows.size()) + " runs" + (failed ? ", " + std::to_string(failed) + " not read" : "") +
                    ". A click on a run opens it in the web viewer; a click on a column's name sorts by it. "
                    "<button id=\"compare\" disabled>Compare the two checked runs</button></p>\n";
    o += "<div class=\"table\"><table id=\"study\">\n<thead><tr>";
    for (const StudyColumn& c : t.columns)
        o += "<th data-kind=\"" + c.kind + "\" data-sort=\"" +
             (c.kind == "parameter" || c.kind == "number" ? "number" : "text") + "\" scope=\"col\" tabindex=\"0\">" +
             escape(printable(c.name)) + "</th>";
    o += "</tr></thead>\n<tbody>\n";
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const auto& row = t.rows[r];
        const bool bad = row.back().is_string();
        const std::string url = escape(h.runUrls[r]), file = escape(printable(row[0].get<std::string>()));
        o += "<tr data-run=\"" + url + "\" data-i=\"" + std::to_string(r) + "\"" + (bad ? " class=\"failed\"" : "") +
             "><td data-v=\"" + file + "\"><input type=\"checkbox\" class=\"pick\" aria-label=\"compare " + file + "\"" +
             (bad ? " disabled" : "") + "> <a class=\"open\" data-run=\"" + url + "\" href=\"" + url + "\">" + file +
             "</a></td>";
        for (size_t c = 1; c < row.size(); ++c) o += cell(row[c], t.columns[c]);
        o += "</tr>\n";
    }
    o += "</tbody>\n</table></div>\n";
    if (!h.trends.empty()) {
        o += "<h2>Trends</h2>\n";
        for (size_t i = 0; i < h.trends.size(); ++i) o += "<figure class=\"trend\">" + trendFigure(h.trends[i], i) + "</figure>\n";
    }
    if (!h.maps.empty()) {
        o += "<h2>Chain maps</h2>\n<div class=\"maps\">\n";
        for (size_t r = 0; r < t.rows.size(); ++r) {
            const RunMap& m = h.maps[r];
            const std::string url = escape(h.runUrls[r]), caption = escape(parametersOf(t, r));
            o += "<figure data-run=\"" + url + "\"><a class=\"open\" data-run=\"" + url + "\" href=\"" + url + "\">";
            if (m.plot.rows > 0)
                o += "<img src=\"" + pngUri(heatmapImage(m.plot, h.mapWidth, h.mapHeight)) + "\" width=\"" +
                     std::to_string(h.mapWidth) + "\" height=\"" + std::to_string(h.mapHeight) + "\" alt=\"" +
                     escape(m.plot.title) + "\">";
            else
                o += escape(printable(t.rows[r][0].get<std::string>()));
            o += "</a><figcaption>" + caption + (m.plot.rows > 0 ? "" : (caption.empty() ? "" : "<br>") +
                                                                   escape("no map: " + printable(m.error, 200))) +
                 "</figcaption></figure>\n";
        }
        o += "</div>\n";
    }
    o += "<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
    return o;
}

}  // namespace stripview
