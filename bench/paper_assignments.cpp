#include "bench/paper_assignments.h"

#include <algorithm>

#include "render/triangle_bucketing.h"

namespace dovetail::paper_assignments {
namespace {

class Naive : public SlabOrdering {
public:
    // As the paper has it: every triangle is clipped, however shallow.
    float unclippedSlabs() const override { return 0.0f; }
    void order(const OrderingFrame& frame, SlabDrawList& drawList) override {
        const std::vector<uint32_t>& triangles = frame.storage.translucentToGlobal();
        drawList.begin(frame.layout.bucketCount());
        for (int b = 0; b < frame.layout.bucketCount(); ++b) {
            drawList.entries.insert(drawList.entries.end(), triangles.begin(), triangles.end());
            drawList.endBucket(b);
        }
    }
};

// A triangle joins the active list at the first slab its depth range reaches
// and leaves after the last; the list is kept in storage order, so each slab
// draws what bucketing would.
class ActiveList : public SlabOrdering {
public:
    void order(const OrderingFrame& frame, SlabDrawList& drawList) override {
        const std::vector<uint32_t>& toGlobal = frame.storage.translucentToGlobal();
        const std::vector<float>& depths = frame.storage.vertexDepths();
        const double tolerance = frame.storage.tolerance();
        const size_t triangles = toGlobal.size();
        const int count = frame.layout.bucketCount();
        // Order the triangles by the first (farthest) bucket they meet.
        firstBuckets_.resize(triangles);
        lastBuckets_.resize(triangles);
        sweep_.resize(triangles);
        for (size_t t = 0; t < triangles; ++t) {
            const float* d = &depths[3 * t];
            firstBuckets_[t] = frame.layout.bucketOf(std::max({d[0], d[1], d[2]}) + tolerance);
            lastBuckets_[t] = frame.layout.bucketOf(std::min({d[0], d[1], d[2]}) - tolerance);
            sweep_[t] = static_cast<uint32_t>(t);
        }
        std::sort(sweep_.begin(), sweep_.end(), [&](uint32_t a, uint32_t b) { return firstBuckets_[a] < firstBuckets_[b]; });
        active_.clear();
        drawList.begin(count);
        size_t next = 0;
        for (int b = 0; b < count; ++b) {
            size_t before = active_.size();
            while (next < triangles && firstBuckets_[sweep_[next]] <= b) active_.push_back(sweep_[next++]);
            if (active_.size() != before) std::sort(active_.begin(), active_.end());
            active_.erase(std::remove_if(active_.begin(), active_.end(), [&](uint32_t t) { return lastBuckets_[t] < b; }),
                          active_.end());
            for (uint32_t t : active_) drawList.entries.push_back(toGlobal[t]);
            drawList.endBucket(b);
        }
    }

private:
    std::vector<int> firstBuckets_, lastBuckets_;
    std::vector<uint32_t> sweep_, active_;
};

// Fig. 9: every triangle cut to every slab it meets, on the CPU, in its mesh's
// frame (depth is affine there); the pieces (up to pentagons, fanned) go to the
// GPU each frame after the meshes' own triangles, in storage order per slab.
class CpuClip : public SlabOrdering {
public:
    // The pieces meet edge to edge on the cuts: the per-sample test against
    // their own (rounded) planes would drop samples there.
    bool piecesClippedOnCpu() const override { return true; }
    void order(const OrderingFrame& frame, SlabDrawList& drawList) override {
        const MeshBuffers& meshes = frame.meshes;
        const std::vector<glm::vec3>& positions = meshes.positions();
        const std::vector<uint32_t>& toGlobal = frame.storage.translucentToGlobal();
        const std::vector<float>& vertexDepths = frame.storage.vertexDepths();
        const SlabBuckets& buckets = frame.storage.buckets();
        positions_.clear();
        normals_.clear();
        meshOf_.clear();
        const uint32_t base = meshes.baseTriangleCount();
        const int count = frame.layout.bucketCount();
        drawList.begin(count);
        for (int b = 0; b < count; ++b) {
            double low, high;
            frame.layout.bucketRange(b, low, high);
            const uint32_t* entries = buckets.entries().data() + buckets.bucketBegin(b);
            for (uint32_t i = 0; i < buckets.bucketSize(b); ++i) {
                uint32_t local = entries[i], global = toGlobal[local];
                const float* depth = &vertexDepths[3 * local];
                // Sutherland-Hodgman against depth >= low, then depth <= high.
                glm::vec3 polygon[9], next[9], normals[9], nextNormals[9];
                float depths[9], nextDepths[9];
                int n = 3;
                for (int c = 0; c < 3; ++c) {
                    polygon[c] = positions[3 * global + c];
                    normals[c] = meshes.normal(global, c);
                    depths[c] = depth[c];
                }
                for (int side = 0; side < 2 && n > 0; ++side) {
                    int m = 0;
                    for (int k = 0; k < n; ++k) {
                        int j = (k + 1) % n;
                        float dk = side == 0 ? depths[k] - float(low) : float(high) - depths[k];
                        float dj = side == 0 ? depths[j] - float(low) : float(high) - depths[j];
                        if (dk >= 0) next[m] = polygon[k], nextNormals[m] = normals[k], nextDepths[m++] = depths[k];
                        if ((dk >= 0) != (dj >= 0)) {
                            // From the inside end, so the neighbour sharing this
                            // edge (which walks it the other way) cuts it at the
                            // very same point: the pieces stay watertight.
                            int a = dk >= 0 ? k : j, z = dk >= 0 ? j : k;
                            float da = dk >= 0 ? dk : dj, dz = dk >= 0 ? dj : dk;
                            float t = da / (da - dz);
                            next[m] = polygon[a] + (polygon[z] - polygon[a]) * t;
                            nextNormals[m] = normals[a] + (normals[z] - normals[a]) * t;
                            nextDepths[m++] = depths[a] + (depths[z] - depths[a]) * t;
                        }
                    }
                    n = m;
                    std::copy(next, next + m, polygon);
                    std::copy(nextNormals, nextNormals + m, normals);
                    std::copy(nextDepths, nextDepths + m, depths);
                }
                for (int k = 1; k + 1 < n; ++k) {
                    drawList.entries.push_back(base + static_cast<uint32_t>(positions_.size() / 3));
                    positions_.insert(positions_.end(), {polygon[0], polygon[k], polygon[k + 1]});
                    normals_.insert(normals_.end(), {normals[0], normals[k], normals[k + 1]});
                    meshOf_.push_back(meshes.meshOf(global));
                }
            }
            drawList.endBucket(b);
        }
        frame.meshes.setExtraTriangles(positions_, normals_, meshOf_);
        frame.extra.owner = this;  // the bsp order's pieces were replaced
    }

private:
    std::vector<glm::vec3> positions_, normals_;
    std::vector<uint32_t> meshOf_;
};

std::unique_ptr<SlabOrdering> make(SlabAssignment assignment) {
    switch (assignment) {
        case SlabAssignment::Naive: return std::make_unique<Naive>();
        case SlabAssignment::ActiveList: return std::make_unique<ActiveList>();
        case SlabAssignment::CpuClip: return std::make_unique<CpuClip>();
        case SlabAssignment::Buckets: break;
    }
    return nullptr;
}

}  // namespace

void provide() { provideSlabAssignments(&make); }

}  // namespace dovetail::paper_assignments
