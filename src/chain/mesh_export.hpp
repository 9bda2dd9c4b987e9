// The deformed chain as triangle meshes (the plates in one, the rigid bodies in others), and
// writers that take them to other tools: PLY and OBJ for Blender, VTK XML PolyData (.vtp), a
// multiblock (.vtm) naming one .vtp per block and a .pvd time collection for ParaView.
//
// How to use:
//   std::vector<Mesh> meshes = ...;                     // one per plate type (makePlateMesh),
//   for (Mesh& m : meshes) m = weldVertices(m);         // shared where the surface is smooth
//   DeformedMesh m = deformPlates(info, meshes, states, zoom, DeformOptions{});
//   m.arrays.push_back({"stress", "MPa", plateValues(info, meshes, states, hermites, options)});
//   DeformedMesh pins = placeBodies(info, bodyMeshes, poses, onlyThePins);  // `plate`: body index
//   MeshExportMeta meta;                                // field name, time, zoom for the headers
//   exportMesh("chain.ply", MeshFormat::Ply, m, meta);  // all or nothing (writeAtomically)
//   writeVtp(m, meta, put);                             // or any writer into any PutBytes
//   writeVtm({{"plates", "run/plates.vtp"}, {"pins", "run/pins.vtp"}}, meta, put);
//
// deformPlates runs the CPU core (prepareStrip with the zoom, deformVertex on every vertex of
// the plate type's mesh), so what a file holds is what the reference kinematics computes.
// Plates whose state is not finite are left out (findInvalidPlates names them for a warning).
//
// The layouts (every number little-endian, positions in metres):
//
// * PLY, binary_little_endian 1.0:
//     comment stripview: <source>, t = <time> s, zoom <K>
//     comment field: <name> [<unit>]     (the values are the vertex property "field")
//     element vertex N
//     property float x, y, z, nx, ny, nz, field   (one line each)
//     property int plate                          (index of the plate in the chain)
//     property uchar red, green, blue             (only when the mesh has colours)
//     element face M
//     property list uchar int vertex_indices      (always 3)
//     end_header
//   then N vertex records of 32 + 4 per array (+3 with colours) bytes and M face records of 13.
// * OBJ: comments (source, time, zoom, field, counts), "o plates", then every vertex as
//   "v x y z" ("v x y z r g b", colours 0..1, when the mesh has them), every normal "vn",
//   and the faces "f a//a b//b c//c" (1-based), a "g plate_<i>" line before each plate's faces;
//   with bodies, "o bodies" and the same for theirs ("g body_<j>"), numbered on from the plates'.
//   OBJ has no per-vertex scalars: the field is in the colours only.
// * VTP, VTKFile type="PolyData" version="1.0" header_type="UInt64": FieldData TimeValue (the
//   time, so ParaView shows it), one Piece with Points (Float32 x3), PointData "Normals"
//   (Float32 x3) and each array as "<name> [<unit>]" (Float32; "[-]" when dimensionless; a
//   mesh without arrays: `field` under meta.fieldName, none where that is ""), CellData "<partName>" (Int32), and
//   Polys connectivity + offsets (Int32, offsets are the ends of each triangle: 3, 6, 9, ...).
//   Data arrays are format="binary" (base64 of a UInt64 byte count followed by the values,
//   encoded as one stream, as VTK's writer does) or format="ascii".
// * VTM, VTKFile type="vtkMultiBlockDataSet" version="1.0": one <DataSet index="i" name="..."
//   file="..."/> per block, in the order given (files relative to the .vtm).
// * PVD: VTKFile type="Collection" with one <DataSet timestep="t" group="" part="0" file="..."/>
//   per entry, in the order given.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "chain/chain.hpp"
#include "chain/mesh.hpp"
#include "chain/results_file.hpp"
#include "core/quantity.hpp"

namespace stripview {

// A named per-vertex quantity with its unit ("" when dimensionless).
struct PointArray {
    std::string name, unit;
    std::vector<float> values;  // one per vertex
};

// "stress [MPa]", "strain [-]": how the VTP and VTM name an array (ParaView shows the name).
std::string arrayLabel(const std::string& name, const std::string& unit);

// Every plate's deformed vertices, plate after plate. Each plate keeps its own vertices (no
// welding between plates), so `plate` per vertex also gives the plate of every triangle.
struct DeformedMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;    // unit
    std::vector<float> field;
    std::vector<uint32_t> plate;       // per vertex: index of its plate (its body) in the chain
    std::vector<uint32_t> triangles;   // 3 vertex indices each, counter-clockwise from outside
    std::vector<glm::vec3> colors;     // empty, or sRGB 0..1 per vertex (PLY and OBJ write them)
    std::vector<PointArray> arrays;    // the named quantities (VTP, PLY write each)

    size_t vertexCount() const { return positions.size(); }
    size_t triangleCount() const { return triangles.size() / 3; }
    uint32_t trianglePlate(size_t t) const { return plate[triangles[3 * t]]; }
};

// The mesh of every plate with a finite state, deformed at `zoom`: typeMeshes[info.plateType[i]]
// with l = that type's pitch. Throws std::invalid_argument when states or typeMeshes do not
// match info. progress(done, total) is called after each plate.
DeformedMesh deformPlates(const ChainInfo& info, const std::vector<Mesh>& typeMeshes,
                          const std::vector<StripState>& states, double zoom, const DeformOptions& options,
                          const std::function<void(size_t done, size_t total)>& progress = {});

// The mesh with the vertices that agree in position, normal and texcoord merged into one: a
// smooth surface's vertices shared, split only at sharp edges (where the normals differ), as
// the generators' per-face vertices are not. Triangles and their order are kept; the shape a
// deformation gives is the same, since it is a function of each vertex alone.
Mesh weldVertices(const Mesh& mesh);

// One value per vertex of the plates deformPlates writes for `states` (the same plates in the
// same order): plate i's cubic perPlate[i] (core/quantity.hpp) at the vertex's axial
// coordinate p, as the core evaluates a field (clamped to the middle where the ends are rigid).
std::vector<float> plateValues(const ChainInfo& info, const std::vector<Mesh>& typeMeshes,
                               const std::vector<StripState>& states, const std::vector<HermiteValues>& perPlate,
                               const DeformOptions& options);

// The rigid bodies whose `include` entry is set (all when empty) in a mesh of their own: body
// j's mesh placed at poses[j], `plate` = j (its index among the chain's bodies), `field` the
// pose's. Throws std::invalid_argument when the sizes do not match info.
DeformedMesh placeBodies(const ChainInfo& info, const std::vector<Mesh>& bodyMeshes,
                         const std::vector<BodyPose>& poses, const std::vector<uint8_t>& include = {});

// Appends the rigid bodies whose `include` entry is set (all when empty): body j's mesh
// (bodyMeshes[info.bodyType[j]], chain/body_mesh.hpp) placed at poses[j], its field the
// pose's, and `plate` = plateCount + j, so a tool tells pins and sheaves from plates by index.
// Throws std::invalid_argument when the sizes do not match info.
void appendBodies(DeformedMesh& m, const ChainInfo& info, const std::vector<Mesh>& bodyMeshes,
                  const std::vector<BodyPose>& poses, const std::vector<uint8_t>& include = {});

// What the headers say about the mesh.
struct MeshExportMeta {
    std::string source = "stripview";  // the chain it came from
    std::string fieldName = "field", fieldUnit;
    double time = 0;                   // seconds
    double zoom = 1;
    std::string partName = "plate";    // the per-triangle index's name ("body" for bodies)
    std::string scalars;               // VTP: the array ParaView colours by first (its name)
};

enum class MeshFormat { Ply, Obj, Vtp, Vtm };
enum class VtpEncoding { Base64, Ascii };

// "ply" | "obj" | "vtp" | "vtm" (the extension, lower case); throws std::invalid_argument otherwise.
MeshFormat parseMeshFormat(const std::string& name);
const char* meshFormatName(MeshFormat format);

// Each writer produces the whole file through put, in pieces of about 1 MiB. Throws
// std::invalid_argument for a mesh whose arrays do not match (or more than 2^31 vertices).
void writePly(const DeformedMesh& mesh, const MeshExportMeta& meta, const PutBytes& put);
// `bodies` (optional): a second object "bodies" after the plates'.
void writeObj(const DeformedMesh& mesh, const MeshExportMeta& meta, const PutBytes& put,
              const DeformedMesh* bodies = nullptr);
void writeVtp(const DeformedMesh& mesh, const MeshExportMeta& meta, const PutBytes& put,
              VtpEncoding encoding = VtpEncoding::Base64);

// At least the bytes writeObj (format Obj, with `bodies`) or writeVtp with VtpEncoding::Ascii
// (format Vtp) write for these meshes, from the counts alone (each number at its longest, 17
// characters a float): a size check before a text export without formatting it twice.
uint64_t textBytesBound(MeshFormat format, const DeformedMesh& mesh, const DeformedMesh* bodies = nullptr);

struct PvdEntry {
    double time = 0;
    std::string file;  // relative to the .pvd (ParaView resolves it from there)
};
void writePvd(const std::vector<PvdEntry>& entries, const PutBytes& put);

struct VtmBlock {
    std::string name;  // "plates", "pins", ...
    std::string file;  // relative to the .vtm
};
// The meta's source, time and zoom go in a header comment (the blocks hold the rest).
void writeVtm(const std::vector<VtmBlock>& blocks, const MeshExportMeta& meta, const PutBytes& put);

// The writer for `format` (not Vtm: its blocks are files of their own) into path, through
// writeAtomically: a failure leaves no partial file.
void exportMesh(const std::string& path, MeshFormat format, const DeformedMesh& mesh, const MeshExportMeta& meta,
                VtpEncoding encoding = VtpEncoding::Base64, const OutputOptions& options = {});

}  // namespace stripview
