// The sample meshes (scene/sample_meshes.h, written by `dovetail make-samples`)
// are closed solids: every edge between two triangles running along it in
// opposite directions, no degenerate triangle, each connected part facing
// outward (a positive volume of its own), and the volume the shape's formula
// gives where it has one. An implant's volume and cross-sections (planning/)
// mean nothing otherwise.
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "geometry/half_edge_mesh.h"
#include "scene/sample_meshes.h"

using namespace dovetail;

namespace {

constexpr double kPi = glm::pi<double>();

// The area of a regular n-gon over that of its circle: rings of n corners
// cut every circle of a surface of revolution so (the quads between two
// rings are planar trapezoids, so the solid is exactly those polygons).
double polygonFactor(int n) { return std::sin(2.0 * kPi / n) / (2.0 * kPi / n); }

// Each connected part's enclosed volume (divergence theorem over its faces).
std::vector<double> partVolumes(const Mesh& mesh) {
    WeldedMesh welded = weldTriangles(mesh.positions);
    HalfEdgeMesh& m = welded.mesh;
    std::vector<int> part(m.n_faces(), -1);
    std::vector<double> volumes;
    for (auto start : m.faces()) {
        if (part[start.idx()] >= 0) continue;
        const int index = static_cast<int>(volumes.size());
        volumes.push_back(0.0);
        std::vector<OpenMesh::FaceHandle> stack{start};
        part[start.idx()] = index;
        while (!stack.empty()) {
            OpenMesh::FaceHandle face = stack.back();
            stack.pop_back();
            std::vector<glm::dvec3> corners;
            for (auto vertex : m.fv_range(face)) {
                const auto& p = m.point(vertex);
                corners.emplace_back(p[0], p[1], p[2]);
            }
            volumes[index] += glm::dot(corners[0], glm::cross(corners[1], corners[2])) / 6.0;
            for (auto neighbour : m.ff_range(face))
                if (part[neighbour.idx()] < 0) {
                    part[neighbour.idx()] = index;
                    stack.push_back(neighbour);
                }
        }
    }
    return volumes;
}

void expectClosedSolid(const Mesh& mesh, size_t parts) {
    SurfaceCheck check = checkSurface(mesh.positions);
    EXPECT_EQ(check.triangles, mesh.triangleCount()) << mesh.name;
    EXPECT_EQ(check.degenerateTriangles, 0u) << mesh.name;
    EXPECT_EQ(check.unlinkedTriangles, 0u) << mesh.name;
    EXPECT_EQ(check.boundaryEdges, 0u) << mesh.name;
    EXPECT_TRUE(check.manifold()) << mesh.name;
    EXPECT_EQ(check.inconsistentEdges, 0u) << mesh.name;
    EXPECT_TRUE(check.closedSurface()) << mesh.name;
    // Outward part by part (one part inside out would still leave the sum positive).
    std::vector<double> volumes = partVolumes(mesh);
    EXPECT_EQ(volumes.size(), parts) << mesh.name;
    for (double volume : volumes) EXPECT_GT(volume, 0.0) << mesh.name;
}

}  // namespace

TEST(SampleMeshes, TheCranialPlateIsAClosedShellOfTheSphere) {
    const double radius = 70.0, halfAngle = 28.0, thickness = 2.5;
    const int rings = 24, segments = 40;
    Mesh plate = cranialPlate(radius, halfAngle, thickness, rings, segments);
    expectClosedSolid(plate, 1);
    // A spherical shell segment: 2 pi / 3 (1 - cos a) (R^3 - r^3), its rings
    // cut to 40-gons. The facets between rings are chords of the spheres,
    // within R (1 - cos(da / 2)) < 0.004 mm of them (da = 28 / 24 degrees),
    // for both surfaces: under 2e-3 of the 2.5 mm thickness.
    const double inner = radius - thickness;
    const double shell = 2.0 * kPi / 3.0 * (1.0 - std::cos(glm::radians(halfAngle))) *
                         (std::pow(radius, 3) - std::pow(inner, 3));
    const double expected = shell * polygonFactor(segments);
    EXPECT_NEAR(checkSurface(plate.positions).enclosedVolume, expected, 2e-3 * expected);
}

TEST(SampleMeshes, TheGlassAndItsLiquidAreClosedCylinders) {
    const double radius = 30.0, height = 70.0, wall = 2.0;
    const int segments = 64;
    Mesh glass = glassContainer(radius, height, wall, segments);
    expectClosedSolid(glass, 1);
    // The outer cylinder less the inner one above the bottom: exact for 64-gons.
    const double inner = radius - wall;
    const double glassVolume = kPi * (radius * radius * height - inner * inner * (height - wall));
    EXPECT_NEAR(checkSurface(glass.positions).enclosedVolume, glassVolume * polygonFactor(segments),
                1e-9 * glassVolume);

    const double liquidRadius = 27.5, level = 45.0, bottom = 2.5;  // bottom: containerLiquid's
    Mesh liquid = containerLiquid(liquidRadius, level, segments);
    expectClosedSolid(liquid, 1);
    const double liquidVolume = kPi * liquidRadius * liquidRadius * (level - bottom);
    EXPECT_NEAR(checkSurface(liquid.positions).enclosedVolume, liquidVolume * polygonFactor(segments),
                1e-9 * liquidVolume);
}

TEST(SampleMeshes, TheScalpelIsABladeAndAHandleBothClosed) {
    const double bladeLength = 40.0, handleLength = 110.0;
    Mesh knife = scalpel(bladeLength, handleLength);
    expectClosedSolid(knife, 2);
    // The blade: 0.6 mm thick over the outline from back (2 t) to belly
    // (9 sin(pi t / 2)), t = x / length: length (1 + 18 / pi) in area. Its
    // 24 straight steps are the trapezoid rule: error under length h^2 / 12
    // max|f''| = 40 / 576 / 12 * 9 (pi / 2)^2 = 0.13 mm^2 (h = 1 / 24 in t).
    const double blade = 0.6 * bladeLength * (1.0 + 18.0 / kPi);
    // The handle: a frustum of octagons of radius 4 to 3, flattened to 0.45 in z.
    const double r0 = 4.0, r1 = 3.0;
    const double octagon = 0.5 * 8 * std::sin(2.0 * kPi / 8);  // area of the unit-radius octagon
    const double handle = 0.45 * octagon * handleLength * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0;
    EXPECT_NEAR(checkSurface(knife.positions).enclosedVolume, blade + handle, 0.6 * 0.13 + 1e-9 * handle);
}
