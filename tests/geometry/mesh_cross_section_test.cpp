// Cross-sections whose outline is known: a sphere's is a circle of radius
// sqrt(R^2 - d^2) at distance d from the centre, a box's a rectangle; cuts
// through vertices and edges exactly, and through a mesh with a hole.
#include <cmath>
#include <random>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "geometry/mesh_cross_section.h"
#include "scene/procedural.h"

using namespace dovetail;

namespace {

std::vector<glm::dvec3> generated(MeshShape shape, const glm::dvec3& size = glm::dvec3(10.0), double radius = 5.0,
                                  int segments = 32, int rings = 16) {
    ProceduralMesh d;
    d.shape = shape;
    d.size = size;
    d.radius = radius;
    d.segments = segments;
    d.rings = rings;
    Mesh mesh;
    generateMesh(d, mesh);
    return mesh.positions;
}

// The polygon's area around `normal` (unit): positive when counter-clockwise
// seen from the normal's side.
double signedArea(const std::vector<glm::dvec3>& points, const glm::dvec3& normal) {
    glm::dvec3 sum(0.0);
    for (size_t i = 0; i < points.size(); ++i) sum += glm::cross(points[i], points[(i + 1) % points.size()]);
    return 0.5 * glm::dot(sum, normal);
}

// As in half_edge_mesh_test.cpp: the latitude-longitude sphere's surface lies
// between radius sqrt(R^2 - L^2 / 3) and R, L = 2 R (sin(pi / n) + sin(pi / (2 m))).
double inscribedRadius(double radius, int segments, int rings) {
    const double pi = glm::pi<double>();
    double longest = 2 * radius * (std::sin(pi / segments) + std::sin(pi / (2 * rings)));
    return std::sqrt(radius * radius - longest * longest / 3.0);
}

}  // namespace

// Any plane at distance d < r_in from the centre cuts the surface in one loop
// whose points lie at sqrt(|p|^2 - d^2) from the plane's foot of the centre,
// so between sqrt(r_in^2 - d^2) and sqrt(R^2 - d^2); the loop encloses that
// foot (the polyhedron is convex and holds the inner ball), so its area lies
// between the two discs'.
TEST(CrossSection, SphereCutByAnyPlaneIsOneCircleOfRadiusSqrtRSquaredMinusDSquared) {
    const double radius = 10.0, pi = glm::pi<double>();
    const int segments = 64, rings = 32;
    const double inner = inscribedRadius(radius, segments, rings);
    const std::vector<glm::dvec3> sphere = generated(MeshShape::Sphere, glm::dvec3(1.0), radius, segments, rings);
    std::mt19937 random(7);
    std::normal_distribution<double> gaussian;
    std::uniform_real_distribution<double> offset(-0.95 * inner, 0.95 * inner);
    for (int trial = 0; trial < 40; ++trial) {
        glm::dvec3 normal = glm::normalize(glm::dvec3(gaussian(random), gaussian(random), gaussian(random)));
        if (trial == 0) normal = {0, 0, 1};
        const double d = trial == 0 ? 0.0 : offset(random);
        const CutPlane plane{d * normal, normal};
        std::vector<CrossSectionLoop> loops = crossSection(sphere, plane);
        SCOPED_TRACE(trial);
        ASSERT_EQ(loops.size(), 1u);
        const CrossSectionLoop& loop = loops[0];
        EXPECT_TRUE(loop.closed);
        ASSERT_GT(loop.points.size(), size_t(segments) / 2);
        const double low = std::sqrt(inner * inner - d * d), high = std::sqrt(radius * radius - d * d);
        for (const glm::dvec3& p : loop.points) {
            EXPECT_NEAR(glm::dot(p, normal), d, 1e-9);  // on the plane, to rounding
            double r = glm::length(p - d * normal);
            EXPECT_GE(r, low - 1e-9);
            EXPECT_LE(r, high + 1e-9);
        }
        std::vector<glm::dvec3> centred;
        for (const glm::dvec3& p : loop.points) centred.push_back(p - d * normal);
        double area = signedArea(centred, normal);
        EXPECT_GT(area, pi * low * low);
        EXPECT_LT(area, pi * high * high);
    }
}

// Cut between its vertices, the box gives its rectangle: the four corners
// and the points where the side faces' diagonals cross, all on the sides.
TEST(CrossSection, BoxCutAcrossIsItsRectangle) {
    const glm::dvec3 half(1.0, 1.5, 2.0);
    std::vector<CrossSectionLoop> loops = crossSection(generated(MeshShape::Box, 2.0 * half), CutPlane{{0, 0, 0.5}, {0, 0, 1}});
    ASSERT_EQ(loops.size(), 1u);
    const CrossSectionLoop& loop = loops[0];
    EXPECT_TRUE(loop.closed);
    EXPECT_EQ(loop.points.size(), 8u);
    int corners = 0;
    for (const glm::dvec3& p : loop.points) {
        EXPECT_DOUBLE_EQ(p.z, 0.5);
        bool onSide = std::abs(std::abs(p.x) - half.x) < 1e-12 || std::abs(std::abs(p.y) - half.y) < 1e-12;
        EXPECT_TRUE(onSide) << p.x << " " << p.y;
        corners += std::abs(std::abs(p.x) - half.x) < 1e-12 && std::abs(std::abs(p.y) - half.y) < 1e-12;
    }
    EXPECT_EQ(corners, 4);
    EXPECT_NEAR(signedArea(loop.points, {0, 0, 1}), 4.0 * half.x * half.y, 1e-12);
    // Seen from the other side the same outline runs the other way round.
    std::vector<CrossSectionLoop> flipped =
        crossSection(generated(MeshShape::Box, 2.0 * half), CutPlane{{0, 0, 0.5}, {0, 0, -1}});
    ASSERT_EQ(flipped.size(), 1u);
    EXPECT_NEAR(signedArea(flipped[0].points, {0, 0, -1}), 4.0 * half.x * half.y, 1e-12);
}

// The plane through the box's top face: every top vertex lies exactly on it.
// Counted on the positive side, the top face is not crossed and the walls
// are, each at its top edge: the outline is the top rectangle's four corners.
TEST(CrossSection, PlaneThroughAFaceGivesThatFacesOutline) {
    const glm::dvec3 half(1.0, 1.5, 2.0);
    std::vector<CrossSectionLoop> loops =
        crossSection(generated(MeshShape::Box, 2.0 * half), CutPlane{{0, 0, half.z}, {0, 0, 1}});
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_TRUE(loops[0].closed);
    ASSERT_EQ(loops[0].points.size(), 4u);
    for (const glm::dvec3& p : loops[0].points) {
        EXPECT_EQ(std::abs(p.x), half.x);
        EXPECT_EQ(std::abs(p.y), half.y);
        EXPECT_EQ(p.z, half.z);
    }
    EXPECT_NEAR(signedArea(loops[0].points, {0, 0, 1}), 4.0 * half.x * half.y, 1e-12);
}

// The diagonal plane x = y through two opposite vertical edges of a cube: four
// of its vertices lie on the plane. The section is the rectangle 2 by 2 sqrt(2).
TEST(CrossSection, PlaneThroughTwoEdgesGivesTheDiagonalRectangle) {
    const glm::dvec3 normal = glm::normalize(glm::dvec3(1.0, -1.0, 0.0));
    std::vector<CrossSectionLoop> loops = crossSection(generated(MeshShape::Box, glm::dvec3(2.0)), CutPlane{{0, 0, 0}, normal});
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_TRUE(loops[0].closed);
    for (const glm::dvec3& p : loops[0].points) EXPECT_NEAR(p.x, p.y, 1e-15);
    EXPECT_NEAR(signedArea(loops[0].points, normal), 2.0 * 2.0 * std::sqrt(2.0), 1e-12);
}

// A box without its top (the last face written, +z): cut along x = 0 the
// outline is a U, open at both ends where it reaches the hole.
TEST(CrossSection, OpenMeshGivesAnOpenPolylineEndingAtTheHole) {
    const glm::dvec3 half(1.0, 1.5, 2.0);
    std::vector<glm::dvec3> box = generated(MeshShape::Box, 2.0 * half);
    box.resize(box.size() - 6);
    std::vector<CrossSectionLoop> loops = crossSection(box, CutPlane{{0.25, 0, 0}, {1, 0, 0}});
    ASSERT_EQ(loops.size(), 1u);
    const CrossSectionLoop& loop = loops[0];
    EXPECT_FALSE(loop.closed);
    ASSERT_GE(loop.points.size(), 4u);
    EXPECT_DOUBLE_EQ(loop.points.front().z, half.z);
    EXPECT_DOUBLE_EQ(loop.points.back().z, half.z);
    EXPECT_NE(loop.points.front().y, loop.points.back().y);
    for (const glm::dvec3& p : loop.points) EXPECT_DOUBLE_EQ(p.x, 0.25);
    // Cut across the walls, below the hole, the loop is still closed.
    std::vector<CrossSectionLoop> across = crossSection(box, CutPlane{{0, 0, 0}, {0, 0, 1}});
    ASSERT_EQ(across.size(), 1u);
    EXPECT_TRUE(across[0].closed);
}

TEST(CrossSection, PlaneMissingTheMeshGivesNothing) {
    EXPECT_TRUE(crossSection(generated(MeshShape::Sphere), CutPlane{{0, 0, 6}, {0, 0, 1}}).empty());
}
