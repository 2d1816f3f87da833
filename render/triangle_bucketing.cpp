#include "render/triangle_bucketing.h"

#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>

#include "render/mesh_origin.h"
#include "render/shown_objects.h"

namespace dovetail {

void TriangleBucketing::resize(size_t meshCount) {
    records_.resize(meshCount);
    eyeFromMesh_.resize(meshCount);
    depthRows_.resize(meshCount);
}

void TriangleBucketing::build(const Scene& scene, const FrameView& view, const SlabLayout& layout,
                              const MeshBuffers& meshes, bool bucket, FrameStats& stats) {
    vertexDepths_.clear();
    translucentToGlobal_.clear();
    stats.translucentTriangles = stats.opaqueTriangles = 0;
    const std::vector<glm::vec3>& positions = meshes.positions();
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        const glm::dmat4& eyeFromMesh = eyeFromMesh_[m] = view.eyeFromWorld * worldFromStored(mesh, meshes.origin(m));
        MeshRecord& record = records_[m];
        record.eyeFromMesh = glm::mat4(eyeFromMesh);
        record.normalFromMesh = glm::mat4(glm::inverseTranspose(glm::dmat3(eyeFromMesh)));
        record.color = mesh.color;
        record.options = glm::vec4(mesh.lit ? 1.0f : 0.0f, 0, 0, 0);
        if (const VertexBands* bands = meshes.bandsOf(m)) {
            record.bandLimits = glm::vec4(float(bands->bands.redBelow), float(bands->bands.amberBelow), 1.0f, 0.0f);
            record.bandRed = glm::vec4(bands->colors.red, 1.0f);
            record.bandAmber = glm::vec4(bands->colors.amber, 1.0f);
            record.bandGreen = glm::vec4(bands->colors.green, 1.0f);
        } else {
            record.bandLimits = glm::vec4(0.0f);
        }
        uint32_t first = meshes.firstTriangle(m), count = meshes.triangleCount(m);
        if (!drawn(mesh)) continue;
        if (!mesh.translucent()) {
            stats.opaqueTriangles += count;
            continue;
        }
        stats.translucentTriangles += count;
        // Depth is minus the eye z: the third row of eyeFromMesh, negated.
        glm::dvec4 row(-eyeFromMesh[0][2], -eyeFromMesh[1][2], -eyeFromMesh[2][2], -eyeFromMesh[3][2]);
        depthRows_[m] = row;
        if (!bucket) continue;
        for (uint32_t t = first; t < first + count; ++t) {
            translucentToGlobal_.push_back(t);
            for (int corner = 0; corner < 3; ++corner) vertexDepths_.push_back(depthOf(row, positions[3 * t + corner]));
        }
    }
    tolerance_ = 1e-3 * layout.spacing + 1e-6 * (std::abs(layout.back) + 1.0);
    if (bucket) buckets_.build(layout, vertexDepths_, {}, tolerance_);
}

}  // namespace dovetail
