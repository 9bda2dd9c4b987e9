#include "chain/mesh_export.hpp"

#include "chain/body_mesh.hpp"

#include "io/number_format.hpp"
#include "io/text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <map>
#include <tuple>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <type_traits>

namespace stripview {

namespace {

constexpr size_t kChunk = 1 << 20;  // bytes handed to put at a time
constexpr size_t kMaxVertices = size_t(std::numeric_limits<int32_t>::max());  // PLY int, VTP Int32

// Output buffered into ~1 MiB pieces; numbers little-endian whatever the host is.
class Out {
public:
    explicit Out(const PutBytes& put) : put_(put) { buf_.reserve(kChunk + 4096); }
    ~Out() = default;

    void text(std::string_view s) {
        buf_.append(s);
        if (buf_.size() >= kChunk) flush();
    }
    void byte(uint8_t b) { buf_.push_back(char(b)); }
    void u32(uint32_t u) {
        const char b[4] = {char(u & 0xff), char((u >> 8) & 0xff), char((u >> 16) & 0xff), char(u >> 24)};
        buf_.append(b, 4);
    }
    void f32(float v) {
        uint32_t u;
        std::memcpy(&u, &v, 4);
        u32(u);
    }
    // The shortest text that reads back to the same value.
    template <class T>
    void num(T v) {
        if constexpr (std::is_floating_point_v<T>) {
            appendExact(buf_, v);
        } else {
            char b[24];
            const auto r = std::to_chars(b, b + sizeof b, v);
            buf_.append(b, r.ptr);
        }
    }
    void endRecord() {
        if (buf_.size() >= kChunk) flush();
    }
    void flush() {
        if (!buf_.empty()) put_(buf_);
        buf_.clear();
    }
    std::string& buffer() { return buf_; }

private:
    const PutBytes& put_;
    std::string buf_;
};

// One base64 stream into Out: bytes are grouped in threes across calls, so a header and the
// values that follow it are encoded together, as VTK's writer does.
class Base64 {
public:
    explicit Base64(Out& out) : out_(out) {}
    void byte(uint8_t b) {
        pending_[n_++] = b;
        if (n_ == 3) emit();
    }
    void u32(uint32_t u) {
        for (int i = 0; i < 4; ++i) byte(uint8_t(u >> (8 * i)));
    }
    void u64(uint64_t u) {
        for (int i = 0; i < 8; ++i) byte(uint8_t(u >> (8 * i)));
    }
    void value(float v) {
        uint32_t u;
        std::memcpy(&u, &v, 4);
        u32(u);
    }
    void value(int32_t v) { u32(uint32_t(v)); }
    // Pads the last group with '=' (one or two bytes left over).
    void finish() {
        if (n_ == 0) return;
        for (size_t i = n_; i < 3; ++i) pending_[i] = 0;
        char c[4];
        encode(c);
        for (size_t i = n_ + 1; i < 4; ++i) c[i] = '=';
        out_.buffer().append(c, 4);
        n_ = 0;
    }

private:
    void encode(char c[4]) const {
        static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const uint32_t v = uint32_t(pending_[0]) << 16 | uint32_t(pending_[1]) << 8 | pending_[2];
        c[0] = kAlphabet[v >> 18];
        c[1] = kAlphabet[(v >> 12) & 63];
        c[2] = kAlphabet[(v >> 6) & 63];
        c[3] = kAlphabet[v & 63];
    }
    void emit() {
        char c[4];
        encode(c);
        out_.buffer().append(c, 4);
        n_ = 0;
        if (++groups_ % 4096 == 0) out_.endRecord();
    }
    Out& out_;
    uint8_t pending_[3] = {0, 0, 0};
    size_t n_ = 0, groups_ = 0;
};

// Header comments are single lines.
std::string oneLine(const std::string& s) {
    std::string r = s;
    for (char& c : r)
        if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    return r;
}

// Names come from files and the command line: bytes that are not printable UTF-8 (which XML
// 1.0 may not hold) are escaped to \xNN text first (io/text.hpp), then the XML specials.
std::string xmlEscape(const std::string& s) {
    std::string r;
    for (char c : printable(s, s.size())) switch (c) {
            case '&': r += "&amp;"; break;
            case '<': r += "&lt;"; break;
            case '>': r += "&gt;"; break;
            case '"': r += "&quot;"; break;
            case '\'': r += "&apos;"; break;
            default: r += c;
        }
    return r;
}

// XML comments may not hold "--".
std::string xmlComment(const std::string& s) {
    std::string r = printable(s, s.size());
    for (size_t i = r.find("--"); i != std::string::npos; i = r.find("--", i)) r[i + 1] = ' ';
    return r;
}

std::string numberText(double v) { return exactNumber(v); }

std::string fieldLabel(const MeshExportMeta& meta) {
    return oneLine(meta.fieldName) + (meta.fieldUnit.empty() ? "" : " [" + oneLine(meta.fieldUnit) + "]");
}

std::string describe(const MeshExportMeta& meta) {
    return oneLine(meta.source) + ", t = " + numberText(meta.time) + " s, zoom " + numberText(meta.zoom);
}

void check(const DeformedMesh& m, const char* writer) {
    const size_t n = m.vertexCount();
    auto fail = [&](const std::string& what) { throw std::invalid_argument(std::string(writer) + ": " + what); };
    if (m.normals.size() != n || m.field.size() != n || m.plate.size() != n)
        fail("normals, field and plate must have one entry per vertex");
    if (!m.colors.empty() && m.colors.size() != n) fail("colors must be empty or one per vertex");
    for (const PointArray& a : m.arrays)
        if (a.values.size() != n) fail("array " + a.name + " must have one value per vertex");
    if (m.triangles.size() % 3 != 0) fail("triangles must hold 3 indices each");
    if (n > kMaxVertices) fail(std::to_string(n) + " vertices are more than 2^31 - 1");
    if (m.triangles.size() > kMaxVertices) fail("more than 2^31 - 1 triangle indices");
    for (uint32_t i : m.triangles)
        if (i >= n) fail("triangle index " + std::to_string(i) + " past the last vertex");
}

// A PLY property name: letters, digits and '_' (a space would end it), never empty.
std::string propertyName(const std::string& name) {
    std::string r;
    for (char c : name) r += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return r.empty() ? "array" : r;
}

// The arrays' property names, each unlike the fixed properties and the others ("_" appended).
std::vector<std::string> arrayProperties(const DeformedMesh& m, const std::string& part) {
    std::vector<std::string> taken = {"x", "y", "z", "nx", "ny", "nz", "field", part, "red", "green", "blue"}, names;
    for (const PointArray& a : m.arrays) {
        std::string n = propertyName(a.name);
        while (std::find(taken.begin(), taken.end(), n) != taken.end()) n += '_';
        taken.push_back(n);
        names.push_back(n);
    }
    return names;
}

uint8_t colorByte(float c) {
    const float v = c < 0 ? 0 : c > 1 ? 1 : c;
    return uint8_t(v * 255.0f + 0.5f);
}

template <class T, class Get>
void dataArray(Out& o, const char* type, const std::string& name, int components, size_t values, VtpEncoding enc,
               const Get& get) {
    o.text("        <DataArray type=\"");
    o.text(type);
    o.text("\" Name=\"" + xmlEscape(name) + "\"");
    if (components > 1) o.text(" NumberOfComponents=\"" + std::to_string(components) + "\"");
    o.text(enc == VtpEncoding::Ascii ? " format=\"ascii\">\n" : " format=\"binary\">\n");
    if (enc == VtpEncoding::Base64) {
        Base64 b(o);
        b.u64(uint64_t(values) * sizeof(T));
        for (size_t i = 0; i < values; ++i) b.value(T(get(i)));
        b.finish();
        o.text("\n");
    } else {
        const size_t perLine = components > 1 ? size_t(components) : 9;
        for (size_t i = 0; i < values; ++i) {
            o.num(T(get(i)));
            o.byte((i + 1) % perLine == 0 || i + 1 == values ? '\n' : ' ');
            o.endRecord();
        }
    }
    o.text("        </DataArray>\n");
}

}  // namespace

std::string arrayLabel(const std::string& name, const std::string& unit) {
    return name + " [" + (unit.empty() ? "-" : unit) + "]";
}

Mesh weldVertices(const Mesh& mesh) {
    // Exact equality of every float: the generators compute a shared corner by one formula,
    // and a vertex that differs in any bit keeps its own (never a wrong merge).
    using Key = std::tuple<float, float, float, float, float, float, float, float>;
    std::map<Key, uint32_t> index;
    std::vector<uint32_t> remap(mesh.vertexCount());
    const bool uv = mesh.texcoords.size() == mesh.vertexCount();
    Mesh out;
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        const glm::vec3& p = mesh.positions[v];
        const glm::vec3& n = mesh.normals[v];
        const glm::vec2 t = uv ? mesh.texcoords[v] : glm::vec2(0);
        const auto [it, added] = index.emplace(Key{p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y}, uint32_t(out.vertexCount()));
        if (added) {
            out.positions.push_back(p);
            out.normals.push_back(n);
            if (uv) out.texcoords.push_back(t);
        }
        remap[v] = it->second;
    }
    out.indices.reserve(mesh.indices.size());
    for (uint32_t i : mesh.indices) out.indices.push_back(remap.at(i));
    return out;
}

std::vector<float> plateValues(const ChainInfo& info, const std::vector<Mesh>& typeMeshes,
                               const std::vector<StripState>& states, const std::vector<HermiteValues>& perPlate,
                               const DeformOptions& options) {
    if (states.size() != info.plateCount() || perPlate.size() != info.plateCount() ||
        typeMeshes.size() != info.types.size())
        throw std::invalid_argument("plateValues: " + std::to_string(perPlate.size()) + " values and " +
                                    std::to_string(states.size()) + " states for " +
                                    std::to_string(info.plateCount()) + " plates");
    std::vector<float> values;
    for (size_t i = 0; i < states.size(); ++i) {
        if (!isDrawable(states[i])) continue;
        const Mesh& mesh = typeMeshes.at(info.plateType[i]);
        const double l = info.types[info.plateType[i]].pitch;
        for (const glm::vec3& r : mesh.positions) {
            const double x = options.rigidEnds ? std::clamp(double(r.x), -l / 2, l / 2) : double(r.x);
            values.push_back(float(hermiteAt(perPlate[i], axialCoordinate(x, l))));
        }
    }
    return values;
}

DeformedMesh placeBodies(const ChainInfo& info, const std::vector<Mesh>& bodyMeshes,
                         const std::vector<BodyPose>& poses, const std::vector<uint8_t>& include) {
    DeformedMesh m;
    appendBodies(m, info, bodyMeshes, poses, include);
    for (uint32_t& j : m.plate) j -= uint32_t(info.plateCount());
    return m;
}

void appendBodies(DeformedMesh& m, const ChainInfo& info, const std::vector<Mesh>& bodyMeshes,
                  const std::vector<BodyPose>& poses, const std::vector<uint8_t>& include) {
    if (poses.size() != info.bodyCount() || bodyMeshes.size() != info.bodyTypes.size() ||
        (!include.empty() && include.size() != poses.size()))
        throw std::invalid_argument("appendBodies: " + std::to_string(poses.size()) + " poses, " +
                                    std::to_string(bodyMeshes.size()) + " meshes for " +
                                    std::to_string(info.bodyCount()) + " bodies of " +
                                    std::to_string(info.bodyTypes.size()) + " types");
    for (size_t j = 0; j < poses.size(); ++j) {
        if (!include.empty() && !include[j]) continue;
        const Mesh& mesh = bodyMeshes.at(info.bodyType[j]);
        const uint32_t base = uint32_t(m.vertexCount());
        if (m.vertexCount() + mesh.vertexCount() > kMaxVertices)
            throw std::invalid_argument("appendBodies: more than 2^31 - 1 vertices");
        for (size_t v = 0; v < mesh.vertexCount(); ++v) {
            m.positions.emplace_back(placePoint(poses[j], glm::dvec3(mesh.positions[v])));
            m.normals.emplace_back(poses[j].orientation * glm::dvec3(mesh.normals[v]));
            m.field.push_back(float(poses[j].field));
            m.plate.push_back(uint32_t(info.plateCount() + j));
        }
        for (uint32_t i : mesh.indices) m.triangles.push_back(base + i);
    }
}

DeformedMesh deformPlates(const ChainInfo& info, const std::vector<Mesh>& typeMeshes,
                          const std::vector<StripState>& states, double zoom, const DeformOptions& options,
                          const std::function<void(size_t done, size_t total)>& progress) {
    if (states.size() != info.plateCount())
        throw std::invalid_argument("deformPlates: " + std::to_string(states.size()) + " states for " +
                                    std::to_string(info.plateCount()) + " plates");
    if (typeMeshes.size() != info.types.size())
        throw std::invalid_argument("deformPlates: " + std::to_string(typeMeshes.size()) + " meshes for " +
                                    std::to_string(info.types.size()) + " plate types");
    size_t vertices = 0, indices = 0;
    for (size_t i = 0; i < states.size(); ++i) {
        if (info.plateType[i] >= typeMeshes.size())
            throw std::invalid_argument("deformPlates: plate " + std::to_string(i) + " has no plate type");
        if (!isDrawable(states[i])) continue;
        vertices += typeMeshes[info.plateType[i]].vertexCount();
        indices += typeMeshes[info.plateType[i]].indices.size();
    }
    if (vertices > kMaxVertices)
        throw std::invalid_argument("deformPlates: " + std::to_string(vertices) + " vertices are more than 2^31 - 1");

    DeformedMesh m;
    m.positions.reserve(vertices);
    m.normals.reserve(vertices);
    m.field.reserve(vertices);
    m.plate.reserve(vertices);
    m.triangles.reserve(indices);
    for (size_t i = 0; i < states.size(); ++i) {
        if (isDrawable(states[i])) {
            const Mesh& mesh = typeMeshes[info.plateType[i]];
            const double l = info.types[info.plateType[i]].pitch;
            const StripFrame<double> f = prepareStrip(states[i], l, zoom);
            const uint32_t base = uint32_t(m.positions.size());
            for (size_t v = 0; v < mesh.vertexCount(); ++v) {
                const DeformedVertex<double> d =
                    deformVertex(f, l, glm::dvec3(mesh.positions[v]), glm::dvec3(mesh.normals[v]), options);
                m.positions.emplace_back(d.position);
                m.normals.emplace_back(d.normal);
                m.field.push_back(float(d.field));
                m.plate.push_back(uint32_t(i));
            }
            for (uint32_t index : mesh.indices) m.triangles.push_back(base + index);
        }
        if (progress) progress(i + 1, states.size());
    }
    return m;
}

MeshFormat parseMeshFormat(const std::string& name) {
    if (name == "ply") return MeshFormat::Ply;
    if (name == "obj") return MeshFormat::Obj;
    if (name == "vtp") return MeshFormat::Vtp;
    if (name == "vtm") return MeshFormat::Vtm;
    throw std::invalid_argument("expected ply|obj|vtp|vtm, got '" + name + "'");
}

const char* meshFormatName(MeshFormat format) {
    switch (format) {
        case MeshFormat::Ply: return "ply";
        case MeshFormat::Obj: return "obj";
        case MeshFormat::Vtp: return "vtp";
        case MeshFormat::Vtm: return "vtm";
    }
    return "?";
}

void writePly(const DeformedMesh& m, const MeshExportMeta& meta, const PutBytes& put) {
    check(m, "writePly");
    const bool colors = !m.colors.empty();
    Out o(put);
    o.text("ply\nformat binary_little_endian 1.0\ncomment stripview: " + describe(meta) + "\ncomment field: " +
           fieldLabel(meta) + " (the vertex property \"field\")\n");
    const std::string part = propertyName(meta.partName.empty() ? "plate" : meta.partName);
    const std::vector<std::string> names = arrayProperties(m, part);
    for (size_t a = 0; a < names.size(); ++a)
        o.text("comment array " + names[a] + ": " + oneLine(arrayLabel(m.arrays[a].name, m.arrays[a].unit)) + "\n");
    o.text("element vertex " + std::to_string(m.vertexCount()) +
           "\nproperty float x\nproperty float y\nproperty float z\n"
           "property float nx\nproperty float ny\nproperty float nz\n"
           "property float field\nproperty int " + part + "\n");
    for (const std::string& n : names) o.text("property float " + n + "\n");
    if (colors) o.text("property uchar red\nproperty uchar green\nproperty uchar blue\n");
    o.text("element face " + std::to_string(m.triangleCount()) +
           "\nproperty list uchar int vertex_indices\nend_header\n");
    for (size_t i = 0; i < m.vertexCount(); ++i) {
        for (int k = 0; k < 3; ++k) o.f32(m.positions[i][k]);
        for (int k = 0; k < 3; ++k) o.f32(m.normals[i][k]);
        o.f32(m.field[i]);
        o.u32(m.plate[i]);
        for (const PointArray& a : m.arrays) o.f32(a.values[i]);
        if (colors)
            for (int k = 0; k < 3; ++k) o.byte(colorByte(m.colors[i][k]));
        o.endRecord();
    }
    for (size_t t = 0; t < m.triangleCount(); ++t) {
        o.byte(3);
        for (int k = 0; k < 3; ++k) o.u32(m.triangles[3 * t + size_t(k)]);
        o.endRecord();
    }
    o.flush();
}

namespace {

// One object of an OBJ file: its vertices, normals and faces, numbered on after `base` vertices
// of the objects before it, a "g <group>_<i>" line where the part index changes.
void objObject(Out& o, const DeformedMesh& m, const char* object, const char* group, size_t base) {
    const bool colors = !m.colors.empty();
    o.text(std::string("o ") + object + "\n");
    for (size_t i = 0; i < m.vertexCount(); ++i) {
        o.text("v");
        for (int k = 0; k < 3; ++k) o.byte(' '), o.num(m.positions[i][k]);
        if (colors)
            for (int k = 0; k < 3; ++k) o.byte(' '), o.num(m.colors[i][k]);
        o.byte('\n');
        o.endRecord();
    }
    for (size_t i = 0; i < m.vertexCount(); ++i) {
        o.text("vn");
        for (int k = 0; k < 3; ++k) o.byte(' '), o.num(m.normals[i][k]);
        o.byte('\n');
        o.endRecord();
    }
    for (size_t t = 0; t < m.triangleCount(); ++t) {
        if (t == 0 || m.trianglePlate(t) != m.trianglePlate(t - 1)) {
            o.text(std::string("g ") + group + "_");
            o.num(m.trianglePlate(t));
            o.byte('\n');
        }
        o.byte('f');
        for (int k = 0; k < 3; ++k) {
            const size_t v = m.triangles[3 * t + size_t(k)] + base + 1;
            o.byte(' ');
            o.num(v);
            o.text("//");
            o.num(v);
        }
        o.byte('\n');
        o.endRecord();
    }
}

}  // namespace

void writeObj(const DeformedMesh& m, const MeshExportMeta& meta, const PutBytes& put, const DeformedMesh* bodies) {
    check(m, "writeObj");
    if (bodies) check(*bodies, "writeObj");
    if (bodies && m.colors.empty() != bodies->colors.empty())
        throw std::invalid_argument("writeObj: plates and bodies must both have colours or neither");
    if (bodies && m.vertexCount() + bodies->vertexCount() > kMaxVertices)
        throw std::invalid_argument("writeObj: more than 2^31 - 1 vertices");
    const bool colors = !m.colors.empty();
    Out o(put);
    o.text("# stripview: " + describe(meta) + "\n# field: " + fieldLabel(meta) +
           (colors ? " in the vertex colours (v x y z r g b)\n" : " (not written: OBJ has no vertex scalars)\n") +
           "# " + std::to_string(m.vertexCount()) + " vertices, " + std::to_string(m.triangleCount()) +
           " triangles, one group per plate\n");
    if (bodies)
        o.text("# bodies: " + std::to_string(bodies->vertexCount()) + " vertices, " +
               std::to_string(bodies->triangleCount()) + " triangles, one group per body\n");
    objObject(o, m, "plates", "plate", 0);
    if (bodies) objObject(o, *bodies, "bodies", "body", m.vertexCount());
    o.flush();
}

void writeVtp(const DeformedMesh& m, const MeshExportMeta& meta, const PutBytes& put, VtpEncoding enc) {
    check(m, "writeVtp");
    // Without arrays the `field` under meta.fieldName, or no scalars at all where it is "".
    const std::string& field = meta.fieldName;
    const std::string scalars = !m.arrays.empty() ? (meta.scalars.empty() ? arrayLabel(m.arrays[0].name, m.arrays[0].unit)
                                                                         : meta.scalars)
                                                  : field;
    const std::string part = meta.partName.empty() ? "plate" : meta.partName;
    const size_t nv = m.vertexCount(), nt = m.triangleCount();
    Out o(put);
    o.text("<?xml version=\"1.0\"?>\n<!-- stripview: " + xmlComment(describe(meta) + "; field: " + fieldLabel(meta)) +
           " -->\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
           "  <PolyData>\n    <FieldData>\n"
           "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">" +
           numberText(meta.time) +
           "</DataArray>\n    </FieldData>\n"
           "    <Piece NumberOfPoints=\"" + std::to_string(nv) +
           "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(nt) +
           "\">\n      <PointData" + (scalars.empty() ? "" : " Scalars=\"" + xmlEscape(scalars) + "\"") +
           " Normals=\"Normals\">\n");
    dataArray<float>(o, "Float32", "Normals", 3, 3 * nv, enc, [&](size_t i) { return m.normals[i / 3][int(i % 3)]; });
    if (m.arrays.empty() && !field.empty()) dataArray<float>(o, "Float32", field, 1, nv, enc, [&](size_t i) { return m.field[i]; });
    for (const PointArray& a : m.arrays)
        dataArray<float>(o, "Float32", arrayLabel(a.name, a.unit), 1, nv, enc, [&](size_t i) { return a.values[i]; });
    o.text("      </PointData>\n      <CellData Scalars=\"" + xmlEscape(part) + "\">\n");
    dataArray<int32_t>(o, "Int32", part, 1, nt, enc, [&](size_t t) { return m.trianglePlate(t); });
    o.text("      </CellData>\n      <Points>\n");
    dataArray<float>(o, "Float32", "Points", 3, 3 * nv, enc, [&](size_t i) { return m.positions[i / 3][int(i % 3)]; });
    o.text("      </Points>\n      <Polys>\n");
    dataArray<int32_t>(o, "Int32", "connectivity", 1, 3 * nt, enc, [&](size_t i) { return m.triangles[i]; });
    dataArray<int32_t>(o, "Int32", "offsets", 1, nt, enc, [&](size_t t) { return 3 * (t + 1); });
    o.text("      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n");
    o.flush();
}

uint64_t textBytesBound(MeshFormat format, const DeformedMesh& m, const DeformedMesh* bodies) {
    constexpr uint64_t kFloat = 18, kInt = 11;  // "-1.23456789e-38 " at most, a 32-bit int and a space
    const auto groups = [](const DeformedMesh& d) {
        uint64_t n = 0;
        for (size_t t = 0; t < d.triangleCount(); ++t) n += t == 0 || d.trianglePlate(t) != d.trianglePlate(t - 1);
        return n;
    };
    const auto obj = [&](const DeformedMesh& d) {
        const uint64_t v = d.vertexCount(), t = d.triangleCount();
        return 64 + v * (2 + 3 * kFloat + (d.colors.empty() ? 0 : 3 * kFloat)) + v * (3 + 3 * kFloat) +
               t * (2 + 3 * (1 + 2 * kInt + 2)) + groups(d) * (12 + kInt);
    };
    if (format == MeshFormat::Obj) return 1024 + obj(m) + (bodies ? obj(*bodies) : 0);
    const uint64_t v = m.vertexCount(), t = m.triangleCount();
    const uint64_t arrays = m.arrays.empty() ? 1 : m.arrays.size();
    return 4096 + 256 * (arrays + 6) + v * (6 + arrays) * kFloat + t * 5 * kInt;
}

void writePvd(const std::vector<PvdEntry>& entries, const PutBytes& put) {
    Out o(put);
    o.text("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n");
    for (const PvdEntry& e : entries)
        o.text("    <DataSet timestep=\"" + numberText(e.time) + "\" group=\"\" part=\"0\" file=\"" + xmlEscape(e.file) +
               "\"/>\n");
    o.text("  </Collection>\n</VTKFile>\n");
    o.flush();
}

void writeVtm(const std::vector<VtmBlock>& blocks, const MeshExportMeta& meta, const PutBytes& put) {
    Out o(put);
    o.text("<?xml version=\"1.0\"?>\n<!-- stripview: " + xmlComment(describe(meta)) + " -->\n<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" "
           "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <vtkMultiBlockDataSet>\n");
    for (size_t i = 0; i < blocks.size(); ++i)
        o.text("    <DataSet index=\"" + std::to_string(i) + "\" name=\"" + xmlEscape(blocks[i].name) + "\" file=\"" +
               xmlEscape(blocks[i].file) + "\"/>\n");
    o.text("  </vtkMultiBlockDataSet>\n</VTKFile>\n");
    o.flush();
}

void exportMesh(const std::string& path, MeshFormat format, const DeformedMesh& mesh, const MeshExportMeta& meta,
                VtpEncoding encoding, const OutputOptions& options) {
    writeAtomically(path, [&](const PutBytes& put) {
        switch (format) {
            case MeshFormat::Ply: writePly(mesh, meta, put); break;
            case MeshFormat::Obj: writeObj(mesh, meta, put); break;
            case MeshFormat::Vtp: writeVtp(mesh, meta, put, encoding); break;
            case MeshFormat::Vtm: throw std::invalid_argument("exportMesh: a .vtm's blocks are files of their own");
        }
    }, options);
}

}  // namespace stripview
