// The reference's ray-triangle test is watertight: a ray that enters a closed
// mesh leaves it, so a ray through a convex mesh hits it exactly twice, also
// where it passes exactly through a shared edge or a shared vertex (the two
// triangles, or the fan around the vertex, must count it once between them).
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "geometry/triangle_bvh.h"
#include "scene/procedural.h"

using namespace dovetail;

namespace {

// The octahedron |x| + |y| + |z| = 1: its edges project onto the coordinate
// axes for a ray along an axis, exactly in binary. Consistent winding: every
// face counter-clockwise seen from outside; otherwise every other face (of
// each pair of neighbours, which differ in one sign) the other way.
std::vector<glm::dvec3> octahedron(bool consistentWinding = true) {
    std::vector<glm::dvec3> vertices;
    for (int sx = -1; sx <= 1; sx += 2)
        for (int sy = -1; sy <= 1; sy += 2)
            for (int sz = -1; sz <= 1; sz += 2) {
                glm::dvec3 a(sx, 0, 0), b(0, sy, 0), c(0, 0, sz);
                if (sx * sy * sz > 0 || !consistentWinding) vertices.insert(vertices.end(), {a, b, c});
                else vertices.insert(vertices.end(), {a, c, b});
            }
    return vertices;
}

size_t hitCount(const TriangleBvh& bvh, const glm::dvec3& origin, const glm::dvec3& direction) {
    std::vector<RayHit> hits;
    bvh.intersectAll(origin, direction, 0.0, 1e30, hits);
    return hits.size();
}

std::vector<glm::dvec3> meshVertices(const ProceduralMesh& description, const glm::dmat4& transform) {
    Mesh mesh;
    generateMesh(description, mesh);
    std::vector<glm::dvec3> vertices;
    for (const glm::dvec3& p : mesh.positions) vertices.push_back(glm::dvec3(transform * glm::dvec4(p, 1.0)));
    return vertices;
}

}  // namespace

// Rays along each of the six axis directions, exactly through the vertex on
// that axis and exactly through the four edges that meet there (on both sides
// of the vertex): every edge function of those triangles is exactly zero, so
// only the tie rule decides.
TEST(TriangleBvh, RaysExactlyThroughEdgesAndVerticesHitAClosedMeshTwice) {
    TriangleBvh bvh;
    bvh.build(octahedron());
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
            glm::dvec3 direction(0.0);
            direction[axis] = sign;
            int u = (axis + 1) % 3, v = (axis + 2) % 3;
            for (double offset : {-0.75, -0.5, -0.125, 0.0, 0.125, 0.5, 0.75})
                for (int across : {u, v}) {
                    glm::dvec3 origin = -4.0 * direction;
                    origin[across] = offset;
                    EXPECT_EQ(hitCount(bvh, origin, direction), 2u)
                        << "axis " << axis << " sign " << sign << " offset " << offset << " along " << across;
                }
        }
}

// The same with every other triangle's winding reversed, as triangle soups
// from STL files can have them: the two triangles of an edge then list it in
// the same direction, and the tie rule must still give it to one of them.
TEST(TriangleBvh, TiesHoldForInconsistentWinding) {
    std::vector<glm::dvec3> vertices = octahedron(false);
    TriangleBvh bvh;
    bvh.build(vertices);
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 direction(0.0);
        direction[axis] = -1.0;
        for (double offset : {-0.5, 0.0, 0.25})
            for (int across : {(axis + 1) % 3, (axis + 2) % 3}) {
                glm::dvec3 origin = -4.0 * direction;
                origin[across] = offset;
                EXPECT_EQ(hitCount(bvh, origin, direction), 2u) << "axis " << axis << " offset " << offset;
            }
    }
}

// A box's faces are split along a diagonal: rays along the axes exactly
// through both diagonals of every face (one of them a shared edge).
TEST(TriangleBvh, RaysThroughFaceDiagonalsOfABoxHitItTwice) {
    ProceduralMesh box;
    box.shape = MeshShape::Box;
    box.size = glm::dvec3(8.0);
    TriangleBvh bvh;
    bvh.build(meshVertices(box, glm::dmat4(1.0)));
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 direction(0.0);
        direction[axis] = -1.0;
        int u = (axis + 1) % 3, v = (axis + 2) % 3;
        for (double s : {-3.0, -1.5, -0.25, 0.0, 0.25, 1.5, 3.0})
            for (double diagonal : {1.0, -1.0}) {
                glm::dvec3 origin(0.0);
                origin[axis] = 10.0;
                origin[u] = s;
                origin[v] = diagonal * s;
                EXPECT_EQ(hitCount(bvh, origin, direction), 2u) << "axis " << axis << " at " << s << ", " << diagonal * s;
            }
    }
}

// A sphere off the origin, turned: rays from outside aimed through the
// centre at each vertex and at each edge's midpoint (through them within
// rounding, where a test that is not watertight misses or doubles).
TEST(TriangleBvh, RaysThroughEveryVertexAndEdgeOfASphereHitItTwice) {
    ProceduralMesh sphere;
    sphere.shape = MeshShape::Sphere;
    sphere.radius = 20.0;
    sphere.segments = 24;
    sphere.rings = 12;
    glm::dmat4 place = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(31.3, -7.1, 102.9)), 0.7,
                                   glm::normalize(glm::dvec3(1.0, 2.0, -0.5)));
    std::vector<glm::dvec3> vertices = meshVertices(sphere, place);
    glm::dvec3 centre(place[3]);
    TriangleBvh bvh;
    bvh.build(vertices);
    size_t rays = 0, wrong = 0;
    auto shoot = [&](const glm::dvec3& through) {
        glm::dvec3 direction = glm::normalize(centre - through);
        ++rays;
        if (hitCount(bvh, through - 30.0 * direction, direction) != 2) ++wrong;
    };
    // Aimed within a few units in the last place of each vertex: the edge
    // functions there are below their rounding, where only exact signs keep
    // the fan around the vertex consistent.
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> ulps(-4.0, 4.0);
    for (size_t t = 0; t < vertices.size() / 3; ++t)
        for (int c = 0; c < 3; ++c) {
            const glm::dvec3& p = vertices[3 * t + c];
            shoot(p);
            shoot(0.5 * (p + vertices[3 * t + (c + 1) % 3]));
            for (int k = 0; k < 8; ++k) {
                glm::dvec3 moved = p;
                for (int a = 0; a < 3; ++a) moved[a] += ulps(random) * std::ldexp(1.0, std::ilogb(p[a]) - 52);
                shoot(moved);
            }
        }
    EXPECT_EQ(wrong, 0u) << "of " << rays << " rays";
}

// Rays along the planes of a turned box's faces, through the faces: seen
// edge-on, a face is a sliver around the ray within rounding, and its own
// three edge signs must agree with its neighbours' (only exact signs do), so
// that a ray that enters the box also leaves it: an even number of hits.
TEST(TriangleBvh, RaysInTheFacePlanesOfATurnedBoxHitItAnEvenNumberOfTimes) {
    ProceduralMesh box;
    box.shape = MeshShape::Box;
    box.size = glm::dvec3(7.0, 9.0, 11.0);
    glm::dmat4 place = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(3.3, -1.7, 20.1)), 0.9,
                                   glm::normalize(glm::dvec3(0.3, -1.0, 0.6)));
    std::vector<glm::dvec3> vertices = meshVertices(box, place);
    TriangleBvh bvh;
    bvh.build(vertices);
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    size_t rays = 0, odd = 0;
    for (size_t t = 0; t < vertices.size() / 3; ++t) {
        const glm::dvec3 &p0 = vertices[3 * t], &p1 = vertices[3 * t + 1], &p2 = vertices[3 * t + 2];
        for (int k = 0; k < 400; ++k) {
            // A point of the triangle and a direction in its plane.
            double a = unit(random), b = unit(random) * (1 - a);
            glm::dvec3 through = p0 + a * (p1 - p0) + b * (p2 - p0);
            double angle = 6.283185307179586 * unit(random);
            glm::dvec3 direction = glm::normalize(std::cos(angle) * (p1 - p0) + std::sin(angle) * (p2 - p0));
            ++rays;
            if (hitCount(bvh, through - 40.0 * direction, direction) % 2) ++odd;
        }
    }
    EXPECT_EQ(odd, 0u) << "of " << rays << " rays";
}
