// The scalpel path: the blade placed on the line, and its clearance profile
// past a straight vessel at a known distance, against the closed form.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/planning/planning_test_scenes.h"
#include "planning/scalpel_path.h"

using namespace dovetail;

namespace {

// A needle along +x from its tip at the origin (the scalpel's convention),
// `length` long and 2 * halfWidth square across.
Mesh needle(double length, double halfWidth) {
    Mesh mesh;
    mesh.id = 7;
    mesh.name = "needle";
    generateMesh({.shape = MeshShape::Box, .size = {length, 2 * halfWidth, 2 * halfWidth}}, mesh);
    for (glm::dvec3& p : mesh.positions) p.x += 0.5 * length;
    return mesh;
}

}  // namespace

TEST(ScalpelPath, PoseHasItsTipAtTheDepthAndItsHandleBehind) {
    ScalpelPath path;
    path.entry = {10, -5, 3};
    path.target = {10 + 30, -5 + 40, 3};  // 50 mm along (0.6, 0.8, 0)
    glm::dmat4 pose = scalpelPose(path, 20.0);
    glm::dvec3 along(0.6, 0.8, 0.0);
    EXPECT_NEAR(glm::length(apply(pose, {0, 0, 0}) - (path.entry + 20.0 * along)), 0.0, 1e-12);
    // The handle (mesh +x) back toward the entry; a rigid pose.
    EXPECT_NEAR(glm::length(apply(pose, {1, 0, 0}) - (path.entry + 19.0 * along)), 0.0, 1e-12);
    glm::dmat3 linear(pose);
    EXPECT_NEAR(glm::determinant(linear), 1.0, 1e-12);
    glm::dmat3 gram = glm::transpose(linear) * linear;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(gram[i][j], i == j ? 1.0 : 0.0, 1e-12);
    // The blade's y toward world +z.
    EXPECT_NEAR(linear[1].z, 1.0, 1e-12);
    path.target = path.entry;
    EXPECT_THROW(scalpelPose(path, 0.0), std::invalid_argument);
}

// A vessel of radius R along the volume's z; the path runs along x, passing
// c mm from the vessel's axis at depth z0. The needle from its tip at depth d
// back 60 mm covers the path's depths [d - 60, d], whose nearest approach to
// the axis is sqrt(c^2 + max(0, z0 - d)^2): the profile less R. Under the
// margin m first where that is m: d* = z0 - sqrt((m + R)^2 - c^2).
TEST(ScalpelPath, ProfilePastAStraightVesselEqualsTheClosedFormWithinHalfAVoxel) {
    const double spacing = 0.5, radius = 3.0, c = 4.0, margin = 2.0, halfWidth = 0.01, z0 = 20.0;
    const glm::dvec2 axis(70.3, 30.6);
    Scene scene;
    scene.volumes.push_back(tubeVolume({120, 60, 80}, spacing, axis, radius));
    scene.volumes[0].name = "vessel";
    scene.meshes.push_back(needle(60.0, halfWidth));
    glm::dvec3 axisPoint = apply(scene.volumes[0].indexToWorld(), {axis.x, axis.y, 40.0});
    ScalpelPath path;
    path.mesh = 7;
    path.entry = axisPoint + glm::dvec3(-z0, c, 0.0);
    path.target = path.entry + glm::dvec3(40.0, 0.0, 0.0);
    path.margin = margin;
    path.structure = {1, 0.5};
    path.profileSamples = 9;  // every 5 mm: the first depth under the margin (17) is found between samples
    ClearanceCache cache;
    PathProfile profile = clearanceProfile(scene, path, cache);
    ASSERT_EQ(profile.samples.size(), 9u);

    double h = 0.5 * std::sqrt(3.0) * spacing, surface = tubeSurfaceBound(spacing, radius);
    // The needle's surface lies within halfWidth * sqrt(2) of its axis.
    double across = halfWidth * std::sqrt(2.0);
    EXPECT_LE(profile.samplingBound, 0.25);
    auto analytic = [&](double d) { return std::hypot(c, std::max(0.0, z0 - d)) - radius; };
    for (const ProfileSample& sample : profile.samples) {
        // Each distance: at least the blade's true one less the surface's
        // interpolation bound; at most its true one plus h (the structure)
        // plus the sampling bound (the nearest sample to the true nearest
        // point).
        EXPECT_GE(sample.distance, analytic(sample.depth) - across - surface) << "depth " << sample.depth;
        EXPECT_LE(sample.distance, analytic(sample.depth) + across + h + profile.samplingBound)
            << "depth " << sample.depth;
    }
    ASSERT_TRUE(profile.firstDepthUnderMargin.has_value());
    // The profile falls at slope (z0 - d) / sqrt(c^2 + (z0 - d)^2) = 3 / 5 at
    // d*: a distance error e moves the crossing by at most e / (3 / 5) (the
    // slope only grows before d*, where the profile is convex).
    double expected = z0 - std::sqrt((margin + radius) * (margin + radius) - c * c);
    double error = across + h + profile.samplingBound;
    EXPECT_NEAR(*profile.firstDepthUnderMargin, expected, error / 0.6);
    EXPECT_NEAR(expected, 17.0, 1e-12);
}

TEST(ScalpelPath, NoDepthUnderTheMarginWhenThePathStaysClear) {
    const double spacing = 0.5, radius = 3.0;
    const glm::dvec2 axis(70.3, 30.6);
    Scene scene;
    scene.volumes.push_back(tubeVolume({120, 60, 80}, spacing, axis, radius));
    scene.meshes.push_back(needle(60.0, 0.01));
    glm::dvec3 axisPoint = apply(scene.volumes[0].indexToWorld(), {axis.x, axis.y, 40.0});
    ScalpelPath path;
    path.mesh = 7;
    path.entry = axisPoint + glm::dvec3(-20.0, 9.0, 0.0);  // 6 mm from the vessel's wall at best
    path.target = path.entry + glm::dvec3(40.0, 0.0, 0.0);
    path.margin = 2.0;
    path.structure = {1, 0.5};
    path.profileSamples = 9;
    ClearanceCache cache;
    PathProfile profile = clearanceProfile(scene, path, cache);
    EXPECT_FALSE(profile.firstDepthUnderMargin.has_value());
    path.structure = {99, 0.5};
    EXPECT_THROW(clearanceProfile(scene, path, cache), std::invalid_argument);
}
