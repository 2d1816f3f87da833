#pragma once
// An exact back-to-front visibility order for translucent triangles: a BSP
// tree over them in world space, splitting the triangles that straddle a
// splitting plane (so depth cycles and interpenetrating meshes come out
// right). The tree depends only on the triangles: it is kept while the
// translucent meshes keep their transforms, and traversed anew from each eye.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

struct BspTriangle {
    glm::dvec3 position[3];  // world
    glm::dvec3 barycentric[3];  // of each corner in the source triangle (for normals)
    uint32_t source = 0;     // index of the triangle it was cut from
};

class BspTree {
public:
    // Three world positions per triangle. Returns the triangles after splitting.
    void build(const std::vector<glm::dvec3>& positions);
    const std::vector<BspTriangle>& triangles() const { return triangles_; }
    // Indices into triangles(), farthest from the eye first.
    void backToFront(const glm::dvec3& eye, std::vector<uint32_t>& order) const;
    void backToFrontOrthographic(const glm::dvec3& viewDirection, std::vector<uint32_t>& order) const;
    size_t sourceCount() const { return sourceCount_; }
    double buildMs() const { return buildMs_; }

private:
    struct Node {
        glm::dvec3 normal;
        double offset = 0.0;  // plane: dot(normal, p) = offset
        int32_t front = -1, back = -1;
        std::vector<uint32_t> coplanar;
    };
    int32_t buildNode(std::vector<uint32_t>& items, int depth);
    template <typename Side>
    void traverse(int32_t node, Side side, std::vector<uint32_t>& order) const;

    struct Step {
        int32_t node;
        bool emit;
    };
    mutable std::vector<Step> stack_;
    std::vector<BspTriangle> triangles_;
    std::vector<Node> nodes_;
    size_t sourceCount_ = 0;
    double epsilon_ = 1e-9;
    double buildMs_ = 0.0;
};

}  // namespace dovetail
