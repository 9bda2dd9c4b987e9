// `stripview export` as a user runs it: the files it writes read back by the independent readers
// of support/mesh_readers.hpp and compared with the CPU core on the same results file, the
// --all-frames collection, exit codes and one-line messages, and no output left by a failure.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "chain/body_mesh.hpp"
#include "chain/demo_chain.hpp"
#include "chain/mesh_export.hpp"
#include "chain/plate_mesh.hpp"
#include "chain/results_file.hpp"
#include "image/colormap.hpp"
#include "support/mesh_readers.hpp"
#include "support/run_process.hpp"

using namespace stripview;
using stripview::test::runStripview;
using stripview::test::shellQuote;
using stripview::test::TempDir;
namespace t = stripview::test;
using stripview::test::exists;
using stripview::test::expectOneLineError;

namespace {

const char* kExportCsv =
    "# field,stress,MPa\n"
    "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n"
    "# plate_type,inner,0.0081,0.0129,0.006,0.0014,0.0098,0.003\n"
    "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,f0,g0,f1,g1\n"
    "0,0,0,-0.00435,0,0,0.00435087,0,0,0,0.0001,1e-4,-1e-4,10,0,12,0\n"
    "0,1,1,0.00435,0,0,0.012450405,0,0,0.1,0.1,0,2e-4,5,0,6,0\n"
    "0.001,0,0,-0.00435,0.0001,0,0.004350435,0.0001,0,0,0.0002,1e-4,-1e-4,11,0,13,0\n"
    "0.001,1,1,0.00435,0.0001,0,0.01244919,0.0001,0,0,nan,0,0,5,0,6,0\n";

// The small demo file of the task: 50 links x 2 plates, 3 frames; plates only unless `bodies`.
std::string smallDemo(const TempDir& d, bool bodies = false) {
    const std::string svr = d / "x.svr";
    const auto r = runStripview("demo -o " + shellQuote(svr) + " --links 50 --across 2 --frames 3" +
                                (bodies ? "" : " --no-pins --no-pulleys"));
    EXPECT_EQ(r.status, 0) << r.err;
    return svr;
}

size_t meshVertices(const ChainInfo& info, const char* preset) {
    std::vector<size_t> perType;
    for (const PlateType& type : info.types)
        perType.push_back(weldVertices(makePlateMesh(type, tessellation(preset))).vertexCount());
    size_t n = 0;
    for (uint32_t type : info.plateType) n += perType[type];
    return n;
}

t::XmlElement readXmlFile(const std::string& path) {
    t::XmlElement root;
    EXPECT_EQ(t::parseXml(t::readFile(path), root), "") << path;
    return root;
}

const t::XmlElement& piece(const t::XmlElement& vtp) {
    static const t::XmlElement none;
    const t::XmlElement* poly = vtp.child("PolyData");
    return poly && poly->child("Piece") ? *poly->child("Piece") : none;
}

double timeValue(const t::XmlElement& vtp) {
    std::vector<double> v;
    const t::XmlElement* fd = vtp.child("PolyData") ? vtp.child("PolyData")->child("FieldData") : nullptr;
    if (!fd || !fd->child("DataArray") || t::vtkArrayValues(*fd->child("DataArray"), v) != "" || v.size() != 1) return NAN;
    return v[0];
}

}  // namespace

// The PLY of frame 1 of a results file holds, vertex for vertex, the CPU core's deformation of
// the coarse plate meshes with the file's states at zoom 50.
TEST(ExportCli, PlyOfAResultsFileIsTheCoreResult) {
    TempDir d;
    const std::string svr = smallDemo(d), ply = d / "a.ply";
    const auto r = runStripview("export " + shellQuote(svr) + " --frame 1 --zoom 50 --tessellation coarse "
                                "--quantities strain,curvature -o " + shellQuote(ply));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "");
    EXPECT_FALSE(exists(ply + ".tmp"));
    EXPECT_FALSE(exists(d / "a_bodies.ply")) << "no bodies: no file of theirs";

    auto file = ResultsFile::open(svr);
    const ChainInfo& info = file->info();
    std::vector<StripState> states;
    file->readFrame(1, states);
    std::vector<Mesh> meshes;
    for (const PlateType& type : info.types) meshes.push_back(weldVertices(makePlateMesh(type, tessellation("coarse"))));

    const t::PlyFile f = t::readPly(t::readFile(ply));
    // Every field and each quantity asked for: a property, its unit in a comment.
    for (const char* c : {"array stress: stress [MPa]", "array strain: strain [-]", "array curvature: curvature [1/m]"})
        EXPECT_NE(std::find(f.comments.begin(), f.comments.end(), c), f.comments.end()) << c;
    ASSERT_EQ(f.error, "");
    EXPECT_EQ(f.bytesLeft, 0u);
    ASSERT_EQ(f.elements.size(), 2u);
    ASSERT_EQ(f.elements[0].count, meshVertices(info, "coarse"));
    ASSERT_EQ(f.vertex.count("red"), 1u) << "colours by default";
    EXPECT_NE(f.comments.at(0).find("zoom 50"), std::string::npos);
    EXPECT_NE(f.comments.at(1).find("stress [MPa]"), std::string::npos);
    size_t v = 0, faces = 0;
    for (uint32_t p = 0; p < info.plateCount(); ++p) {
        const Mesh& mesh = meshes[info.plateType[p]];
        const double l = info.types[info.plateType[p]].pitch;
        const StripFrame<double> frame = prepareStrip(states[p], l, 50);
        for (size_t i = 0; i < mesh.vertexCount(); ++i, ++v) {
            const DeformedVertex<double> c =
                deformVertex(frame, l, glm::dvec3(mesh.positions[i]), glm::dvec3(mesh.normals[i]), DeformOptions{});
            ASSERT_EQ(float(f.vertex.at("x")[v]), float(c.position.x)) << p << " " << i;
            ASSERT_EQ(float(f.vertex.at("y")[v]), float(c.position.y));
            ASSERT_EQ(float(f.vertex.at("z")[v]), float(c.position.z));
            ASSERT_EQ(float(f.vertex.at("nx")[v]), float(c.normal.x));
            ASSERT_EQ(float(f.vertex.at("field")[v]), float(c.field));
            ASSERT_EQ(f.vertex.at("plate")[v], double(p));
            ASSERT_NEAR(f.vertex.at("stress")[v], c.field, 1e-5 * std::max(1.0, std::abs(c.field))) << p << " " << i;
            const double strain = glm::length(states[p].B - states[p].A) / l - 1;
            ASSERT_NEAR(f.vertex.at("strain")[v], strain, 1e-9) << p;  // constant along the plate
        }
        faces += mesh.triangleCount();
    }
    EXPECT_EQ(f.elements[1].count, faces);
}

// The rigid bodies are a mesh of their own: in a PLY beside the plates' (<stem>_bodies.ply), body
// j as `body` j, its mesh placed at the pose the file holds for that frame; the plates' PLY
// holds the plates alone; --no-pins and --pulleys off leave the bodies out.
TEST(ExportCli, PinsAndPulleysAreAMeshOfTheirOwn) {
    TempDir d;
    const std::string svr = smallDemo(d, true), ply = d / "a.ply";
    auto r = runStripview("export " + shellQuote(svr) + " --frame 1 --tessellation coarse -o " + shellQuote(ply));
    ASSERT_EQ(r.status, 0) << r.err;
    auto file = ResultsFile::open(svr);
    const ChainInfo& info = file->info();
    ASSERT_EQ(info.bodyCount(), 4u + 2u * 50u);
    std::vector<BodyPose> poses;
    file->readBodyPoses(1, poses);
    EXPECT_EQ(t::readPly(t::readFile(ply)).vertex.at("x").size(), meshVertices(info, "coarse"));
    const t::PlyFile f = t::readPly(t::readFile(d / "a_bodies.ply"));
    ASSERT_EQ(f.error, "");
    ASSERT_EQ(f.vertex.count("plate"), 0u);
    ASSERT_EQ(f.vertex.count("stress"), 0u) << "no plate field on the bodies";
    size_t v = 0;
    std::vector<size_t> order;  // the pins first, then the sheaves (a block each in a .vtm)
    for (BodyKind kind : {BodyKind::Pin, BodyKind::Sheave})
        for (size_t j = 0; j < info.bodyCount(); ++j)
            if (info.bodyTypes[info.bodyType[j]].kind == kind) order.push_back(j);
    ASSERT_EQ(order.size(), info.bodyCount());
    for (size_t j : order) {
        const Mesh mesh = weldVertices(makeBodyMesh(info.bodyTypes[info.bodyType[j]]));
        for (size_t i = 0; i < mesh.vertexCount(); ++i, ++v) {
            ASSERT_LT(v, f.vertex.at("x").size());
            ASSERT_EQ(f.vertex.at("body")[v], double(j)) << "vertex " << v;
            const glm::dvec3 p = placePoint(poses[j], glm::dvec3(mesh.positions[i]));
            const glm::dvec3 got(f.vertex.at("x")[v], f.vertex.at("y")[v], f.vertex.at("z")[v]);
            ASSERT_LT(glm::length(got - p), 1e-7) << "body " << j << " vertex " << i;
        }
    }
    EXPECT_EQ(v, f.vertex.at("x").size());
    r = runStripview("export " + shellQuote(svr) + " --frame 1 --tessellation coarse --no-pins --pulleys off -o " +
                     shellQuote(d / "b.ply"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(t::readPly(t::readFile(d / "b.ply")).vertex.at("x").size(), meshVertices(info, "coarse"));
    EXPECT_FALSE(exists(d / "b_bodies.ply"));
    // OBJ: one file, the bodies an object after the plates'.
    r = runStripview("export " + shellQuote(svr) + " --frame 1 --tessellation coarse -o " + shellQuote(d / "a.obj"));
    ASSERT_EQ(r.status, 0) << r.err;
    const t::ObjFile obj = t::readObj(t::readFile(d / "a.obj"));
    ASSERT_EQ(obj.error, "");
    EXPECT_EQ(obj.objects, (std::vector<std::string>{"plates", "bodies"}));
    EXPECT_EQ(obj.v.size(), meshVertices(info, "coarse") + v);
    EXPECT_EQ(obj.groups.back(), "body_" + std::to_string(order.back()));
}

// A .vtm: the plates, pins and sheaves as blocks of their own, each a .vtp in a folder beside it
// (read by ParaView and VTK in cli/export_vtk_check.py).
TEST(ExportCli, VtmHasABlockPerKindOfPart) {
    TempDir d;
    const std::string svr = smallDemo(d, true), vtm = d / "chain.vtm";
    const auto r = runStripview("export " + shellQuote(svr) + " --tessellation coarse --quantities twist -o " +
                                shellQuote(vtm));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const t::XmlElement root = readXmlFile(vtm);
    EXPECT_EQ(root.attr("type"), "vtkMultiBlockDataSet");
    ASSERT_NE(root.child("vtkMultiBlockDataSet"), nullptr);
    const auto sets = root.child("vtkMultiBlockDataSet")->all("DataSet");
    ASSERT_EQ(sets.size(), 3u);
    const std::string folder = sets[0]->attr("file").substr(0, sets[0]->attr("file").find('/'));
    EXPECT_EQ(d.names(), (std::set<std::string>{"x.svr", "chain.vtm", folder}));
    EXPECT_EQ(TempDir::namesIn(d / folder),
              (std::set<std::string>{"chain_plates.vtp", "chain_pins.vtp", "chain_sheaves.vtp"}));
    const char* names[] = {"plates", "pins", "sheaves"};
    for (size_t i = 0; i < 3; ++i) {
        SCOPED_TRACE(names[i]);
        EXPECT_EQ(sets[i]->attr("name"), names[i]);
        const t::XmlElement vtp = readXmlFile(d / sets[i]->attr("file"));
        std::set<std::string> point;
        for (const t::XmlElement* a : piece(vtp).child("PointData")->all("DataArray")) point.insert(a->attr("Name"));
        const std::string cell = piece(vtp).child("CellData")->child("DataArray")->attr("Name");
        if (i == 0) {
            EXPECT_EQ(point, (std::set<std::string>{"Normals", "stress [MPa]", "stress_minus_z [MPa]", "tension [N]",
                                                    "twist [rad]"}));
            EXPECT_EQ(cell, "plate");
        } else {
            EXPECT_EQ(point, std::set<std::string>{"Normals"}) << "the demo's bodies carry no field";
            EXPECT_EQ(cell, "body");
        }
    }
}

TEST(ExportCli, ObjAndVtpOfOneTime) {
    TempDir d;
    const std::string svr = smallDemo(d);
    const size_t vertices = meshVertices(ResultsFile::open(svr)->info(), "coarse");

    auto r = runStripview("export " + shellQuote(svr) + " --time 0.5 --tessellation coarse --zoom 0 -o " +
                          shellQuote(d / "a.obj"));
    ASSERT_EQ(r.status, 0) << r.err;
    const t::ObjFile obj = t::readObj(t::readFile(d / "a.obj"));
    ASSERT_EQ(obj.error, "");
    EXPECT_EQ(obj.v.size(), vertices);
    EXPECT_EQ(obj.vn.size(), vertices);
    EXPECT_EQ(obj.v.at(0).size(), 6u) << "colours by default";
    EXPECT_EQ(obj.groups.size(), 100u);
    EXPECT_NE(obj.comments.at(0).find("t = 0.5 s, zoom 0"), std::string::npos) << obj.comments.at(0);

    r = runStripview("export " + shellQuote(svr) + " --no-color --tessellation coarse -o " + shellQuote(d / "b.obj"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(t::readObj(t::readFile(d / "b.obj")).v.at(0).size(), 3u);

    for (const char* extra : {"", "--ascii"}) {
        SCOPED_TRACE(extra);
        r = runStripview("export " + shellQuote(svr) + " --time 0.5 --tessellation coarse " + extra + " -o " +
                         shellQuote(d / "a.vtp"));
        ASSERT_EQ(r.status, 0) << r.err;
        const t::XmlElement vtp = readXmlFile(d / "a.vtp");
        EXPECT_EQ(piece(vtp).attr("NumberOfPoints"), std::to_string(vertices));
        EXPECT_EQ(timeValue(vtp), 0.5);
        const t::XmlElement* pointData = piece(vtp).child("PointData");
        ASSERT_NE(pointData, nullptr);
        std::set<std::string> names;
        for (const t::XmlElement* a : pointData->all("DataArray")) {
            names.insert(a->attr("Name"));
            EXPECT_EQ(a->attr("format"), *extra ? "ascii" : "binary");
        }
        EXPECT_EQ(names, (std::set<std::string>{"Normals", "stress [MPa]", "stress_minus_z [MPa]", "tension [N]"}))
            << "every field, each with its unit";
    }
    // --format names the format whatever the file is called.
    r = runStripview("export " + shellQuote(svr) + " --format vtp --tessellation coarse -o " + shellQuote(d / "mesh.xml"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(piece(readXmlFile(d / "mesh.xml")).attr("NumberOfPoints"), std::to_string(vertices));
}

TEST(ExportCli, NoInputIsTheDemoChain) {
    TempDir d;
    const auto r = runStripview("export --tessellation coarse --zoom auto -o " + shellQuote(d / "demo.vtp"));
    ASSERT_EQ(r.status, 0) << r.err;
    const t::XmlElement vtp = readXmlFile(d / "demo.vtp");
    const DemoChain demo{DemoParams{}};
    EXPECT_EQ(demo.info().plateCount(), 1000u);
    EXPECT_EQ(demo.info().bodyCount(), 204u);
    // A .vtp holds the plates; the bodies are the .vtm's (said, not dropped without a word).
    EXPECT_EQ(piece(vtp).attr("NumberOfPoints"), std::to_string(meshVertices(demo.info(), "coarse")));
    EXPECT_NE(r.err.find("warning: " + (d / "demo.vtp") + " holds the plates; the 204 bodies are written to a .vtm"),
              std::string::npos)
        << r.err;
}

TEST(ExportCli, AllFramesWritesOneVtpPerFrameAndTheCollection) {
    TempDir d;
    const std::string svr = smallDemo(d), pvd = d / "run.pvd";
    const auto r = runStripview("export " + shellQuote(svr) + " --all-frames --zoom auto --tessellation coarse -o " +
                                shellQuote(pvd));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    // The frames in one fresh folder beside the .pvd: run_frames.<12 hex digits>/run_<k>.vtp.
    const std::set<std::string> names = d.names();
    ASSERT_EQ(names.size(), 3u);
    EXPECT_EQ(names.count("x.svr") + names.count("run.pvd"), 2u);
    std::string folder;
    for (const std::string& n : names)
        if (n.rfind("run_frames.", 0) == 0) folder = n;
    ASSERT_EQ(folder.size(), std::string("run_frames.").size() + 12) << *names.begin();
    EXPECT_EQ(TempDir::namesIn(d / folder), (std::set<std::string>{"run_0.vtm", "run_0_plates.vtp", "run_1.vtm",
                                                                   "run_1_plates.vtp", "run_2.vtm", "run_2_plates.vtp"}));

    const ChainInfo info = ResultsFile::open(svr)->info();
    const t::XmlElement root = readXmlFile(pvd);
    EXPECT_EQ(root.attr("type"), "Collection");
    ASSERT_NE(root.child("Collection"), nullptr);
    const auto sets = root.child("Collection")->all("DataSet");
    ASSERT_EQ(sets.size(), info.frameCount());
    std::set<std::string> zooms;
    for (size_t k = 0; k < sets.size(); ++k) {
        SCOPED_TRACE(k);
        const double time = std::stod(sets[k]->attr("timestep"));
        EXPECT_EQ(time, info.frameTimes[k]);
        if (k > 0) {
            EXPECT_GT(time, std::stod(sets[k - 1]->attr("timestep")));
        }
        EXPECT_EQ(sets[k]->attr("file"), folder + "/run_" + std::to_string(k) + ".vtm");
        const t::XmlElement vtm = readXmlFile(d / sets[k]->attr("file"));
        ASSERT_NE(vtm.child("vtkMultiBlockDataSet"), nullptr);
        const auto blocks = vtm.child("vtkMultiBlockDataSet")->all("DataSet");
        ASSERT_EQ(blocks.size(), 1u) << "plates only";
        EXPECT_EQ(blocks[0]->attr("name"), "plates");
        EXPECT_EQ(blocks[0]->attr("file"), "run_" + std::to_string(k) + "_plates.vtp") << "beside the .vtm";
        const std::string plates = d / (folder + "/" + blocks[0]->attr("file"));
        const std::string text = t::readFile(plates);
        const t::XmlElement vtp = readXmlFile(plates);
        EXPECT_EQ(piece(vtp).attr("NumberOfPoints"), std::to_string(meshVertices(info, "coarse")));
        EXPECT_EQ(timeValue(vtp), info.frameTimes[k]);
        const size_t z = text.find("zoom ");
        zooms.insert(text.substr(z, text.find(';', z) - z));
    }
    // One zoom for the whole run (the auto zoom of the most deformed frame), not 100.
    EXPECT_EQ(zooms.size(), 1u);
    EXPECT_EQ(zooms.count("zoom 100"), 0u);
}

// --every 2 of 3 frames: frames 0 and 2; -v prints the estimate before writing, and the
// estimate is close to what was written (the first frame's size times the frames).
TEST(ExportCli, EveryNthFrameWithTheSizeEstimateFirst) {
    TempDir d;
    const std::string svr = smallDemo(d, true), pvd = d / "run.pvd";
    const auto r = runStripview("export " + shellQuote(svr) + " --all-frames --every 2 -v --tessellation coarse -o " +
                                shellQuote(pvd));
    ASSERT_EQ(r.status, 0) << r.err;
    const ChainInfo info = ResultsFile::open(svr)->info();
    const t::XmlElement root = readXmlFile(pvd);
    ASSERT_NE(root.child("Collection"), nullptr);
    const auto sets = root.child("Collection")->all("DataSet");
    ASSERT_EQ(sets.size(), 2u);
    EXPECT_EQ(std::stod(sets[0]->attr("timestep")), info.frameTimes[0]);
    EXPECT_EQ(std::stod(sets[1]->attr("timestep")), info.frameTimes[2]);
    const size_t at = r.err.find("stripview export: writing about ");
    ASSERT_EQ(at, 0u) << r.err;
    EXPECT_NE(r.err.find(" (2 frames of "), std::string::npos) << r.err;
    const double estimate = std::stod(r.err.substr(at + 32));  // "123 kB" or "1.23 MB"
    const std::string unit = r.err.substr(r.err.find(' ', at + 32) + 1, 2);
    uint64_t bytes = std::filesystem::file_size(pvd);
    const std::string folder = sets[0]->attr("file").substr(0, sets[0]->attr("file").find('/'));
    for (const auto& e : std::filesystem::directory_iterator(d / folder)) bytes += e.file_size();
    const double written = double(bytes) / (unit == "MB" ? 1e6 : unit == "kB" ? 1e3 : 1);
    EXPECT_NEAR(estimate, written, 0.05 * written) << r.err;
}

TEST(ExportCli, PlatesThatAreNotFiniteAreSkippedWithAWarning) {
    TempDir d;
    const std::string csv = d.file("nan.csv", kExportCsv);
    const auto r = runStripview("export " + shellQuote(csv) + " --frame 1 -o " + shellQuote(d / "a.ply"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "stripview export: warning: " + csv + ": frame 1, plate 1: phi1 is NaN (skipped)\n");
    const t::PlyFile f = t::readPly(t::readFile(d / "a.ply"));
    ASSERT_EQ(f.error, "");
    PlateType outer;
    outer.pitch = 0.0087;
    outer.length = 0.0137;
    outer.windowLength = 0.0104;
    EXPECT_EQ(f.elements.at(0).count, makePlateMesh(outer, tessellation("default")).vertexCount());
    EXPECT_EQ(std::set<double>(f.vertex.at("plate").begin(), f.vertex.at("plate").end()), std::set<double>{0});
}

TEST(ExportCli, BadInputExitsWithTwoAndWritesNothing) {
    TempDir d;
    const std::string svr = smallDemo(d), csv = d.file("bad.csv", "not,a,results,file\n");
    const std::string in = shellQuote(svr);
    const std::pair<std::string, std::string> cases[] = {
        {in + " --format stl -o " + shellQuote(d / "a.ply"), "--format: expected ply|obj|vtp|vtm, got 'stl'"},
        {in + " --all-frames -o " + shellQuote(d / "a.ply"), "--all-frames: writes .vtm files and a .pvd collection, not --format ply"},
        {in + " --all-frames --format ply -o " + shellQuote(d / "a.pvd"), "--all-frames: writes .vtm files"},
        {in + " --all-frames -o " + shellQuote(d / "a.vtp"), "--all-frames: writes .vtm files and a .pvd collection, not --format vtp"},
        {in + " --all-frames -o " + shellQuote(d / "a.vtm"), "--all-frames: -o names the .pvd collection"},
        {in + " -o " + shellQuote(d / "a.pvd"), "a.pvd: a .pvd collection needs --all-frames"},
        {in + " -o " + shellQuote(d / "a.stl"), "a.stl: cannot tell the format"},
        {in + " --format ply -o " + shellQuote(d / "a.obj"), "a.obj does not end in .ply (--format ply)"},
        {in + " --frame 3 -o " + shellQuote(d / "a.ply"), "--frame: 3 is past the last frame 2"},
        {in + " --zoom big -o " + shellQuote(d / "a.ply"), "--zoom: expected a factor 0..1e6 or 'auto', got 'big'"},
        {in + " --ascii -o " + shellQuote(d / "a.ply"), "--ascii: only for vtp and vtm"},
        {in + " --every 2 -o " + shellQuote(d / "a.ply"), "--every: only with --all-frames"},
        {in + " --max-size lots -o " + shellQuote(d / "a.ply"), "--max-size: expected a size like 500M, 2G or 0 (no limit), got 'lots'"},
        {in + " --quantities strain,bogus -o " + shellQuote(d / "a.ply"), "--quantities: no field or quantity 'bogus'"},
        {in + " --quantities max:strain -o " + shellQuote(d / "a.ply"), "--quantities: max:strain: export writes instantaneous quantities"},
        {in + " --max-size 10k -o " + shellQuote(d / "a.vtm"), "--max-size: " + d / "a.vtm" + " would take about"},
        {in + " --all-frames --max-size 1M -o " + shellQuote(d / "a.pvd"), "(3 frames of "},
        {in + " --auto-fraction 2 --zoom auto -o " + shellQuote(d / "a.ply"), "--auto-fraction: must be in (0, 1]"},
        {shellQuote(d / "missing.svr") + " -o " + shellQuote(d / "a.ply"), "missing.svr: cannot open"},
        {shellQuote(d.file("junk.svr", "not a results file")) + " -o " + shellQuote(d / "a.vtp"),
         "junk.svr: not a stripview results file"},
        {shellQuote(csv) + " --all-frames -o " + shellQuote(d / "a.pvd"), "bad.csv"},
    };
    for (const auto& [args, message] : cases) {
        SCOPED_TRACE(args);
        expectOneLineError(runStripview("export " + args), message);
        EXPECT_EQ(d.names(), (std::set<std::string>{"x.svr", "bad.csv", "junk.svr"}));
    }
    // CLI11's own checks: exit 2 naming the option.
    for (const char* args : {"--frame 1 --time 0.1", "--all-frames --frame 1", "--tessellation huge", "--mode odd",
                             "--every 0 --all-frames"}) {
        SCOPED_TRACE(args);
        const auto r = runStripview("export " + in + " " + args + " -o " + shellQuote(d / "a.ply"));
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find(std::string(args).substr(0, std::string(args).find(' '))), std::string::npos) << r.err;
        EXPECT_FALSE(exists(d / "a.ply"));
    }
    const auto noOutput = runStripview("export " + in);
    EXPECT_EQ(noOutput.status, 2);
    EXPECT_NE(noOutput.err.find("--output"), std::string::npos) << noOutput.err;
}

TEST(ExportCli, UnwritableOutputExitsWithOneNamingIt) {
    TempDir d;
    const std::string svr = smallDemo(d);
    for (const char* out : {"/nonexistent-dir/a.ply", "/nonexistent-dir/a.pvd"}) {
        SCOPED_TRACE(out);
        const bool all = std::string(out).find(".pvd") != std::string::npos;
        const auto r = runStripview("export " + shellQuote(svr) + " --tessellation coarse " +
                                    (all ? "--all-frames " : "") + "-o " + out);
        EXPECT_EQ(r.status, 1) << r.err;
        EXPECT_EQ(r.out, "");
        EXPECT_NE(r.err.find("/nonexistent-dir/a"), std::string::npos) << r.err;
    }
    EXPECT_EQ(d.names(), std::set<std::string>{"x.svr"});
}

// A collection that fails part way: tests/cli/test_collections_cli.cpp.

// The colours are the picture's (chainFrame's range and map, the settings keys range, min,
// max, map): a fixed range above every value draws every plate vertex in the map's lowest
// colour, coolwarm's blue; a frame range spans the map from end to end.
TEST(ExportCli, ColoursFollowThePicturesRangeAndMap) {
    TempDir d;
    const std::string svr = smallDemo(d), fixed = d / "fixed.ply", frame = d / "frame.ply";
    const std::string base = "export " + shellQuote(svr) + " --frame 1 --tessellation coarse --no-pins --pulleys off";
    ASSERT_EQ(runStripview(base + " --range fixed --range-min 1e6 --range-max 2e6 --colormap coolwarm -o " +
                           shellQuote(fixed)).status, 0);
    ASSERT_EQ(runStripview(base + " --range frame -o " + shellQuote(frame)).status, 0);
    const t::PlyFile a = t::readPly(t::readFile(fixed)), b = t::readPly(t::readFile(frame));
    ASSERT_EQ(a.error, "");
    ASSERT_EQ(b.error, "");
    const glm::vec3 low = sampleColorMap(ColorMap::CoolWarm, 0.0f);
    size_t off = 0;
    for (size_t v = 0; v < a.vertex.at("red").size(); ++v)
        off += std::abs(a.vertex.at("red")[v] - std::round(low.r * 255)) > 1 ||
               std::abs(a.vertex.at("blue")[v] - std::round(low.b * 255)) > 1;
    EXPECT_EQ(off, 0u) << "every vertex below the fixed range: the map's low end";
    // Frame range: the smallest and the largest field values take the map's two ends.
    const std::vector<double>& field = b.vertex.at("field");
    const size_t lo = size_t(std::min_element(field.begin(), field.end()) - field.begin());
    const size_t hi = size_t(std::max_element(field.begin(), field.end()) - field.begin());
    const glm::vec3 v0 = sampleColorMap(ColorMap::Viridis, 0.0f), v1 = sampleColorMap(ColorMap::Viridis, 1.0f);
    EXPECT_NEAR(b.vertex.at("red")[lo], std::round(v0.r * 255), 2);
    EXPECT_NEAR(b.vertex.at("green")[hi], std::round(v1.g * 255), 2);
}
