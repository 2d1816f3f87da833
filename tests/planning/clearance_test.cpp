// Clearance against closed forms. A volume's distances are bounded by the
// derivation in docs/design.md ("Clearance"): at a point p outside the
// structure the reported distance d is the distance to a point of the
// threshold surface on the segment to a nearest foreground voxel centre c, so
//   true(p) <= d <= |p - c| <= true(p) + h,
// h = half the voxel diagonal, where every point of the threshold surface
// lies within h of a foreground centre (it does for a binary box at T = 0.5:
// its faces lie half a voxel beyond the outer centres).
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "planning/clearance.h"
#include "tests/planning/planning_test_scenes.h"

using namespace dovetail;


TEST(Clearance, SphereAboveABoxVolumesFaceAtEachVertexWithinHalfAVoxelDiagonal) {
    const glm::dvec3 spacing(0.8, 0.8, 1.5);
    Volume box = boxVolume({40, 40, 30}, spacing, {2, 2, 0}, {37, 37, 9});
    // The volume turned and moved: the clearance is measured in the world.
    box.transform = glm::rotate(glm::translate(glm::dmat4(1.0), {-10.0, 4.0, 2.0}), 0.4, glm::dvec3(1, -2, 0.5));
    // The top face (binary 1 inside, 0 outside, T = 0.5): half a voxel above the top centres, z index 9.5.
    glm::dmat4 toWorld = box.indexToWorld();
    glm::dvec3 faceCentre = apply(toWorld, {19.5, 19.5, 9.5});
    glm::dvec3 normal = glm::normalize(glm::dvec3(glm::transpose(glm::inverse(glm::dmat3(toWorld))) * glm::dvec3(0, 0, 1)));
    const double radius = 6.0, gap = 3.3;
    // The sphere's south pole (its mesh's -z) faces the face, gap mm above it.
    glm::dmat4 pose = glm::translate(glm::dmat4(1.0), faceCentre + (gap + radius) * normal) *
                      glm::dmat4(glm::dmat3(box.transform)) * glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0, 0, 1));
    Mesh sphere = sphereMesh(radius, pose);

    MeshSamples samples(sphere);
    VolumeDistanceField field(box, 0.5);
    ClearanceResult result = clearanceToVolume(sphere, samples, box, field, {});
    ASSERT_TRUE(result.found);
    double h = 0.5 * glm::length(spacing);
    EXPECT_DOUBLE_EQ(result.structureBound, h);
    // Tighter on a flat face, from the crossing: a vertex d above the plane,
    // its nearest centre sigma = s_z / 2 below it and e to the side
    // (e^2 <= (s_x^2 + s_y^2) / 4: the top layer's centre nearest its
    // projection), is measured to where the segment between them crosses the
    // plane, d * sqrt(1 + e^2 / (d + sigma)^2) <= d + d e^2 / (2 (d + sigma)^2),
    // at most d + e^2 / (8 sigma) (at d = sigma). Plus the bisection's last
    // interval: 2^-10 of at most one voxel diagonal in index units, at most
    // sqrt(3) * 1.5 mm * 2^-10 in the world.
    const double flatFaceBound = (spacing.x * spacing.x + spacing.y * spacing.y) / 4.0 / (4.0 * spacing.z) +
                                 std::sqrt(3.0) * spacing.z / 1024.0;
    for (size_t i = 0; i < samples.vertices.size(); ++i) {
        // Every vertex projects onto the face (28.8 mm across, the sphere 12), so its distance is the plane's.
        double analytic = glm::dot(apply(pose, samples.vertices[i]) - faceCentre, normal);
        EXPECT_GE(result.vertexDistances[i], analytic - 1e-9) << "vertex " << i;
        EXPECT_LE(result.vertexDistances[i], analytic + h) << "vertex " << i;
        EXPECT_LE(result.vertexDistances[i], analytic + flatFaceBound) << "vertex " << i;
    }
    // The pole is a vertex on the sphere: the minimum is the gap.
    EXPECT_GE(result.minimum, gap - 1e-9);
    EXPECT_LE(result.minimum, gap + h);
    EXPECT_NEAR(glm::length(result.meshPoint - (faceCentre + gap * normal)), 0.0, 1e-9);
    // Its nearest point is on the face: at the plane and below the pole within h.
    EXPECT_NEAR(glm::dot(result.structurePoint - faceCentre, normal), 0.0, h);
    EXPECT_LE(glm::length(result.structurePoint - faceCentre), h + 1e-9);
    // Bands: every vertex counted once, in the band of its distance.
    EXPECT_EQ(result.bandCounts[0] + result.bandCounts[1] + result.bandCounts[2], samples.vertices.size());
    size_t green = 0;
    for (double d : result.vertexDistances) green += d >= 5.0;
    EXPECT_EQ(result.bandCounts[2], green);
    EXPECT_GT(result.bandCounts[1], 0u);  // the cap from 3.3 to 5 mm
}

TEST(Clearance, SphereBesideATubeVolumeAtEachVertexWithinHalfAVoxelDiagonal) {
    const double spacing = 1.0, tubeRadius = 6.0, radius = 5.0, gap = 4.2;
    const glm::dvec2 axis(14.3, 20.6);
    Volume tube = tubeVolume({64, 42, 40}, spacing, axis, tubeRadius);
    glm::dmat4 toWorld = tube.indexToWorld();
    glm::dvec3 axisPoint = apply(toWorld, {axis.x, axis.y, 0.0}), axisDirection(0, 0, 1);
    // The sphere beside the tube in +x, halfway along it; turned so no pole faces it.
    glm::dvec3 centre = apply(toWorld, {axis.x, axis.y, 19.7}) + glm::dvec3(tubeRadius + gap + radius, 0, 0);
    glm::dmat4 pose = glm::rotate(glm::translate(glm::dmat4(1.0), centre), 1.1, glm::dvec3(0.3, 1, 0.2));
    Mesh sphere = sphereMesh(radius, pose);

    MeshSamples samples(sphere);
    VolumeDistanceField field(tube, 0.5);
    ClearanceResult result = clearanceToVolume(sphere, samples, tube, field, {});
    ASSERT_TRUE(result.found);
    double h = 0.5 * std::sqrt(3.0) * spacing, surface = tubeSurfaceBound(spacing, tubeRadius);
    auto cylinderDistance = [&](const glm::dvec3& p) {
        glm::dvec3 offset = p - axisPoint;
        return glm::length(offset - glm::dot(offset, axisDirection) * axisDirection) - tubeRadius;
    };
    double analyticMinimum = 1e300;
    for (size_t i = 0; i < samples.vertices.size(); ++i) {
        double analytic = cylinderDistance(apply(pose, samples.vertices[i]));
        analyticMinimum = std::min(analyticMinimum, analytic);
        EXPECT_GE(result.vertexDistances[i], analytic - surface) << "vertex " << i;
        EXPECT_LE(result.vertexDistances[i], analytic + h) << "vertex " << i;
    }
    // The samples' minimum: the vertices' (and the centroids', which lie
    // inside the sphere, so no nearer than the surface's gap).
    EXPECT_LE(result.minimum, analyticMinimum + h);
    EXPECT_GE(result.minimum, gap - surface);
    EXPECT_NEAR(cylinderDistance(result.structurePoint), 0.0, surface + 1e-9);
    // The sphere's own surface comes to `gap`: within the sampling bound of the samples' minimum.
    EXPECT_LE(result.minimum - result.samplingBound, gap);
}

TEST(Clearance, InsideTheStructureTheDistanceIsZero) {
    Volume box = boxVolume({20, 20, 20}, glm::dvec3(1.0), {0, 0, 0}, {19, 19, 9});
    Mesh sphere = sphereMesh(3.0, glm::translate(glm::dmat4(1.0), apply(box.indexToWorld(), {10, 10, 9.5})));
    MeshSamples samples(sphere);
    ClearanceResult result = clearanceToVolume(sphere, samples, box, VolumeDistanceField(box, 0.5), {});
    EXPECT_EQ(result.minimum, 0.0);
    EXPECT_GT(result.bandCounts[0], 0u);
}

TEST(Clearance, AnEmptyStructureFindsNothing) {
    Volume box = boxVolume({8, 8, 8}, glm::dvec3(1.0), {0, 0, 0}, {7, 7, 7});
    Mesh sphere = sphereMesh(3.0, glm::dmat4(1.0));
    MeshSamples samples(sphere);
    VolumeDistanceField field(box, 2.0);  // every voxel is 1: none at 2
    EXPECT_TRUE(field.empty());
    EXPECT_FALSE(clearanceToVolume(sphere, samples, box, field, {}).found);
}

TEST(Clearance, TwoSpheresAtAKnownGap) {
    const double a = 5.0, b = 7.0, gap = 8.25;
    glm::dvec3 direction = glm::normalize(glm::dvec3(1, 2, -2));
    // Both poles on the line between the centres (each mesh's z turned onto
    // it): the nearest points are the poles, vertices on both spheres.
    glm::dmat3 turn(glm::rotate(glm::dmat4(1.0), std::acos(direction.z),
                                glm::normalize(glm::cross(glm::dvec3(0, 0, 1), direction))));
    glm::dvec3 centreA(3, -1, 4), centreB = centreA + (a + b + gap) * direction;
    Mesh sphereA = sphereMesh(a, glm::translate(glm::dmat4(1.0), centreA) * glm::dmat4(turn));
    // B's south pole (-z) faces A; B also scaled uniformly (a similarity) from radius 3.5.
    Mesh sphereB = sphereMesh(b / 2.0, glm::scale(glm::translate(glm::dmat4(1.0), centreB) * glm::dmat4(turn),
                                                  glm::dvec3(2.0)));
    sphereB.id = 3;
    MeshSamples samples(sphereA);
    ClearanceResult result = clearanceToMesh(sphereA, samples, sphereB, buildMeshBvh(sphereB), {});
    ASSERT_TRUE(result.found);
    EXPECT_NEAR(result.minimum, gap, 1e-9);
    EXPECT_NEAR(glm::length(result.meshPoint - (centreA + a * direction)), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(result.structurePoint - (centreB - b * direction)), 0.0, 1e-9);
    EXPECT_EQ(result.structureBound, 0.0);
    // Every vertex of A is at least the gap from B (B's triangles lie inside its sphere, A's vertices on A's).
    for (double d : result.vertexDistances) EXPECT_GE(d, gap - 1e-9);

    // A non-uniform scale of B (an ellipsoid, semi-axis 7 along the line as before): searched in the world.
    sphereB.transform = glm::scale(glm::translate(glm::dmat4(1.0), centreB) * glm::dmat4(turn), glm::dvec3(1.5, 3.0, 2.0));
    ClearanceResult stretched = clearanceToMesh(sphereA, samples, sphereB, buildMeshBvh(sphereB), {});
    EXPECT_NEAR(stretched.minimum, gap, 1e-9);
}

TEST(Clearance, CacheBuildsTheFieldOnceAndFollowsTheMeshAndVolumeAsTheyMove) {
    Volume box = boxVolume({30, 30, 20}, glm::dvec3(1.0), {0, 0, 0}, {29, 29, 5});
    Mesh sphere = sphereMesh(4.0, glm::translate(glm::dmat4(1.0), apply(box.indexToWorld(), {15, 15, 5.5}) +
                                                                        glm::dvec3(0, 0, 9.0)));
    ClearanceCache cache;
    const VolumeDistanceField* first = &cache.field(box, 0.5);
    ClearanceResult before = cache.toVolume(sphere, box, 0.5, {});
    EXPECT_NEAR(before.minimum, 5.0, before.structureBound);
    // The mesh 2 mm down and the volume 1 mm up: 2 mm closer, the same field.
    sphere.transform = glm::translate(glm::dmat4(1.0), {0, 0, -2.0}) * sphere.transform;
    box.transform = glm::translate(glm::dmat4(1.0), {0, 0, 1.0});
    ClearanceResult after = cache.toVolume(sphere, box, 0.5, {});
    EXPECT_EQ(&cache.field(box, 0.5), first);
    EXPECT_NEAR(after.minimum, 2.0, after.structureBound);
    ClearanceResult fresh = clearanceToVolume(sphere, MeshSamples(sphere), box, VolumeDistanceField(box, 0.5), {});
    EXPECT_EQ(after.minimum, fresh.minimum);
    EXPECT_NE(&cache.field(box, 0.7), first);  // another threshold, another field
}

TEST(Clearance, ConfigurableBands) {
    ClearanceBands bands{1.0, 3.0};
    EXPECT_EQ(bandOf(0.99, bands), ClearanceBand::Red);
    EXPECT_EQ(bandOf(1.0, bands), ClearanceBand::Amber);
    EXPECT_EQ(bandOf(2.99, bands), ClearanceBand::Amber);
    EXPECT_EQ(bandOf(3.0, bands), ClearanceBand::Green);
}
