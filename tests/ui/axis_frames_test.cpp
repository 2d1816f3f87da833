// Frames and absolute poses (ui/axis_frames.h).
#include <gtest/gtest.h>

#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/transform.h"
#include "ui/axis_frames.h"

namespace dovetail {
namespace {

// Entries of rotations are O(1) and positions O(1e3) mm after a few dozen
// operations: double rounding leaves ~1e-13; 1e-9 is far above it and far
// below a wrong convention (whole degrees, a sign).
constexpr double kTolerance = 1e-9;

void expectMatrixNear(const glm::dmat4& actual, const glm::dmat4& expected, double tolerance) {
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            EXPECT_NEAR(actual[column][row], expected[column][row], tolerance) << "[" << column << "][" << row << "]";
}

void expectOrthonormalRightHanded(const glm::dmat3& axes) {
    glm::dmat3 gram = glm::transpose(axes) * axes;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(gram[i][j], i == j ? 1.0 : 0.0, kTolerance);
    EXPECT_NEAR(glm::determinant(axes), 1.0, kTolerance);
}

TEST(AxisFrames, EulerAnglesRoundTrip) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> turn(-179.0, 179.0), tilt(-89.0, 89.0);
    for (int i = 0; i < 500; ++i) {
        glm::dvec3 degrees(turn(random), tilt(random), turn(random));
        glm::dvec3 back = eulerDegreesFromRotation(rotationFromEulerDegrees(degrees));
        // Near y = +-89 degrees x and z are conditioned by 1 / cos(y) = 57.
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], degrees[k], 1e-10) << k;
    }
}

// The convention in words: rotations about the fixed x, then y, then z axes.
TEST(AxisFrames, EulerAnglesFollowTheSceneFilesConvention) {
    const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    EXPECT_LT(glm::length(rotationFromEulerDegrees({0, 0, 90}) * x - y), kTolerance);
    EXPECT_LT(glm::length(rotationFromEulerDegrees({90, 0, 0}) * y - z), kTolerance);
    // x first (y to z), then y (z to x): y ends on x. The other order would leave y on z.
    EXPECT_LT(glm::length(rotationFromEulerDegrees({90, 90, 0}) * y - x), kTolerance);
    // A mesh placed by the scene file's translate and rotate_deg has that pose in the world.
    glm::dvec3 translate(12.5, -40.0, 300.25), rotate(20.0, -35.0, 110.0);
    Pose pose = poseInFrame(composeTransform(translate, rotate, glm::dvec3(2.0, 1.0, 0.5)), worldFrame());
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(pose.positionMm[k], translate[k], kTolerance);
        EXPECT_NEAR(pose.rotationDegrees[k], rotate[k], kTolerance);
    }
}

TEST(AxisFrames, GimbalLockKeepsTheRotation) {
    for (double tilt : {90.0, -90.0}) {
        glm::dmat3 rotation = rotationFromEulerDegrees({30.0, tilt, 50.0});
        glm::dvec3 degrees = eulerDegreesFromRotation(rotation);
        EXPECT_NEAR(degrees.y, tilt, 1e-6);
        EXPECT_EQ(degrees.x, 0.0);
        expectMatrixNear(glm::dmat4(rotationFromEulerDegrees(degrees)), glm::dmat4(rotation), kTolerance);
    }
}

AxisFrame obliqueFrame() {
    glm::dmat4 placement = composeTransform({-118.0, 82.5, 1040.0}, {15.0, -25.0, 70.0}, glm::dvec3(1.0));
    return AxisFrame{glm::dvec3(placement[3]), glm::dmat3(placement)};
}

TEST(AxisFrames, PoseInAFrameRoundTripsAndKeepsScale) {
    AxisFrame frame = obliqueFrame();
    // Scaled and sheared after the rotation, as a "matrix" transform may be.
    glm::dmat4 shear(1.0);
    shear[1][0] = 0.3;
    glm::dmat4 mesh = composeTransform({40.0, -7.0, 980.0}, {-60.0, 10.0, 145.0}, {1.5, 0.5, 2.0}) * shear;

    Pose pose = poseInFrame(mesh, frame);
    expectMatrixNear(transformWithPose(mesh, pose, frame), mesh, kTolerance);

    Pose wanted{{1.25, -3.5, 200.0}, {33.0, -12.0, 170.0}};
    glm::dmat4 moved = transformWithPose(mesh, wanted, frame);
    Pose back = poseInFrame(moved, frame);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(back.positionMm[k], wanted.positionMm[k], kTolerance);
        EXPECT_NEAR(back.rotationDegrees[k], wanted.rotationDegrees[k], kTolerance);
        // The mesh keeps its size and shape: column lengths and the angles between them.
        EXPECT_NEAR(glm::length(glm::dvec3(moved[k])), glm::length(glm::dvec3(mesh[k])), kTolerance);
    }
    EXPECT_NEAR(glm::dot(glm::dvec3(moved[0]), glm::dvec3(moved[1])),
                glm::dot(glm::dvec3(mesh[0]), glm::dvec3(mesh[1])), kTolerance);

    // Position is measured along the frame's axes from its origin: 10 mm along
    // the frame's second axis in the world is +10 in y.
    glm::dmat4 shifted = glm::translate(glm::dmat4(1.0), frame.axis(1) * 10.0) * mesh;
    EXPECT_NEAR(poseInFrame(shifted, frame).positionMm.y - pose.positionMm.y, 10.0, kTolerance);
    EXPECT_NEAR(poseInFrame(shifted, frame).positionMm.x - pose.positionMm.x, 0.0, kTolerance);
}

TEST(AxisFrames, MirroredMeshRoundTrips) {
    glm::dmat4 mesh = composeTransform({5.0, 6.0, 7.0}, {10.0, 20.0, 30.0}, {-1.0, 1.0, 1.0});
    AxisFrame local = meshLocalFrame(mesh);
    expectOrthonormalRightHanded(local.axes);
    Pose pose = poseInFrame(mesh, worldFrame());
    expectMatrixNear(transformWithPose(mesh, pose, worldFrame()), mesh, kTolerance);
}

TEST(AxisFrames, MeshLocalAxesAreTheTransformsOrthonormalised) {
    glm::dmat4 shear(1.0);
    shear[1][0] = 0.4;  // y leans towards x
    glm::dmat4 mesh = composeTransform({1.0, 2.0, 3.0}, {0.0, 0.0, 30.0}, {3.0, 2.0, 0.25}) * shear;
    AxisFrame local = meshLocalFrame(mesh);
    expectOrthonormalRightHanded(local.axes);
    // x keeps its direction; y is the transform's y with its x part removed.
    EXPECT_LT(glm::length(local.axis(0) - glm::normalize(glm::dvec3(mesh[0]))), kTolerance);
    glm::dvec3 rotatedY = glm::dvec3(composeTransform({}, {0.0, 0.0, 30.0}, glm::dvec3(1.0))[1]);
    EXPECT_LT(glm::length(local.axis(1) - rotatedY), kTolerance);
    EXPECT_LT(glm::length(local.origin - glm::dvec3(1.0, 2.0, 3.0)), kTolerance);
    // A flattened transform still gives axes.
    glm::dmat4 flat = glm::scale(glm::dmat4(1.0), {2.0, 0.0, 1.0});
    expectOrthonormalRightHanded(meshLocalFrame(flat).axes);
}

// The patient frame is where the volume's transform puts LPS, whatever the
// voxel axes: NIfTI's RAS data has its x and y voxel axes towards the patient's
// right and front, and the reader's index-to-local flips them into LPS.
TEST(AxisFrames, PatientFrameIsThePlacementOfLpsNotTheVoxelAxes) {
    Volume volume;
    volume.dims = {10, 10, 10};
    volume.indexToLocal = glm::translate(glm::dmat4(1.0), {90.0, 126.0, -72.0}) *
                          glm::scale(glm::dmat4(1.0), {-1.0, -1.0, 1.0});
    AxisFrame identity = patientFrame(volume);
    expectMatrixNear(glm::dmat4(identity.axes), glm::dmat4(1.0), kTolerance);

    volume.transform = composeTransform({10.0, 0.0, -5.0}, {0.0, 0.0, 90.0}, glm::dvec3(2.0));
    AxisFrame placed = patientFrame(volume);
    expectOrthonormalRightHanded(placed.axes);
    // The patient's left (+x of LPS) now lies along world +y.
    EXPECT_LT(glm::length(placed.axis(0) - glm::dvec3(0, 1, 0)), kTolerance);
    EXPECT_LT(glm::length(placed.axis(2) - glm::dvec3(0, 0, 1)), kTolerance);
    EXPECT_LT(glm::length(placed.origin - glm::dvec3(10.0, 0.0, -5.0)), kTolerance);
}

TEST(AxisFrames, MeshCentreIsItsBoxCentreInTheWorld) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {10, 0, 0}, {0, 4, 0}, {0, 0, 6}, {10, 4, 6}, {2, 2, 2}};
    mesh.transform = composeTransform({100.0, 0.0, 0.0}, {0.0, 0.0, 90.0}, glm::dvec3(1.0));
    // Box centre (5, 2, 3), turned 90 degrees about z to (-2, 5, 3), then moved.
    EXPECT_LT(glm::length(meshCentre(mesh) - glm::dvec3(98.0, 5.0, 3.0)), kTolerance);
}

}  // namespace
}  // namespace dovetail
