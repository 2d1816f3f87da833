#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/object_id.h"
#include "scene/source.h"

namespace dovetail {

// A triangle soup in the mesh's own frame; `transform` places it in the world.
struct Mesh {
    ObjectId id = kNoObjectId;
    std::string name;
    std::vector<glm::dvec3> positions;  // three per triangle
    std::vector<glm::vec3> normals;     // one per position; empty means flat normals
    glm::dmat4 transform{1.0};
    glm::vec4 color{1.0f, 1.0f, 1.0f, 1.0f};  // not premultiplied
    bool lit = true;
    bool visible = true;
    MeshSource source;

    bool operator==(const Mesh&) const = default;

    size_t triangleCount() const { return positions.size() / 3; }
    bool translucent() const { return color.a < 1.0f; }
};

// Fills normals with area-weighted vertex normals, merging equal positions.
void computeSmoothNormals(Mesh& mesh);

}  // namespace dovetail
