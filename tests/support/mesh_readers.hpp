// Small independent readers for the files of chain/mesh_export.hpp, so the tests check what a
// file says rather than what the writer meant: binary PLY (header + records), OBJ lines, and a
// strict little XML parser (well-formedness, entities) with VTK DataArray decoding (ascii, or
// base64 of a UInt64 byte count followed by the values). No python vtk or meshio here.
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/files.hpp"

namespace stripview::test {

// ---- PLY ---------------------------------------------------------------------------------

struct PlyProperty {
    std::string type, name;
    bool list = false;
    std::string countType;  // list only
};

struct PlyElement {
    std::string name;
    size_t count = 0;
    std::vector<PlyProperty> properties;
};

struct PlyFile {
    std::string error;  // empty when it parsed
    std::string format;
    std::vector<std::string> comments;
    std::vector<PlyElement> elements;
    std::map<std::string, std::vector<double>> vertex;  // per scalar vertex property
    std::vector<uint32_t> faces;                        // vertex_indices, 3 per face
    size_t bytesLeft = 0;                               // after the last record (should be 0)
};

inline size_t plyTypeSize(const std::string& t) {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
}

inline double plyValue(const std::string& t, const unsigned char* p) {
    uint64_t u = 0;
    const size_t n = plyTypeSize(t);
    for (size_t i = 0; i < n; ++i) u |= uint64_t(p[i]) << (8 * i);  // little-endian
    if (t == "float" || t == "float32") {
        const uint32_t w = uint32_t(u);
        float f;
        std::memcpy(&f, &w, 4);
        return f;
    }
    if (t == "double" || t == "float64") {
        double d;
        std::memcpy(&d, &u, 8);
        return d;
    }
    if (t == "char" || t == "int8") return double(int8_t(u));
    if (t == "short" || t == "int16") return double(int16_t(u));
    if (t == "int" || t == "int32") return double(int32_t(uint32_t(u)));
    return double(u);
}

inline PlyFile readPly(const std::string& bytes) {
    PlyFile f;
    const size_t end = bytes.find("end_header\n");
    if (bytes.rfind("ply\n", 0) != 0 || end == std::string::npos) {
        f.error = "no ply magic or no end_header";
        return f;
    }
    std::istringstream header(bytes.substr(4, end - 4));
    std::string line;
    while (std::getline(header, line)) {
        std::istringstream w(line);
        std::string key;
        w >> key;
        if (key == "format") {
            std::string version;
            w >> f.format >> version;
            if (version != "1.0") f.error = "format version " + version;
        } else if (key == "comment") {
            f.comments.push_back(line.substr(8));
        } else if (key == "element") {
            PlyElement e;
            w >> e.name >> e.count;
            f.elements.push_back(e);
        } else if (key == "property") {
            if (f.elements.empty()) {
                f.error = "property before element";
                return f;
            }
            PlyProperty p;
            w >> p.type;
            if (p.type == "list") {
                p.list = true;
                w >> p.countType >> p.type;
            }
            w >> p.name;
            if (!plyTypeSize(p.type) || (p.list && !plyTypeSize(p.countType))) {
                f.error = "unknown type in: " + line;
                return f;
            }
            f.elements.back().properties.push_back(p);
        } else {
            f.error = "unknown header line: " + line;
            return f;
        }
    }
    if (f.format != "binary_little_endian") {
        f.error = "format " + f.format;
        return f;
    }
    const unsigned char* p = reinterpret_cast<const unsigned char*>(bytes.data()) + end + 11;
    const unsigned char* stop = reinterpret_cast<const unsigned char*>(bytes.data()) + bytes.size();
    for (const PlyElement& e : f.elements)
        for (size_t r = 0; r < e.count; ++r)
            for (const PlyProperty& prop : e.properties) {
                size_t n = 1;
                if (prop.list) {
                    if (p + plyTypeSize(prop.countType) > stop) return f.error = "truncated", f;
                    n = size_t(plyValue(prop.countType, p));
                    p += plyTypeSize(prop.countType);
                }
                if (p + n * plyTypeSize(prop.type) > stop) return f.error = "truncated", f;
                for (size_t i = 0; i < n; ++i, p += plyTypeSize(prop.type)) {
                    const double v = plyValue(prop.type, p);
                    if (e.name == "vertex" && !prop.list) f.vertex[prop.name].push_back(v);
                    if (e.name == "face" && prop.name == "vertex_indices") f.faces.push_back(uint32_t(v));
                }
                if (e.name == "face" && prop.list && n != 3) return f.error = "a face of " + std::to_string(n), f;
            }
    f.bytesLeft = size_t(stop - p);
    return f;
}

// ---- OBJ ---------------------------------------------------------------------------------

struct ObjFile {
    std::string error;
    std::vector<std::vector<float>> v;   // 3 or 6 numbers each
    std::vector<std::vector<float>> vn;  // 3 each
    std::vector<uint32_t> faceV, faceVn; // 1-based, 3 per face
    std::vector<std::string> groups, objects, comments;
    std::vector<size_t> groupFirstFace;  // face index where each group starts
};

inline ObjFile readObj(const std::string& text) {
    ObjFile f;
    std::istringstream in(text);
    std::string line;
    size_t number = 0;
    auto numbers = [](std::istringstream& w, std::vector<float>& out) {
        std::string tok;
        while (w >> tok) {
            char* end = nullptr;
            out.push_back(std::strtof(tok.c_str(), &end));
            if (*end != '\0') return false;
        }
        return true;
    };
    while (std::getline(in, line)) {
        ++number;
        if (line.empty()) continue;
        if (line[0] == '#') {
            f.comments.push_back(line);
            continue;
        }
        std::istringstream w(line);
        std::string key;
        w >> key;
        std::vector<float> vals;
        if (key == "v") {
            if (!numbers(w, vals) || (vals.size() != 3 && vals.size() != 6))
                return f.error = "line " + std::to_string(number) + ": bad v", f;
            f.v.push_back(vals);
        } else if (key == "vn") {
            if (!numbers(w, vals) || vals.size() != 3) return f.error = "line " + std::to_string(number) + ": bad vn", f;
            f.vn.push_back(vals);
        } else if (key == "f") {
            std::string tok;
            int corners = 0;
            while (w >> tok) {
                unsigned a = 0, b = 0;
                char tail = 0;
                if (std::sscanf(tok.c_str(), "%u//%u%c", &a, &b, &tail) != 2)
                    return f.error = "line " + std::to_string(number) + ": bad corner " + tok, f;
                f.faceV.push_back(a);
                f.faceVn.push_back(b);
                ++corners;
            }
            if (corners != 3) return f.error = "line " + std::to_string(number) + ": not a triangle", f;
        } else if (key == "g") {
            std::string name;
            w >> name;
            f.groups.push_back(name);
            f.groupFirstFace.push_back(f.faceV.size() / 3);
        } else if (key == "o") {
            std::string name;
            w >> name;
            f.objects.push_back(name);
        } else {
            return f.error = "line " + std::to_string(number) + ": unknown statement " + key, f;
        }
    }
    return f;
}

// ---- XML ---------------------------------------------------------------------------------

struct XmlElement {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::string text;  // character data directly inside, entities decoded
    std::vector<XmlElement> children;

    const XmlElement* child(const std::string& n) const {
        for (const XmlElement& c : children)
            if (c.name == n) return &c;
        return nullptr;
    }
    std::vector<const XmlElement*> all(const std::string& n) const {
        std::vector<const XmlElement*> r;
        for (const XmlElement& c : children)
            if (c.name == n) r.push_back(&c);
        return r;
    }
    std::string attr(const std::string& n) const {
        const auto it = attributes.find(n);
        return it == attributes.end() ? std::string() : it->second;
    }
};

// A strict subset of XML 1.0: one optional <?xml ...?> prolog, comments, elements, attributes
// in quotes, the five predefined entities and &#N;. Returns "" or the first problem.
inline std::string parseXml(const std::string& s, XmlElement& root) {
    size_t i = 0;
    auto isName = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' || c == '.'; };
    auto decode = [](const std::string& raw, std::string& out) -> bool {
        out.clear();
        for (size_t k = 0; k < raw.size(); ++k) {
            if (raw[k] == '<') return false;
            if (raw[k] != '&') {
                out += raw[k];
                continue;
            }
            const size_t semi = raw.find(';', k);
            if (semi == std::string::npos) return false;
            const std::string e = raw.substr(k + 1, semi - k - 1);
            if (e == "amp") out += '&';
            else if (e == "lt") out += '<';
            else if (e == "gt") out += '>';
            else if (e == "quot") out += '"';
            else if (e == "apos") out += '\'';
            else if (e.size() > 1 && e[0] == '#' && std::all_of(e.begin() + 1, e.end(), ::isdigit)) out += char(std::atoi(e.c_str() + 1));
            else return false;
            k = semi;
        }
        return true;
    };
    auto skipMisc = [&]() -> std::string {
        for (;;) {
            while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
            if (s.compare(i, 4, "<!--") == 0) {
                const size_t e = s.find("-->", i + 4);
                if (e == std::string::npos) return "unterminated comment";
                if (s.substr(i + 4, e - i - 4).find("--") != std::string::npos) return "-- inside a comment";
                i = e + 3;
            } else {
                return "";
            }
        }
    };
    if (s.compare(0, 5, "<?xml") == 0) {
        const size_t e = s.find("?>");
        if (e == std::string::npos) return "unterminated prolog";
        i = e + 2;
    }
    if (std::string err = skipMisc(); !err.empty()) return err;
    std::vector<XmlElement*> stack;
    bool haveRoot = false;
    while (i < s.size()) {
        if (s[i] != '<') {
            const size_t e = s.find('<', i);
            if (stack.empty()) {
                for (size_t k = i; k < (e == std::string::npos ? s.size() : e); ++k)
                    if (!std::isspace(static_cast<unsigned char>(s[k]))) return "text outside the root element";
            } else {
                std::string text;
                if (!decode(s.substr(i, e - i), text)) return "bad character data in <" + stack.back()->name + ">";
                stack.back()->text += text;
            }
            if (e == std::string::npos) break;
            i = e;
            continue;
        }
        if (s.compare(i, 4, "<!--") == 0) {
            if (std::string err = skipMisc(); !err.empty()) return err;
            continue;
        }
        if (s.compare(i, 2, "</") == 0) {
            size_t k = i + 2;
            while (k < s.size() && isName(s[k])) ++k;
            const std::string name = s.substr(i + 2, k - i - 2);
            while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
            if (k >= s.size() || s[k] != '>') return "bad end tag";
            if (stack.empty() || stack.back()->name != name) return "end tag </" + name + "> does not match";
            stack.pop_back();
            i = k + 1;
            if (stack.empty()) {
                if (std::string err = skipMisc(); !err.empty()) return err;
                if (i != s.size()) return "content after the root element";
            }
            continue;
        }
        size_t k = i + 1;
        while (k < s.size() && isName(s[k])) ++k;
        XmlElement el;
        el.name = s.substr(i + 1, k - i - 1);
        if (el.name.empty()) return "bad start tag at " + std::to_string(i);
        bool selfClosing = false;
        for (;;) {
            while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
            if (k >= s.size()) return "unterminated tag <" + el.name;
            if (s[k] == '>') { ++k; break; }
            if (s.compare(k, 2, "/>") == 0) { k += 2; selfClosing = true; break; }
            size_t n = k;
            while (n < s.size() && isName(s[n])) ++n;
            const std::string an = s.substr(k, n - k);
            if (an.empty() || n + 1 >= s.size() || s[n] != '=' || (s[n + 1] != '"' && s[n + 1] != '\''))
                return "bad attribute in <" + el.name + ">";
            const size_t close = s.find(s[n + 1], n + 2);
            if (close == std::string::npos) return "unterminated attribute " + an;
            std::string value;
            if (!decode(s.substr(n + 2, close - n - 2), value)) return "bad attribute value " + an;
            if (!el.attributes.emplace(an, value).second) return "duplicate attribute " + an;
            k = close + 1;
        }
        i = k;
        XmlElement* placed = nullptr;
        if (stack.empty()) {
            if (haveRoot) return "a second root element";
            haveRoot = true;
            root = el;
            placed = &root;
        } else {
            stack.back()->children.push_back(el);
            placed = &stack.back()->children.back();
        }
        if (!selfClosing) stack.push_back(placed);
        else if (stack.empty()) {
            if (std::string err = skipMisc(); !err.empty()) return err;
            if (i != s.size()) return "content after the root element";
        }
    }
    if (!stack.empty()) return "unclosed <" + stack.back()->name + ">";
    if (!haveRoot) return "no root element";
    return "";
}

inline bool decodeBase64(const std::string& text, std::string& out) {
    static const std::string kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string s;
    for (char c : text)
        if (!std::isspace(static_cast<unsigned char>(c))) s += c;
    if (s.size() % 4 != 0) return false;
    out.clear();
    for (size_t i = 0; i < s.size(); i += 4) {
        uint32_t v = 0;
        int pad = 0;
        for (int k = 0; k < 4; ++k) {
            const char c = s[i + size_t(k)];
            if (c == '=') {
                if (i + 4 != s.size() || k < 2) return false;  // padding only at the very end
                ++pad;
                v <<= 6;
                continue;
            }
            if (pad) return false;
            const size_t d = kAlphabet.find(c);
            if (d == std::string::npos) return false;
            v = v << 6 | uint32_t(d);
        }
        out += char(v >> 16);
        if (pad < 2) out += char((v >> 8) & 0xff);
        if (pad < 1) out += char(v & 0xff);
    }
    return true;
}

// The values of a VTK <DataArray> (Float32, Float64, Int32, UInt8 ...) as doubles.
inline std::string vtkArrayValues(const XmlElement& a, std::vector<double>& values) {
    values.clear();
    const std::string type = a.attr("type"), format = a.attr("format");
    if (format == "ascii") {
        std::istringstream in(a.text);
        std::string tok;
        while (in >> tok) {
            char* end = nullptr;
            values.push_back(std::strtod(tok.c_str(), &end));
            if (*end != '\0') return "bad number " + tok;
        }
        return "";
    }
    if (format != "binary") return "format " + format;
    std::string bytes;
    if (!decodeBase64(a.text, bytes)) return "bad base64";
    if (bytes.size() < 8) return "no header";
    uint64_t count = 0;
    for (int i = 0; i < 8; ++i) count |= uint64_t(static_cast<unsigned char>(bytes[size_t(i)])) << (8 * i);
    if (count != bytes.size() - 8) return "header says " + std::to_string(count) + " bytes, " + std::to_string(bytes.size() - 8) + " follow";
    const std::string plyType = type == "Float32" ? "float" : type == "Float64" ? "double" : type == "Int32" ? "int"
                              : type == "UInt32" ? "uint" : type == "UInt8" ? "uchar" : "";
    if (plyType.empty()) return "type " + type;
    const size_t w = plyTypeSize(plyType);
    if (count % w) return "byte count not a multiple of the type";
    const unsigned char* p = reinterpret_cast<const unsigned char*>(bytes.data()) + 8;
    for (size_t i = 0; i < count / w; ++i) values.push_back(plyValue(plyType, p + i * w));
    return "";
}

}  // namespace stripview::test
