// Mesh export (chain/mesh_export.hpp): deformPlates against the CPU core vertex by vertex, the
// zoom 0 rest shape, and each writer read back by the independent readers of
// support/mesh_readers.hpp (PLY header and records, OBJ lines, VTP as well-formed XML with
// decoded arrays, PVD entries).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "chain/body_mesh.hpp"
#include "chain/demo_chain.hpp"
#include "chain/mesh_export.hpp"
#include "chain/plate_mesh.hpp"
#include "support/mesh_readers.hpp"
#include "support/temp_dir.hpp"

using namespace stripview;
using namespace stripview::test;

namespace {

// A small demo chain (100 plates, two pitches mixed) at frame 1, coarse meshes.
struct Fixture {
    DemoChain chain{[] {
        DemoParams p;
        p.links = 50;
        p.platesAcross = 2;
        p.frames = 3;
        return p;
    }()};
    std::vector<Mesh> meshes;
    std::vector<StripState> states;
    DeformOptions options;
    Fixture() {
        for (const PlateType& t : chain.info().types) meshes.push_back(makePlateMesh(t, tessellation("coarse")));
        chain.readFrame(1, states);
    }
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

std::string collect(const std::function<void(const PutBytes&)>& write) {
    std::string bytes;
    write([&](const std::string& piece) { bytes += piece; });
    return bytes;
}

// The CPU core on one plate, as the test computes it itself.
std::vector<DeformedVertex<double>> corePlate(const ChainInfo& info, const std::vector<Mesh>& meshes,
                                              const StripState& s, uint32_t plate, double zoom,
                                              const DeformOptions& o) {
    const uint32_t type = info.plateType[plate];
    const double l = info.types[type].pitch;
    const StripFrame<double> f = prepareStrip(s, l, zoom);
    std::vector<DeformedVertex<double>> r;
    for (size_t v = 0; v < meshes[type].vertexCount(); ++v)
        r.push_back(deformVertex(f, l, glm::dvec3(meshes[type].positions[v]), glm::dvec3(meshes[type].normals[v]), o));
    return r;
}

// A tiny hand-made mesh: n vertices (n = 1, 2, 3 exercise every base64 tail), one triangle when
// n >= 3, colours when asked.
DeformedMesh tinyMesh(size_t n, bool colors) {
    DeformedMesh m;
    for (size_t i = 0; i < n; ++i) {
        m.positions.push_back({0.1f * float(i), -0.25f, 1e-7f * float(i + 1)});
        m.normals.push_back(glm::normalize(glm::vec3(1, float(i), 2)));
        m.field.push_back(-3.5f + float(i));
        m.plate.push_back(uint32_t(7 + i / 2));
        if (colors) m.colors.push_back({float(i) / 3, 0.5f, 1.0f});
    }
    if (n >= 3) m.triangles = {0, 1, 2};
    return m;
}

MeshExportMeta meta() {
    MeshExportMeta m;
    m.source = "test <chain> & \"co\" -- x";
    m.fieldName = "stress";
    m.fieldUnit = "MPa";
    m.time = 0.0125;
    m.zoom = 50;
    return m;
}

}  // namespace

TEST(DeformPlates, EveryVertexIsTheCoreResult) {
    const Fixture& f = fixture();
    const ChainInfo& info = f.chain.info();
    ASSERT_EQ(info.types.size(), 2u);  // mixed pitch: both meshes are used
    const double zoom = 80;
    DeformOptions o;
    o.normal = NormalMode::Rotated;
    o.mode = KinematicsMode::Simplified;
    size_t progressCalls = 0;
    const DeformedMesh m = deformPlates(info, f.meshes, f.states, zoom, o, [&](size_t done, size_t total) {
        EXPECT_EQ(done, ++progressCalls);
        EXPECT_EQ(total, info.plateCount());
    });
    EXPECT_EQ(progressCalls, info.plateCount());
    size_t v = 0, t = 0;
    for (uint32_t p = 0; p < info.plateCount(); ++p) {
        const Mesh& mesh = f.meshes[info.plateType[p]];
        const auto core = corePlate(info, f.meshes, f.states[p], p, zoom, o);
        for (size_t i = 0; i < core.size(); ++i, ++v) {
            ASSERT_LT(v, m.vertexCount());
            EXPECT_EQ(m.positions[v], glm::vec3(core[i].position)) << "plate " << p << " vertex " << i;
            EXPECT_EQ(m.normals[v], glm::vec3(core[i].normal));
            EXPECT_EQ(m.field[v], float(core[i].field));
            EXPECT_EQ(m.plate[v], p);
        }
        for (size_t i = 0; i < mesh.indices.size(); ++i, ++t) EXPECT_EQ(m.triangles[t], v - core.size() + mesh.indices[i]);
    }
    EXPECT_EQ(v, m.vertexCount());
    EXPECT_EQ(t, m.triangles.size());
    EXPECT_TRUE(m.colors.empty());
}

TEST(DeformPlates, SkipsPlatesThatAreNotFinite) {
    const Fixture& f = fixture();
    const ChainInfo& info = f.chain.info();
    std::vector<StripState> states = f.states;
    states[3].phi1 = NAN;
    states[40].B.y = INFINITY;
    const DeformedMesh all = deformPlates(info, f.meshes, f.states, 10, {});
    const DeformedMesh m = deformPlates(info, f.meshes, states, 10, {});
    const size_t gone = f.meshes[info.plateType[3]].vertexCount() + f.meshes[info.plateType[40]].vertexCount();
    EXPECT_EQ(m.vertexCount(), all.vertexCount() - gone);
    const std::set<uint32_t> plates(m.plate.begin(), m.plate.end());
    EXPECT_EQ(plates.size(), info.plateCount() - 2);
    EXPECT_EQ(plates.count(3), 0u);
    EXPECT_EQ(plates.count(40), 0u);
    for (const glm::vec3& p : m.positions) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    for (uint32_t i : m.triangles) ASSERT_LT(i, m.vertexCount());
}

TEST(DeformPlates, RejectsMismatchedInputs) {
    const Fixture& f = fixture();
    std::vector<StripState> fewer(f.states.begin(), f.states.end() - 1);
    EXPECT_THROW(deformPlates(f.chain.info(), f.meshes, fewer, 1, {}), std::invalid_argument);
    std::vector<Mesh> one(f.meshes.begin(), f.meshes.begin() + 1);
    EXPECT_THROW(deformPlates(f.chain.info(), one, f.states, 1, {}), std::invalid_argument);
}

// Zoom 0 is the rigidly placed rest shape: every plate is its rest mesh moved rigidly (all
// distances between its vertices kept), whatever the extension, bending and twist about the mean.
TEST(DeformPlates, ZoomZeroIsTheRigidlyPlacedRestShape) {
    const Fixture& f = fixture();
    const ChainInfo& info = f.chain.info();
    const DeformedMesh m = deformPlates(info, f.meshes, f.states, 0, {});
    const DeformedMesh k = deformPlates(info, f.meshes, f.states, 100, {});
    std::vector<StripState> other = f.states;  // same chord midpoint, direction and mean twist
    for (StripState& s : other) {
        const glm::dvec3 M = (s.A + s.B) / 2.0, d = (s.B - s.A) * 0.5 * 1.01;
        s.A = M - d;
        s.B = M + d;
        const double mean = (s.phi0 + s.phi1) / 2;
        s.phi0 = mean - 0.02;
        s.phi1 = mean + 0.02;
        s.du0 += 0.03;
        s.du1 -= 0.01;
    }
    const DeformedMesh o = deformPlates(info, f.meshes, other, 0, {});
    ASSERT_EQ(m.vertexCount(), o.vertexCount());
    size_t base = 0;
    double worst = 0, worstZoomed = 0;
    for (uint32_t p = 0; p < info.plateCount(); ++p) {
        const Mesh& rest = f.meshes[info.plateType[p]];
        const size_t n = rest.vertexCount();
        for (size_t i = 0; i < n; i += 7)
            for (size_t j = i + 3; j < n; j += 11) {
                const double d0 = glm::distance(glm::dvec3(rest.positions[i]), glm::dvec3(rest.positions[j]));
                const double d = glm::distance(glm::dvec3(m.positions[base + i]), glm::dvec3(m.positions[base + j]));
                const double dz = glm::distance(glm::dvec3(k.positions[base + i]), glm::dvec3(k.positions[base + j]));
                worst = std::max(worst, std::abs(d - d0));
                worstZoomed = std::max(worstZoomed, std::abs(dz - d0));
            }
        for (size_t i = 0; i < n; ++i) {
            ASSERT_LT(glm::distance(m.positions[base + i], o.positions[base + i]), 1e-7f) << "plate " << p;
            // A rigid motion turns normals with the mesh: the angle between two stays.
            const float rest01 = glm::dot(rest.normals[i], rest.normals[0]);
            ASSERT_NEAR(glm::dot(m.normals[base + i], m.normals[base]), rest01, 1e-5f);
        }
        base += n;
    }
    // Float positions ~0.1 m from the origin: distances to a few 1e-8 m. Zoom 100 changes them.
    EXPECT_LT(worst, 5e-8);
    EXPECT_GT(worstZoomed, 1e-6);
}

TEST(MeshExport, PlyReadsBackExactly) {
    const Fixture& f = fixture();
    const ChainInfo& info = f.chain.info();
    DeformedMesh m = deformPlates(info, f.meshes, f.states, 100, {});
    for (bool colors : {false, true}) {
        SCOPED_TRACE(colors ? "with colours" : "plain");
        if (colors) {
            m.colors.resize(m.vertexCount());
            for (size_t i = 0; i < m.vertexCount(); ++i) m.colors[i] = {float(i % 256) / 255, 0.0f, 1.0f};
        }
        const std::string bytes = collect([&](const PutBytes& put) { writePly(m, meta(), put); });
        const PlyFile ply = readPly(bytes);
        ASSERT_EQ(ply.error, "");
        EXPECT_EQ(ply.bytesLeft, 0u);
        ASSERT_EQ(ply.elements.size(), 2u);
        EXPECT_EQ(ply.elements[0].name, "vertex");
        EXPECT_EQ(ply.elements[0].count, m.vertexCount());
        EXPECT_EQ(ply.elements[1].name, "face");
        EXPECT_EQ(ply.elements[1].count, m.triangleCount());
        std::vector<std::string> names;
        for (const PlyProperty& p : ply.elements[0].properties) names.push_back(p.type + " " + p.name);
        std::vector<std::string> expected = {"float x", "float y", "float z", "float nx", "float ny",
                                             "float nz", "float field", "int plate"};
        if (colors) expected.insert(expected.end(), {"uchar red", "uchar green", "uchar blue"});
        EXPECT_EQ(names, expected);
        ASSERT_EQ(ply.elements[1].properties.size(), 1u);
        EXPECT_TRUE(ply.elements[1].properties[0].list);
        EXPECT_EQ(ply.elements[1].properties[0].countType, "uchar");
        EXPECT_EQ(ply.elements[1].properties[0].type, "int");
        ASSERT_EQ(ply.comments.size(), 2u);
        EXPECT_NE(ply.comments[0].find("t = 0.0125 s, zoom 50"), std::string::npos) << ply.comments[0];
        EXPECT_NE(ply.comments[1].find("stress [MPa]"), std::string::npos) << ply.comments[1];

        // Values against the CPU core directly, not against the mesh the writer got.
        size_t v = 0;
        for (uint32_t p = 0; p < info.plateCount(); ++p)
            for (const DeformedVertex<double>& c : corePlate(info, f.meshes, f.states[p], p, 100, {})) {
                ASSERT_EQ(float(ply.vertex.at("x")[v]), float(c.position.x)) << v;
                ASSERT_EQ(float(ply.vertex.at("y")[v]), float(c.position.y)) << v;
                ASSERT_EQ(float(ply.vertex.at("z")[v]), float(c.position.z)) << v;
                ASSERT_EQ(float(ply.vertex.at("nz")[v]), float(c.normal.z)) << v;
                ASSERT_EQ(float(ply.vertex.at("field")[v]), float(c.field)) << v;
                ASSERT_EQ(ply.vertex.at("plate")[v], double(p));
                if (colors) {
                    ASSERT_EQ(ply.vertex.at("red")[v], double(v % 256));
                    ASSERT_EQ(ply.vertex.at("blue")[v], 255.0);
                }
                ++v;
            }
        EXPECT_EQ(ply.faces, m.triangles);
    }
}

TEST(MeshExport, ObjReadsBack) {
    const Fixture& f = fixture();
    const ChainInfo& info = f.chain.info();
    std::vector<StripState> states = f.states;
    states[5].du0 = NAN;  // a gap in the plate numbers: groups follow the plate ids
    DeformedMesh m = deformPlates(info, f.meshes, states, 100, {});
    for (bool colors : {false, true}) {
        SCOPED_TRACE(colors ? "with colours" : "plain");
        if (colors) m.colors.assign(m.vertexCount(), glm::vec3(0.25f, 0.5f, 0.125f));
        const ObjFile obj = readObj(collect([&](const PutBytes& put) { writeObj(m, meta(), put); }));
        ASSERT_EQ(obj.error, "");
        ASSERT_EQ(obj.v.size(), m.vertexCount());
        ASSERT_EQ(obj.vn.size(), m.vertexCount());
        ASSERT_EQ(obj.faceV.size(), m.triangles.size());
        EXPECT_EQ(obj.objects, std::vector<std::string>{"plates"});
        for (size_t i = 0; i < m.vertexCount(); ++i) {
            ASSERT_EQ(obj.v[i].size(), colors ? 6u : 3u);
            for (int k = 0; k < 3; ++k) {
                ASSERT_EQ(obj.v[i][size_t(k)], m.positions[i][k]) << i;  // shortest text reads back exactly
                ASSERT_EQ(obj.vn[i][size_t(k)], m.normals[i][k]) << i;
                if (colors) {
                    ASSERT_EQ(obj.v[i][size_t(k) + 3], m.colors[i][k]);
                }
            }
        }
        for (size_t i = 0; i < m.triangles.size(); ++i) {
            ASSERT_EQ(obj.faceV[i], m.triangles[i] + 1);
            ASSERT_EQ(obj.faceVn[i], obj.faceV[i]);
        }
        ASSERT_EQ(obj.groups.size(), info.plateCount() - 1);
        for (size_t g = 0; g < obj.groups.size(); ++g) {
            const uint32_t plate = m.trianglePlate(obj.groupFirstFace[g]);
            EXPECT_EQ(obj.groups[g], "plate_" + std::to_string(plate));
        }
        EXPECT_EQ(std::count(obj.groups.begin(), obj.groups.end(), "plate_5"), 0);
        ASSERT_FALSE(obj.comments.empty());
        EXPECT_NE(obj.comments[0].find("zoom 50"), std::string::npos);
    }
}

namespace {

// The arrays of a parsed VTP piece by name, decoded; fails the test on any problem.
std::map<std::string, std::vector<double>> vtpArrays(const XmlElement& section, std::map<std::string, int>* components = nullptr) {
    std::map<std::string, std::vector<double>> r;
    for (const XmlElement* a : section.all("DataArray")) {
        std::vector<double> values;
        const std::string err = vtkArrayValues(*a, values);
        EXPECT_EQ(err, "") << a->attr("Name");
        r[a->attr("Name")] = values;
        if (components) (*components)[a->attr("Name")] = a->attr("NumberOfComponents").empty() ? 1 : std::stoi(a->attr("NumberOfComponents"));
    }
    return r;
}

void checkVtp(const DeformedMesh& m, const MeshExportMeta& info, VtpEncoding enc) {
    const std::string text = collect([&](const PutBytes& put) { writeVtp(m, info, put, enc); });
    XmlElement root;
    ASSERT_EQ(parseXml(text, root), "") << text.substr(0, 2000);
    EXPECT_EQ(root.name, "VTKFile");
    EXPECT_EQ(root.attr("type"), "PolyData");
    EXPECT_EQ(root.attr("byte_order"), "LittleEndian");
    EXPECT_EQ(root.attr("header_type"), "UInt64");
    const XmlElement* poly = root.child("PolyData");
    ASSERT_NE(poly, nullptr);
    ASSERT_NE(poly->child("FieldData"), nullptr);
    const auto fieldData = vtpArrays(*poly->child("FieldData"));
    ASSERT_EQ(fieldData.count("TimeValue"), 1u);
    EXPECT_EQ(fieldData.at("TimeValue"), std::vector<double>{info.time});
    ASSERT_EQ(poly->all("Piece").size(), 1u);
    const XmlElement& piece = *poly->child("Piece");
    EXPECT_EQ(piece.attr("NumberOfPoints"), std::to_string(m.vertexCount()));
    EXPECT_EQ(piece.attr("NumberOfPolys"), std::to_string(m.triangleCount()));
    for (const char* none : {"NumberOfVerts", "NumberOfLines", "NumberOfStrips"}) EXPECT_EQ(piece.attr(none), "0");
    for (const char* section : {"PointData", "CellData", "Points", "Polys"}) ASSERT_NE(piece.child(section), nullptr) << section;

    std::map<std::string, int> comps;
    const auto pointData = vtpArrays(*piece.child("PointData"), &comps);
    EXPECT_EQ(piece.child("PointData")->attr("Scalars"), info.fieldName);
    EXPECT_EQ(piece.child("PointData")->attr("Normals"), "Normals");
    ASSERT_EQ(pointData.count("Normals"), 1u);
    ASSERT_EQ(pointData.count(info.fieldName), 1u) << "the field under its own name";
    EXPECT_EQ(comps["Normals"], 3);
    const auto cellData = vtpArrays(*piece.child("CellData"));
    ASSERT_EQ(cellData.count("plate"), 1u);
    const auto points = vtpArrays(*piece.child("Points"), &comps);
    ASSERT_EQ(points.count("Points"), 1u);
    EXPECT_EQ(comps["Points"], 3);
    const auto polys = vtpArrays(*piece.child("Polys"));

    ASSERT_EQ(points.at("Points").size(), 3 * m.vertexCount());
    ASSERT_EQ(pointData.at("Normals").size(), 3 * m.vertexCount());
    ASSERT_EQ(pointData.at(info.fieldName).size(), m.vertexCount());
    for (size_t i = 0; i < m.vertexCount(); ++i) {
        for (int k = 0; k < 3; ++k) {
            ASSERT_EQ(float(points.at("Points")[3 * i + size_t(k)]), m.positions[i][k]) << i;
            ASSERT_EQ(float(pointData.at("Normals")[3 * i + size_t(k)]), m.normals[i][k]) << i;
        }
        ASSERT_EQ(float(pointData.at(info.fieldName)[i]), m.field[i]);
    }
    ASSERT_EQ(cellData.at("plate").size(), m.triangleCount());
    ASSERT_EQ(polys.at("connectivity").size(), m.triangles.size());
    ASSERT_EQ(polys.at("offsets").size(), m.triangleCount());
    for (size_t t = 0; t < m.triangleCount(); ++t) {
        ASSERT_EQ(cellData.at("plate")[t], double(m.trianglePlate(t)));
        ASSERT_EQ(polys.at("offsets")[t], double(3 * (t + 1)));
    }
    for (size_t i = 0; i < m.triangles.size(); ++i) ASSERT_EQ(polys.at("connectivity")[i], double(m.triangles[i]));
}

}  // namespace

TEST(MeshExport, VtpIsWellFormedWithEveryArray) {
    const Fixture& f = fixture();
    const DeformedMesh chain = deformPlates(f.chain.info(), f.meshes, f.states, 100, {});
    for (VtpEncoding enc : {VtpEncoding::Base64, VtpEncoding::Ascii}) {
        SCOPED_TRACE(enc == VtpEncoding::Ascii ? "ascii" : "base64");
        checkVtp(chain, meta(), enc);
        // 1, 2, 3 vertices: every length mod 3 of the base64 streams, and empty cell arrays.
        for (size_t n : {1, 2, 3, 4, 5}) {
            SCOPED_TRACE(n);
            checkVtp(tinyMesh(n, false), meta(), enc);
        }
        MeshExportMeta odd = meta();
        odd.fieldName = "von <Mises> & \"co\"";
        checkVtp(tinyMesh(3, false), odd, enc);
    }
}

// Named arrays: each under "<name> [<unit>]" ("[-]" without a unit), Scalars the one meta
// names, the per-triangle index under the meta's part name; no `field` array beside them.
TEST(MeshExport, VtpWritesEveryArrayWithItsUnit) {
    DeformedMesh m = tinyMesh(4, false);
    m.arrays = {{"stress", "MPa", {1, 2, 3, 4}}, {"strain", "", {-1e-4f, 0, 1e-4f, 2e-4f}}};
    MeshExportMeta info = meta();
    info.partName = "body";
    info.scalars = "strain [-]";
    for (VtpEncoding enc : {VtpEncoding::Base64, VtpEncoding::Ascii}) {
        XmlElement root;
        ASSERT_EQ(parseXml(collect([&](const PutBytes& put) { writeVtp(m, info, put, enc); }), root), "");
        const XmlElement& piece = *root.child("PolyData")->child("Piece");
        const auto point = vtpArrays(*piece.child("PointData"));
        std::set<std::string> names;
        for (const auto& [name, values] : point) names.insert(name);
        EXPECT_EQ(names, (std::set<std::string>{"Normals", "stress [MPa]", "strain [-]"}));
        EXPECT_EQ(piece.child("PointData")->attr("Scalars"), "strain [-]");
        EXPECT_EQ(point.at("stress [MPa]"), (std::vector<double>{1, 2, 3, 4}));
        EXPECT_EQ(float(point.at("strain [-]")[3]), 2e-4f);
        const auto cell = vtpArrays(*piece.child("CellData"));
        EXPECT_EQ(cell.count("body"), 1u);
        EXPECT_EQ(cell.count("plate"), 0u);
    }
    // A mesh with neither arrays nor a field name (bodies without a field): no scalars at all.
    MeshExportMeta bare = meta();
    bare.fieldName = "";
    XmlElement root;
    ASSERT_EQ(parseXml(collect([&](const PutBytes& put) { writeVtp(tinyMesh(3, false), bare, put); }), root), "");
    const XmlElement& pd = *root.child("PolyData")->child("Piece")->child("PointData");
    EXPECT_EQ(pd.attr("Scalars"), "");
    EXPECT_EQ(vtpArrays(pd).size(), 1u) << "Normals alone";
    EXPECT_EQ(arrayLabel("curvature", "1/m"), "curvature [1/m]");
}

TEST(MeshExport, PlyWritesEveryArrayAsAProperty) {
    DeformedMesh m = tinyMesh(3, true);
    // A field called "field" and one whose name has a space: properties of their own names.
    m.arrays = {{"field", "", {1, 2, 3}}, {"von Mises", "MPa", {4, 5, 6}}};
    const PlyFile f = readPly(collect([&](const PutBytes& put) { writePly(m, meta(), put); }));
    ASSERT_EQ(f.error, "");
    EXPECT_EQ(f.vertex.at("field_"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(f.vertex.at("von_Mises"), (std::vector<double>{4, 5, 6}));
    EXPECT_EQ(f.vertex.at("field").at(0), -3.5);
    EXPECT_NE(std::find(f.comments.begin(), f.comments.end(), "array von_Mises: von Mises [MPa]"), f.comments.end());
    EXPECT_EQ(f.vertex.at("red").size(), 3u);
}

TEST(MeshExport, VtmNamesEveryBlockInOrder) {
    XmlElement root;
    ASSERT_EQ(parseXml(collect([&](const PutBytes& put) {
                  writeVtm({{"plates", "f/a_plates.vtp"}, {"pins", "f/a_pins.vtp"}, {"a&b", "x.vtp"}}, meta(), put);
              }),
                       root),
              "");
    EXPECT_EQ(root.attr("type"), "vtkMultiBlockDataSet");
    ASSERT_NE(root.child("vtkMultiBlockDataSet"), nullptr);
    const auto sets = root.child("vtkMultiBlockDataSet")->all("DataSet");
    ASSERT_EQ(sets.size(), 3u);
    EXPECT_EQ(sets[1]->attr("index"), "1");
    EXPECT_EQ(sets[1]->attr("name"), "pins");
    EXPECT_EQ(sets[1]->attr("file"), "f/a_pins.vtp");
    EXPECT_EQ(sets[2]->attr("name"), "a&b");
}

// Welding merges the vertices a smooth surface shares and keeps the ones of a crease apart.
TEST(MeshExport, WeldSharesSmoothVerticesOnly) {
    // Two coplanar triangles with their own corners (6 vertices) and a third folded up at the
    // shared edge x = 1: the flat pair welds to 4, the folded one keeps its 3.
    Mesh m;
    const glm::vec3 up(0, 0, 1), side = glm::normalize(glm::vec3(1, 0, 1));
    const glm::vec3 corners[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (const glm::vec3& c : corners) m.positions.push_back(c), m.normals.push_back(up);
    for (const glm::vec3& c : {glm::vec3(1, 0, 0), glm::vec3(1.5f, 0.5f, -0.5f), glm::vec3(1, 1, 0)})
        m.positions.push_back(c), m.normals.push_back(side);
    m.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    const Mesh w = weldVertices(m);
    EXPECT_EQ(w.vertexCount(), 4u + 3u);
    ASSERT_EQ(w.indices.size(), m.indices.size());
    for (size_t i = 0; i < m.indices.size(); ++i) {
        EXPECT_EQ(w.positions[w.indices[i]], m.positions[m.indices[i]]) << i;
        EXPECT_EQ(w.normals[w.indices[i]], m.normals[m.indices[i]]) << i;
    }
    // The generators already share theirs: welding changes no vertex count of a plate.
    for (const Mesh& plate : fixture().meshes) EXPECT_EQ(weldVertices(plate).vertexCount(), plate.vertexCount());
}

// plateValues is the core's field evaluation: with each plate's own field numbers it gives the
// field deformVertex gives, vertex for vertex (the rigid ends clamped alike).
TEST(MeshExport, PlateValuesAreTheCoresField) {
    const Fixture& f = fixture();
    const ChainInfo& info = f.chain.info();
    std::vector<StripState> states = f.states;
    states[3].phi0 = NAN;  // skipped by both
    const DeformedMesh m = deformPlates(info, f.meshes, states, 100, {});
    std::vector<HermiteValues> h;
    for (const StripState& s : states) h.push_back(fieldHermite(s));
    const std::vector<float> v = plateValues(info, f.meshes, states, h, {});
    ASSERT_EQ(v.size(), m.vertexCount());
    size_t off = 0;
    for (size_t i = 0; i < v.size(); ++i) off += std::abs(v[i] - m.field[i]) > 1e-5f * std::max(1.0f, std::abs(m.field[i]));
    EXPECT_EQ(off, 0u);
    EXPECT_THROW(plateValues(info, f.meshes, states, {}, {}), std::invalid_argument);
}

TEST(MeshExport, PlacedBodiesAreNumberedAmongTheBodies) {
    DemoChain demo{DemoParams{}};
    const ChainInfo& info = demo.info();
    ASSERT_GT(info.bodyCount(), 2u);
    std::vector<BodyPose> poses;
    demo.readBodyPoses(0, poses);
    std::vector<Mesh> meshes;
    for (const BodyType& t : info.bodyTypes) meshes.push_back(makeBodyMesh(t));
    std::vector<uint8_t> include(info.bodyCount(), 0);
    include[1] = include[2] = 1;
    const DeformedMesh m = placeBodies(info, meshes, poses, include);
    EXPECT_EQ(m.vertexCount(), meshes[info.bodyType[1]].vertexCount() + meshes[info.bodyType[2]].vertexCount());
    EXPECT_EQ(std::set<uint32_t>(m.plate.begin(), m.plate.end()), (std::set<uint32_t>{1, 2}));
}

// The text formats' bound (what export checks --max-size against without formatting twice):
// never below what the writer writes, and not far above it.
TEST(MeshExport, TextBoundHoldsEveryTextWrite) {
    const Fixture& f = fixture();
    DeformedMesh chain = deformPlates(f.chain.info(), f.meshes, f.states, 100, {});
    chain.arrays = {{"stress", "MPa", chain.field}, {"strain", "", chain.field}};
    DeformedMesh odd = tinyMesh(5, true);
    odd.positions[1] = {-1.17549435e-38f, 3.40282347e38f, -1.0e-7f};  // the longest numbers
    for (const DeformedMesh* m : {&chain, &odd}) {
        const uint64_t vtp = collect([&](const PutBytes& put) { writeVtp(*m, meta(), put, VtpEncoding::Ascii); }).size();
        EXPECT_GE(textBytesBound(MeshFormat::Vtp, *m), vtp);
        DeformedMesh colored = *m;
        colored.colors.assign(colored.vertexCount(), glm::vec3(0.123456789f, 1, 0));
        const uint64_t obj = collect([&](const PutBytes& put) { writeObj(colored, meta(), put, &colored); }).size();
        EXPECT_GE(textBytesBound(MeshFormat::Obj, colored, &colored), obj);
        if (m == &chain) {
            EXPECT_LT(textBytesBound(MeshFormat::Vtp, *m), 3 * vtp);
            EXPECT_LT(textBytesBound(MeshFormat::Obj, colored, &colored), 3 * obj);
        }
    }
}

TEST(MeshExport, PvdListsEveryEntryInOrder) {
    const std::vector<PvdEntry> entries = {{0, "run_0.vtp"}, {0.0166666666666666664, "run_1.vtp"}, {1.5, "a&b_2.vtp"}};
    XmlElement root;
    ASSERT_EQ(parseXml(collect([&](const PutBytes& put) { writePvd(entries, put); }), root), "");
    EXPECT_EQ(root.name, "VTKFile");
    EXPECT_EQ(root.attr("type"), "Collection");
    ASSERT_NE(root.child("Collection"), nullptr);
    const auto sets = root.child("Collection")->all("DataSet");
    ASSERT_EQ(sets.size(), entries.size());
    for (size_t i = 0; i < sets.size(); ++i) {
        EXPECT_EQ(std::stod(sets[i]->attr("timestep")), entries[i].time);  // every digit kept
        EXPECT_EQ(sets[i]->attr("file"), entries[i].file);
        EXPECT_EQ(sets[i]->attr("part"), "0");
    }
}

TEST(MeshExport, ReadersCatchBrokenFiles) {
    // The readers must be able to fail, or the tests above prove nothing.
    const DeformedMesh m = tinyMesh(3, true);
    std::string ply = collect([&](const PutBytes& put) { writePly(m, meta(), put); });
    EXPECT_NE(readPly(ply.substr(0, ply.size() - 1)).error, "");
    EXPECT_NE(readPly(ply + "x").bytesLeft, 0u);
    XmlElement root;
    const std::string vtp = collect([&](const PutBytes& put) { writeVtp(m, meta(), put); });
    EXPECT_NE(parseXml(vtp.substr(0, vtp.size() - 12), root), "");
    std::string swapped = vtp;
    swapped.replace(swapped.find("</Points>"), 9, "</Point>>");
    EXPECT_NE(parseXml(swapped, root), "");
    EXPECT_NE(parseXml("<a x=\"1 & 2\"/>", root), "");
    EXPECT_NE(parseXml("<a><!-- a -- b --></a>", root), "");
    std::vector<double> values;
    ASSERT_EQ(parseXml(vtp, root), "");
    XmlElement points = *root.child("PolyData")->child("Piece")->child("Points")->child("DataArray");
    points.text = points.text.substr(4);  // drops 3 bytes of the header: the count no longer fits
    EXPECT_NE(vtkArrayValues(points, values), "");
    EXPECT_NE(readObj("v 1 2\n").error, "");
    EXPECT_NE(readObj("f 1/1 2//2 3//3\n").error, "");
}

TEST(MeshExport, WritersRejectInconsistentMeshes) {
    DeformedMesh m = tinyMesh(3, false);
    m.field.pop_back();
    EXPECT_THROW(collect([&](const PutBytes& put) { writePly(m, meta(), put); }), std::invalid_argument);
    m = tinyMesh(3, false);
    m.triangles = {0, 1, 3};
    EXPECT_THROW(collect([&](const PutBytes& put) { writeObj(m, meta(), put); }), std::invalid_argument);
    m = tinyMesh(3, true);
    m.colors.pop_back();
    EXPECT_THROW(collect([&](const PutBytes& put) { writeVtp(m, meta(), put); }), std::invalid_argument);
    EXPECT_EQ(parseMeshFormat("vtp"), MeshFormat::Vtp);
    EXPECT_STREQ(meshFormatName(parseMeshFormat("obj")), "obj");
    EXPECT_THROW(parseMeshFormat("stl"), std::invalid_argument);
    EXPECT_THROW(parseMeshFormat("PLY"), std::invalid_argument);
}

TEST(MeshExport, ExportMeshIsAllOrNothing) {
    const test::TempDir dir;
    const std::string d = dir.path;
    struct stat st {};
    const DeformedMesh m = tinyMesh(5, true);
    exportMesh(d + "/a.ply", MeshFormat::Ply, m, meta());
    EXPECT_EQ(readFile(d + "/a.ply"), collect([&](const PutBytes& put) { writePly(m, meta(), put); }));
    EXPECT_NE(::stat((d + "/a.ply.tmp").c_str(), &st), 0);
    exportMesh(d + "/a.vtp", MeshFormat::Vtp, m, meta(), VtpEncoding::Ascii);
    XmlElement root;
    EXPECT_EQ(parseXml(readFile(d + "/a.vtp"), root), "");

    DeformedMesh bad = m;
    bad.normals.pop_back();
    EXPECT_THROW(exportMesh(d + "/b.obj", MeshFormat::Obj, bad, meta()), std::invalid_argument);
    EXPECT_NE(::stat((d + "/b.obj").c_str(), &st), 0);
    EXPECT_NE(::stat((d + "/b.obj.tmp").c_str(), &st), 0);
    EXPECT_THROW(exportMesh(d + "/missing/c.ply", MeshFormat::Ply, m, meta()), std::runtime_error);
}
