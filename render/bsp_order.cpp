#include "render/bsp_order.h"

#include <chrono>

#include "render/triangle_bucketing.h"

namespace dovetail {

void BspOrder::bucketPieces(const OrderingFrame& frame) {
    // The trees, rebuilt only for what the meshes' motion invalidated; their
    // pieces go to the GPU after the meshes' own triangles, in their mesh's frame.
    const BspForestUpdate& update = forest_.update(frame.scene.meshes);
    if (update.piecesChanged || frame.extra.owner != this)
        frame.meshes.setExtraTriangles(forest_.piecePositions(), forest_.pieceNormals(), forest_.pieceMeshes(),
                                       forest_.pieceSources());
    frame.extra.owner = this;
    frame.stats.bspBuildMs = update.buildMs;
    frame.stats.bspTreesBuilt = update.meshTreesBuilt + update.groupTreesBuilt;
    frame.stats.bspGroups = update.groups;

    auto start = std::chrono::steady_clock::now();
    if (frame.view.orthographic) forest_.backToFrontOrthographic(eyeFrame(frame.scene.camera).forward, order_);
    else forest_.backToFront(frame.scene.camera.eye, order_);
    frame.stats.bspTraversalMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const std::vector<glm::vec3>& positions = frame.meshes.positions();
    const uint32_t base = frame.meshes.baseTriangleCount();
    depths_.clear();
    const std::vector<uint32_t>& pieceMeshes = forest_.pieceMeshes();
    for (size_t k = 0; k < pieceMeshes.size(); ++k) {
        const glm::dvec4& row = frame.storage.depthRow(pieceMeshes[k]);
        for (int corner = 0; corner < 3; ++corner)
            depths_.push_back(TriangleBucketing::depthOf(row, positions[3 * (base + k) + corner]));
    }
    frame.stats.trianglesAfterSplit = forest_.pieceCount();
    buckets_.build(frame.layout, depths_, order_, frame.storage.tolerance());
}

void BspOrder::order(const OrderingFrame& frame, SlabDrawList& drawList) {
    bucketPieces(frame);
    const uint32_t base = frame.meshes.baseTriangleCount();
    drawList.begin(frame.layout.bucketCount());
    for (int b = 0; b < frame.layout.bucketCount(); ++b) {
        const uint32_t* entries = buckets_.entries().data() + buckets_.bucketBegin(b);
        for (uint32_t i = 0; i < buckets_.bucketSize(b); ++i) drawList.entries.push_back(base + entries[i]);
        drawList.endBucket(b);
    }
}

}  // namespace dovetail
