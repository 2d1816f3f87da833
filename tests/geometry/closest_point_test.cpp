// Nearest points on triangles: Ericson's region walk against a second method
// (project onto the plane; if outside the triangle, the nearest of the three
// edges' clamped projections), and the BVH's search against trying every
// triangle.
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "geometry/closest_point.h"
#include "geometry/triangle_bvh.h"
#include "scene/procedural.h"

using namespace dovetail;

namespace {

glm::dvec3 nearestOnSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    glm::dvec3 edge = b - a;
    double t = glm::clamp(glm::dot(p - a, edge) / glm::dot(edge, edge), 0.0, 1.0);
    return a + t * edge;
}

glm::dvec3 nearestByProjection(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    glm::dvec3 normal = glm::normalize(glm::cross(b - a, c - a));
    glm::dvec3 projected = p - glm::dot(p - a, normal) * normal;
    // Inside when it lies on the inner side of all three edges.
    auto inner = [&](const glm::dvec3& from, const glm::dvec3& to) {
        return glm::dot(glm::cross(to - from, projected - from), normal) >= 0;
    };
    if (inner(a, b) && inner(b, c) && inner(c, a)) return projected;
    glm::dvec3 best = nearestOnSegment(p, a, b);
    for (glm::dvec3 q : {nearestOnSegment(p, b, c), nearestOnSegment(p, c, a)})
        if (glm::length(q - p) < glm::length(best - p)) best = q;
    return best;
}

}  // namespace

TEST(ClosestPoint, RegionWalkAgreesWithProjectionOnRandomTriangles) {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
    auto point = [&] { return glm::dvec3(coordinate(random), coordinate(random), coordinate(random)); };
    for (int i = 0; i < 20000; ++i) {
        glm::dvec3 a = point(), b = point(), c = point(), p = point();
        if (glm::length(glm::cross(b - a, c - a)) < 1e-3) continue;
        glm::dvec3 walked = closestPointOnTriangle(p, a, b, c);
        glm::dvec3 projected = nearestByProjection(p, a, b, c);
        // Both are computed in double from coordinates of at most 10 mm and
        // several products: 1e-9 mm is a thousand times their rounding.
        ASSERT_NEAR(glm::length(walked - p), glm::length(projected - p), 1e-9) << i;
        ASSERT_NEAR(glm::length(walked - projected), 0.0, 1e-6) << i;
    }
}

TEST(ClosestPoint, DegenerateTrianglesGiveTheirSegmentsPoint) {
    glm::dvec3 a(0, 0, 0), b(2, 0, 0);
    EXPECT_NEAR(glm::length(closestPointOnTriangle({1, 3, 0}, a, b, b) - glm::dvec3(1, 0, 0)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(closestPointOnTriangle({5, 1, 0}, a, a, a) - a), 0.0, 1e-12);
}

TEST(ClosestPoint, BvhNearestPointEqualsTryingEveryTriangle) {
    Mesh mesh;
    generateMesh({.shape = MeshShape::Torus, .radius = 20.0, .tubeRadius = 5.0, .segments = 48, .rings = 24}, mesh);
    glm::dmat4 pose = glm::rotate(glm::translate(glm::dmat4(1.0), {3.0, -2.0, 7.0}), 0.7, glm::dvec3(1, 2, 3));
    std::vector<glm::dvec3> vertices;
    for (const glm::dvec3& p : mesh.positions) vertices.push_back(glm::dvec3(pose * glm::dvec4(p, 1.0)));
    TriangleBvh bvh;
    bvh.build(vertices);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> coordinate(-40.0, 40.0);
    for (int i = 0; i < 500; ++i) {
        glm::dvec3 p(coordinate(random), coordinate(random), coordinate(random));
        double best = 1e300;
        for (size_t t = 0; t < vertices.size() / 3; ++t)
            best = std::min(best, glm::length(closestPointOnTriangle(p, vertices[3 * t], vertices[3 * t + 1],
                                                                     vertices[3 * t + 2]) - p));
        NearestPoint nearest = bvh.nearestPoint(p);
        ASSERT_TRUE(nearest.found);
        EXPECT_EQ(nearest.distance, best) << "point " << i;  // the same triangle's same computation
        EXPECT_NEAR(glm::length(nearest.point - p), nearest.distance, 1e-12);
    }
    EXPECT_FALSE(bvh.nearestPoint({100, 0, 0}, 10.0).found);  // beyond the search radius
    EXPECT_FALSE(TriangleBvh().nearestPoint({0, 0, 0}).found);
}
