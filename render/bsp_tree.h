#pragma once
// An exact back-to-front visibility order for translucent triangles: a BSP
// tree over them in one frame (a mesh's own, so it holds wherever the mesh is
// placed), splitting the triangles that straddle a splitting plane so depth
// cycles and interpenetrating meshes come out right. Splitting planes are the
// triangles' own planes or, where those would leave a chain (a convex
// surface puts every other triangle behind each of its planes), axis-aligned
// planes through the middle of the triangles. Where a cut ends on an edge
// shared with a triangle that was not cut, that triangle takes the cut point
// too, so the pieces meet edge to edge: no T-junctions for the rasteriser.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

struct BspTriangle {
    glm::dvec3 position[3];
    uint32_t source = 0;  // the input triangle it was cut from
    // The line edge k (corner k to k+1) lies on, shared with every piece along
    // it: an input triangle's edge, a cut or a piece's diagonal.
    uint32_t edgeLine[3] = {0, 0, 0};
};

class BspTree {
public:
    // Three positions per triangle, in the tree's frame; the sources are
    // numbered in that order. Zero-area triangles are left out: never drawn.
    void build(const std::vector<glm::dvec3>& positions);
    // Building keeps its working memory for the next build (a group's tree is
    // rebuilt as its members move); a tree built once can let it go.
    void releaseWorkingMemory();
    const std::vector<BspTriangle>& triangles() const { return triangles_; }
    size_t sourceCount() const { return sourceCorners_.size() / 3; }
    double buildMs() const { return buildMs_; }
    size_t nodeCount() const { return nodes_.size(); }

    // Appends offset + the indices of triangles(), farthest from the eye first;
    // the eye (or the view direction) in the tree's frame.
    void appendBackToFront(const glm::dvec3& eye, uint32_t offset, std::vector<uint32_t>& order) const;
    void appendBackToFrontOrthographic(const glm::dvec3& viewDirection, uint32_t offset,
                                       std::vector<uint32_t>& order) const;
    void backToFront(const glm::dvec3& eye, std::vector<uint32_t>& order) const {
        order.clear();
        appendBackToFront(eye, 0, order);
    }

private:
    struct Node {
        glm::dvec3 normal{0.0};
        double offset = 0.0;  // plane: dot(normal, p) = offset
        int32_t front = -1, back = -1;
        uint32_t first = 0, count = 0;  // its triangles, all in its plane
    };
    struct Task {
        int32_t parent;  // where the new node hangs (-1: the root), and on which side
        bool front;
        int axisBudget;  // axis-plane splits still allowed below
        std::vector<uint32_t> items;
    };
    struct Placed {
        int32_t node;
        uint32_t item;
    };
    struct Plane {
        glm::dvec3 normal;
        double offset;
    };
    Plane choosePlane(const std::vector<uint32_t>& items, bool axisPlanes, bool& fromTriangle);
    void partition(const Plane& plane, int32_t node, std::vector<uint32_t>& items, std::vector<uint32_t>& front,
                   std::vector<uint32_t>& back);
    void cut(uint32_t item, const double distance[3], std::vector<uint32_t>& front, std::vector<uint32_t>& back);
    uint32_t freshLine(const glm::dvec3& a, const glm::dvec3& b);
    void recordCutPoint(uint32_t line, const glm::dvec3& point);
    double lineParameter(uint32_t line, const glm::dvec3& point) const;
    void closeTJunctions();
    void compact();
    template <typename Side>
    void traverse(Side side, uint32_t offset, std::vector<uint32_t>& order) const;

    std::vector<Node> nodes_;
    std::vector<BspTriangle> triangles_;   // in node order: node.first .. first + count
    std::vector<glm::dvec3> sourceCorners_;
    std::vector<glm::dvec4> sourcePlanes_;
    double epsilon_ = 0.0;
    double buildMs_ = 0.0;

    // Only while building: the new triangles, where they went, and the
    // points cuts left on each line (parameters along it).
    std::vector<BspTriangle> work_;
    std::vector<Placed> placed_;
    std::vector<uint32_t> sample_;
    std::vector<double> centres_;
    std::vector<std::pair<glm::dvec3, glm::dvec3>> freshLines_;  // origin, direction
    struct EdgeKey {
        glm::dvec3 low, high;  // an input edge's ends, in a fixed order
        bool operator==(const EdgeKey& other) const { return low == other.low && high == other.high; }
    };
    struct EdgeKeyHash {
        size_t operator()(const EdgeKey& key) const;
    };
    EdgeKey edgeKey(uint32_t line) const;
    std::unordered_map<uint32_t, std::vector<double>> freshLinePoints_;
    std::unordered_map<EdgeKey, std::vector<double>, EdgeKeyHash> edgePoints_;
    std::vector<double>* pointsOn(uint32_t line, bool create);

    struct Step {
        int32_t node;
        bool emit;
    };
    mutable std::vector<Step> stack_;
};

}  // namespace dovetail
