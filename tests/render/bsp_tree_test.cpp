// The bsp order on the CPU: the order is a visibility order (checked by rays
// against every piece), splitting loses and doubles no area, cuts leave no
// T-junction (every edge of a closed mesh's pieces is matched by an opposite
// edge), and the forest rebuilds only what relative motion invalidates.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/bsp_forest.h"
#include "render/bsp_tree.h"
#include "render/mesh_origin.h"
#include "scene/procedural.h"

using namespace dovetail;

namespace {

Mesh proceduralMesh(MeshShape shape, double radius, double tubeRadius, int segments, int rings) {
    ProceduralMesh description;
    description.shape = shape;
    description.radius = radius;
    description.tubeRadius = tubeRadius;
    description.segments = segments;
    description.rings = rings;
    Mesh mesh;
    generateMesh(description, mesh);
    mesh.color = glm::vec4(0.5f, 0.5f, 0.5f, 0.5f);
    return mesh;
}

// Ray parameter of the hit with triangle (a, b, c), or -1 (double precision).
double hitDistance(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& a, const glm::dvec3& b,
                   const glm::dvec3& c) {
    glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(direction, e2);
    double determinant = glm::dot(e1, p);
    if (std::abs(determinant) < 1e-14) return -1.0;
    glm::dvec3 s = origin - a;
    double u = glm::dot(s, p) / determinant;
    if (u < 0.0 || u > 1.0) return -1.0;
    glm::dvec3 q = glm::cross(s, e1);
    double v = glm::dot(direction, q) / determinant;
    if (v < 0.0 || u + v > 1.0) return -1.0;
    return glm::dot(e2, q) / determinant;
}

// Along rays from the eye, every hit piece must come later in the order than
// every piece hit farther away. Returns the number of rays that hit two
// pieces or more (so the check is not vacuous). Hits closer than `slack`
// (shared edges, coplanar pieces) have no order to check.
// With `parallel`, the rays share the direction target - eye and start on a
// plane far behind `eye` (an orthographic view).
int expectVisibilityOrder(const std::vector<std::array<glm::dvec3, 3>>& pieces, const std::vector<uint32_t>& order,
                          const glm::dvec3& eye, const glm::dvec3& target, double spread, int rays, double slack,
                          bool parallel = false) {
    std::vector<int> rank(pieces.size(), -1);
    for (size_t i = 0; i < order.size(); ++i) rank[order[i]] = static_cast<int>(i);
    for (size_t i = 0; i < pieces.size(); ++i) EXPECT_GE(rank[i], 0) << "piece " << i << " missing from the order";
    EXPECT_EQ(order.size(), pieces.size());
    std::mt19937 random(11);
    std::uniform_real_distribution<double> offset(-spread, spread);
    int layered = 0;
    for (int r = 0; r < rays; ++r) {
        glm::dvec3 jitter(offset(random), offset(random), offset(random));
        glm::dvec3 direction = glm::normalize(parallel ? target - eye : target + jitter - eye);
        glm::dvec3 origin = parallel ? eye + jitter - 1000.0 * direction : eye;
        std::vector<std::pair<double, int>> hits;
        for (size_t i = 0; i < pieces.size(); ++i) {
            double t = hitDistance(origin, direction, pieces[i][0], pieces[i][1], pieces[i][2]);
            if (t > 0.0) hits.push_back({t, rank[i]});
        }
        std::sort(hits.begin(), hits.end());
        layered += hits.size() > 1;
        for (size_t i = 0; i < hits.size(); ++i)
            for (size_t j = i + 1; j < hits.size(); ++j)
                if (hits[j].first - hits[i].first > slack)
                    EXPECT_GT(hits[i].second, hits[j].second) << "ray " << r << ": a nearer piece is drawn first";
    }
    return layered;
}

std::vector<std::array<glm::dvec3, 3>> treePieces(const BspTree& tree) {
    std::vector<std::array<glm::dvec3, 3>> pieces;
    for (const BspTriangle& t : tree.triangles()) pieces.push_back({t.position[0], t.position[1], t.position[2]});
    return pieces;
}

double area(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return 0.5 * glm::length(glm::cross(b - a, c - a));
}

// Directed edges of a closed mesh's pieces that no piece of the same mesh
// runs the other way: zero when the pieces meet edge to edge.
size_t unmatchedEdges(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& meshOf, uint32_t mesh) {
    auto less = [](const glm::vec3& a, const glm::vec3& b) {
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    };
    auto edgeLess = [&](const std::pair<glm::vec3, glm::vec3>& a, const std::pair<glm::vec3, glm::vec3>& b) {
        if (less(a.first, b.first)) return true;
        if (less(b.first, a.first)) return false;
        return less(a.second, b.second);
    };
    std::map<std::pair<glm::vec3, glm::vec3>, int, decltype(edgeLess)> edges(edgeLess);
    for (size_t t = 0; t < meshOf.size(); ++t) {
        if (meshOf[t] != mesh) continue;
        for (int k = 0; k < 3; ++k) ++edges[{positions[3 * t + k], positions[3 * t + (k + 1) % 3]}];
    }
    size_t unmatched = 0;
    for (const auto& [edge, count] : edges) {
        auto opposite = edges.find({edge.second, edge.first});
        if (opposite == edges.end() || opposite->second != count) unmatched += count;
    }
    return unmatched;
}

glm::dmat4 translation(const glm::dvec3& t) {
    glm::dmat4 m(1.0);
    m[3] = glm::dvec4(t, 1.0);
    return m;
}

}  // namespace

// Random large triangles through one another: every pair may cross, so the
// tree must cut; any eye then sees its pieces in a visibility order.
TEST(BspTree, OrdersCrossingTrianglesFromAnyEye) {
    std::mt19937 random(5);
    std::uniform_real_distribution<double> place(-20.0, 20.0);
    std::vector<glm::dvec3> positions;
    for (int t = 0; t < 60; ++t)
        for (int c = 0; c < 3; ++c) positions.push_back({place(random), place(random), place(random)});
    BspTree tree;
    tree.build(positions);
    EXPECT_GT(tree.triangles().size(), 60u) << "crossing triangles must be cut";
    std::vector<uint32_t> order;
    for (glm::dvec3 eye : {glm::dvec3(0, 0, 90), glm::dvec3(70, -40, 10), glm::dvec3(-5, 60, -50), glm::dvec3(1, 2, 3)}) {
        tree.backToFront(eye, order);
        EXPECT_GT(expectVisibilityOrder(treePieces(tree), order, eye, glm::dvec3(0.0), 15.0, 400, 1e-7), 100);
    }
}

// Cutting neither loses nor doubles a surface: the pieces' areas add up to the sources'.
TEST(BspTree, PiecesCoverTheSourcesExactly) {
    std::mt19937 random(8);
    std::uniform_real_distribution<double> place(-10.0, 10.0);
    std::vector<glm::dvec3> positions;
    double sourceArea = 0.0;
    for (int t = 0; t < 200; ++t) {
        glm::dvec3 a(place(random), place(random), place(random)), b(place(random), place(random), place(random)),
            c(place(random), place(random), place(random));
        positions.insert(positions.end(), {a, b, c});
        sourceArea += area(a, b, c);
    }
    BspTree tree;
    tree.build(positions);
    std::vector<double> perSource(200, 0.0);
    double pieceArea = 0.0;
    for (const BspTriangle& t : tree.triangles()) {
        double a = area(t.position[0], t.position[1], t.position[2]);
        pieceArea += a;
        perSource[t.source] += a;
    }
    // Each piece's area carries rounding of a few ulps of the coordinates (1e-15 relative).
    EXPECT_NEAR(pieceArea, sourceArea, 1e-9 * sourceArea);
    for (int s = 0; s < 200; ++s)
        EXPECT_NEAR(perSource[s], area(positions[3 * s], positions[3 * s + 1], positions[3 * s + 2]), 1e-9 * sourceArea);
}

// A convex surface puts every other triangle behind each triangle's plane;
// axis planes keep the tree from being a chain of one node per triangle.
TEST(BspTree, ConvexSurfaceIsNotAChain) {
    Mesh sphere = proceduralMesh(MeshShape::Sphere, 30.0, 0.0, 64, 32);
    BspTree tree;
    tree.build(sphere.positions);
    size_t triangles = sphere.triangleCount();
    // As a chain the tree would have a node per triangle; axis planes at the
    // top cut a few rings of triangles and leave convex patches.
    EXPECT_LT(tree.nodeCount(), triangles * 3 / 4);
    EXPECT_LT(tree.triangles().size(), 2 * triangles);
    std::vector<uint32_t> order;
    glm::dvec3 eye(10, 20, 100);
    tree.backToFront(eye, order);
    EXPECT_GT(expectVisibilityOrder(treePieces(tree), order, eye, glm::dvec3(0.0), 25.0, 300, 1e-7), 200);
}

// A torus cut by its own tree and a sphere cut into a copy of it: every edge
// of each closed mesh's pieces meets an opposite edge, bit for bit, as the GPU
// gets them (floats in the mesh's frame).
TEST(BspTree, CutsLeaveNoTJunctions) {
    Mesh torus = proceduralMesh(MeshShape::Torus, 40.0, 9.0, 40, 14);
    Mesh sphere = proceduralMesh(MeshShape::Sphere, 25.0, 0.0, 32, 16);
    glm::dmat4 turn(glm::dmat3(1, 0, 0, 0, 0, 1, 0, -1, 0));  // a quarter turn about x
    torus.transform = turn;
    sphere.transform = translation({38.0, 0.0, 0.0});  // through the ring's tube
    BspForest forest;
    forest.update({torus});
    EXPECT_GT(forest.pieceCount(), torus.triangleCount()) << "a torus's own tree cuts";
    EXPECT_EQ(unmatchedEdges(forest.piecePositions(), forest.pieceMeshes(), 0), 0u);
    BspForest both;
    both.update({torus, sphere});
    EXPECT_EQ(both.groupCount(), 1u);
    EXPECT_EQ(unmatchedEdges(both.piecePositions(), both.pieceMeshes(), 0), 0u);
    EXPECT_EQ(unmatchedEdges(both.piecePositions(), both.pieceMeshes(), 1), 0u);
    // The sources themselves are closed: the check can tell.
    std::vector<glm::vec3> cut = both.piecePositions();
    cut.resize(cut.size() - 3);
    std::vector<uint32_t> cutMeshes(both.pieceMeshes().begin(), both.pieceMeshes().end() - 1);
    EXPECT_GT(unmatchedEdges(cut, cutMeshes, cutMeshes.back()), 0u);
}

// Interlocked meshes share one tree; seen from anywhere its pieces, placed in
// the world by their meshes' transforms, come in a visibility order.
TEST(BspForest, OrdersInterlockedAndSeparateMeshes) {
    Mesh torus = proceduralMesh(MeshShape::Torus, 40.0, 9.0, 32, 12);
    Mesh sphere = proceduralMesh(MeshShape::Sphere, 25.0, 0.0, 24, 12);
    Mesh far = proceduralMesh(MeshShape::Sphere, 10.0, 0.0, 16, 8);
    torus.transform = glm::dmat4(glm::dmat3(1, 0, 0, 0, 0, 1, 0, -1, 0));
    sphere.transform = translation({38.0, 0.0, 0.0});
    // Mirrored and stretched: a tree's planes and sides survive any affine map.
    far.transform = glm::scale(translation({0.0, 0.0, -150.0}), glm::dvec3(-1.5, 1.0, 2.0));
    std::vector<Mesh> meshes = {torus, sphere, far};
    BspForest forest;
    forest.update(meshes);
    EXPECT_EQ(forest.groupCount(), 2u);
    std::vector<std::array<glm::dvec3, 3>> pieces;
    for (size_t k = 0; k < forest.pieceCount(); ++k) {
        const Mesh& mesh = meshes[forest.pieceMeshes()[k]];
        const glm::dmat4 place = worldFromStored(mesh, meshOrigin(mesh));  // pieces are relative to the origin
        std::array<glm::dvec3, 3> piece;
        for (int c = 0; c < 3; ++c) piece[c] = glm::dvec3(place * glm::dvec4(glm::dvec3(forest.piecePositions()[3 * k + c]), 1.0));
        pieces.push_back(piece);
    }
    std::vector<uint32_t> order;
    for (glm::dvec3 eye : {glm::dvec3(20, 30, 200), glm::dvec3(0, 0, -300), glm::dvec3(150, -20, -60)}) {
        forest.backToFront(eye, order);
        // Float corners: pieces on shared edges agree to 1e-5 mm.
        EXPECT_GT(expectVisibilityOrder(pieces, order, eye, glm::dvec3(0.0, 0.0, -40.0), 45.0, 400, 1e-4), 50);
        // The same eye at infinity: an orthographic view along its direction.
        glm::dvec3 direction = glm::normalize(glm::dvec3(0.0, 0.0, -40.0) - eye);
        forest.backToFrontOrthographic(direction, order);
        EXPECT_GT(expectVisibilityOrder(pieces, order, eye, glm::dvec3(0.0, 0.0, -40.0), 45.0, 400, 1e-4, true), 50);
    }
}

// A ball, a ring and a small ball, each 100 mm from the others: three groups.
static std::vector<Mesh> threeMeshesApart() {
    Mesh a = proceduralMesh(MeshShape::Sphere, 10.0, 0.0, 16, 8);
    Mesh b = proceduralMesh(MeshShape::Torus, 15.0, 4.0, 16, 8);
    Mesh c = proceduralMesh(MeshShape::Sphere, 5.0, 0.0, 12, 6);
    a.transform = translation({-100, 0, 0});
    b.transform = translation({100, 0, 0});
    c.transform = translation({0, 100, 0});
    return {a, b, c};
}

// What each motion costs: moving a lone mesh rebuilds nothing, moving a group
// as a whole rebuilds nothing, moving one member of a group rebuilds that
// group's tree only.
TEST(BspForest, RebuildsOnlyWhatRelativeMotionInvalidates) {
    std::vector<Mesh> meshes = threeMeshesApart();
    BspForest forest;
    BspForestUpdate first = forest.update(meshes);
    EXPECT_EQ(first.meshTreesBuilt, 3);
    EXPECT_EQ(first.groupTreesBuilt, 0);
    EXPECT_EQ(first.groups, 3);

    meshes[0].transform = glm::rotate(translation({-90, 5, 3}), 0.7, glm::dvec3(0.3, 1.0, 0.2));
    BspForestUpdate moved = forest.update(meshes);
    EXPECT_EQ(moved.meshTreesBuilt + moved.groupTreesBuilt, 0);
    EXPECT_FALSE(moved.piecesChanged);

    meshes[2].transform = translation({100, 8, 0});  // into b's ring
    BspForestUpdate joined = forest.update(meshes);
    EXPECT_EQ(joined.meshTreesBuilt, 0);
    EXPECT_EQ(joined.groupTreesBuilt, 1);
    EXPECT_EQ(joined.groups, 2);
    EXPECT_TRUE(joined.piecesChanged);

    glm::dmat4 carry = glm::rotate(translation({-30, 40, 12}), 1.1, glm::dvec3(0.0, 0.6, 0.8));
    meshes[1].transform = carry * meshes[1].transform;
    meshes[2].transform = carry * meshes[2].transform;
    BspForestUpdate carried = forest.update(meshes);
    EXPECT_EQ(carried.meshTreesBuilt + carried.groupTreesBuilt, 0);
    EXPECT_FALSE(carried.piecesChanged);

    meshes[2].transform = meshes[2].transform * translation({0.5, 0, 0});
    BspForestUpdate nudged = forest.update(meshes);
    EXPECT_EQ(nudged.meshTreesBuilt, 0);
    EXPECT_EQ(nudged.groupTreesBuilt, 1);

    meshes[0].color.a = 1.0f;  // opaque: out of the order
    BspForestUpdate opaque = forest.update(meshes);
    EXPECT_EQ(opaque.groups, 1);
    EXPECT_TRUE(opaque.piecesChanged);
    EXPECT_EQ(std::count(forest.pieceMeshes().begin(), forest.pieceMeshes().end(), 0u), 0);
}

// A mesh given new triangles: its own tree is built again, or its group's,
// and no other; the pieces are those of a forest built afresh.
TEST(BspForest, RebuildsOnlyTheTreeOfAMeshWithNewTriangles) {
    std::vector<Mesh> meshes = threeMeshesApart();
    BspForest forest;
    ASSERT_EQ(forest.update(meshes).meshTreesBuilt, 3);
    auto expectFresh = [&](const char* step) {
        BspForest fresh;
        fresh.update(meshes);
        EXPECT_EQ(forest.piecePositions(), fresh.piecePositions()) << step;
        EXPECT_EQ(forest.pieceMeshes(), fresh.pieceMeshes()) << step;
        std::vector<uint32_t> kept, freshOrder;
        forest.backToFront(glm::dvec3(20, 30, 200), kept);
        fresh.backToFront(glm::dvec3(20, 30, 200), freshOrder);
        EXPECT_EQ(kept, freshOrder) << step;
    };

    // A lone mesh: its tree alone.
    const glm::dmat4 pose = meshes[0].transform;
    meshes[0] = proceduralMesh(MeshShape::Sphere, 12.0, 0.0, 20, 10);
    meshes[0].transform = pose;
    forest.meshChanged(0);
    BspForestUpdate lone = forest.update(meshes);
    EXPECT_EQ(lone.meshTreesBuilt, 1);
    EXPECT_EQ(lone.groupTreesBuilt, 0);
    EXPECT_TRUE(lone.piecesChanged);
    expectFresh("a lone mesh");

    // In a group: the group's tree alone (c inside b's ring).
    meshes[2].transform = translation({100, 8, 0});
    ASSERT_EQ(forest.update(meshes).groupTreesBuilt, 1);
    meshes[2] = proceduralMesh(MeshShape::Sphere, 4.0, 0.0, 10, 5);
    meshes[2].transform = translation({100, 8, 0});
    forest.meshChanged(2);
    BspForestUpdate grouped = forest.update(meshes);
    EXPECT_EQ(grouped.meshTreesBuilt, 0);
    EXPECT_EQ(grouped.groupTreesBuilt, 1);
    expectFresh("a group's member");

    // Nothing changed since: nothing built.
    BspForestUpdate after = forest.update(meshes);
    EXPECT_EQ(after.meshTreesBuilt + after.groupTreesBuilt, 0);
}
