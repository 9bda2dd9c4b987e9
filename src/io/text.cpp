#include "io/text.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace stripview {

namespace {

// Length of the well-formed UTF-8 sequence at s[i], or 0.
size_t utf8Length(std::string_view s, size_t i, unsigned* codePoint) {
    const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned c = b(i);
    size_t n = 0;
    unsigned cp = 0, min = 0;
    if (c < 0x80) return *codePoint = c, 1;
    if (c >= 0xC2 && c <= 0xDF) n = 2, cp = c & 0x1F, min = 0x80;
    else if (c >= 0xE0 && c <= 0xEF) n = 3, cp = c & 0x0F, min = 0x800;
    else if (c >= 0xF0 && c <= 0xF4) n = 4, cp = c & 0x07, min = 0x10000;
    else return 0;
    if (i + n > s.size()) return 0;
    for (size_t k = 1; k < n; ++k) {
        if ((b(i + k) & 0xC0) != 0x80) return 0;
        cp = cp << 6 | (b(i + k) & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
    *codePoint = cp;
    return n;
}

}  // namespace

std::string printable(std::string_view s, size_t maxBytes) {
    std::string r;
    const size_t end = std::min(s.size(), maxBytes);
    char hex[8];
    for (size_t i = 0; i < end;) {
        unsigned cp = 0;
        const size_t n = utf8Length(s, i, &cp);
        const bool control = n == 0 || cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0);
        if (control) {
            std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned char>(s[i]));
            r += hex;
            ++i;
        } else if (cp == '\\') {
            r += "\\\\";
            ++i;
        } else {
            r.append(s.substr(i, n));
            i += n;
        }
    }
    if (s.size() > maxBytes) r += "...";
    return r;
}

bool isValidUtf8(std::string_view s) {
    for (size_t i = 0; i < s.size();) {
        unsigned cp = 0;
        const size_t n = utf8Length(s, i, &cp);
        if (n == 0) return false;
        i += n;
    }
    return true;
}

std::string closestName(std::string_view word, const std::vector<std::string>& names) {
    std::string best;
    size_t bestDistance = SIZE_MAX;
    std::vector<size_t> row, prev;
    for (const std::string& name : names) {
        // Levenshtein distance, two rows.
        prev.resize(name.size() + 1);
        row.resize(name.size() + 1);
        for (size_t j = 0; j <= name.size(); ++j) prev[j] = j;
        for (size_t i = 1; i <= word.size(); ++i) {
            row[0] = i;
            for (size_t j = 1; j <= name.size(); ++j)
                row[j] = std::min({prev[j] + 1, row[j - 1] + 1, prev[j - 1] + (word[i - 1] != name[j - 1])});
            std::swap(row, prev);
        }
        const size_t d = prev[name.size()];
        if (d < bestDistance) bestDistance = d, best = name;
    }
    const size_t longer = std::max(word.size(), best.size());
    if (best.empty() || bestDistance > 3 || 3 * bestDistance > longer) return "";
    return best;
}

std::string csvCell(std::string_view s) {
    if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

bool hasExtension(const std::string& path, const std::string& ext) {
    if (path.size() < ext.size() + 1 || path[path.size() - ext.size() - 1] != '.') return false;
    for (size_t i = 0; i < ext.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(path[path.size() - ext.size() + i])) != ext[i]) return false;
    return true;
}

}  // namespace stripview
