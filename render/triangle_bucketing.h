#pragma once
// Each frame's placement of the meshes (their records for the GPU) and the
// drawn translucent triangles in storage order: their eye depths and, when
// the ordering asks, their slab buckets (slab_buckets.h).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/frame_stats.h"
#include "render/frame_view.h"
#include "render/mesh_buffers.h"
#include "render/slab_buckets.h"
#include "scene/scene.h"

namespace dovetail {

class TriangleBucketing {
public:
    void resize(size_t meshCount);
    // Fills every mesh's record and the storage-order triangles of the drawn
    // translucent meshes (their depths and buckets only when `bucket`), and
    // counts the triangles in `stats`.
    void build(const Scene& scene, const FrameView& view, const SlabLayout& layout, const MeshBuffers& meshes,
               bool bucket, FrameStats& stats);

    const std::vector<MeshRecord>& records() const { return records_; }
    // From the mesh's stored positions (its origin folded in, in double).
    const glm::dmat4& eyeFromMesh(size_t mesh) const { return eyeFromMesh_[mesh]; }
    // Eye depth of a stored position of a drawn translucent mesh: depthOf(depthRow(mesh), p).
    const glm::dvec4& depthRow(size_t mesh) const { return depthRows_[mesh]; }
    static float depthOf(const glm::dvec4& row, const glm::vec3& p) {
        return static_cast<float>(row.x * p.x + row.y * p.y + row.z * p.z + row.w);
    }
    // The storage-order triangles: three eye depths each, and each one's index
    // among the GPU's triangles.
    const std::vector<float>& vertexDepths() const { return vertexDepths_; }
    const std::vector<uint32_t>& translucentToGlobal() const { return translucentToGlobal_; }
    const SlabBuckets& buckets() const { return buckets_; }
    // How far a triangle's depth range is widened: enough for float rounding
    // of depths on the CPU and the GPU.
    double tolerance() const { return tolerance_; }

private:
    std::vector<MeshRecord> records_;
    std::vector<glm::dmat4> eyeFromMesh_;
    std::vector<glm::dvec4> depthRows_;
    std::vector<float> vertexDepths_;
    std::vector<uint32_t> translucentToGlobal_;
    SlabBuckets buckets_;
    double tolerance_ = 0.0;
};

}  // namespace dovetail
