#include "planning/clearance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>

namespace dovetail {
namespace {

// Bisection steps for the threshold crossing, on a segment of at most one
// voxel diagonal: 2^-10 of it, far below the half-diagonal bound.
constexpr int kCrossingSteps = 10;

glm::dvec3 apply(const glm::dmat4& transform, const glm::dvec3& p) { return glm::dvec3(transform * glm::dvec4(p, 1.0)); }

// The largest distance from a point of the triangle to its nearest vertex:
// the circumradius for an acute triangle (at the circumcentre, inside it),
// half the longest edge otherwise.
double triangleCoveringRadius(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    double ab = glm::length(b - a), bc = glm::length(c - b), ca = glm::length(a - c);
    double longest = std::max({ab, bc, ca});
    double others = ab * ab + bc * bc + ca * ca - longest * longest;
    if (longest * longest >= others) return 0.5 * longest;  // right or obtuse
    double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    return area > 0 ? ab * bc * ca / (4.0 * area) : 0.5 * longest;
}

// True when the matrix's linear part maps every length by one factor (a
// rotation, a reflection, a uniform scale): nearest points stay nearest.
bool isSimilarity(const glm::dmat4& transform) {
    glm::dmat3 linear(transform);
    glm::dmat3 metric = glm::transpose(linear) * linear;
    double scale = (metric[0][0] + metric[1][1] + metric[2][2]) / 3.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (std::abs(metric[i][j] - (i == j ? scale : 0.0)) > 1e-9 * scale) return false;
    return true;
}

// The most the transform's linear part lengthens any vector: the columns'
// length for a similarity, else the Frobenius norm (an upper bound).
double largestStretch(const glm::dmat4& transform) {
    glm::dmat3 linear(transform);
    if (isSimilarity(transform)) return glm::length(linear[0]);
    return std::sqrt(glm::dot(linear[0], linear[0]) + glm::dot(linear[1], linear[1]) + glm::dot(linear[2], linear[2]));
}

// Minimum, per-vertex distances, bands and the sampling bound, given the
// distance and nearest point of a world point: nearestOf(p, radius, exact,
// vertex) searches within `radius` (`vertex`: the distinct vertex's index, or
// kNotAVertex); `exact`: the radius bounds the distance (a
// search that finds nothing within it, by rounding, searches everywhere),
// otherwise nothing found within it is an answer (found false).
constexpr size_t kNotAVertex = std::numeric_limits<size_t>::max();
constexpr uint32_t kNoTriangle = std::numeric_limits<uint32_t>::max();

// `exactVertices`: the vertices' distances are exact, so a surface point's
// distance is at least d(v) - |p - v| for each corner v of its triangle
// (1-Lipschitz), and a point whose bound reaches the minimum is not searched.
template <typename NearestOf>
ClearanceResult sampleMesh(const Mesh& mesh, const MeshSamples& samples, const ClearanceBands& bands,
                           bool exactVertices, NearestOf nearestOf) {
    ClearanceResult result;
    std::vector<glm::dvec3> world(samples.vertices.size());
    for (size_t i = 0; i < world.size(); ++i) world[i] = apply(mesh.transform, samples.vertices[i]);
    // The distance is 1-Lipschitz: the last sample's distance plus the way
    // from it bounds this one's, so a search can start with that radius.
    glm::dvec3 last(0.0);
    double lastDistance = std::numeric_limits<double>::infinity();
    auto nearestWithHint = [&](const glm::dvec3& p, size_t vertex) {
        auto found = nearestOf(p, lastDistance + glm::length(p - last) * (1.0 + 1e-12) + 1e-9, true, vertex);
        last = p;
        lastDistance = std::get<1>(found);
        return found;
    };
    auto consider = [&](const glm::dvec3& p, double distance, const glm::dvec3& point) {
        if (distance < result.minimum) {
            result.minimum = distance;
            result.meshPoint = p;
            result.structurePoint = point;
            result.found = true;
        }
    };
    result.vertexDistances.resize(world.size());
    result.samplingBound = samples.coveringRadius * largestStretch(mesh.transform);
    for (size_t i = 0; i < world.size(); ++i) {
        auto [found, distance, point] = nearestWithHint(world[i], i);
        if (!found) return ClearanceResult{};
        result.vertexDistances[i] = distance;
        consider(world[i], distance, point);
        ++result.bandCounts[static_cast<int>(bandOf(distance, bands))];
    }
    // The surface points only ever lower the minimum: each is searched within
    // the minimum so far, and one with nothing nearer is passed over (most
    // are, and a search pruned at that radius ends early).
    for (size_t k = 0; k < samples.surfacePoints.size(); ++k) {
        glm::dvec3 p = apply(mesh.transform, samples.surfacePoints[k]);
        if (exactVertices) {
            const size_t t = samples.surfaceTriangle[k];
            double bound = 0.0;
            for (int c = 0; c < 3; ++c) {
                const uint32_t v = samples.positionVertex[3 * t + c];
                bound = std::max(bound, result.vertexDistances[v] - glm::length(p - world[v]));
            }
            if (bound >= result.minimum) continue;
        }
        auto [found, distance, point] = nearestOf(p, result.minimum, false, kNotAVertex);
        if (found) consider(p, distance, point);
    }
    return result;
}

}  // namespace

ClearanceBand bandOf(double distance, const ClearanceBands& bands) {
    if (distance < bands.redBelow) return ClearanceBand::Red;
    if (distance < bands.amberBelow) return ClearanceBand::Amber;
    return ClearanceBand::Green;
}

MeshSamples::MeshSamples(const Mesh& mesh, double maxCoveringRadius) {
    struct Hash {
        size_t operator()(const glm::dvec3& p) const {
            std::hash<double> h;
            return h(p.x) ^ (h(p.y) * 31) ^ (h(p.z) * 1000003);
        }
    };
    std::unordered_map<glm::dvec3, uint32_t, Hash> index;
    positionVertex.reserve(mesh.positions.size());
    for (const glm::dvec3& p : mesh.positions) {
        auto [entry, fresh] = index.emplace(p, static_cast<uint32_t>(vertices.size()));
        if (fresh) vertices.push_back(p);
        positionVertex.push_back(entry->second);
    }
    // Longest-edge bisection until each piece is within the radius: a sliver
    // splits along its length only. Each split's midpoint and each final
    // piece's centroid are samples; the pieces' vertices are all samples.
    struct Piece {
        glm::dvec3 a, b, c;
    };
    std::vector<Piece> pieces;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        pieces.push_back({mesh.positions[3 * t], mesh.positions[3 * t + 1], mesh.positions[3 * t + 2]});
        while (!pieces.empty()) {
            Piece piece = pieces.back();
            pieces.pop_back();
            double radius = triangleCoveringRadius(piece.a, piece.b, piece.c);
            if (radius <= maxCoveringRadius) {
                surfacePoints.push_back((piece.a + piece.b + piece.c) / 3.0);
                surfaceTriangle.push_back(static_cast<uint32_t>(t));
                coveringRadius = std::max(coveringRadius, radius);
                continue;
            }
            if (surfacePoints.size() > (1u << 26))
                throw std::invalid_argument("mesh '" + mesh.name + "': too fine a sampling asked for");
            // Rotate so that a-b is the longest edge, then split it.
            double ab = glm::length(piece.b - piece.a), bc = glm::length(piece.c - piece.b),
                   ca = glm::length(piece.a - piece.c);
            if (bc >= ab && bc >= ca) piece = {piece.b, piece.c, piece.a};
            else if (ca >= ab && ca >= bc) piece = {piece.c, piece.a, piece.b};
            glm::dvec3 middle = 0.5 * (piece.a + piece.b);
            surfacePoints.push_back(middle);
            surfaceTriangle.push_back(static_cast<uint32_t>(t));
            pieces.push_back({piece.a, middle, piece.c});
            pieces.push_back({middle, piece.b, piece.c});
        }
    }
}

VolumeDistanceField::VolumeDistanceField(const Volume& volume, double threshold) : threshold_(threshold) {
    glm::dmat3 linear(volume.indexToWorld());
    glm::dvec3 spacing(glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2]));
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (std::abs(glm::dot(linear[i], linear[j])) > 1e-9 * spacing[i] * spacing[j])
                throw std::invalid_argument("volume '" + volume.name +
                                            "': its voxel axes are not orthogonal (a sheared grid), which the "
                                            "distance transform cannot measure");
    std::vector<uint8_t> mask(volume.voxels.count());
    for (size_t i = 0; i < mask.size(); ++i) {
        mask[i] = volume.voxels.at(i) >= threshold ? 1 : 0;
        if (mask[i]) empty_ = false;
    }
    transform_ = euclideanDistanceTransform(mask, volume.dims, spacing);
}

bool VolumeDistanceField::inStructure(const Volume& volume, const glm::dvec3& index) const {
    bool inside = false;
    double value = volume.sampleIndex(index, inside);
    return inside && value >= threshold_;
}

VolumeDistanceField::Nearest VolumeDistanceField::nearest(const Volume& volume, const glm::dvec3& world) const {
    glm::dmat4 toWorld = volume.indexToWorld();
    return nearest(volume, toWorld, glm::inverse(toWorld), world);
}

VolumeDistanceField::Nearest VolumeDistanceField::nearest(const Volume& volume, const glm::dmat4& toWorld,
                                                          const glm::dmat4& toIndex, const glm::dvec3& world) const {
    if (empty_) return {};
    glm::dvec3 index = apply(toIndex, world);
    if (inStructure(volume, index)) return {true, 0.0, world};
    // The nearest foreground centre of each of the 8 surrounding voxel
    // centres (clamped to the grid); the nearest of those to the point.
    glm::ivec3 dims = transform_.dims;
    glm::dvec3 clamped = glm::clamp(index, glm::dvec3(0.0), glm::dvec3(dims - 1));
    glm::ivec3 base = glm::min(glm::ivec3(glm::floor(clamped)), glm::max(dims - 2, 0));
    glm::dmat3 linear(toWorld);
    double best = std::numeric_limits<double>::infinity();
    glm::dvec3 bestCentre(0.0);
    for (int corner = 0; corner < 8; ++corner) {
        glm::ivec3 voxel = glm::min(base + glm::ivec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1), dims - 1);
        glm::dvec3 centre(transform_.voxelOf(transform_.nearest[transform_.linearIndex(voxel)]));
        glm::dvec3 offset = linear * (centre - index);
        double squared = glm::dot(offset, offset);
        if (squared < best) best = squared, bestCentre = centre;
    }
    // Where the segment from that centre (in the structure) to the point (not
    // in it) crosses the threshold: first within one voxel diagonal of the
    // centre, where the surface is, else anywhere on the segment.
    glm::dvec3 inside = bestCentre, outside = index;
    glm::dvec3 toPoint = index - bestCentre;
    double indexLength = glm::length(toPoint);
    if (indexLength > std::sqrt(3.0)) {
        glm::dvec3 near = bestCentre + toPoint * (std::sqrt(3.0) / indexLength);
        if (inStructure(volume, near)) inside = near;
        else outside = near;
    }
    for (int step = 0; step < kCrossingSteps; ++step) {
        glm::dvec3 middle = 0.5 * (inside + outside);
        if (inStructure(volume, middle)) inside = middle;
        else outside = middle;
    }
    // The inner end: a point of the structure, so the distance never falls
    // below the true one.
    glm::dvec3 point = apply(toWorld, inside);
    return {true, glm::length(world - point), point};
}

ClearanceResult clearanceToVolume(const Mesh& mesh, const MeshSamples& samples, const Volume& volume,
                                  const VolumeDistanceField& field, const ClearanceBands& bands) {
    if (field.empty()) return {};
    glm::dmat4 toWorld = volume.indexToWorld(), toIndex = glm::inverse(toWorld);
    // The field's distances exceed the true ones by up to h: no bound from them.
    ClearanceResult result = sampleMesh(mesh, samples, bands, false, [&](const glm::dvec3& p, double, bool, size_t) {
        VolumeDistanceField::Nearest n = field.nearest(volume, toWorld, toIndex, p);
        return std::tuple{n.found, n.distance, n.point};
    });
    result.structureBound = field.halfVoxelDiagonal();
    return result;
}

TriangleBvh buildMeshBvh(const Mesh& mesh) {
    TriangleBvh bvh;
    bvh.build(mesh.positions);
    return bvh;
}

ClearanceResult clearanceToMesh(const Mesh& mesh, const MeshSamples& samples, const Mesh& structure,
                                const TriangleBvh& structureBvh, const ClearanceBands& bands,
                                std::vector<uint32_t>* nearestTriangles) {
    if (structure.positions.empty()) return {};
    // A similarity keeps nearest points nearest: query in the structure's own
    // frame. Otherwise (a non-uniform scale) a BVH of its world triangles.
    TriangleBvh worldBvh;
    glm::dmat4 toStructure(1.0), fromStructure(1.0);
    const TriangleBvh* bvh = &structureBvh;
    if (isSimilarity(structure.transform)) {
        toStructure = glm::inverse(structure.transform);
        fromStructure = structure.transform;
    } else {
        std::vector<glm::dvec3> world;
        for (const glm::dvec3& p : structure.positions) world.push_back(apply(structure.transform, p));
        worldBvh.build(world);
        bvh = &worldBvh;
    }
    // Searched within the hint, in the structure's frame (scaled by the similarity's factor).
    double scale = glm::length(glm::dmat3(toStructure)[0]);
    // Last time's triangles index the BVH they were found in: the structure's own.
    if (nearestTriangles && (bvh != &structureBvh || nearestTriangles->size() != samples.vertices.size()))
        nearestTriangles->assign(samples.vertices.size(), kNoTriangle);
    return sampleMesh(mesh, samples, bands, true, [&](const glm::dvec3& p, double radius, bool exact, size_t vertex) {
        glm::dvec3 q = apply(toStructure, p);
        double searched = std::isfinite(radius) ? radius * scale * (1.0 + 1e-9) : 1e300;  // in the structure's frame
        uint32_t* last = nearestTriangles && vertex != kNotAVertex ? &(*nearestTriangles)[vertex] : nullptr;
        if (last && *last != kNoTriangle && *last < bvh->triangleCount()) {
            glm::dvec3 onLast = bvh->closestPointOf(q, *last);
            searched = std::min(searched, glm::length(onLast - q) * (1.0 + 1e-9) + 1e-12);
        }
        NearestPoint n = bvh->nearestPoint(q, searched);
        if (!n.found && !exact) return std::tuple{false, 0.0, glm::dvec3(0.0)};
        if (!n.found) n = bvh->nearestPoint(q);  // the radius was rounded too tight
        if (last && n.found) *last = n.triangle;
        glm::dvec3 point = apply(fromStructure, n.point);
        return std::tuple{n.found, glm::length(p - point), point};
    });
}

const VolumeDistanceField& ClearanceCache::field(const Volume& volume, double threshold) {
    std::unique_ptr<VolumeDistanceField>& entry = fields_[{volume.id, threshold}];
    if (!entry) entry = std::make_unique<VolumeDistanceField>(volume, threshold);
    return *entry;
}

const MeshSamples& ClearanceCache::samples(const Mesh& mesh, double maxCoveringRadius) {
    std::unique_ptr<MeshSamples>& entry = samples_[{mesh.id, maxCoveringRadius}];
    if (!entry || entry->positionVertex.size() != mesh.positions.size())
        entry = std::make_unique<MeshSamples>(mesh, maxCoveringRadius);
    return *entry;
}

const TriangleBvh& ClearanceCache::bvh(const Mesh& mesh) {
    std::unique_ptr<TriangleBvh>& entry = bvhs_[mesh.id];
    if (!entry) entry = std::make_unique<TriangleBvh>(buildMeshBvh(mesh));
    return *entry;
}

void ClearanceCache::forget(ObjectId id) {
    for (auto it = fields_.begin(); it != fields_.end();) it = it->first.first == id ? fields_.erase(it) : std::next(it);
    for (auto it = samples_.begin(); it != samples_.end();) it = it->first.first == id ? samples_.erase(it) : std::next(it);
    bvhs_.erase(id);
    for (auto it = nearestTriangles_.begin(); it != nearestTriangles_.end();)
        it = std::get<0>(it->first) == id || std::get<1>(it->first) == id ? nearestTriangles_.erase(it) : std::next(it);
}

ClearanceResult ClearanceCache::toVolume(const Mesh& mesh, const Volume& volume, double threshold,
                                         const ClearanceBands& bands, double maxCoveringRadius) {
    return clearanceToVolume(mesh, samples(mesh, maxCoveringRadius), volume, field(volume, threshold), bands);
}

ClearanceResult ClearanceCache::toMesh(const Mesh& mesh, const Mesh& structure, const ClearanceBands& bands,
                                       double maxCoveringRadius) {
    return clearanceToMesh(mesh, samples(mesh, maxCoveringRadius), structure, bvh(structure), bands,
                           &nearestTriangles_[{mesh.id, structure.id, maxCoveringRadius}]);
}

}  // namespace dovetail
