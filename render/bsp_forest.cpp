#include "render/bsp_forest.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "render/frame_view.h"
#include "render/mesh_origin.h"
#include "render/shown_objects.h"

namespace dovetail {
namespace {

// Hidden meshes are left out of the trees, as opaque ones are.
bool sortedByTree(const Mesh& mesh) { return mesh.translucent() && drawn(mesh); }

bool boxesOverlap(const glm::dvec3& lowA, const glm::dvec3& highA, const glm::dvec3& lowB, const glm::dvec3& highB) {
    for (int axis = 0; axis < 3; ++axis)
        if (highA[axis] < lowB[axis] || highB[axis] < lowA[axis]) return false;
    return true;
}

// Equal up to rounding: a group moved as a whole recomputes its relative
// transforms with errors of a few ulps, which must not cost a rebuild.
bool sameTransform(const glm::dmat4& a, const glm::dmat4& b) {
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            if (std::abs(a[column][row] - b[column][row]) > 1e-9 * (1.0 + std::abs(a[column][row]))) return false;
    return true;
}

// Barycentric coordinates of p in the triangle (a, b, c), p in its plane.
glm::dvec3 barycentric(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    glm::dvec3 e0 = b - a, e1 = c - a, e2 = p - a;
    double d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
    double d20 = glm::dot(e2, e0), d21 = glm::dot(e2, e1);
    double denominator = d00 * d11 - d01 * d01;
    if (denominator == 0.0) return {1.0, 0.0, 0.0};
    double v = (d11 * d20 - d01 * d21) / denominator, w = (d00 * d21 - d01 * d20) / denominator;
    return {1.0 - v - w, v, w};
}

}  // namespace

void BspForest::clear() {
    trees_.clear();
    groups_.clear();
    splits_.clear();
    root_ = -1;
    placements_.clear();
    positions_.clear();
    normals_.clear();
    meshes_.clear();
    sources_.clear();
}

void BspForest::meshChanged(size_t mesh) {
    if (mesh >= trees_.size()) return;  // not built yet: the next update builds it
    trees_[mesh] = MeshTree{};
    for (Group& group : groups_)
        if (std::find(group.members.begin(), group.members.end(), mesh) != group.members.end()) group.stale = true;
    placements_.clear();  // the next update looks again, even if nothing moved
}

const BspForestUpdate& BspForest::update(const std::vector<Mesh>& meshes) {
    auto start = std::chrono::steady_clock::now();
    report_ = {};
    if (trees_.size() != meshes.size()) {
        clear();
        trees_.resize(meshes.size());
    }
    // Nothing moved (the camera may have): nothing to do, nothing allocated.
    bool same = placements_.size() == meshes.size();
    for (size_t m = 0; same && m < meshes.size(); ++m)
        same = placements_[m].first == meshes[m].transform && placements_[m].second == sortedByTree(meshes[m]);
    report_.groups = static_cast<int>(groups_.size());
    if (same) return report_;
    placements_.clear();
    for (const Mesh& mesh : meshes) placements_.push_back({mesh.transform, sortedByTree(mesh)});
    // Each translucent mesh's box in the world.
    std::vector<Box> boxes;
    for (uint32_t m = 0; m < meshes.size(); ++m) {
        const Mesh& mesh = meshes[m];
        if (!sortedByTree(mesh) || mesh.triangleCount() == 0) continue;
        MeshTree& tree = trees_[m];
        if (!tree.boxKnown) {
            tree.low = glm::dvec3(std::numeric_limits<double>::max());
            tree.high = -tree.low;
            for (const glm::dvec3& p : mesh.positions) {
                tree.low = glm::min(tree.low, p);
                tree.high = glm::max(tree.high, p);
            }
            tree.origin = meshOrigin(mesh);
            tree.boxKnown = true;
        }
        Box box{glm::dvec3(std::numeric_limits<double>::max()), glm::dvec3(-std::numeric_limits<double>::max()), {m}};
        glm::dvec3 corners[8];
        boxWorldCorners(tree.low, tree.high, mesh.transform, corners);
        for (const glm::dvec3& world : corners) {
            box.low = glm::min(box.low, world);
            box.high = glm::max(box.high, world);
        }
        boxes.push_back(std::move(box));
    }
    // Overlapping boxes join, until no two overlap.
    for (bool joined = true; joined;) {
        joined = false;
        for (size_t i = 0; i < boxes.size() && !joined; ++i)
            for (size_t j = i + 1; j < boxes.size() && !joined; ++j) {
                if (!boxesOverlap(boxes[i].low, boxes[i].high, boxes[j].low, boxes[j].high)) continue;
                boxes[i].low = glm::min(boxes[i].low, boxes[j].low);
                boxes[i].high = glm::max(boxes[i].high, boxes[j].high);
                boxes[i].members.insert(boxes[i].members.end(), boxes[j].members.begin(), boxes[j].members.end());
                boxes.erase(boxes.begin() + j);
                joined = true;
            }
    }
    splits_.clear();
    std::vector<std::vector<uint32_t>> wanted;
    root_ = boxes.empty() ? -1 : separate(boxes, wanted);

    // Keep the groups whose members kept their relative placement.
    std::vector<Group> next(wanted.size());
    bool changed = wanted.size() != groups_.size();
    std::vector<bool> taken(groups_.size(), false);
    for (size_t w = 0; w < wanted.size(); ++w) {
        std::vector<uint32_t>& members = wanted[w];
        std::sort(members.begin(), members.end());
        auto base = std::max_element(members.begin(), members.end(), [&](uint32_t a, uint32_t b) {
            return meshes[a].triangleCount() < meshes[b].triangleCount();
        });
        std::rotate(members.begin(), base, base + 1);  // the base first, the rest in index order
        // Frames of the stored positions (relative to each mesh's origin).
        glm::dmat4 baseFromWorld = glm::inverse(worldFromStored(meshes[members[0]], trees_[members[0]].origin));
        std::vector<glm::dmat4> relative;
        for (uint32_t m : members) relative.push_back(baseFromWorld * worldFromStored(meshes[m], trees_[m].origin));
        bool found = false;
        for (size_t g = 0; g < groups_.size() && !found; ++g) {
            if (taken[g] || groups_[g].stale || groups_[g].members != members) continue;
            taken[g] = found = true;
            next[w] = std::move(groups_[g]);
            changed |= g != w;
            bool same = true;
            for (size_t i = 1; i < members.size() && same; ++i) same = sameTransform(next[w].relative[i], relative[i]);
            if (same) continue;
            // Moved relative to each other: rebuilt in place (its tree keeps its working memory).
            next[w].relative = relative;
            buildGroup(next[w], meshes);
            changed = true;
        }
        if (!found) {
            next[w].members = members;
            next[w].relative = relative;
            buildGroup(next[w], meshes);
            changed = true;
        }
        next[w].baseFromWorld = baseFromWorld;
    }
    groups_ = std::move(next);
    report_.groups = static_cast<int>(groups_.size());
    if (changed) {
        positions_.clear();
        normals_.clear();
        meshes_.clear();
        sources_.clear();
        size_t total = 0;
        for (const Group& group : groups_) total += group.meshes.size();
        positions_.reserve(3 * total);
        normals_.reserve(3 * total);
        meshes_.reserve(total);
        sources_.reserve(total);
        for (Group& group : groups_) {
            group.pieceOffset = static_cast<uint32_t>(meshes_.size());
            positions_.insert(positions_.end(), group.positions.begin(), group.positions.end());
            normals_.insert(normals_.end(), group.normals.begin(), group.normals.end());
            meshes_.insert(meshes_.end(), group.meshes.begin(), group.meshes.end());
            sources_.insert(sources_.end(), group.sources.begin(), group.sources.end());
        }
    }
    report_.piecesChanged = changed;
    if (report_.meshTreesBuilt || report_.groupTreesBuilt)
        report_.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return report_;
}

// Splits the boxes by an axis-aligned plane that none of them crosses (the
// most even such split), recursively; boxes no such plane separates share a
// group, which orders them by one tree.
int32_t BspForest::separate(std::vector<Box>& boxes, std::vector<std::vector<uint32_t>>& wanted) {
    const int32_t index = static_cast<int32_t>(splits_.size());
    splits_.push_back({});
    int bestAxis = -1;
    size_t bestCount = 0;
    double bestPosition = 0.0;
    std::vector<size_t> order(boxes.size());
    for (int axis = 0; axis < 3 && boxes.size() > 1; ++axis) {
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return boxes[a].low[axis] < boxes[b].low[axis]; });
        double reach = -std::numeric_limits<double>::max();
        for (size_t i = 0; i + 1 < order.size(); ++i) {
            reach = std::max(reach, boxes[order[i]].high[axis]);
            double nextLow = boxes[order[i + 1]].low[axis];
            if (!(reach < nextLow)) continue;
            size_t lowCount = i + 1;
            auto balance = [&](size_t count) { return std::max(count, boxes.size() - count); };
            if (bestAxis < 0 || balance(lowCount) < balance(bestCount)) {
                bestAxis = axis;
                bestCount = lowCount;
                bestPosition = 0.5 * (reach + nextLow);
            }
        }
    }
    if (bestAxis < 0) {
        std::vector<uint32_t> members;
        for (const Box& box : boxes) members.insert(members.end(), box.members.begin(), box.members.end());
        splits_[index].group = static_cast<int32_t>(wanted.size());
        wanted.push_back(std::move(members));
        return index;
    }
    std::vector<Box> low, high;
    for (Box& box : boxes) (box.high[bestAxis] < bestPosition ? low : high).push_back(std::move(box));
    splits_[index].axis = bestAxis;
    splits_[index].position = bestPosition;
    int32_t lowChild = separate(low, wanted);
    int32_t highChild = separate(high, wanted);
    splits_[index].low = lowChild;
    splits_[index].high = highChild;
    return index;
}

const BspTree& BspForest::treeOf(const Group& group) const {
    return group.members.size() == 1 ? trees_[group.members[0]].tree : group.combined;
}

// A group's tree, built over all its members' triangles in the base's frame
// (cutting one mesh's triangles into a copy of another's tree was tried: the
// first mesh's planes, a chain of them on a convex part, cut the second into
// ten times its triangles), and its pieces, each in its own mesh's frame.
void BspForest::buildGroup(Group& group, const std::vector<Mesh>& meshes) {
    group.sourceStart.clear();
    if (group.members.size() > 1) {
        std::vector<glm::dvec3> positions;
        for (size_t i = 0; i < group.members.size(); ++i) {
            const Mesh& mesh = meshes[group.members[i]];
            const glm::dvec3 origin = trees_[group.members[i]].origin;
            group.sourceStart.push_back(static_cast<uint32_t>(positions.size() / 3));
            for (const glm::dvec3& p : mesh.positions)
                positions.push_back(i == 0 ? p - origin : glm::dvec3(group.relative[i] * glm::dvec4(p - origin, 1.0)));
        }
        group.combined.build(positions);
        ++report_.groupTreesBuilt;
    } else {
        group.sourceStart = {0};
        // A mesh on its own: its tree, built the first time it is alone.
        MeshTree& tree = trees_[group.members[0]];
        if (!tree.built) {
            std::vector<glm::dvec3> stored(meshes[group.members[0]].positions);
            for (glm::dvec3& p : stored) p -= tree.origin;
            tree.tree.build(stored);
            tree.tree.releaseWorkingMemory();  // built once
            tree.built = true;
            ++report_.meshTreesBuilt;
        }
    }
    std::vector<glm::dmat4> memberFromBase;
    for (const glm::dmat4& relative : group.relative) memberFromBase.push_back(glm::inverse(relative));
    const std::vector<BspTriangle>& pieces = treeOf(group).triangles();
    group.positions.clear();
    group.normals.clear();
    group.meshes.clear();
    group.sources.clear();
    group.positions.reserve(3 * pieces.size());
    group.normals.reserve(3 * pieces.size());
    group.meshes.reserve(pieces.size());
    group.sources.reserve(pieces.size());
    for (const BspTriangle& piece : pieces) {
        size_t member = std::upper_bound(group.sourceStart.begin(), group.sourceStart.end(), piece.source) -
                        group.sourceStart.begin() - 1;
        const uint32_t m = group.members[member];
        const Mesh& mesh = meshes[m];
        const size_t triangle = piece.source - group.sourceStart[member];
        const glm::dvec3 origin = trees_[m].origin;
        group.meshes.push_back(m);
        PieceSource source;
        source.triangle = static_cast<uint32_t>(triangle);
        for (int c = 0; c < 3; ++c) {
            // The base's own pieces are in its frame already: copied exactly.
            glm::dvec3 local = member == 0 ? piece.position[c]
                                           : glm::dvec3(memberFromBase[member] * glm::dvec4(piece.position[c], 1.0));
            group.positions.push_back(glm::vec3(local));
            // Its weights in the source triangle: normals and per-vertex
            // values are interpolated by them, as the GPU would across the source.
            glm::dvec3 b = barycentric(local, mesh.positions[3 * triangle] - origin,
                                       mesh.positions[3 * triangle + 1] - origin,
                                       mesh.positions[3 * triangle + 2] - origin);
            source.weights[c] = glm::vec3(b);
            glm::dvec3 normal(0.0, 0.0, 1.0);
            if (!mesh.normals.empty())
                normal = b.x * glm::dvec3(mesh.normals[3 * triangle]) + b.y * glm::dvec3(mesh.normals[3 * triangle + 1]) +
                         b.z * glm::dvec3(mesh.normals[3 * triangle + 2]);
            group.normals.push_back(glm::vec3(normal));
        }
        group.sources.push_back(source);
    }
}

// Groups in back-to-front order: at each split, the side away from the eye first.
template <typename Visit>
void BspForest::walk(Visit visit) const {
    if (root_ < 0) return;
    stack_.clear();
    stack_.push_back(root_);
    while (!stack_.empty()) {
        int32_t index = stack_.back();
        stack_.pop_back();
        const Split& split = splits_[index];
        if (split.group >= 0) {
            visit(groups_[split.group]);
            continue;
        }
        bool eyeLow = visit.eyeOnLowSide(split);
        stack_.push_back(eyeLow ? split.low : split.high);   // near: drawn last
        stack_.push_back(eyeLow ? split.high : split.low);   // far: drawn first
    }
}

void BspForest::pieceOrder(const glm::dvec3* eye, const glm::dvec3* viewDirection, std::vector<uint32_t>& order) const {
    order.clear();
    struct Visit {
        const glm::dvec3* eye;
        const glm::dvec3* viewDirection;
        std::vector<uint32_t>& order;
        const BspForest& forest;
        bool eyeOnLowSide(const Split& split) const {
            // An orthographic eye is infinitely far back along the view direction.
            return eye ? (*eye)[split.axis] < split.position : (*viewDirection)[split.axis] > 0.0;
        }
        void operator()(const Group& group) const {
            const BspTree& tree = forest.treeOf(group);
            if (eye)
                tree.appendBackToFront(glm::dvec3(group.baseFromWorld * glm::dvec4(*eye, 1.0)), group.pieceOffset, order);
            else
                tree.appendBackToFrontOrthographic(glm::dvec3(group.baseFromWorld * glm::dvec4(*viewDirection, 0.0)),
                                                   group.pieceOffset, order);
        }
    };
    walk(Visit{eye, viewDirection, order, *this});
}

void BspForest::backToFront(const glm::dvec3& eye, std::vector<uint32_t>& order) const {
    pieceOrder(&eye, nullptr, order);
}

void BspForest::backToFrontOrthographic(const glm::dvec3& viewDirection, std::vector<uint32_t>& order) const {
    pieceOrder(nullptr, &viewDirection, order);
}

}  // namespace dovetail
