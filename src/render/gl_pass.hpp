// The fixed-function state and vertex plumbing a draw pass of the renderer sets, shared by
// the strip and the rigid-body renderers (what each sets is listed in strip_renderer.hpp,
// "In someone else's GL frame"; the caller holds a GlStateBackup around it).
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "chain/mesh.hpp"
#include "image/colormap.hpp"
#include "render/culling.hpp"
#include "render/gl_caps.hpp"
#include "render/gl_objects.hpp"

namespace stripview {

// An embedded shader's text; throws GlError when there is none of that name.
const char* requireShader(const char* name);

// Depth test on. Opaque: no blend, GL_LESS, depth writes, no polygon offset, back faces
// culled when `cull`. Translucent: alpha blend, GL_LEQUAL, no depth writes, polygon offset
// (-1, -1), back faces culled (a closed body is tinted once).
void setPassState(bool translucent, bool cull);

// A float attribute at `location` from the bound GL_ARRAY_BUFFER, enabled.
void setAttribute(GLuint location, int components, GLsizei stride, size_t offsetFloats);

// Divisors of the attributes a draw reads: 0, but `slotDivisor` for `slot`. Set each time: the
// host may have left its own divisors there. Nothing without an instancing entry point.
void setDivisors(GlVertexAttribDivisorFn divisor, std::initializer_list<GLuint> locations, GLuint slot,
                 GLuint slotDivisor);

// The 256 x 1 lookup table of a colour map, left bound to the active unit. Its upload reads
// the host's pixel unpack state (GL defaults assumed).
Texture colorMapTexture(ColorMap map);

// Triangle indices of `copies` copies of a mesh of `vertexCount` vertices, copy c offset by
// c * vertexCount (the replicated batch layout; 16-bit, so copies * vertexCount <= 65536).
std::vector<uint16_t> replicatedIndices(const std::vector<uint32_t>& indices, size_t vertexCount, int copies);

// The most vertices one draw of 16-bit indices addresses (OpenGL ES 2 without
// OES_element_index_uint, as Mali-400 class GPUs have it).
constexpr size_t kMaxShortIndexVertices = 65535;

// The mesh's triangles, in their order, in consecutive parts of at most `maxVertices` vertices
// each, every part numbering its own vertices from 0 (a vertex two parts use is in both): the
// mesh itself as the one part when it fits.
std::vector<Mesh> shortIndexParts(const Mesh& mesh, size_t maxVertices = kMaxShortIndexVertices);

// A mesh's index buffers by FacesShown::variant() (render/culling.hpp): [0] every triangle
// in the mesh's order, the others without the sides that may be turned away from the eye,
// where the mesh has both flat faces (faceSides) or both long walls (wallSides); each of
// `copies` copies as replicatedIndices lays them out. Counts are of one copy. Leaves the new buffer bound to
// GL_ELEMENT_ARRAY_BUFFER (the caller's GlBufferBackup puts it back).
struct FaceRuns {
    Buffer indices[kFaceVariants];
    size_t indexCount[kFaceVariants] = {}, vertexCount[kFaceVariants] = {};
    bool faceSides = false, wallSides = false;
    // The run drawn for `shown`: a side this mesh lacks on either hand is never left out.
    int variant(FacesShown shown) const;
};
FaceRuns uploadFaceRuns(const Mesh& mesh, int copies);

}  // namespace stripview
