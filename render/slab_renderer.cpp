#include "render/slab_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>

#include "shaders/polygon.frag.h"
#include "shaders/polygon.vert.h"
#include "shaders/slice.frag.h"
#include "shaders/fragment_resolve.frag.h"
#include "shaders/fragment_resolve.vert.h"
#include "shaders/slice.vert.h"
#include "render/mesh_origin.h"
#include "render/order_bound.h"
#include "render/shown_objects.h"
#include "scene/scene_objects.h"
#include "render/slice_shader.h"

namespace dovetail {
namespace {

// Depths beyond any scene, standing in for the infinite ends of the outer buckets.
constexpr float kFarAway = 3.0e38f;

float finiteOrFar(double depth) {
    if (depth >= kFarAway) return kFarAway;
    if (depth <= -kFarAway) return -kFarAway;
    return static_cast<float>(depth);
}

// The paper's alternatives replace bucketing in storage order only; the other
// orders always bucket.
SlabAssignment assignmentInUse(const RenderSettings& settings, IntraSlabOrder order) {
    return order == IntraSlabOrder::None ? settings.slabAssignment : SlabAssignment::Buckets;
}

// The per-pixel lists: the resolve's layers before any growth, and the most it
// may grow to (each layer costs the resolve 24 bytes of registers a pixel).
constexpr int kDefaultLayers = 32;
constexpr int kMostLayers = 256;
// The node buffer: a header of 8 counters (polygon.frag), then 32-byte nodes.
constexpr size_t kListHeaderBytes = 32, kListNodeBytes = 32;

std::string layersPrelude(int layers) { return "#define MAX_LAYERS " + std::to_string(layers) + "\n"; }

// Triangles at most this many slabs deep are drawn whole in each slab they
// reach, not clipped (polygon.vert says why).
constexpr float kUnclippedSlabs = 8.0f;

double milliseconds(std::chrono::steady_clock::duration d) {
    return std::chrono::duration<double, std::milli>(d).count();
}

}  // namespace

SlabRenderer::SlabRenderer() {
    gl::GenVertexArrays(1, &emptyArray_);
    gl::GenVertexArrays(1, &sliceArray_);
    gl::GenBuffers(1, &sliceBuffer_);
    gl::BindVertexArray(sliceArray_);
    gl::BindBuffer(GL_ARRAY_BUFFER, sliceBuffer_);
    gl::EnableVertexAttribArray(0);
    gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    gl::BindVertexArray(0);
    stats_.renderer = reinterpret_cast<const char*>(gl::GetString(GL_RENDERER));
}

SlabRenderer::~SlabRenderer() {
    if (listHeads_) gl::DeleteTextures(1, &listHeads_);
    if (listNodes_) gl::DeleteBuffers(1, &listNodes_);
    gl::DeleteVertexArrays(1, &emptyArray_);
    gl::DeleteVertexArrays(1, &sliceArray_);
    gl::DeleteBuffers(1, &sliceBuffer_);
}

void SlabRenderer::setScene(const Scene& scene) {
    if (scene.volumes.size() > kMaxVolumes)
        throw std::invalid_argument("a scene holds at most " + std::to_string(kMaxVolumes) + " volumes, this one " +
                                    std::to_string(scene.volumes.size()));
    GLint units = 0;  // one sampler per volume; OpenGL 4.5 guarantees kMaxVolumes
    gl::GetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
    if (static_cast<GLint>(scene.volumes.size()) > units)
        throw std::runtime_error("this GL context can sample at most " + std::to_string(units) + " volumes at once");
    volumes_.upload(scene.volumes);
    meshes_.upload(scene.meshes);
    bsp_.clear();
    bspPiecesUploaded_ = false;
    bricksVolume_ = -1;

    buildMediumPrograms(scene);
    resolveProgram_ = ShaderProgram(k_fragment_resolve_vert, k_fragment_resolve_frag, layersPrelude(kDefaultLayers));
    listLayers_ = kDefaultLayers;
    updateTransferFunctions(scene);
    // The bricks of the one volume that contributes, now rather than in the first frame.
    int contributing = -1, contributingCount = 0;
    for (size_t v = 0; v < scene.volumes.size(); ++v)
        if (contributes(scene.volumes[v])) contributing = static_cast<int>(v), ++contributingCount;
    if (contributingCount == 1) classifyBricks(scene, contributing);
    records_.resize(scene.meshes.size());
    eyeFromMesh_.resize(scene.meshes.size());
    meshColors_.resize(scene.meshes.size());
}

void SlabRenderer::buildMediumPrograms(const Scene& scene) {
    // Both programs are built for exactly the scene's volumes and transfer
    // point counts: unused volumes cost nothing.
    int count = std::max<int>(1, static_cast<int>(scene.volumes.size()));
    std::vector<int>& pointCounts = pointCounts_;
    pointCounts.clear();
    pointCapacity_ = 1;
    for (const Volume& volume : scene.volumes) {
        pointCounts.push_back(static_cast<int>(volume.transfer.points.size()));
        pointCapacity_ = std::max(pointCapacity_, pointCounts.back());
    }
    std::string counts = "#define VOLUME_COUNT " + std::to_string(count) + "\n";
    sliceProgram_ = ShaderProgram(k_slice_vert, k_slice_frag, counts, sliceShaderPrelude(pointCounts));
    polygonProgram_ = ShaderProgram(k_polygon_vert, k_polygon_frag, "", polygonShaderPrelude(pointCounts));
    listProgram_ = ShaderProgram(k_polygon_vert, k_polygon_frag, "",
                                 polygonShaderPrelude(pointCounts) + "#define FRAGMENT_LISTS 1\n");
    const ShaderProgram& s = sliceProgram_;
    sliceUniforms_ = {s.location("projection"), s.location("sliceSpacing"), s.location("orthographic")};
    sliceMedium_.locate(s, count);
    for (auto [program, uniforms, medium] : {std::tuple{&polygonProgram_, &polygonUniforms_, &polygonMedium_},
                                             std::tuple{&listProgram_, &listUniforms_, &listMedium_}}) {
        const ShaderProgram& p = *program;
        *uniforms = {p.location("projection"),        p.location("useEntries"),   p.location("clipToSlab"),
                     p.location("slabRange"),         p.location("opaquePass"),   p.location("clipMargin"),
                     p.location("viewportSize"),      p.location("inverseProjection"),
                     p.location("correctAttenuation"), p.location("sliceSpacing"), p.location("orthographic"),
                     p.location("sliceExtent"),       p.location("piecesClippedOnCpu"), p.location("unclippedSlabs")};
        medium->locate(p, count);
    }
}

void MediumUniforms::locate(const ShaderProgram& program, int count) {
    transferSegment = program.location("transferSegment");
    transferDelta = program.location("transferDelta");
    textureFromEye.clear();
    valueToScalar.clear();
    unitDistance.clear();
    extinctionScale.clear();
    program.use();
    for (int i = 0; i < count; ++i) {
        std::string index = "[" + std::to_string(i) + "]";
        textureFromEye.push_back(program.location(("textureFromEye" + index).c_str()));
        valueToScalar.push_back(program.location(("valueToScalar" + index).c_str()));
        unitDistance.push_back(program.location(("unitDistance" + index).c_str()));
        extinctionScale.push_back(program.location(("extinctionScale" + index).c_str()));
        setUniform(program.location(("voxels" + index).c_str()), i);
    }
}

void SlabRenderer::updateTransferFunctions(const Scene& scene) {
    if (bricksVolume_ >= 0) bricks_.classify(scene.volumes[bricksVolume_].transfer);
    std::vector<glm::vec2> segments(scene.volumes.size() * pointCapacity_, glm::vec2(0.0f));
    std::vector<glm::vec4> deltas(segments.size(), glm::vec4(0.0f));
    std::vector<TransferUniforms> functions;
    for (size_t i = 0; i < scene.volumes.size(); ++i) {
        functions.push_back(transferUniforms(scene.volumes[i].transfer));
        const TransferUniforms& u = functions.back();
        if (u.pointCount > pointCapacity_)
            throw std::runtime_error("transfer function of '" + scene.volumes[i].name +
                                     "' gained points: call setScene again");
        std::copy(u.segments.begin(), u.segments.end(), segments.begin() + i * pointCapacity_);
        std::copy(u.deltas.begin(), u.deltas.end(), deltas.begin() + i * pointCapacity_);
    }
    for (auto [program, medium] : {std::pair{&sliceProgram_, &sliceMedium_}, std::pair{&polygonProgram_, &polygonMedium_},
                                   std::pair{&listProgram_, &listMedium_}}) {
        program->use();
        for (size_t i = 0; i < scene.volumes.size(); ++i) {
            setUniform(medium->unitDistance[i], functions[i].unitDistance);
            setUniform(medium->valueToScalar[i], volumes_.valueToScalar(i));
        }
        if (!segments.empty()) {
            gl::Uniform2fv(medium->transferSegment, static_cast<GLsizei>(segments.size()), &segments[0].x);
            gl::Uniform4fv(medium->transferDelta, static_cast<GLsizei>(deltas.size()), &deltas[0].x);
        }
    }
}

// Builds (when it holds another volume) and classifies the bricks of `volume`.
void SlabRenderer::classifyBricks(const Scene& scene, int volume) {
    if (bricksVolume_ != volume) bricks_.build(scene.volumes[volume]);
    bricksVolume_ = volume;
    bricks_.classify(scene.volumes[volume].transfer);
}

void SlabRenderer::update(const Scene& scene, const ChangeReport& changes) {
    if (scene.meshes.size() != records_.size() || scene.volumes.size() != pointCounts_.size()) {
        setScene(scene);  // objects came or went: not an edit of these
        return;
    }
    bool meshGeometry = false, volumeGeometry = false, transfer = false;
    for (const auto& [id, change] : changes.objects()) {
        bool isVolume = findVolume(scene, id) != nullptr;
        if (contains(change, Change::Geometry)) (isVolume ? volumeGeometry : meshGeometry) = true;
        if (isVolume && contains(change, Change::TransferFunction)) transfer = true;
    }
    if (volumeGeometry) {
        setScene(scene);  // new voxels: their textures, ranges and bricks
        return;
    }
    if (meshGeometry) {
        meshes_.uploadChanged(scene.meshes, changes);  // each changed mesh alone
        bsp_.clear();
        bspPiecesUploaded_ = false;
    }
    if (transfer) {
        // The shaders unroll each transfer function point by point (slice_shader.h).
        bool samePoints = true;
        for (size_t v = 0; v < scene.volumes.size(); ++v)
            samePoints = samePoints && static_cast<int>(scene.volumes[v].transfer.points.size()) == pointCounts_[v];
        if (!samePoints) buildMediumPrograms(scene);
        updateTransferFunctions(scene);
    }
}

void SlabRenderer::prepareSlices(const Scene& scene) {
    // Only the volumes that contribute set the slices (shown_objects.h).
    std::vector<size_t>& contributing = contributingVolumes_;  // a member: a frame allocates nothing
    contributing.clear();
    for (size_t v = 0; v < scene.volumes.size(); ++v)
        if (contributes(scene.volumes[v])) contributing.push_back(v);
    if (contributing.empty()) {
        layout_.rebuild(0.0, 0.0, 0);
        return;
    }
    double low = std::numeric_limits<double>::max(), high = -low;
    for (size_t v : contributing)
        for (const glm::dvec3& corner : scene.volumes[v].worldCorners()) {
            double d = view_.depth(corner);
            low = std::min(low, d);
            high = std::max(high, d);
        }
    // A camera inside the volumes sees only what lies beyond the near plane.
    double front = view_.orthographic ? low : std::max(low, view_.nearDepth * (1.0 + 1e-6));
    layout_.rebuild(front, high, settings_.slices);

    // The proxy box, in the first contributing volume's index space.
    const Volume& first = scene.volumes[contributing[0]];
    glm::dvec3 boxLow = glm::dvec3(-0.5), boxHigh = glm::dvec3(first.dims) - 0.5;
    bool visible = true;
    if (contributing.size() == 1) {
        // One volume: the box around its visible bricks. (One cell per brick
        // skips more empty space but multiplies the slice triangles; on
        // llvmpipe that measured twice as slow, docs/design.md.)
        if (bricksVolume_ != static_cast<int>(contributing[0])) classifyBricks(scene, static_cast<int>(contributing[0]));
        visible = bricks_.visibleBounds(first.dims, boxLow, boxHigh);
    } else {
        // Several volumes: the first one's box, grown to hold every other.
        glm::dmat4 worldToIndex = glm::inverse(first.indexToWorld());
        for (size_t k = 1; k < contributing.size(); ++k)
            for (const glm::dvec3& corner : scene.volumes[contributing[k]].worldCorners()) {
                glm::dvec3 index(worldToIndex * glm::dvec4(corner, 1.0));
                boxLow = glm::min(boxLow, index);
                boxHigh = glm::max(boxHigh, index);
            }
    }
    glm::dmat4 eyeFromIndex = view_.eyeFromWorld * first.indexToWorld();
    BoxCorners eyeCorners;
    for (int i = 0; i < 8; ++i) {
        glm::dvec3 index((i & 1) ? boxHigh.x : boxLow.x, (i & 2) ? boxHigh.y : boxLow.y,
                         (i & 4) ? boxHigh.z : boxLow.z);
        eyeCorners[i] = glm::dvec3(eyeFromIndex * glm::dvec4(index, 1.0));
    }
    slicePolygons_.build(layout_, eyeCorners, visible);
}

// The bsp trees, rebuilt only for what the meshes' motion invalidated; their
// pieces go to the GPU after the meshes' own triangles, in their mesh's frame.
void SlabRenderer::updateBspTree(const Scene& scene) {
    const BspForestUpdate& update = bsp_.update(scene.meshes);
    if (update.piecesChanged || !bspPiecesUploaded_)
        meshes_.setExtraTriangles(bsp_.piecePositions(), bsp_.pieceNormals(), bsp_.pieceMeshes());
    bspPiecesUploaded_ = true;
    stats_.bspBuildMs = update.buildMs;
    stats_.bspTreesBuilt = update.meshTreesBuilt + update.groupTreesBuilt;
    stats_.bspGroups = update.groups;
}

void SlabRenderer::bucketTranslucentTriangles(const Scene& scene) {
    vertexDepths_.clear();
    translucentToGlobal_.clear();
    stats_.translucentTriangles = stats_.opaqueTriangles = 0;
    stats_.slabsSorted = 0;
    stats_.largestUnsortedBound = 0.0;
    const IntraSlabOrder order = order_;
    const bool useNone = order != IntraSlabOrder::Bsp;
    const bool useBsp = order == IntraSlabOrder::Bsp || order == IntraSlabOrder::Adaptive;
    if (useBsp) updateBspTree(scene);
    const std::vector<glm::vec3>& positions = meshes_.positions();
    // Eye depth of a mesh-frame point: the mesh's depth row applied to it.
    auto depthOf = [](const glm::dvec4& row, const glm::vec3& p) {
        return static_cast<float>(row.x * p.x + row.y * p.y + row.z * p.z + row.w);
    };
    std::vector<glm::dvec4>& depthRows = depthRows_;
    depthRows.resize(scene.meshes.size());
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        // From the stored positions: the mesh's origin folded in, in double.
        const glm::dmat4& eyeFromMesh = eyeFromMesh_[m] =
            view_.eyeFromWorld * worldFromStored(mesh, meshes_.origin(m));
        MeshRecord& record = records_[m];
        record.eyeFromMesh = glm::mat4(eyeFromMesh);
        record.normalFromMesh = glm::mat4(glm::inverseTranspose(glm::dmat3(eyeFromMesh)));
        record.color = mesh.color;
        record.options = glm::vec4(mesh.lit ? 1.0f : 0.0f, 0, 0, 0);
        uint32_t first = meshes_.firstTriangle(m), count = meshes_.triangleCount(m);
        if (!drawn(mesh)) continue;
        if (!mesh.translucent()) {
            stats_.opaqueTriangles += count;
            continue;
        }
        stats_.translucentTriangles += count;
        // Depth is minus the eye z: the third row of eyeFromMesh, negated.
        glm::dvec4 row(-eyeFromMesh[0][2], -eyeFromMesh[1][2], -eyeFromMesh[2][2], -eyeFromMesh[3][2]);
        depthRows[m] = row;
        if (!useNone) continue;  // only the tree's pieces are bucketed
        for (uint32_t t = first; t < first + count; ++t) {
            translucentToGlobal_.push_back(t);
            for (int corner = 0; corner < 3; ++corner) {
                const glm::vec3& p = positions[3 * t + corner];
                vertexDepths_.push_back(depthOf(row, p));
            }
        }
    }
    // Wide enough for float rounding of depths on the CPU and the GPU.
    double tolerance = 1e-3 * layout_.spacing + 1e-6 * (std::abs(layout_.back) + 1.0);
    if (useNone) buckets_.build(layout_, vertexDepths_, {}, tolerance);
    stats_.trianglesAfterSplit = stats_.translucentTriangles;
    if (useBsp) {
        auto start = std::chrono::steady_clock::now();
        if (view_.orthographic) bsp_.backToFrontOrthographic(eyeFrame(scene.camera).forward, bspOrder_);
        else bsp_.backToFront(scene.camera.eye, bspOrder_);
        stats_.bspTraversalMs = milliseconds(std::chrono::steady_clock::now() - start);
        uint32_t base = meshes_.baseTriangleCount();
        bspDepths_.clear();
        const std::vector<uint32_t>& pieceMeshes = bsp_.pieceMeshes();
        for (size_t k = 0; k < pieceMeshes.size(); ++k) {
            const glm::dvec4& row = depthRows[pieceMeshes[k]];
            for (int corner = 0; corner < 3; ++corner) {
                const glm::vec3& p = positions[3 * (base + k) + corner];
                bspDepths_.push_back(depthOf(row, p));
            }
        }
        stats_.trianglesAfterSplit = bsp_.pieceCount();
        bspBuckets_.build(layout_, bspDepths_, bspOrder_, tolerance);
    }

    // The entries drawn, bucket after bucket, as indices of the GPU's triangles.
    const int count = layout_.bucketCount();
    drawOffsets_.assign(count + 1, 0);
    uploadEntries_.clear();
    if (const SlabAssignment assignment = assignmentInUse(settings_, order); assignment != SlabAssignment::Buckets) {
        assignWithoutBuckets(assignment, tolerance);
        stats_.trianglesDrawn = uploadEntries_.size();
        stats_.slices = layout_.sliceCount;
        return;
    }
    if (order == IntraSlabOrder::Adaptive) measureOrderBounds(scene);
    uint32_t base = meshes_.baseTriangleCount();
    for (int b = 0; b < count; ++b) {
        bool sorted = order == IntraSlabOrder::Bsp ||
                      (order == IntraSlabOrder::Adaptive && slabBounds_[b] > settings_.adaptiveTolerance);
        if (order == IntraSlabOrder::Adaptive) {
            if (sorted) ++stats_.slabsSorted;
            else stats_.largestUnsortedBound = std::max(stats_.largestUnsortedBound, slabBounds_[b]);
        }
        const SlabBuckets& from = sorted ? bspBuckets_ : buckets_;
        const uint32_t* entries = from.entries().data() + from.bucketBegin(b);
        for (uint32_t i = 0; i < from.bucketSize(b); ++i)
            uploadEntries_.push_back(sorted ? base + entries[i] : translucentToGlobal_[entries[i]]);
        drawOffsets_[b + 1] = static_cast<uint32_t>(uploadEntries_.size());
    }
    stats_.trianglesDrawn = uploadEntries_.size();
    stats_.slices = layout_.sliceCount;
}

// The paper's rejected alternatives to bucketing, same images, other costs.
// naive: every translucent triangle in every slab (the clip planes cut them).
// active-list: slabs swept back to front; a triangle joins the active list at
// the first slab its depth range reaches and leaves after the last; the list
// is kept in storage order, so each slab draws what bucketing would.
void SlabRenderer::assignWithoutBuckets(SlabAssignment assignment, double tolerance) {
    const int count = layout_.bucketCount();
    const size_t triangles = translucentToGlobal_.size();
    if (assignment == SlabAssignment::CpuClip) {
        clipOnCpu();
        return;
    }
    if (assignment == SlabAssignment::Naive) {
        for (int b = 0; b < count; ++b) {
            uploadEntries_.insert(uploadEntries_.end(), translucentToGlobal_.begin(), translucentToGlobal_.end());
            drawOffsets_[b + 1] = static_cast<uint32_t>(uploadEntries_.size());
        }
        return;
    }
    // Order the triangles by the first (farthest) bucket they meet.
    firstBuckets_.resize(triangles);
    lastBuckets_.resize(triangles);
    sweep_.resize(triangles);
    for (size_t t = 0; t < triangles; ++t) {
        const float* d = &vertexDepths_[3 * t];
        firstBuckets_[t] = layout_.bucketOf(std::max({d[0], d[1], d[2]}) + tolerance);
        lastBuckets_[t] = layout_.bucketOf(std::min({d[0], d[1], d[2]}) - tolerance);
        sweep_[t] = static_cast<uint32_t>(t);
    }
    std::sort(sweep_.begin(), sweep_.end(), [&](uint32_t a, uint32_t b) { return firstBuckets_[a] < firstBuckets_[b]; });
    active_.clear();
    size_t next = 0;
    for (int b = 0; b < count; ++b) {
        size_t before = active_.size();
        while (next < triangles && firstBuckets_[sweep_[next]] <= b) active_.push_back(sweep_[next++]);
        if (active_.size() != before) std::sort(active_.begin(), active_.end());
        active_.erase(std::remove_if(active_.begin(), active_.end(), [&](uint32_t t) { return lastBuckets_[t] < b; }),
                      active_.end());
        for (uint32_t t : active_) uploadEntries_.push_back(translucentToGlobal_[t]);
        drawOffsets_[b + 1] = static_cast<uint32_t>(uploadEntries_.size());
    }
}

// Fig. 9: every triangle cut to every slab it meets, on the CPU, in its mesh's
// frame (depth is affine there); the pieces (up to pentagons, fanned) go to the
// GPU each frame after the meshes' own triangles, in storage order per slab.
void SlabRenderer::clipOnCpu() {
    const std::vector<glm::vec3>& positions = meshes_.positions();
    std::vector<glm::vec3>& piecePositions = clipPositions_;
    std::vector<glm::vec3>& pieceNormals = clipNormals_;
    std::vector<uint32_t>& pieceMesh = clipMesh_;
    piecePositions.clear();
    pieceNormals.clear();
    pieceMesh.clear();
    const uint32_t base = meshes_.baseTriangleCount();
    const int count = layout_.bucketCount();
    for (int b = 0; b < count; ++b) {
        double low, high;
        layout_.bucketRange(b, low, high);
        const uint32_t* entries = buckets_.entries().data() + buckets_.bucketBegin(b);
        for (uint32_t i = 0; i < buckets_.bucketSize(b); ++i) {
            uint32_t local = entries[i], global = translucentToGlobal_[local];
            const float* depth = &vertexDepths_[3 * local];
            // Sutherland-Hodgman against depth >= low, then depth <= high.
            glm::vec3 polygon[9], next[9], normals[9], nextNormals[9];
            float depths[9], nextDepths[9];
            int n = 3;
            for (int c = 0; c < 3; ++c) {
                polygon[c] = positions[3 * global + c];
                normals[c] = meshes_.normal(global, c);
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
                uploadEntries_.push_back(base + static_cast<uint32_t>(piecePositions.size() / 3));
                piecePositions.insert(piecePositions.end(), {polygon[0], polygon[k], polygon[k + 1]});
                pieceNormals.insert(pieceNormals.end(), {normals[0], normals[k], normals[k + 1]});
                pieceMesh.push_back(meshes_.meshOf(global));
            }
        }
        drawOffsets_[b + 1] = static_cast<uint32_t>(uploadEntries_.size());
    }
    meshes_.setExtraTriangles(piecePositions, pieceNormals, pieceMesh);
    bspPiecesUploaded_ = false;  // the forest's pieces were replaced
}

// The paper's bound on the storage-order error of each slab: the sum over
// pairs of its triangles whose screen boxes overlap of a_i a_j |C_i - C_j|
// (largest channel), over the colours composited (order_bound.h): lit
// colours at the ends of their shading range [0.3, 1] (see polygon.frag),
// and with the slab correction on, rewritten by up to half a slab of medium.
void SlabRenderer::measureOrderBounds(const Scene& scene) {
    const int count = layout_.bucketCount();
    slabBounds_.assign(count, 0.0);
    // The scalars the GPU can meet: its texture values 0 to 1, mapped. Read
    // each frame: visibility and opacity scales change without a new upload.
    std::vector<glm::dvec2>& scalarRanges = scalarRanges_;  // a member: a frame allocates nothing
    scalarRanges.clear();
    for (size_t i = 0; i < scene.volumes.size(); ++i) {
        glm::dvec2 map(volumes_.valueToScalar(i));
        scalarRanges.push_back({std::min(map.y, map.x + map.y), std::max(map.y, map.x + map.y)});
    }
    medium_ = mediumBounds(scene.volumes, scalarRanges);
    double mediumOpacity = 0.0;
    if (settings_.attenuationCorrection && layout_.sliceCount > 0) {
        // Ray length per unit depth, largest at the corners of the view.
        double perDepth = 1.0;
        if (!view_.orthographic) {
            double tangent = std::tan(glm::radians(0.5 * scene.camera.fovDegrees));
            double aspect = static_cast<double>(view_.width) / view_.height;
            perDepth = std::sqrt(1.0 + tangent * tangent * (1.0 + aspect * aspect));
        }
        mediumOpacity = -std::expm1(-medium_.extinction * 0.5 * layout_.spacing * perDepth);
    }
    for (size_t m = 0; m < scene.meshes.size(); ++m)
        meshColors_[m] = correctedRange(shadedRange(scene.meshes[m]), medium_, mediumOpacity);
    // Screen boxes of the storage-order triangles, in NDC.
    const std::vector<glm::vec3>& positions = meshes_.positions();
    screenBoxes_.resize(translucentToGlobal_.size());
    triangleMesh_.resize(translucentToGlobal_.size());
    for (size_t m = 0, k = 0; m < scene.meshes.size(); ++m) {
        if (!scene.meshes[m].translucent() || !drawn(scene.meshes[m])) continue;
        glm::dmat4 clipFromMesh = view_.projection * eyeFromMesh_[m];
        uint32_t first = meshes_.firstTriangle(m);
        for (uint32_t t = first; t < first + meshes_.triangleCount(m); ++t, ++k) {
            glm::vec4 box(1e30f, 1e30f, -1e30f, -1e30f);
            for (int c = 0; c < 3; ++c) {
                glm::dvec4 clip = clipFromMesh * glm::dvec4(glm::dvec3(positions[3 * t + c]), 1.0);
                if (clip.w <= 0) {
                    box = glm::vec4(-1e30f, -1e30f, 1e30f, 1e30f);  // crosses the eye plane: anywhere
                    break;
                }
                glm::vec2 p(clip.x / clip.w, clip.y / clip.w);
                box = glm::vec4(glm::min(glm::vec2(box), p), glm::max(glm::vec2(box.z, box.w), p));
            }
            screenBoxes_[k] = box;
            triangleMesh_[k] = static_cast<uint32_t>(m);
        }
    }
    auto boundOf = [&](uint32_t i, uint32_t j) {
        const uint32_t a = triangleMesh_[i], b = triangleMesh_[j];
        return pairBound(scene.meshes[a].color.a, meshColors_[a], scene.meshes[b].color.a, meshColors_[b]);
    };
    for (int b = 0; b < count; ++b) {
        const uint32_t* entries = buckets_.entries().data() + buckets_.bucketBegin(b);
        uint32_t size = buckets_.bucketSize(b);
        // Sweep along x: only pairs whose x ranges overlap are tested.
        sweep_.assign(entries, entries + size);
        std::sort(sweep_.begin(), sweep_.end(), [&](uint32_t i, uint32_t j) { return screenBoxes_[i].x < screenBoxes_[j].x; });
        double bound = 0.0;
        for (size_t i = 0; i < sweep_.size() && bound <= settings_.adaptiveTolerance; ++i) {
            const glm::vec4& bi = screenBoxes_[sweep_[i]];
            for (size_t j = i + 1; j < sweep_.size() && screenBoxes_[sweep_[j]].x <= bi.z; ++j) {
                const glm::vec4& bj = screenBoxes_[sweep_[j]];
                if (bj.y > bi.w || bj.w < bi.y) continue;
                bound += boundOf(sweep_[i], sweep_[j]);
                if (bound > settings_.adaptiveTolerance) break;
            }
        }
        slabBounds_[b] = bound;
    }
}

void SlabRenderer::render(const Scene& scene) { render(scene, scene.render); }

void SlabRenderer::render(const Scene& scene, const RenderSettings& settings) {
    settings_ = settings;
    order_ = settings_.intraSlabOrder;
    stats_.fragmentOverflow = 0;
    stats_.fragmentListsRedrawn = stats_.fragmentFallbackToBsp = false;
    renderOnce(scene);
    if (order_ != IntraSlabOrder::PerPixel) {
        stats_.fragmentBudgetAsked = stats_.fragmentBudgetUsed = stats_.fragmentLayersUsed = 0;
        return;
    }
    // What did not fit the lists: grow them and draw the frame again (the
    // same fragments, so the nodes fit at once; the layers double until they
    // do), or, past what the GPU can bind or the resolve can sort, draw it
    // in the bsp order. Either way the image is complete.
    stats_.fragmentOverflow = uint64_t(listHeader_[kDroppedNodes]) + listHeader_[kOverflowedPixels];
    double bucketing = 0.0, upload = 0.0, drawing = 0.0;
    for (int redrawing = 0; listHeader_[kDroppedNodes] || listHeader_[kOverflowedPixels]; ++redrawing) {
        bucketing += stats_.bucketingMs;
        upload += stats_.uploadMs;
        drawing += stats_.drawingMs;
        // Layers double from 32 to at most 256: three more drawings, a fourth to spare.
        if (redrawing == 4 || !growFragmentLists(settings_)) {
            order_ = IntraSlabOrder::Bsp;
            renderOnce(scene);
            stats_.fragmentFallbackToBsp = true;
            break;
        }
        renderOnce(scene);
        stats_.fragmentListsRedrawn = true;
    }
    // The frame's cost is every drawing of it.
    stats_.bucketingMs += bucketing;
    stats_.uploadMs += upload;
    stats_.drawingMs += drawing;
    stats_.fragmentBudgetAsked = settings_.fragmentBudget;
    stats_.fragmentBudgetUsed = listBudget_;
    stats_.fragmentLayersUsed = listLayers_;
}

// Room for what the last drawing dropped: a slab that dropped k fragments
// needed its capacity plus k nodes, and k is at most the frame's total, so
// capacity + total holds every slab; twice the layers where a pixel had more.
// False when that is more than the GPU can bind or the resolve can sort.
bool SlabRenderer::growFragmentLists(const RenderSettings& settings) {
    const size_t pixels = static_cast<size_t>(settings.width) * settings.height;
    const size_t needed = listCapacity_ + listHeader_[kDroppedNodes];
    const size_t budget = (needed + pixels - 1) / pixels;
    GLint largestBlock = 0;
    gl::GetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &largestBlock);
    if (kListHeaderBytes + kListNodeBytes * pixels * budget > static_cast<size_t>(largestBlock)) return false;
    const int layers = listHeader_[kOverflowedPixels] ? 2 * listLayers_ : listLayers_;
    if (layers > kMostLayers) return false;
    listBudget_ = static_cast<int>(budget);
    if (layers != listLayers_) {
        resolveProgram_ = ShaderProgram(k_fragment_resolve_vert, k_fragment_resolve_frag, layersPrelude(layers));
        listLayers_ = layers;
    }
    return true;
}

void SlabRenderer::renderOnce(const Scene& scene) {
    using Clock = std::chrono::steady_clock;
    const RenderSettings& settings = settings_;
    Clock::time_point start = Clock::now();
    view_ = makeFrameView(scene, settings.width, settings.height);
    prepareSlices(scene);
    bucketTranslucentTriangles(scene);
    Clock::time_point bucketed = Clock::now();

    meshes_.uploadRecords(records_);
    meshes_.uploadEntries(uploadEntries_);
    const std::vector<glm::vec3>& sliceVertices = slicePolygons_.vertices();
    size_t sliceBytes = sliceVertices.size() * sizeof(glm::vec3);
    gl::BindBuffer(GL_ARRAY_BUFFER, sliceBuffer_);
    if (sliceBytes > sliceBufferCapacity_ || sliceBufferCapacity_ == 0) {
        sliceBufferCapacity_ = std::max({sliceBytes, 2 * sliceBufferCapacity_, size_t(1024)});
        gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sliceBufferCapacity_), nullptr, GL_DYNAMIC_DRAW);
    }
    if (sliceBytes) gl::BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(sliceBytes), sliceVertices.data());
    Clock::time_point uploaded = Clock::now();

    draw(scene);
    gl::Finish();
    Clock::time_point drawn = Clock::now();
    stats_.bucketingMs = milliseconds(bucketed - start);
    stats_.uploadMs = milliseconds(uploaded - bucketed);
    stats_.drawingMs = milliseconds(drawn - uploaded);
}

void SlabRenderer::draw(const Scene& scene) {
    const RenderSettings& settings = settings_;
    target_.resize(settings.width, settings.height, settings.msaa);
    target_.bindForDrawing();
    gl::ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl::DepthMask(GL_TRUE);
    gl::ClearColor(static_cast<float>(scene.background.r), static_cast<float>(scene.background.g),
                   static_cast<float>(scene.background.b), 1.0f);
    // Reversed float depth (frame_view.h): 1 at the near plane, 0 at the far one.
    gl::ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl::ClearDepth(0.0);
    gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl::Enable(GL_DEPTH_TEST);
    gl::DepthFunc(GL_GREATER);
    gl::Enable(GL_CLIP_DISTANCE0);
    gl::Enable(GL_CLIP_DISTANCE1);
    glm::mat4 projection(view_.projection);

    // Where each volume is, for the slice shader and for the polygon shader's
    // slab correction.
    glm::dmat4 worldFromEye = glm::inverse(view_.eyeFromWorld);
    std::vector<glm::mat4>& textureFromEye = textureFromEye_;
    textureFromEye.resize(scene.volumes.size());
    for (size_t i = 0; i < scene.volumes.size(); ++i)
        textureFromEye[i] = glm::mat4(volumes_.textureFromIndex(i) * glm::inverse(scene.volumes[i].indexToWorld()) *
                                      worldFromEye);
    // Opacity scales and visibility: read each frame, like the placements.
    for (auto [program, medium] : {std::pair{&sliceProgram_, &sliceMedium_}, std::pair{&polygonProgram_, &polygonMedium_},
                                   std::pair{&listProgram_, &listMedium_}}) {
        program->use();
        for (size_t i = 0; i < scene.volumes.size(); ++i)
            setUniform(medium->extinctionScale[i], static_cast<float>(extinctionScale(scene.volumes[i])));
    }
    if (layout_.sliceCount > 0) {
        volumes_.bind();
        sliceProgram_.use();
        setUniform(sliceUniforms_.projection, projection);
        setUniform(sliceUniforms_.sliceSpacing, static_cast<float>(layout_.spacing));
        setUniform(sliceUniforms_.orthographic, view_.orthographic ? 1 : 0);
        for (size_t i = 0; i < scene.volumes.size(); ++i) setUniform(sliceMedium_.textureFromEye[i], textureFromEye[i]);
    }
    bool correct = settings.attenuationCorrection && layout_.sliceCount > 0;
    for (auto [program, u, medium] : {std::tuple{&listProgram_, &listUniforms_, &listMedium_},
                                      std::tuple{&polygonProgram_, &polygonUniforms_, &polygonMedium_}}) {
        program->use();
        setUniform(u->projection, projection);
        setUniform(u->inverseProjection, glm::mat4(glm::inverse(view_.projection)));
        setUniform(u->viewportSize, glm::vec2(settings.width, settings.height));
        setUniform(u->correctAttenuation, correct ? 1 : 0);
        setUniform(u->orthographic, view_.orthographic ? 1 : 0);  // the headlight's direction, and the correction
        setUniform(u->useEntries, 1);
        setUniform(u->clipToSlab, layout_.sliceCount > 0 ? 1 : 0);
        const SlabAssignment assignment = assignmentInUse(settings, order_);
        setUniform(u->piecesClippedOnCpu, assignment == SlabAssignment::CpuClip ? 1 : 0);
        // Naive, as the paper has it: every triangle in every slab, cut by the clip planes.
        setUniform(u->unclippedSlabs, assignment == SlabAssignment::Naive ? 0.0f : kUnclippedSlabs);
        setUniform(u->opaquePass, 0);
        // Covers float rounding of depth between clipping and the fragment test.
        setUniform(u->clipMargin, static_cast<float>(0.01 * layout_.spacing));
        if (correct) {
            setUniform(u->sliceSpacing, static_cast<float>(layout_.spacing));
            setUniform(u->sliceExtent, glm::vec2(layout_.sliceDepth(0), layout_.sliceDepth(layout_.sliceCount - 1)));
            for (size_t i = 0; i < scene.volumes.size(); ++i) setUniform(medium->textureFromEye[i], textureFromEye[i]);
        }
    }
    // polygonProgram_ is in use now.
    perPixel_ = order_ == IntraSlabOrder::PerPixel;
    if (perPixel_) prepareFragmentLists(settings);

    // (a) opaque meshes write depth; everything after only tests against it.
    meshes_.bind();
    gl::BindVertexArray(emptyArray_);
    setUniform(polygonUniforms_.useEntries, 0);
    setUniform(polygonUniforms_.clipToSlab, 0);
    setUniform(polygonUniforms_.opaquePass, 1);
    gl::Disable(GL_BLEND);
    for (size_t m = 0; m < scene.meshes.size(); ++m)
        if (!scene.meshes[m].translucent() && drawn(scene.meshes[m]) && meshes_.triangleCount(m))
            gl::DrawArrays(GL_TRIANGLES, static_cast<GLint>(3 * meshes_.firstTriangle(m)),
                           static_cast<GLsizei>(3 * meshes_.triangleCount(m)));

    // (b) to (d): premultiplied over, back to front.
    gl::Enable(GL_BLEND);
    gl::BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl::DepthMask(GL_FALSE);
    setUniform(polygonUniforms_.useEntries, 1);
    setUniform(polygonUniforms_.clipToSlab, layout_.sliceCount > 0 ? 1 : 0);
    setUniform(polygonUniforms_.opaquePass, 0);
    currentProgram_ = 0;
    for (int b = 0; b < layout_.bucketCount(); ++b) {
        drawBucket(b);
        if (b < layout_.sliceCount) drawSlice(b);
    }
    gl::BindVertexArray(0);
    if (perPixel_) {
        gl::MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, listNodes_);
        gl::GetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(listHeader_), listHeader_);
    }
    target_.resolve();
    gl::ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // GL's default, for whoever draws next (the viewer's panel)
}

void SlabRenderer::drawBucket(int bucket) {
    uint32_t size = drawOffsets_[bucket + 1] - drawOffsets_[bucket];
    if (size == 0) return;
    const ShaderProgram& program = perPixel_ ? listProgram_ : polygonProgram_;
    const PolygonUniforms& polygonUniforms = perPixel_ ? listUniforms_ : polygonUniforms_;
    if (currentProgram_ != program.id()) {
        program.use();
        gl::BindVertexArray(emptyArray_);
        currentProgram_ = program.id();
    }
    double low, high;
    layout_.bucketRange(bucket, low, high);
    // Hardware clipping cuts the geometry a little outside the slab; the exact
    // half-open test in the fragment shader then decides each fragment.
    setUniform(polygonUniforms.slabRange, glm::vec2(finiteOrFar(low), finiteOrFar(high)));
    if (perPixel_) {
        // Store this slab's fragments, then sort and composite them per pixel.
        const uint32_t zero = 0;
        gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, listNodes_);
        gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(zero), &zero);
        gl::ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    }
    gl::DrawArrays(GL_TRIANGLES, static_cast<GLint>(3 * drawOffsets_[bucket]),
                   static_cast<GLsizei>(3 * size));
    if (perPixel_) {
        gl::ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        gl::MemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
        resolveProgram_.use();
        gl::Disable(GL_DEPTH_TEST);
        gl::DrawArrays(GL_TRIANGLES, 0, 3);
        gl::Enable(GL_DEPTH_TEST);
        gl::MemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
        currentProgram_ = resolveProgram_.id();
    }
}

// The per-pixel lists' storage: one head per pixel, `fragmentBudget` nodes
// per pixel for one slab (32 bytes each), or more where a frame overflowed
// them (they stay grown while the size and the budget asked stay). Reallocated
// only when the size or the budget changes; the heads start empty each frame.
void SlabRenderer::prepareFragmentLists(const RenderSettings& settings) {
    if (settings.msaa > 1) throw std::runtime_error("the per-pixel order needs msaa 1 (its lists are per pixel)");
    if (listWidth_ != settings.width || listHeight_ != settings.height || listBudgetAsked_ != settings.fragmentBudget) {
        listBudget_ = listBudgetAsked_ = settings.fragmentBudget;
    }
    size_t capacity = static_cast<size_t>(settings.width) * settings.height * listBudget_;
    if (!listHeads_) {
        gl::GenTextures(1, &listHeads_);
        gl::GenBuffers(1, &listNodes_);
    }
    if (listWidth_ != settings.width || listHeight_ != settings.height) {
        gl::BindTexture(GL_TEXTURE_2D, listHeads_);
        gl::TexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, settings.width, settings.height, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
        listWidth_ = settings.width;
        listHeight_ = settings.height;
    }
    if (listCapacity_ != capacity) {
        gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, listNodes_);
        gl::BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(kListHeaderBytes + kListNodeBytes * capacity),
                       nullptr, GL_DYNAMIC_DRAW);
        listCapacity_ = capacity;
    }
    const uint32_t empty = 0xFFFFFFFFu;
    gl::ClearTexImage(listHeads_, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &empty);
    uint32_t header[kListHeaderBytes / 4] = {};
    header[kListCapacity] = static_cast<uint32_t>(capacity);
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, listNodes_);
    gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(header), header);
    gl::BindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, listNodes_);
    gl::BindImageTexture(0, listHeads_, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
}

void SlabRenderer::drawSlice(int slice) {
    int count = slicePolygons_.count(slice);
    if (count == 0) return;
    if (currentProgram_ != sliceProgram_.id()) {
        sliceProgram_.use();
        gl::BindVertexArray(sliceArray_);
        currentProgram_ = sliceProgram_.id();
    }
    gl::DrawArrays(GL_TRIANGLES, slicePolygons_.first(slice), count);
}

void SlabRenderer::readImage(Image& image) const {
    target_.readResolved(image);
    for (glm::vec4& p : image.pixels) p.a = 1.0f;
}

}  // namespace dovetail
