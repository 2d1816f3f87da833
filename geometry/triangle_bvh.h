#pragma once
// A bounding volume hierarchy over world-space triangles (double precision),
// answering "every triangle this ray hits" and "the nearest point of any
// triangle". Median split on the longest axis of the centroids' box; leaves of
// at most 4 triangles.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

struct RayHit {
    double t = 0.0;        // distance along the (unit) ray direction
    uint32_t triangle = 0;  // index into the triangles given to build
    double u = 0.0, v = 0.0;  // barycentric weights of vertices 1 and 2
};

struct NearestPoint {
    glm::dvec3 point{0.0};
    double distance = 0.0;  // from the query point
    uint32_t triangle = 0;
    bool found = false;  // false without triangles or beyond the search radius
};

class TriangleBvh {
public:
    // Three vertices per triangle.
    void build(const std::vector<glm::dvec3>& vertices);
    // Appends every hit with t in (tMin, tMax), unordered, by the watertight
    // test (watertight_ray.h): a ray through an edge or a vertex shared by
    // neighbours hits one of them. Zero-area triangles and rays in a
    // triangle's plane hit nothing.
    void intersectAll(const glm::dvec3& origin, const glm::dvec3& direction, double tMin, double tMax,
                      std::vector<RayHit>& hits) const;

    // The point of the triangles nearest `p`, searched within `maxDistance`
    // (nodes are visited nearer box first and skipped beyond the best so far).
    NearestPoint nearestPoint(const glm::dvec3& p, double maxDistance = 1e300) const;
    // The point of one triangle (an index given to build) nearest `p`.
    glm::dvec3 closestPointOf(const glm::dvec3& p, uint32_t triangle) const;
    size_t triangleCount() const { return vertices_.size() / 3; }

private:
    struct Node {
        glm::dvec3 low, high;
        uint32_t first = 0, count = 0;  // leaf: triangles [first, first + count)
        uint32_t left = 0, right = 0;   // inner node: children
    };
    uint32_t buildNode(uint32_t first, uint32_t count);

    std::vector<glm::dvec3> vertices_;
    std::vector<uint32_t> order_;  // triangle indices, grouped by leaf
    std::vector<glm::dvec3> centroids_;
    std::vector<Node> nodes_;
};

}  // namespace dovetail
