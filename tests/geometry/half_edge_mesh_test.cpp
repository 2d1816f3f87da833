// Closed-surface checks on meshes whose answer is known without the code:
// procedural spheres and boxes, and boxes damaged on purpose (a face taken
// away, a triangle turned over, a fin on an edge, every face reversed).
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "geometry/half_edge_mesh.h"
#include "scene/procedural.h"

using namespace dovetail;

namespace {

std::vector<glm::dvec3> generated(const ProceduralMesh& description) {
    Mesh mesh;
    generateMesh(description, mesh);
    return mesh.positions;
}

ProceduralMesh box(const glm::dvec3& size) {
    ProceduralMesh d;
    d.shape = MeshShape::Box;
    d.size = size;
    return d;
}

ProceduralMesh sphere(double radius, int segments, int rings) {
    ProceduralMesh d;
    d.shape = MeshShape::Sphere;
    d.radius = radius;
    d.segments = segments;
    d.rings = rings;
    return d;
}

// The latitude-longitude sphere's vertices lie on the sphere of radius R. Its
// edges join neighbours on a ring (chord 2 R sin(theta) sin(pi / n) at most
// 2 R sin(pi / n)), on a meridian (2 R sin(pi / (2 m))) or both (a diagonal,
// at most their sum): every edge is at most L = 2 R (sin(pi / n) + sin(pi / (2 m))).
// A point p = sum w_i v_i of a triangle with corners on the sphere has
// |p|^2 = R^2 - sum_{i<j} w_i w_j |v_i - v_j|^2 >= R^2 - L^2 / 3 (the weights'
// products sum to at most 1/3). So the surface lies between the spheres of
// radius sqrt(R^2 - L^2 / 3) and R, and the convex polyhedron (each face is
// part of its vertices' convex hull) between the two balls.
double inscribedRadius(double radius, int segments, int rings) {
    const double pi = glm::pi<double>();
    double longest = 2 * radius * (std::sin(pi / segments) + std::sin(pi / (2 * rings)));
    return std::sqrt(radius * radius - longest * longest / 3.0);
}

}  // namespace

TEST(SurfaceCheck, SphereIsClosedWithItsVolumeAndAreaBetweenTheInscribedAndCircumscribedBalls) {
    const double pi = glm::pi<double>(), radius = 10.0;
    for (auto [segments, rings] : {std::pair{16, 8}, std::pair{64, 32}}) {
        SurfaceCheck check = checkSurface(generated(sphere(radius, segments, rings)));
        SCOPED_TRACE(segments);
        EXPECT_TRUE(check.watertight());
        EXPECT_TRUE(check.manifold());
        EXPECT_TRUE(check.consistentlyOriented());
        EXPECT_TRUE(check.closedSurface());
        EXPECT_EQ(check.boundaryLoops, 0u);
        // Two poles and rings - 1 rings of `segments` vertices, welded across the seam.
        EXPECT_EQ(check.vertices, size_t(2 + (rings - 1) * segments));
        double inner = inscribedRadius(radius, segments, rings);
        EXPECT_GT(check.enclosedVolume, 4.0 / 3.0 * pi * inner * inner * inner);
        EXPECT_LT(check.enclosedVolume, 4.0 / 3.0 * pi * radius * radius * radius);
        // Nested convex bodies: the surface areas are ordered as the bodies.
        EXPECT_GT(check.area, 4.0 * pi * inner * inner);
        EXPECT_LT(check.area, 4.0 * pi * radius * radius);
    }
}

TEST(SurfaceCheck, BoxHasItsExactVolumeAndArea) {
    SurfaceCheck check = checkSurface(generated(box({2.0, 3.0, 4.0})));
    EXPECT_TRUE(check.closedSurface());
    EXPECT_EQ(check.vertices, 8u);
    EXPECT_EQ(check.triangles, 12u);
    // Sums of a few products of small binary fractions: exact but for rounding.
    EXPECT_NEAR(check.enclosedVolume, 24.0, 1e-12);
    EXPECT_NEAR(check.area, 2.0 * (6.0 + 8.0 + 12.0), 1e-12);
}

TEST(SurfaceCheck, VolumeDoesNotDependOnWhereTheSolidIs) {
    std::vector<glm::dvec3> positions = generated(box({2.0, 3.0, 4.0}));
    for (glm::dvec3& p : positions) p += glm::dvec3(100.0, -40.0, 7.0);
    EXPECT_NEAR(checkSurface(positions).enclosedVolume, 24.0, 1e-9);
}

TEST(SurfaceCheck, BoxWithAFaceRemovedIsOpenWithOneHoleOfFourEdges) {
    std::vector<glm::dvec3> positions = generated(box({2.0, 3.0, 4.0}));
    positions.erase(positions.begin(), positions.begin() + 6);  // the first face: its two triangles
    SurfaceCheck check = checkSurface(positions);
    EXPECT_FALSE(check.watertight());
    EXPECT_FALSE(check.closedSurface());
    EXPECT_EQ(check.boundaryEdges, 4u);
    EXPECT_EQ(check.boundaryLoops, 1u);
    EXPECT_TRUE(check.manifold());
    EXPECT_TRUE(check.consistentlyOriented());
}

TEST(SurfaceCheck, OneTriangleTurnedOverMakesItsThreeEdgesInconsistent) {
    std::vector<glm::dvec3> positions = generated(box({2.0, 3.0, 4.0}));
    std::swap(positions[1], positions[2]);
    SurfaceCheck check = checkSurface(positions);
    EXPECT_EQ(check.inconsistentEdges, 3u);
    EXPECT_FALSE(check.consistentlyOriented());
    EXPECT_FALSE(check.closedSurface());
    EXPECT_TRUE(check.watertight());
}

TEST(SurfaceCheck, InsideOutSurfaceIsOrientedButEnclosesNegativeVolume) {
    std::vector<glm::dvec3> positions = generated(box({2.0, 3.0, 4.0}));
    for (size_t t = 0; t < positions.size(); t += 3) std::swap(positions[t + 1], positions[t + 2]);
    SurfaceCheck check = checkSurface(positions);
    EXPECT_TRUE(check.consistentlyOriented());
    EXPECT_NEAR(check.enclosedVolume, -24.0, 1e-12);
    EXPECT_FALSE(check.closedSurface());
}

TEST(SurfaceCheck, FinOnAnEdgeIsNonManifold) {
    std::vector<glm::dvec3> positions = generated(box({2.0, 3.0, 4.0}));
    // A third triangle on the box's first edge, pointing away from the box.
    glm::dvec3 a = positions[0], b = positions[1];
    positions.insert(positions.end(), {b, a, 0.5 * (a + b) + glm::dvec3(-5.0, 0.0, 0.0)});
    SurfaceCheck check = checkSurface(positions);
    EXPECT_EQ(check.nonManifoldEdges, 1u);
    EXPECT_FALSE(check.manifold());
    EXPECT_EQ(check.boundaryEdges, 2u);  // the fin's two free edges
}

TEST(SurfaceCheck, TwoBoxesTouchingAtOneCornerMakeANonManifoldVertex) {
    std::vector<glm::dvec3> positions = generated(box({2.0, 2.0, 2.0}));
    std::vector<glm::dvec3> other = positions;
    for (glm::dvec3& p : other) p += glm::dvec3(2.0);  // corner (1, 1, 1) meets corner (-1, -1, -1) + 2
    positions.insert(positions.end(), other.begin(), other.end());
    SurfaceCheck check = checkSurface(positions);
    EXPECT_EQ(check.nonManifoldEdges, 0u);
    EXPECT_EQ(check.nonManifoldVertices, 1u);
    EXPECT_TRUE(check.watertight());
    EXPECT_FALSE(check.manifold());
}

TEST(SurfaceCheck, DegenerateTrianglesAreCountedAndLeftOut) {
    std::vector<glm::dvec3> positions = generated(box({2.0, 3.0, 4.0}));
    positions.insert(positions.end(), {positions[0], positions[0], positions[1]});
    SurfaceCheck check = checkSurface(positions);
    EXPECT_EQ(check.degenerateTriangles, 1u);
    EXPECT_TRUE(check.closedSurface());
    WeldedMesh welded = weldTriangles(positions);
    EXPECT_EQ(welded.mesh.n_faces(), 12u);
    EXPECT_FALSE(welded.faceOfTriangle.back().is_valid());
}
