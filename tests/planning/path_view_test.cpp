// The view perpendicular to a scalpel's path (planning/path_view.h): an
// oblique slice of a procedural sphere is a disc of the radius the plane's
// distance from the centre gives, centred on the centre's foot; the
// structure tint marks the same disc; the camera looks along the path.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "planning/path_view.h"
#include "scene/procedural.h"

using namespace dovetail;

namespace {

constexpr double kSpacing = 0.5;  // mm
constexpr double kRadius = 20.0;  // mm

// A sphere of radius 20 mm, value 1 inside and 0 outside, at the centre of a
// 96^3 grid of 0.5 mm voxels placed with its corner at the origin.
Volume sphereVolume() {
    ProceduralVolume description;
    description.shape = VolumeShape::Sphere;
    description.dims = glm::ivec3(96);
    description.spacing = glm::dvec3(kSpacing);
    description.radius = kRadius;
    Volume volume;
    generateVolume(description, volume);
    return volume;
}

struct Disc {
    double area = 0.0;          // mm^2
    glm::dvec3 centroid{0.0};   // world mm
};

// The pixels whose sample reaches 0.5: the trilinear iso-surface between the
// inside voxels (1) and the outside ones (0).
Disc discOf(const Volume& volume, const SliceFrame& frame) {
    SliceShading edge;
    edge.windowCenter = 0.5;
    edge.windowWidth = 1e-9;
    Image image = sliceImage(volume, frame, edge);
    Disc disc;
    size_t count = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const glm::vec4& p = image.at(x, y);
            if (!(p.a > 0 && p.r >= 0.5f)) continue;
            ++count;
            disc.centroid += frame.world({x + 0.5, y + 0.5});
        }
    const double pixelArea = frame.millimetresPerPixel * frame.millimetresPerPixel;
    disc.area = double(count) * pixelArea;
    if (count) disc.centroid /= double(count);
    return disc;
}

}  // namespace

TEST(PathView, ObliqueSliceOfASphereIsADiscOfTheRightRadius) {
    const Volume volume = sphereVolume();
    const glm::dvec3 centre = glm::dvec3(volume.indexToWorld() * glm::dvec4(47.5, 47.5, 47.5, 1.0));
    // Paths in three directions, none along a grid axis, each plane 12 mm from the centre.
    for (const glm::dvec3 direction : {glm::dvec3(1, 2, 2), glm::dvec3(-3, 1, 0.5), glm::dvec3(0.2, -0.3, 1)}) {
        const glm::dvec3 along = glm::normalize(direction);
        ScalpelPath path;
        path.entry = centre - 40.0 * along;
        path.target = centre + 40.0 * along;
        path.depth = 40.0 - 12.0;  // the tip 12 mm before the centre
        const SliceFrame frame = pathSliceFrame(path, glm::dmat4(1.0), 60.0, 240, 240);
        EXPECT_NEAR(glm::length(frame.axes.normal() - along), 0.0, 1e-12);
        const double expected = std::sqrt(kRadius * kRadius - 12.0 * 12.0);  // 16 mm
        const Disc disc = discOf(volume, frame);
        const double radius = std::sqrt(disc.area / std::numbers::pi);
        // The voxelised sphere's surface lies within half a voxel diagonal of
        // the true one (a voxel is in when its centre is), the 0.5 iso-surface
        // within one spacing of the voxel centres either side, and the pixel
        // count adds at most half a pixel (0.25 mm) to the radius.
        const double bound = 0.5 * std::sqrt(3.0) * kSpacing + 0.5 * frame.millimetresPerPixel;
        EXPECT_NEAR(radius, expected, bound) << "direction " << direction.x << " " << direction.y << " " << direction.z;
        // The disc's centre: the sphere's centre's foot on the plane, the point
        // on the path 12 mm before it. Symmetric errors cancel: a pixel's width.
        EXPECT_NEAR(glm::length(disc.centroid - (centre - 12.0 * along)), 0.0, frame.millimetresPerPixel);
    }
}

TEST(PathView, StructureTintMarksTheThresholdedDisc) {
    const Volume volume = sphereVolume();
    const glm::dvec3 centre = glm::dvec3(volume.indexToWorld() * glm::dvec4(47.5, 47.5, 47.5, 1.0));
    ScalpelPath path;
    path.entry = centre + glm::dvec3(0, 0, 30);
    path.target = centre - glm::dvec3(0, 0, 30);
    path.depth = 30.0;  // through the centre: a 20 mm disc
    const SliceFrame frame = pathSliceFrame(path, glm::dmat4(1.0), 60.0, 120, 120);
    Image image(frame.width, frame.height);
    const size_t tinted = tintStructure(image, volume, frame, 0.5, glm::vec3(1, 0, 0), 1.0f);
    const double area = double(tinted) * frame.millimetresPerPixel * frame.millimetresPerPixel;
    const double bound = 0.5 * std::sqrt(3.0) * kSpacing + 0.5 * frame.millimetresPerPixel;
    EXPECT_NEAR(std::sqrt(area / std::numbers::pi), kRadius, bound);
    // Inside red, the corners (outside the sphere) untouched.
    EXPECT_EQ(image.at(60, 60), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(image.at(2, 2), glm::vec4(0));
}

TEST(PathView, CameraLooksAlongThePathWithTheSlicesUp) {
    ScalpelPath path;
    path.entry = {10, -20, 60};
    path.target = {10, 20, 20};  // forward and down at 45 degrees
    Camera current;
    current.eye = {0, 0, 500};
    current.center = {0, 0, 0};
    const Camera camera = cameraAlongPath(path, current, glm::dmat4(1.0));
    const glm::dvec3 along = glm::normalize(path.target - path.entry);
    EXPECT_NEAR(glm::length(camera.viewDirection() - along), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(camera.center - path.target), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(camera.eye - camera.center), 500.0, 1e-9);  // the distance kept
    // Up: superior (+z) made perpendicular to the path, as the slice's up.
    EXPECT_NEAR(glm::dot(camera.up, along), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(camera.up - glm::normalize(glm::dvec3(0, 1, 1))), 0.0, 1e-12);
    const SliceFrame frame = pathSliceFrame(path, glm::dmat4(1.0), 60.0, 10, 10);
    EXPECT_NEAR(glm::length(camera.up + frame.axes.down), 0.0, 1e-12);
}
