// A triangle mesh in a strip's object frame (axis along x, middle part -l/2..l/2), as the
// strip shader consumes it: the shader deforms positions and normals per vertex.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

namespace stripview {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;    // unit, per vertex (faces with a crease get own vertices)
    std::vector<glm::vec2> texcoords;  // (p, v): axial coordinate p = x/l + 1/2, v across
    std::vector<uint32_t> indices;     // triangles, counter-clockwise seen from outside

    size_t vertexCount() const { return positions.size(); }
    size_t triangleCount() const { return indices.size() / 3; }
};

// A list of meshes (or of what is measured on them) held once, by a run, and shared by
// everything that shows them (its frames, their scenes, a compared run's ghost): a copy copies
// a pointer, never the meshes (the demo's plate types with their levels and its body types
// are some 470 kB). Read as a const vector; the one change, push_back, gives the holder a
// list of its own (the others keep theirs).
//
//   SharedList<Mesh> meshes = std::vector<Mesh>{...};   // once
//   Scene s; s.bodies.meshes = meshes;                 // per frame: no mesh copied
template <class M>
class SharedList {
public:
    SharedList() = default;
    SharedList(std::vector<M> meshes) : list_(std::make_shared<const std::vector<M>>(std::move(meshes))) {}

    const std::vector<M>& list() const { return list_ ? *list_ : none(); }
    operator const std::vector<M>&() const { return list(); }
    size_t size() const { return list().size(); }
    bool empty() const { return list().empty(); }
    const M& at(size_t i) const { return list().at(i); }
    const M& operator[](size_t i) const { return list()[i]; }
    const M& front() const { return list().front(); }
    typename std::vector<M>::const_iterator begin() const { return list().begin(); }
    typename std::vector<M>::const_iterator end() const { return list().end(); }
    void push_back(M mesh) {
        std::vector<M> own = list();
        own.push_back(std::move(mesh));
        *this = SharedList(std::move(own));
    }
    // Whether both hold the very same list (one was copied from the other), not equal ones.
    bool sameAs(const SharedList& o) const { return list_ == o.list_; }

private:
    static const std::vector<M>& none() {
        static const std::vector<M> empty;
        return empty;
    }
    std::shared_ptr<const std::vector<M>> list_;
};

}  // namespace stripview
